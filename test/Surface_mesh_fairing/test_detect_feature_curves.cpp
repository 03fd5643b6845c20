// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// detect_feature_curves() at its defaults: on a noisy cube, a noisy cylinder
// and a noisy block with a curved top, the edges found are the clean model's
// sharp edges (precision and recall >= 0.9); a noisy sphere and a noisy
// cube with fillets have no feature curve; bad input and bad parameters throw
// before the map is written. The pre-fairing taken on the way of a longer
// run is that run's start, exactly.
#include <smf_test/feature_accuracy.h>
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/detect_feature_curves.h>
#include <CGAL/Surface_mesh_fairing/internal/faired_points.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace P = SMF::parameters;

typedef Mesh::Property_map<Mesh::Edge_index, bool> Edge_flags;
typedef Mesh::Property_map<Mesh::Vertex_index, bool> Vertex_flags;

constexpr double noise = 0.3;  // times the mean edge length, per coordinate

// The clean mesh's sharp edges at 60 degrees as "e:reference", then noise.
Mesh noisy_with_reference(Mesh m)
{
  Edge_flags reference = m.add_property_map<Mesh::Edge_index, bool>("e:reference", false).first;
  PMP::detect_sharp_edges(m, 60., reference);
  add_noise(m, noise * mean_edge_length(m), 7u);
  return m;
}

// What the detector marks on `m`, and how it compares with "e:reference"; the corners in `corners`.
Feature_accuracy detect_on(Mesh& m, std::size_t& corners)
{
  Edge_flags found = m.add_property_map<Mesh::Edge_index, bool>("e:found", false).first;
  Vertex_flags corner = m.add_property_map<Mesh::Vertex_index, bool>("v:corner", false).first;
  const SMF::Feature_curves_report r = SMF::detect_feature_curves(m, found, P::vertex_is_corner_map(corner));
  const Feature_accuracy a = feature_accuracy(m, found, existing_property_map<Mesh::Edge_index, bool>(m, "e:reference"));
  corners = 0;
  for(auto v : vertices(m))
    corners += corner[v];
  SMF_CHECK(a.marked == r.feature_edges && corners == r.corners);
  std::cout << "  " << a.marked << " edges found, " << a.reference << " sharp, precision " << a.precision()
            << ", recall " << a.recall() << ", " << corners << " corners" << std::endl;
  return a;
}

void check_recovered(Mesh m)
{
  m = noisy_with_reference(m);
  std::size_t corners = 0;
  const Feature_accuracy a = detect_on(m, corners);
  SMF_CHECK(a.reference > 0);
  SMF_CHECK(a.precision() >= 0.9);
  SMF_CHECK(a.recall() >= 0.9);
}

// The cube [-1, 1]^3 with its top lifted by a smooth bump, z += 0.25 cos(pi x / 2):
// a curved face that meets the sides at sharp edges of 69 to 111 degrees.
Mesh make_block_with_curved_top(std::size_t n)
{
  Mesh m = make_cube(n);
  const double pi = std::acos(-1.);
  for(auto v : vertices(m))
  {
    const Point p = m.point(v);
    const double t = 0.5 * (p.z() + 1.);  // 0 at the bottom, 1 at the top
    m.point(v) = Point(p.x(), p.y(), p.z() + t * 0.25 * std::cos(pi * p.x() / 2.));
  }
  return m;
}

// The cube [-1, 1]^3 with its edges and corners rounded at radius r: fillets
// about two rows wide, 20 to 30 degrees per edge, and no sharp edge.
Mesh make_rounded_cube(std::size_t n, double r)
{
  Mesh m = make_cube(n);
  const double a = 1. - r;
  for(auto v : vertices(m))
  {
    const Point p = m.point(v);
    const Point q(std::max(-a, std::min(a, p.x())), std::max(-a, std::min(a, p.y())), std::max(-a, std::min(a, p.z())));
    const auto d = p - q;
    m.point(v) = q + d * (r / std::sqrt(d.squared_length()));
  }
  return m;
}

void cube() { check_recovered(make_cube(12)); }
void cylinder() { check_recovered(make_cylinder(48, 12, 6)); }
void curved_top_block() { check_recovered(make_block_with_curved_top(14)); }

void cube_corners()
{
  Mesh m = noisy_with_reference(make_cube(12));
  std::size_t corners = 0;
  detect_on(m, corners);
  SMF_CHECK(corners == 8);
}

void sphere_has_no_curve()
{
  Mesh m = make_sphere(3, 1.);
  add_noise(m, noise * mean_edge_length(m), 7u);
  Edge_flags found = m.add_property_map<Mesh::Edge_index, bool>("e:found", false).first;
  const SMF::Feature_curves_report r = SMF::detect_feature_curves(m, found);
  std::cout << "  " << r.feature_edges << " edges found on the sphere" << std::endl;
  SMF_CHECK(r.feature_edges == 0 && r.corners == 0);
}

