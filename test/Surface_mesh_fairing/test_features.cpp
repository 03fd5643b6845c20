// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature curves (edge_is_constrained_map): faired by Alg. 1 as curves, cut at
// their corners, a boundary for the surface; on a cube, a cylinder and CGAL's
// fandisk under noise the features stay sharp and the faces flatten.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_triangle_soup.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace P = SMF::parameters;

typedef Mesh::Property_map<Mesh::Edge_index, bool> Edge_flags;

Edge_flags sharp_edges(Mesh& m, double angle = 60.)
{
  Edge_flags sharp = m.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  PMP::detect_sharp_edges(m, angle, sharp);
  return sharp;
}

std::vector<std::size_t> feature_valence(const Mesh& m, const Edge_flags& sharp)
{
  std::vector<std::size_t> n(num_vertices(m), 0);
  for(auto e : edges(m))
    if(sharp[e])
    {
      ++n[std::size_t(source(e, m))];
      ++n[std::size_t(target(e, m))];
    }
  return n;
}

// Mean angle, in degrees, between the normals of the two faces of the sharp edges.
double mean_dihedral(const Mesh& m, const Edge_flags& sharp)
{
  double sum = 0.;
  std::size_t n = 0;
  for(auto e : edges(m))
  {
    if(!sharp[e])
      continue;
    const auto h = halfedge(e, m);
    const Vector a = PMP::compute_face_normal(face(h, m), m), b = PMP::compute_face_normal(face(opposite(h, m), m), m);
    sum += std::acos(std::max(-1., std::min(1., a * b))) * 180. / std::acos(-1.);
    ++n;
  }
  return sum / double(n);
}

// Distance of p to the nearest face plane of the cube [-1, 1]^3, and to the
// nearest edge line (both largest coordinates at +-1).
double to_cube_face(const Point& p)
{
  return std::abs(std::max({std::abs(p.x()), std::abs(p.y()), std::abs(p.z())}) - 1.);
}
double to_cube_edge(const Point& p)
{
  std::array<double, 3> a = {{std::abs(p.x()), std::abs(p.y()), std::abs(p.z())}};
  std::sort(a.begin(), a.end());
  return std::hypot(a[1] - 1., a[2] - 1.);
}

struct Cube_errors
{
  double face = 0., edge = 0., dihedral = 0.;
};

Cube_errors cube_errors(const Mesh& m, const std::vector<std::size_t>& valence, const Edge_flags& sharp)
{
  Cube_errors c;
  std::size_t nf = 0, ne = 0;
  for(auto v : vertices(m))
  {
    const std::size_t k = valence[std::size_t(v)];
    if(k == 0)
    {
      c.face += to_cube_face(m.point(v));
      ++nf;
    }
    else if(k == 2)
    {
      c.edge += to_cube_edge(m.point(v));
      ++ne;
    }
  }
  c.face /= double(nf);
  c.edge /= double(ne);
  c.dihedral = mean_dihedral(m, sharp);
  return c;
}

// The noisy cube faired with its 12 edges as features: the 8 corners stay, the
// edges come closer to their lines and stay sharp, the faces flatten; without
// the features the edges are rounded off.
void cube_keeps_its_edges()
{
  Mesh clean = make_cube(10);
  Edge_flags sharp = sharp_edges(clean);
  const std::vector<std::size_t> valence = feature_valence(clean, sharp);
  std::size_t corners = 0, sharp_count = 0;
  for(std::size_t k : valence)
    corners += k == 3;
  for(auto e : edges(clean))
    sharp_count += sharp[e];
  SMF_CHECK(corners == 8 && sharp_count == 12 * 10);

  Mesh noisy = clean;
  add_noise(noisy, 0.2 * mean_edge_length(clean), 3);
  Mesh with = noisy, without = noisy;
  const auto s = SMF::fair_mesh(with, P::number_of_iterations(60).edge_is_constrained_map(sharp));
  SMF::fair_mesh(without, P::number_of_iterations(60));
  const Cube_errors n = cube_errors(noisy, valence, sharp), w = cube_errors(with, valence, sharp),
                    o = cube_errors(without, valence, sharp);
  std::cout << "  face distance " << n.face << " -> " << w.face << " (without features " << o.face << "), edge distance "
            << n.edge << " -> " << w.edge << " (" << o.edge << "), dihedral " << n.dihedral << " -> " << w.dihedral
            << " (" << o.dihedral << ") degrees" << std::endl;
  SMF_CHECK(s.number_of_corners == 8 && s.number_of_curves == 12);
  SMF_CHECK(s.number_of_moving_curve_vertices == 12 * 9);
  for(auto v : vertices(with))
    if(valence[std::size_t(v)] == 3)
      SMF_CHECK(with.point(v) == noisy.point(v));
  SMF_CHECK(w.face < 0.5 * n.face);
  SMF_CHECK(w.edge < 0.7 * n.edge && w.edge < 0.4 * o.edge);
  SMF_CHECK(std::abs(w.dihedral - 90.) < 8. && std::abs(o.dihedral - 90.) > 2. * std::abs(w.dihedral - 90.));
}

