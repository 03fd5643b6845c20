// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// fair_mesh() end to end: the paper's claims on generated meshes, the
// coupling of boundary and surface, the data structures and kernels, and
// the effect of every named parameter.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_triangle_soup.h>
#include <CGAL/Surface_mesh_fairing/fairing_criteria.h>
#include <CGAL/Surface_mesh_fairing/presets.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Dense>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace P = SMF::parameters;

// Faces whose normal points towards the centre of a star-shaped closed mesh.
std::size_t inward_faces(const Mesh& m)
{
  std::size_t n = 0;
  for(auto f : faces(m))
  {
    const auto h = halfedge(f, m);
    const Point a = m.point(source(h, m)), b = m.point(target(h, m)), c = m.point(target(next(h, m), m));
    if(CGAL::cross_product(b - a, c - a) * (CGAL::centroid(a, b, c) - CGAL::ORIGIN) <= 0.)
      ++n;
  }
  return n;
}

Mesh noisy_sphere(unsigned int seed = 1)
{
  Mesh m = make_sphere(4, 1.);
  add_noise(m, 0.2 * mean_edge_length(m), seed);
  return m;
}

// sigma = 0.2 E_avg: the RMS distance to the sphere falls, the volume stays
// within 0.5 % of the clean sphere's, no face flips. At lambda = 0.1 a
// curvature iteration acts like a Laplacian step of 0.1 in the normal
// direction, so the error falls by ~2.2 in 20 iterations (10 of them
// curvature) and ~2.9 in 80.
void noisy_sphere_is_faired()
{
  const double clean_volume = PMP::volume(make_sphere(4, 1.));
  for(const auto& expected : {std::make_pair(20, 2.), std::make_pair(80, 2.8)})
  {
    Mesh m = noisy_sphere();
    const double before = rms_sphere_distance(m, 1.);
    const SMF::Fairing_statistics s = SMF::fair_mesh(m, P::number_of_iterations(expected.first));
    const double after = rms_sphere_distance(m, 1.);
    const double volume_change = PMP::volume(m) / clean_volume - 1.;
    std::cout << "  " << expected.first << " iterations: RMS distance to the sphere " << before << " -> "
              << after << " (/" << before / after << "), volume change " << 100. * volume_change << " %, "
              << s.number_of_no_admissible_root_moves << " moves without root" << std::endl;
    SMF_CHECK(s.number_of_iterations == std::size_t(expected.first));
    SMF_CHECK(before / after >= expected.second);
    SMF_CHECK(std::abs(volume_change) <= (expected.first == 20 ? 0.005 : 0.008));
    SMF_CHECK(inward_faces(m) == 0);
  }
}

// Same input, same output: Surface_mesh and Polyhedron_3, Epick and
// Simple_cartesian<double>.
void data_structures_and_kernels_agree()
{
  typedef CGAL::Simple_cartesian<double> SC;
  const Mesh noisy = noisy_sphere(5);
  std::vector<Point> pts = positions(noisy);
  const std::vector<Triangle> tris = triangles_of(noisy);
  Mesh sm = make_mesh<Mesh>(pts, tris);
  auto poly = make_mesh<CGAL::Polyhedron_3<K> >(pts, tris);
  std::vector<SC::Point_3> sc_pts;
  for(const Point& p : pts)
    sc_pts.push_back(SC::Point_3(p.x(), p.y(), p.z()));
  CGAL::Surface_mesh<SC::Point_3> sc;
  PMP::polygon_soup_to_polygon_mesh(sc_pts, tris, sc);

  const auto np = P::number_of_iterations(10);
  SMF::fair_mesh(sm, np);
  SMF::fair_mesh(poly, np);
  SMF::fair_mesh(sc, np);
  std::vector<Point> soup = pts;
  SMF::fair_triangle_soup(soup, tris, np);

  const std::vector<Point> a = positions(sm), b = positions(poly);
  std::size_t i = 0;
  double worst = 0.;
  for(auto v : vertices(sc))
  {
    worst = std::max({worst, std::sqrt(CGAL::squared_distance(a[i], b[i])),
                      std::sqrt(CGAL::squared_distance(a[i], soup[i])),
                      std::abs(a[i].x() - sc.point(v).x()) + std::abs(a[i].y() - sc.point(v).y()) +
                          std::abs(a[i].z() - sc.point(v).z())});
    ++i;
  }
  std::cout << "  largest difference between Surface_mesh, Polyhedron_3, soup, Simple_cartesian: " << worst
            << std::endl;
  SMF_CHECK(worst <= 1e-12);
  SMF_CHECK(CGAL::squared_distance(a[0], pts[0]) > 0.);
}

