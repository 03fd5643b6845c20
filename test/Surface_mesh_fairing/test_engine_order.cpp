// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The engine's seams: the result does not depend on the input's vertex
// numbering (the engine renumbers vertices in a cache order of its own, and
// writes back through it), within 1e-12 of the mesh size, for a mesh and a
// soup; what the reports hold is a parameter, not the visitor's type; a front
// end without named parameters runs the same engine to the same bits.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_triangle_soup.h>
#include <CGAL/Surface_mesh_fairing/internal/read_named_parameters.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace P = SMF::parameters;

double diagonal(const std::vector<Point>& p)
{
  const CGAL::Bbox_3 b = CGAL::bbox_3(p.begin(), p.end());
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

// The points and triangles of `m` with vertex i renamed order[i].
std::pair<std::vector<Point>, std::vector<Triangle> > shuffled(const Mesh& m, std::vector<std::size_t>& order)
{
  const std::vector<Point> p = positions(m);
  order.resize(p.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::shuffle(order.begin(), order.end(), std::mt19937(3));
  std::vector<Point> q(p.size());
  for(std::size_t i = 0; i < p.size(); ++i)
    q[order[i]] = p[i];
  std::vector<Triangle> t = triangles_of(m);
  for(Triangle& f : t)
    for(std::size_t& v : f)
      v = order[v];
  return {q, t};
}

// The largest distance between vertex i of `a` and vertex order[i] of `b`, over the diagonal.
double relative_difference(const std::vector<Point>& a, const std::vector<Point>& b,
                           const std::vector<std::size_t>& order)
{
  double d = 0.;
  for(std::size_t i = 0; i < a.size(); ++i)
    d = std::max(d, std::sqrt(CGAL::squared_distance(a[i], b[order[i]])));
  return d / diagonal(a);
}

void check_numbering_free(const Mesh& input)
{
  const auto np = P::number_of_iterations(10).minimal_average_move(0.);
  Mesh m = input;
  const SMF::Fairing_statistics s = SMF::fair_mesh(m, np);
  std::vector<std::size_t> order;
  auto soup = shuffled(input, order);
  Mesh renumbered = make_mesh(soup.first, soup.second);
  const SMF::Fairing_statistics sr = SMF::fair_mesh(renumbered, np);
  std::vector<Point> points = positions(input);
  SMF::fair_triangle_soup(points, triangles_of(input), np);
  SMF::fair_triangle_soup(soup.first, soup.second, np);
  const double mesh_difference = relative_difference(positions(m), positions(renumbered), order);
  const double soup_difference = relative_difference(points, soup.first, order);
  std::cout << "  renumbered mesh " << mesh_difference << ", soup " << soup_difference << " of the diagonal\n";
  SMF_CHECK(mesh_difference <= 1e-12 && soup_difference <= 1e-12);
  SMF_CHECK(s.number_of_iterations == sr.number_of_iterations);
  SMF_CHECK(positions(m) != positions(input));  // it did move
}

void closed_mesh()
{
  Mesh m = make_sphere(4, 1.);
  add_noise(m, 0.3 * mean_edge_length(m), 11);
  check_numbering_free(m);
}

void open_mesh()
{
  Mesh m = make_patch(40, [](double x, double y) { return 0.3 * x * y; });
  add_noise(m, 0.2 * mean_edge_length(m), 12);
  check_numbering_free(m);
}

// Records the criteria of the reports, by criterion diffused.
struct Criteria_record : SMF::Fairing_visitor_base
{
  std::vector<double> H_of_curvature, U_of_curvature, H_of_irregularity, U_of_irregularity;
  void after_iteration(const SMF::Iteration_report& r, const SMF::Vertex_positions&)
  {
    const bool curvature = r.criterion == SMF::Fairing_criterion::CURVATURE;
    (curvature ? H_of_curvature : H_of_irregularity).push_back(r.H_avg);
    (curvature ? U_of_curvature : U_of_irregularity).push_back(r.U_avg);
  }
};

bool all_positive(const std::vector<double>& v)
{
  return !v.empty() && std::all_of(v.begin(), v.end(), [](double x) { return x > 0.; });
}

bool all_zero(const std::vector<double>& v)
{
  return !v.empty() && std::all_of(v.begin(), v.end(), [](double x) { return x == 0.; });
}

// What the reports hold is report_both_criteria, whatever the visitor: a
// visitor gets both criteria by default, only the diffused one with
// report_both_criteria(false), and the positions are the same in all three
// runs and in a run without a visitor. A visitor derived from the base
// without after_iteration() of its own is called as the base, a no-op.
void reported_criteria_are_a_parameter()
{
  const Mesh input = noisy_patch(12, 5);
  const auto np = P::number_of_iterations(6);
  Mesh quiet = input, both = input, diffused = input, silent = input;
  SMF::fair_mesh(quiet, np);
  Criteria_record with_both, with_diffused;
  SMF::fair_mesh(both, np.visitor(std::ref(with_both)));
  SMF::fair_mesh(diffused, np.visitor(std::ref(with_diffused)).report_both_criteria(false));
  struct Silent : SMF::Fairing_visitor_base {};
  SMF::fair_mesh(silent, np.visitor(Silent()));
  SMF_CHECK(positions(both) == positions(quiet) && positions(diffused) == positions(quiet));
  SMF_CHECK(positions(silent) == positions(quiet) && positions(quiet) != positions(input));
  SMF_CHECK(all_positive(with_both.H_of_curvature) && all_positive(with_both.U_of_curvature));
  SMF_CHECK(all_positive(with_both.H_of_irregularity) && all_positive(with_both.U_of_irregularity));
  SMF_CHECK(with_diffused.H_of_curvature == with_both.H_of_curvature);
  SMF_CHECK(with_diffused.U_of_irregularity == with_both.U_of_irregularity);
  SMF_CHECK(all_zero(with_diffused.U_of_curvature) && all_zero(with_diffused.H_of_irregularity));
}

// A front end without named parameters (a binding that gets arrays and
// keyword arguments) fills the plain settings, policies and input itself,
// reads the mesh it built from the arrays, and runs the engine: the result is
// fair_mesh()'s with the same parameters, bit for bit, and so is the report.
void front_end_without_named_parameters()
{
  namespace I = SMF::internal;
  const Mesh input = noisy_patch(16, 7);
  Criteria_record by_pack, by_settings;
  Mesh m = input;
  const SMF::Fairing_statistics expected = SMF::fair_mesh(
      m, P::number_of_iterations(15).curvature_diffusion_rate(0.3).fairing_schedule(SMF::Fairing_schedule{2, 1})
             .fair_region_border(true).visitor(std::ref(by_pack)));

  I::Engine_settings settings;
  settings.number_of_iterations = 15;
  settings.curvature_diffusion_rate = 0.3;
  settings.fairing_schedule = SMF::Fairing_schedule{2, 1};
  settings.report_both_criteria = true;
  I::check_settings(settings);
  I::Fairing_policies<SMF::Kostliva_curvature_traits, SMF::Kostliva_irregularity_traits, SMF::Fold_move_filter,
                      Criteria_record&>
      policies{{}, {}, SMF::Fold_move_filter(), by_settings};
  const Mesh built = make_mesh(positions(input), triangles_of(input));  // what a binding builds from its arrays
  const I::Face_graph_input<decltype(get(CGAL::vertex_point, built)), K,
                            CGAL::Static_boolean_property_map<Mesh::Vertex_index, false>,
                            CGAL::Static_boolean_property_map<Mesh::Edge_index, false>, I::No_rigidity_map>
      description{get(CGAL::vertex_point, built), K(), {}, {}, true, {}};
  I::Face_graph_complex<Mesh> complex = I::read_face_graph(faces(built), built, description);
  I::prepare(complex.rc, settings);
  const SMF::Fairing_statistics stats = I::run_fairing<CGAL::Sequential_tag>(complex.rc, settings, policies);
  std::vector<Point> faired = positions(input);
  complex.rc.units.for_each_moved(complex.rc.x, [&](std::size_t i, const SMF::Vector_3d& p) {
    faired[i] = Point(p[0], p[1], p[2]);
  });
  SMF_CHECK(faired == positions(m) && faired != positions(input));
  SMF_CHECK(stats.number_of_iterations == expected.number_of_iterations &&
            stats.last_average_move == expected.last_average_move);
  SMF_CHECK(by_settings.H_of_curvature == by_pack.H_of_curvature && !by_pack.H_of_curvature.empty());
  SMF_CHECK(by_settings.U_of_irregularity == by_pack.U_of_irregularity);
}

int main()
{
  return run_tests({{"closed mesh: renumbered input, same result", closed_mesh},
                    {"open mesh: renumbered input, same result", open_mesh},
                    {"what a report holds is report_both_criteria", reported_criteria_are_a_parameter},
                    {"a front end without named parameters runs the same engine", front_end_without_named_parameters}});
}