// For the surface a feature is a boundary: other surface positions leave the
// feature curves exactly where they were (the paper's coupling of Sec. 4,
// tested without the flip safety, which may shorten a curve move).
void features_move_only_as_curves()
{
  Mesh a = make_cube(8);
  const Edge_flags sharp = sharp_edges(a);
  const std::vector<std::size_t> valence = feature_valence(a, sharp);
  add_noise(a, 0.2 * mean_edge_length(a), 5);
  Mesh b = a;
  std::mt19937 rng(2);
  std::normal_distribution<double> n(0., 0.02);
  for(auto v : vertices(b))
    if(valence[std::size_t(v)] == 0)
      b.point(v) = b.point(v) + Vector(n(rng), n(rng), n(rng));
  const Edge_flags sharp_b = smf_test::existing_property_map<Mesh::Edge_index, bool>(b, "e:sharp");  // copied with a
  const Mesh a0 = a;
  const auto np = P::number_of_iterations(20).use_safety_constraints(false);
  SMF::fair_mesh(a, np.edge_is_constrained_map(sharp));
  SMF::fair_mesh(b, np.edge_is_constrained_map(sharp_b));
  std::size_t moved = 0;
  for(auto v : vertices(a))
    if(valence[std::size_t(v)] > 0)
    {
      SMF_CHECK(a.point(v) == b.point(v));
      moved += a.point(v) != a0.point(v);
    }
  SMF_CHECK(moved == 12 * 7);
}

// The rims of a cylinder are closed feature curves without corners: faired as
// closed curves, they keep their radius; the caps flatten.
void cylinder_rims_are_closed_curves()
{
  Mesh clean = make_cylinder(48, 16, 8);
  Edge_flags sharp = sharp_edges(clean);
  Mesh m = clean;
  add_noise(m, 0.2 * mean_edge_length(clean), 7);
  const Mesh noisy = m;
  const auto s = SMF::fair_mesh(m, P::number_of_iterations(40).edge_is_constrained_map(sharp));
  SMF_CHECK(s.number_of_curves == 2 && s.number_of_corners == 0 && s.number_of_moving_curve_vertices == 96);
  auto rim_stats = [&](const Mesh& x, double& radius, double& height) {
    radius = height = 0.;
    std::size_t n = 0;
    for(auto v : vertices(clean))
      if(std::abs(clean.point(v).z()) == 1. && clean.point(v).x() * clean.point(v).x() + clean.point(v).y() * clean.point(v).y() > 0.99)
      {
        const Point& p = x.point(v);
        radius += std::sqrt(p.x() * p.x() + p.y() * p.y());
        height += std::abs(std::abs(p.z()) - 1.);
        ++n;
      }
    radius /= double(n);
    height /= double(n);
  };
  auto cap_flatness = [&](const Mesh& x) {
    double sum = 0.;
    std::size_t n = 0;
    for(auto v : vertices(clean))
      if(std::abs(clean.point(v).z()) == 1. && clean.point(v).x() * clean.point(v).x() + clean.point(v).y() * clean.point(v).y() < 0.9)
      {
        sum += std::abs(std::abs(x.point(v).z()) - 1.);
        ++n;
      }
    return sum / double(n);
  };
  double r0, h0, r1, h1;
  rim_stats(noisy, r0, h0);
  rim_stats(m, r1, h1);
  std::cout << "  rim radius " << r0 << " -> " << r1 << ", off its plane " << h0 << " -> " << h1
            << ", caps off their planes " << cap_flatness(noisy) << " -> " << cap_flatness(m) << std::endl;
  SMF_CHECK(std::abs(r1 - 1.) < 0.01);
  SMF_CHECK(h1 < 0.7 * h0);
  SMF_CHECK(cap_flatness(m) < 0.5 * cap_flatness(noisy));
}

// Mean angle between the face normals of two meshes of the same connectivity, in degrees.
double normal_error(const Mesh& a, const Mesh& b)
{
  double sum = 0.;
  for(auto f : faces(a))
  {
    const Vector na = PMP::compute_face_normal(f, a), nb = PMP::compute_face_normal(f, b);
    sum += std::acos(std::max(-1., std::min(1., na * nb)));
  }
  return sum / double(num_faces(a)) * 180. / std::acos(-1.);
}