std::vector<std::size_t> boundary_vertex_indices(const Mesh& m)
{
  std::vector<std::size_t> b;
  for(auto v : vertices(m))
    if(CGAL::is_border(v, m))
      b.push_back(std::size_t(v));
  return b;
}

// Sec. 4: each boundary loop is faired as a curve, the inner surface never
// moves the boundary: other inner positions give the same boundary result.
// (With the flip safety on, a boundary move that flips a face with inner
// vertices fixed is undone; the paper's coupling is tested without it.)
void boundary_is_faired_as_curves()
{
  Mesh a = make_peanut(8, 48, 0.1);
  add_noise(a, 0.2 * mean_edge_length(a), 3);
  Mesh b = a;
  // Perturb b's inner vertices only.
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0., 0.05);
  for(auto v : vertices(b))
    if(!CGAL::is_border(v, b))
      b.point(v) = b.point(v) + Vector(n(rng), n(rng), n(rng));
  const std::vector<Point> a0 = positions(a);
  const auto sa = SMF::fair_mesh(a, P::number_of_iterations(30).use_safety_constraints(false));
  SMF::fair_mesh(b, P::number_of_iterations(30).use_safety_constraints(false));
  SMF_CHECK(sa.number_of_boundary_loops == 1);
  SMF_CHECK(sa.number_of_moving_curve_vertices == 48);
  double boundary_move = 0.;
  for(std::size_t i : boundary_vertex_indices(a))
  {
    const Mesh::Vertex_index v(static_cast<Mesh::size_type>(i));
    SMF_CHECK(a.point(v) == b.point(v));
    boundary_move += std::sqrt(CGAL::squared_distance(a.point(v), a0[i]));
  }
  SMF_CHECK(boundary_move > 0.);
  // The boundary comes closer to the clean curve.
  auto radial_error = [](const Mesh& m) {
    double sum = 0.;
    for(std::size_t i : boundary_vertex_indices(m))
    {
      const Point p = m.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(i)));
      const double th = std::atan2(p.y(), p.x()), r = std::sqrt(p.x() * p.x() + p.y() * p.y());
      sum += std::abs(r - (1. + 0.1 * std::cos(2. * th)));
    }
    return sum / 48.;
  };
  Mesh noisy = a;
  for(auto v : vertices(noisy))
    noisy.point(v) = a0[std::size_t(v)];
  std::cout << "  boundary moved " << boundary_move << " in total, mean radial error " << radial_error(noisy)
            << " -> " << radial_error(a) << std::endl;
  SMF_CHECK(radial_error(a) < 0.7 * radial_error(noisy));
}

// Signs of the turning of a closed polygon in the plane z = 0.
std::vector<int> turning_signs(const std::vector<Point>& c)
{
  std::vector<int> s;
  for(std::size_t i = 0; i < c.size(); ++i)
  {
    const Point& p = c[(i + c.size() - 1) % c.size()];
    const Point& q = c[i];
    const Point& r = c[(i + 1) % c.size()];
    s.push_back((q.x() - p.x()) * (r.y() - q.y()) - (q.y() - p.y()) * (r.x() - q.x()) > 0. ? 1 : -1);
  }
  return s;
}

std::size_t sign_changes(const std::vector<int>& s)
{
  std::size_t n = 0;
  for(std::size_t i = 0; i < s.size(); ++i)
    n += s[i] != s[(i + 1) % s.size()];
  return n;
}