// Filtered normals turn across a fillet as fast as across a crease: the
// hysteresis marks most fillets, and only step 6 (the fit of the noisy
// points) drops them.
void fillets_are_not_features()
{
  Mesh m = make_rounded_cube(16, 0.2);
  add_noise(m, noise * mean_edge_length(m), 7u);
  Edge_flags found = m.add_property_map<Mesh::Edge_index, bool>("e:found", false).first;
  const std::size_t unchecked = SMF::detect_feature_curves(m, found, P::minimal_residual_decrease(0)).feature_edges;
  const std::size_t checked = SMF::detect_feature_curves(m, found).feature_edges;
  std::cout << "  " << unchecked << " fillet edges marked without the fit, " << checked << " with" << std::endl;
  SMF_CHECK(unchecked > 100);  // of the 192 along the fillets
  SMF_CHECK(checked * 10 < unchecked);
}

// The positions a run of 20 iterations has after 10 are those a run of 10
// leaves, bit for bit, and those of the whole run if it stops before 10:
// detection's pre-fairing is taken on the way of the support test's fairing.
void early_positions_are_a_shorter_run()
{
  Mesh noisy = make_cube(12);
  add_noise(noisy, noise * mean_edge_length(noisy), 7u);
  const SMF::internal::Feature_mesh m = SMF::internal::read_feature_mesh(noisy, get(CGAL::vertex_point, noisy), K());
  typedef CGAL::Sequential_tag Seq;
  std::vector<SMF::Vector_3d> early;
  const std::vector<SMF::Vector_3d> x20 =
      SMF::internal::faired_points<Seq>(m, SMF::presets::noise().number_of_iterations(20), 10, early);
  const std::vector<SMF::Vector_3d> x10 = SMF::internal::faired_points<Seq>(m, SMF::presets::noise().number_of_iterations(10));
  SMF_CHECK(early == x10);
  SMF_CHECK(x20 != x10 && x10 != m.points);  // both runs moved the points, the longer one further
  // A run that the stop rule ends at once: the early positions are its output.
  const auto stops = SMF::presets::noise().number_of_iterations(20).minimal_average_move(1e6);
  const std::vector<SMF::Vector_3d> x1 = SMF::internal::faired_points<Seq>(m, stops, 10, early);
  SMF_CHECK(early == x1 && x1 != m.points);
}

// `detect` throws CGAL::Precondition_exception and leaves every flag true.
template <typename F>
void check_throws(Mesh& m, const F& detect)
{
  Edge_flags found = m.add_property_map<Mesh::Edge_index, bool>("e:untouched", true).first;
  bool threw = false;
  try
  {
    detect(found);
  }
  catch(const CGAL::Precondition_exception& e)
  {
    threw = std::string(e.message()).size() > 0;
  }
  SMF_CHECK(threw);
  for(auto e : edges(m))
    SMF_CHECK(found[e]);
  m.remove_property_map(found);
}

void bad_parameters()
{
  Mesh m = make_cube(4);
  {  // integers are accepted for every parameter
    Edge_flags f = m.add_property_map<Mesh::Edge_index, bool>("e:ints", false).first;
    SMF::detect_feature_curves(
        m, f, P::feature_angle(60).minimal_chain_length(5).normal_filter_passes(10).minimal_residual_decrease(0));
    m.remove_property_map(f);
  }
  for(double a : {0., -10., 180., 200., std::numeric_limits<double>::quiet_NaN()})
    check_throws(m, [&](Edge_flags f) { SMF::detect_feature_curves(m, f, P::feature_angle(a)); });
  for(double s : {0., -1., std::numeric_limits<double>::infinity()})
    check_throws(m, [&](Edge_flags f) { SMF::detect_feature_curves(m, f, P::normal_filter_sigma(s)); });
  for(double d : {-0.1, 1., 2., std::numeric_limits<double>::quiet_NaN()})
    check_throws(m, [&](Edge_flags f) { SMF::detect_feature_curves(m, f, P::minimal_residual_decrease(d)); });
}

void bad_meshes()
{
  Mesh quad;
  const auto a = quad.add_vertex(Point(0, 0, 0)), b = quad.add_vertex(Point(1, 0, 0)), c = quad.add_vertex(Point(1, 1, 0)),
             d = quad.add_vertex(Point(0, 1, 0));
  quad.add_face(a, b, c, d);
  check_throws(quad, [&](Edge_flags f) { SMF::detect_feature_curves(quad, f); });
  Mesh nan = make_cube(4);
  nan.point(*vertices(nan).begin()) = Point(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  check_throws(nan, [&](Edge_flags f) { SMF::detect_feature_curves(nan, f); });
}

int main()
{
  return run_tests({{"noisy cube: its 12 edges", cube},
                    {"noisy cube: its 8 corners", cube_corners},
                    {"noisy cylinder: its two rims", cylinder},
                    {"noisy block with a curved top: its edges", curved_top_block},
                    {"noisy sphere: no feature curve", sphere_has_no_curve},
                    {"noisy cube with fillets: the fillets dropped", fillets_are_not_features},
                    {"pre-fairing on the way of a longer run = a shorter run", early_positions_are_a_shorter_run},
                    {"angle, sigma or residual decrease out of range: an error", bad_parameters},
                    {"quad or non-finite mesh: an error", bad_meshes}});
}