// CGAL's fandisk with noise of 0.3 E_avg, its sharp edges taken from the clean
// model: with them the normal error falls well below what fairing without
// them reaches, and the features keep their dihedral angles.
void noisy_fandisk()
{
  Mesh clean;
  SMF_CHECK(CGAL::IO::read_polygon_mesh(CGAL::data_file_path("meshes/fandisk.off"), clean));
  Edge_flags sharp = sharp_edges(clean);
  Mesh noisy = clean;
  add_noise(noisy, 0.3 * mean_edge_length(clean), 11);
  Mesh with = noisy, without = noisy;
  const auto np = P::number_of_iterations(100);
  SMF::fair_mesh(with, np.edge_is_constrained_map(sharp));
  SMF::fair_mesh(without, np);
  const double e_noisy = normal_error(clean, noisy), e_with = normal_error(clean, with),
               e_without = normal_error(clean, without);
  const double d_clean = mean_dihedral(clean, sharp), d_with = mean_dihedral(with, sharp),
               d_without = mean_dihedral(without, sharp);
  std::cout << "  normal error " << e_noisy << " -> " << e_with << " degrees (without features " << e_without
            << "); dihedral at the features " << d_clean << " -> " << d_with << " (" << d_without << ")" << std::endl;
  SMF_CHECK(e_with < 0.6 * e_without && e_with < 0.2 * e_noisy);
  SMF_CHECK(std::abs(d_with - d_clean) < 0.25 * std::abs(d_without - d_clean));
}

// A feature that ends inside the surface and one that meets the boundary:
// both ends are corners and stay, the boundary loop becomes an open curve
// from the meeting corner back to it.
void ends_and_meeting_the_boundary()
{
  const std::size_t n = 12;
  Mesh m = make_patch(n, [](double x, double y) { return 0.1 * x * y; });
  add_noise(m, 0.05 * mean_edge_length(m), 13);
  Edge_flags feature = m.add_property_map<Mesh::Edge_index, bool>("e:f", false).first;
  auto id = [n](std::size_t i, std::size_t j) { return Mesh::Vertex_index(static_cast<Mesh::size_type>(j * (n + 1) + i)); };
  for(std::size_t i = 0; i < n / 2; ++i)
    put(feature, edge(halfedge(id(i, n / 2), id(i + 1, n / 2), m).first, m), true);
  const Mesh before = m;
  const auto s = SMF::fair_mesh(m, P::number_of_iterations(10).edge_is_constrained_map(feature));
  SMF_CHECK(s.number_of_corners == 2 && s.number_of_curves == 2);
  SMF_CHECK(m.point(id(0, n / 2)) == before.point(id(0, n / 2)));
  SMF_CHECK(m.point(id(n / 2, n / 2)) == before.point(id(n / 2, n / 2)));
  for(std::size_t i = 1; i < n / 2; ++i)
    SMF_CHECK(m.point(id(i, n / 2)) != before.point(id(i, n / 2)));
  SMF_CHECK(s.number_of_moving_curve_vertices == 4 * n - 1 + (n / 2 - 1));
}

// A soup takes its features as pairs of vertex indices and gives what the
// mesh gives.
void soup_features_agree()
{
  Mesh m = make_cube(6);
  const Edge_flags sharp = sharp_edges(m);
  add_noise(m, 0.1 * mean_edge_length(m), 17);
  std::vector<Point> points = positions(m);
  const std::vector<Triangle> triangles = triangles_of(m);
  std::map<std::pair<std::size_t, std::size_t>, bool> soup_sharp;
  for(auto e : edges(m))
    if(sharp[e])
      soup_sharp[std::minmax(std::size_t(source(e, m)), std::size_t(target(e, m)))] = true;
  SMF::fair_mesh(m, P::number_of_iterations(10).edge_is_constrained_map(sharp));
  const auto s = SMF::fair_triangle_soup(
      points, triangles, P::number_of_iterations(10).edge_is_constrained_map(boost::make_assoc_property_map(soup_sharp)));
  SMF_CHECK(s.number_of_corners == 8 && s.number_of_curves == 12);
  double worst = 0.;
  for(auto v : vertices(m))
    worst = std::max(worst, std::sqrt(CGAL::squared_distance(m.point(v), points[std::size_t(v)])));
  SMF_CHECK(worst <= 1e-12);
}

int main()
{
  return run_tests({{"cube: corners stay, edges sharp, faces flat", cube_keeps_its_edges},
                    {"features move only as curves", features_move_only_as_curves},
                    {"cylinder rims: closed feature curves", cylinder_rims_are_closed_curves},
                    {"noisy fandisk", noisy_fandisk},
                    {"feature ends and a feature meeting the boundary", ends_and_meeting_the_boundary},
                    {"soup features = mesh features", soup_features_agree}});
}