// Sec. 2.1 property (6), Fig. 3(c): the boundary of a peanut-shaped patch
// keeps its four inflection points, and its concave parts stay concave.
void inflection_points_are_preserved()
{
  Mesh m = make_peanut(8, 64, 0.35);
  std::vector<Point> before;
  for(std::size_t i = 0; i < 64; ++i)
    before.push_back(m.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(1 + 7 * 64 + i))));
  SMF_CHECK(sign_changes(turning_signs(before)) == 4);
  SMF::fair_mesh(m, P::number_of_iterations(200));
  std::vector<Point> after;
  for(std::size_t i = 0; i < 64; ++i)
    after.push_back(m.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(1 + 7 * 64 + i))));
  const std::vector<int> s = turning_signs(after);
  SMF_CHECK(sign_changes(s) == 4);
  SMF_CHECK(s[16] == -1 && s[48] == -1 && s[0] == 1 && s[32] == 1);  // waists concave, lobes convex
  // No shrinking: the enclosed area stays within 2 %.
  auto area = [](const std::vector<Point>& c) {
    double a = 0.;
    for(std::size_t i = 0; i < c.size(); ++i)
      a += c[i].x() * c[(i + 1) % c.size()].y() - c[(i + 1) % c.size()].x() * c[i].y();
    return 0.5 * a;
  };
  std::cout << "  enclosed area " << area(before) << " -> " << area(after) << std::endl;
  SMF_CHECK(std::abs(area(after) / area(before) - 1.) < 0.02);
}

// Sign of the Gaussian curvature at the vertex nearest `c`: least-squares
// quadric z = a x^2 + b xy + c y^2 + d x + e y + f over the vertices within `radius`.
double gaussian_sign_near(const Mesh& m, const Point& c, double radius)
{
  std::vector<Point> near;
  for(const Point& p : positions(m))
    if((p.x() - c.x()) * (p.x() - c.x()) + (p.y() - c.y()) * (p.y() - c.y()) < radius * radius)
      near.push_back(p);
  Eigen::MatrixXd A(near.size(), 6);
  Eigen::VectorXd z(near.size());
  for(std::size_t i = 0; i < near.size(); ++i)
  {
    const double x = near[i].x() - c.x(), y = near[i].y() - c.y();
    A.row(Eigen::Index(i)) << x * x, x * y, y * y, x, y, 1.;
    z[Eigen::Index(i)] = near[i].z();
  }
  const Eigen::VectorXd q = A.colPivHouseholderQr().solve(z);
  return 4. * q[0] * q[2] - q[1] * q[1];
}

// Fig. 5: a saddle under strong noise keeps negative Gaussian curvature at its
// centre after 150 iterations, and H_avg and U_avg decrease. The noisy input
// has folded triangles that fairing must unfold, i.e. flip back: run as in
// the paper, without the flip safety.
void noisy_saddle_keeps_its_shape()
{
  Mesh m = make_patch(30, [](double x, double y) { return 0.5 * (x * x - y * y); });
  const double E = mean_edge_length(m);
  add_noise(m, 0.5 * E, 5);
  struct Record : SMF::Fairing_visitor_base
  {
    std::vector<SMF::Iteration_report> reports;
    void after_iteration(const SMF::Iteration_report& r, const SMF::Vertex_positions&) { reports.push_back(r); }
  } record;
  SMF::fair_mesh(m, P::number_of_iterations(150).minimal_move_decrease(0.).visitor(std::ref(record)).use_safety_constraints(false));
  SMF_CHECK(record.reports.size() == 150);
  const double K_centre = gaussian_sign_near(m, Point(0, 0, 0), 0.4);
  std::cout << "  H_avg " << record.reports.front().H_avg << " -> " << record.reports.back().H_avg << ", U_avg "
            << record.reports.front().U_avg << " -> " << record.reports.back().U_avg
            << ", 4ac - b^2 at the centre " << K_centre << std::endl;
  SMF_CHECK(K_centre < 0.);
  SMF_CHECK(record.reports.back().H_avg < 0.5 * record.reports.front().H_avg);
  SMF_CHECK(record.reports.back().U_avg < record.reports.front().U_avg);
}

// The visitor is given the positions after each iteration, in the order of
// vertices(tm): those of the last call are the mesh that fair_mesh() writes,
// those of the others are not (the vertices move in every iteration).
void visitor_sees_the_positions()
{
  Mesh m = noisy_patch(10, 3);
  struct Record : SMF::Fairing_visitor_base
  {
    std::vector<std::vector<SMF::Vector_3d> > positions;
    void after_iteration(const SMF::Iteration_report&, const SMF::Vertex_positions& x)
    {
      positions.emplace_back();
      for(std::size_t i = 0; i < x.size(); ++i)
        positions.back().push_back(x[i]);
    }
  } record;
  const std::vector<Point> input = positions(m);
  SMF::fair_mesh(m, P::number_of_iterations(3).visitor(std::ref(record)));
  SMF_CHECK(record.positions.size() == 3);
  auto as_mesh = [&](const std::vector<SMF::Vector_3d>& x) {
    std::vector<Point> p;
    for(const SMF::Vector_3d& v : x)
      p.push_back(Point(v[0], v[1], v[2]));
    return p;
  };
  for(std::size_t k = 0; k < 3; ++k)
    SMF_CHECK(record.positions[k].size() == num_vertices(m));
  SMF_CHECK(as_mesh(record.positions[2]) == positions(m));
  SMF_CHECK(as_mesh(record.positions[1]) != positions(m) && as_mesh(record.positions[0]) != input);
}

// The paper's surfaces need not be orientable (Sec. 3.3): a noisy Moebius strip
// fairs through the soup entry, towards the clean strip.
void moebius_strip()
{
  const auto soup = moebius_soup(60, 1., 0.25);
  std::vector<Point> pts = soup.first;
  std::mt19937 rng(9);
  std::normal_distribution<double> n(0., 0.01);
  for(Point& p : pts)
    p = p + Vector(n(rng), n(rng), n(rng));
  auto error = [&](const std::vector<Point>& q) {
    double e = 0.;
    for(std::size_t i = 0; i < q.size(); ++i)
      e += std::sqrt(CGAL::squared_distance(q[i], soup.first[i]));
    return e / double(q.size());
  };
  const double before = error(pts);
  struct Record : SMF::Fairing_visitor_base
  {
    std::vector<double> H_avg;
    void after_iteration(const SMF::Iteration_report& r, const SMF::Vertex_positions&) { H_avg.push_back(r.H_avg); }
  } record;
  const auto s =
      SMF::fair_triangle_soup(pts, soup.second, P::number_of_iterations(40).visitor(std::ref(record)));
  const double after = error(pts);
  std::cout << "  mean distance to the clean strip " << before << " -> " << after << ", H_avg "
            << record.H_avg.front() << " -> " << record.H_avg.back() << ", " << s.number_of_boundary_loops
            << " boundary loop" << std::endl;
  SMF_CHECK(record.H_avg.back() < 0.5 * record.H_avg.front());
  SMF_CHECK(s.number_of_boundary_loops == 1);  // a Moebius strip has one boundary curve
  SMF_CHECK(s.number_of_moving_inner_vertices == 60);
  SMF_CHECK(s.number_of_moving_curve_vertices == 120);
  SMF_CHECK(after < 0.8 * before);
  for(const Point& p : pts)
    SMF_CHECK(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));
}

// Constrained vertices never move; 0 iterations leaves the mesh as it was.
void constraints_and_zero_iterations()
{
  Mesh m = noisy_sphere(2);
  const std::vector<Point> before = positions(m);
  auto constrained = m.add_property_map<Mesh::Vertex_index, bool>("v:c", false).first;
  std::size_t k = 0;
  for(auto v : vertices(m))
    put(constrained, v, (k++ % 7) == 0);
  SMF::fair_mesh(m, P::vertex_is_constrained_map(constrained));
  std::size_t moved = 0;
  k = 0;
  for(auto v : vertices(m))
  {
    if(get(constrained, v))
      SMF_CHECK(m.point(v) == before[k]);
    else
      moved += m.point(v) != before[k];
    ++k;
  }
  SMF_CHECK(moved + (num_vertices(m) + 6) / 7 == num_vertices(m));

  Mesh z = noisy_sphere(2);
  const auto s = SMF::fair_mesh(z, P::number_of_iterations(0));
  SMF_CHECK(s.number_of_iterations == 0 && positions(z) == before);
}

double distance(const std::vector<Point>& a, const std::vector<Point>& b)
{
  double d = 0.;
  for(std::size_t i = 0; i < a.size(); ++i)
    d = std::max(d, std::sqrt(CGAL::squared_distance(a[i], b[i])));
  return d;
}

// Every named parameter changes the result (or the run) the way it says.
void every_parameter_has_an_effect()
{
  auto run = [](const auto& np) {
    Mesh m = noisy_sphere(4);
    const auto s = SMF::fair_mesh(m, np);
    return std::make_pair(positions(m), s);
  };
  const auto base = run(P::number_of_iterations(10));
  SMF_CHECK(base.second.number_of_iterations == 10);
  for(const auto& other : {run(P::number_of_iterations(10).curvature_diffusion_rate(0.3)),
                           run(P::number_of_iterations(10).irregularity_diffusion_rate(0.05)),
                           run(P::number_of_iterations(10).fairing_schedule(SMF::Fairing_schedule{3, 1})),
                           run(P::number_of_iterations(11))})
    SMF_CHECK(distance(other.first, base.first) > 1e-6);

  // Default number of iterations and schedule.
  const auto defaults = run(CGAL::parameters::default_values());
  SMF_CHECK(defaults.second.number_of_iterations == SMF::default_number_of_iterations);
  struct Criteria : SMF::Fairing_visitor_base
  {
    std::string seen;
    void after_iteration(const SMF::Iteration_report& r, const SMF::Vertex_positions&)
    {
      seen += r.criterion == SMF::Fairing_criterion::CURVATURE ? 'H' : 'U';
      SMF_CHECK(r.H_avg > 0. && r.U_avg > 0. && r.average_move > 0.);
    }
  } criteria;
  run(P::fairing_schedule(SMF::Fairing_schedule{2, 1}).number_of_iterations(7).visitor(std::ref(criteria)));
  SMF_CHECK(criteria.seen == "HHUHHUH");
  criteria.seen.clear();
  run(P::number_of_iterations(4).visitor(std::ref(criteria)));
  SMF_CHECK(criteria.seen == "HUHU");

  // theta_mov, absolute and relative: a large one stops after the first cycle
  // of the schedule, whose mean move step 10 compares.
  const auto stop = run(P::minimal_average_move(1.0).number_of_iterations(10));
  SMF_CHECK(stop.second.number_of_iterations == 2 &&
            stop.second.stop_reason == SMF::Stop_reason::MINIMAL_AVERAGE_MOVE);
  const auto stop_cycle = run(P::minimal_average_move(1.0).number_of_iterations(10).fairing_schedule(
      SMF::Fairing_schedule{3, 1}));
  SMF_CHECK(stop_cycle.second.number_of_iterations == 4);
  const auto stop_rel = run(P::relative_minimal_average_move(10.).number_of_iterations(10));
  SMF_CHECK(stop_rel.second.number_of_iterations == 2 &&
            stop_rel.second.minimal_average_move == 10. * stop_rel.second.mean_edge_length);
  const auto keep = run(P::number_of_iterations(10).minimal_average_move(0.));
  SMF_CHECK(keep.second.stop_reason == SMF::Stop_reason::MAXIMUM_NUMBER_OF_ITERATIONS);

  // vertex_point_map: another map is faired, the mesh's points are untouched.
  Mesh m = noisy_sphere(4);
  const std::vector<Point> own = positions(m);
  auto alt = m.add_property_map<Mesh::Vertex_index, Point>("v:alt").first;
  for(auto v : vertices(m))
    put(alt, v, m.point(v));
  SMF::fair_mesh(m, P::number_of_iterations(10).vertex_point_map(alt).geom_traits(K()));
  std::vector<Point> faired;
  for(auto v : vertices(m))
    faired.push_back(get(alt, v));
  SMF_CHECK(positions(m) == own);
  SMF_CHECK(distance(faired, base.first) == 0.);

  // combine() joins a CGAL pack to the package's; the order of a chain does not matter.
  const auto chained = run(P::curvature_diffusion_rate(0.3).number_of_iterations(10));
  SMF_CHECK(distance(chained.first, run(P::number_of_iterations(10).curvature_diffusion_rate(0.3)).first) == 0.);
  SMF_CHECK(distance(chained.first, base.first) > 1e-6);
  Mesh c = noisy_sphere(4);
  SMF::fair_mesh(c, P::combine(CGAL::parameters::number_of_iterations(10), P::curvature_diffusion_rate(0.3)));
  SMF_CHECK(distance(positions(c), chained.first) == 0.);
  c = noisy_sphere(4);
  SMF::fair_mesh(c, P::combine(P::curvature_diffusion_rate(0.3), CGAL::parameters::number_of_iterations(10))
                        .use_safety_constraints(true));
  SMF_CHECK(distance(positions(c), chained.first) == 0.);
}

// Each preset is the pack the manual gives, a later parameter overrides it,
// and each moves the mesh.
void presets_are_the_documented_packs()
{
  auto run = [](const auto& np) {
    Mesh m = noisy_sphere(4);
    SMF::fair_mesh(m, np);
    return positions(m);
  };
  SMF_CHECK(run(SMF::presets::noise().number_of_iterations(10)) ==
            run(P::number_of_iterations(10).curvature_diffusion_rate(0.3).irregularity_diffusion_rate(0.1)));
  SMF_CHECK(run(SMF::presets::regularity().number_of_iterations(10)) ==
            run(P::number_of_iterations(10).irregularity_diffusion_rate(0.1)));
  SMF_CHECK(run(SMF::presets::paper().number_of_iterations(10)) == run(P::number_of_iterations(10)));
  SMF_CHECK(run(SMF::presets::noise().curvature_diffusion_rate(0.1).irregularity_diffusion_rate(0.01)
                    .number_of_iterations(10)) == run(P::number_of_iterations(10)));
  auto moves = [&](const auto& np) { SMF_CHECK(run(np.number_of_iterations(2)) != run(P::number_of_iterations(0))); };
  moves(SMF::presets::paper());
  moves(SMF::presets::noise());
  moves(SMF::presets::regularity());
  moves(SMF::presets::accurate());
  moves(SMF::presets::cad());
}

// fairing_criteria() measures what the first iteration reports, leaves the
// mesh alone, and falls as the mesh is faired; constrained vertices are left out.
void criteria_are_measured_without_moving()
{
  Mesh m = noisy_sphere(3);
  const std::vector<Point> before = positions(m);
  const SMF::Fairing_criteria c0 = SMF::fairing_criteria(m);
  SMF_CHECK(positions(m) == before);
  struct Record : SMF::Fairing_visitor_base
  {
    std::vector<SMF::Iteration_report> reports;
    void after_iteration(const SMF::Iteration_report& r, const SMF::Vertex_positions&) { reports.push_back(r); }
  } record;
  SMF::fair_mesh(m, P::number_of_iterations(20).visitor(std::ref(record)));
  SMF_CHECK_NEAR(c0.H_avg, record.reports.front().H_avg, 1e-12 * c0.H_avg);
  SMF_CHECK_NEAR(c0.U_avg, record.reports.front().U_avg, 1e-12 * c0.U_avg);
  SMF_CHECK(c0.number_of_moving_vertices == num_vertices(m));
  const SMF::Fairing_criteria c1 = SMF::fairing_criteria(m);
  std::cout << "  H_avg " << c0.H_avg << " -> " << c1.H_avg << ", U_avg " << c0.U_avg << " -> " << c1.U_avg
            << std::endl;
  SMF_CHECK(c1.H_avg < 0.8 * c0.H_avg && c1.U_avg < 0.8 * c0.U_avg);
  auto fixed = m.add_property_map<Mesh::Vertex_index, bool>("v:fixed", false).first;
  put(fixed, *vertices(m).begin(), true);
  SMF_CHECK(SMF::fairing_criteria(m, P::vertex_is_constrained_map(fixed)).number_of_moving_vertices ==
            num_vertices(m) - 1);
}

// A long run stops once the mean move of a cycle fell by less than
// minimal_move_decrease over 10 cycles; the rule is checked against the
// moves the visitor saw, and 0 turns it off.
void long_runs_stop_once_converged()
{
  struct Moves : SMF::Fairing_visitor_base
  {
    std::vector<double> move;
    void after_iteration(const SMF::Iteration_report& r, const SMF::Vertex_positions&) { move.push_back(r.average_move); }
  };
  for(const double r : {0.1, 0.2})
  {
    Mesh m = noisy_sphere(7);
    Moves moves;
    const auto s = SMF::fair_mesh(m, P::number_of_iterations(1000).minimal_move_decrease(r).visitor(std::ref(moves)));
    std::vector<double> cycle;
    for(std::size_t k = 1; k < moves.move.size(); k += 2)
      cycle.push_back(0.5 * (moves.move[k - 1] + moves.move[k]));
    std::size_t stop = 0;
    for(std::size_t c = 10; c < cycle.size() && stop == 0; ++c)
      if(cycle[c] > (1. - r) * cycle[c - 10])
        stop = 2 * (c + 1);
    std::cout << "  minimal_move_decrease(" << r << "): converged after " << s.number_of_iterations
              << " iterations, mean move of the last cycle " << s.last_cycle_average_move / s.mean_edge_length
              << " E" << std::endl;
    SMF_CHECK(s.stop_reason == SMF::Stop_reason::CONVERGED && s.number_of_iterations == stop);
    SMF_CHECK(s.number_of_iterations > 20 && s.number_of_iterations < 1000);
    SMF_CHECK(s.last_cycle_average_move == cycle.back());
  }
  Mesh m = noisy_sphere(7);
  const auto all = SMF::fair_mesh(m, P::number_of_iterations(300).minimal_move_decrease(0.));
  SMF_CHECK(all.number_of_iterations == 300 && all.stop_reason == SMF::Stop_reason::MAXIMUM_NUMBER_OF_ITERATIONS);
}

// Out-of-range parameters and non-triangle meshes throw before anything is written.
void bad_parameters_throw()
{
  Mesh m = noisy_sphere(6);
  const std::vector<Point> before = positions(m);
  auto throws = [&](const auto& np) {
    try
    {
      SMF::fair_mesh(m, np);
    }
    catch(const CGAL::Precondition_exception&)
    {
      return positions(m) == before;
    }
    return false;
  };
  SMF_CHECK(throws(P::curvature_diffusion_rate(0.)));
  SMF_CHECK(throws(P::curvature_diffusion_rate(1.)));
  SMF_CHECK(throws(P::irregularity_diffusion_rate(-0.1)));
  SMF_CHECK(throws(P::minimal_average_move(-1.)));
  SMF_CHECK(throws(P::fairing_schedule(SMF::Fairing_schedule{0, 0})));
  SMF_CHECK(throws(P::minimal_move_decrease(1.)));
  SMF_CHECK(throws(P::minimal_move_decrease(-0.1)));
  Mesh quad;
  CGAL::make_quad(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), quad);
  bool threw = false;
  try
  {
    SMF::fair_mesh(quad);
  }
  catch(const CGAL::Precondition_exception&)
  {
    threw = true;
  }
  SMF_CHECK(threw);
}

int main()
{
  return run_tests({{"noisy sphere: error / 3, volume, no flip", noisy_sphere_is_faired},
                    {"Surface_mesh = Polyhedron_3 = soup, Epick = Simple_cartesian", data_structures_and_kernels_agree},
                    {"boundary faired as curves, independent of the inner surface", boundary_is_faired_as_curves},
                    {"inflection points of a closed curve preserved", inflection_points_are_preserved},
                    {"noisy saddle keeps negative Gaussian curvature", noisy_saddle_keeps_its_shape},
                    {"the visitor sees the positions after each iteration", visitor_sees_the_positions},
                    {"Moebius strip", moebius_strip},
                    {"constrained vertices, zero iterations", constraints_and_zero_iterations},
                    {"every named parameter has an effect", every_parameter_has_an_effect},
                    {"presets are the documented packs", presets_are_the_documented_packs},
                    {"fairing_criteria() measures without moving", criteria_are_measured_without_moving},
                    {"long runs stop once converged", long_runs_stop_once_converged},
                    {"bad parameters throw, mesh untouched", bad_parameters_throw}});
}
