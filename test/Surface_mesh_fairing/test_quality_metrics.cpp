// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The quality benchmark's metrics (benchmark/Surface_mesh_fairing/lib,
// smf_bench/metrics.h, also the fairing_metrics CLI) on cases whose values
// are known: a mesh against itself, a scaled copy, and a fold made by moving
// one vertex of a flat patch, with the flipped faces counted independently
// by CGAL's 2D orientation predicate.
#include <smf_test/meshes.h>
#include <smf_bench/metrics.h>

#include <CGAL/Kernel/global_functions_2.h>

using namespace smf_test;
namespace Q = smf_bench;

std::vector<Point> scaled(const std::vector<Point>& p, double s)
{
  std::vector<Point> q;
  for(const Point& x : p)
    q.push_back(CGAL::ORIGIN + s * (x - CGAL::ORIGIN));
  return q;
}

void a_mesh_against_itself()
{
  const Q::Flat_mesh m = Q::flatten(make_sphere(2, 1.));
  const Q::Metrics r = Q::Reference(m).evaluate(m);
  SMF_CHECK(r.closed && r.flipped_faces == 0 && r.new_folds == 0);
  SMF_CHECK(r.mean_distance == 0. && r.max_distance == 0. && r.hausdorff == 0.);
  SMF_CHECK_NEAR(r.normal_error_deg, 0., 1e-12);
  SMF_CHECK_NEAR(r.volume_ratio, 1., 1e-14);
  SMF_CHECK_NEAR(r.area_ratio, 1., 1e-14);
  SMF_CHECK(r.edge_cv == r.edge_cv_reference && r.edge_cv > 0.);
  SMF_CHECK(r.shape_agreement == 1. && r.K_salient > 0);
}

// Scaling by s about the centre: volume s^3, area s^2, the same normals and
// edge-length variation; every vertex at radius s lies between s - 1 and
// s - d_min from the unit polyhedron, d_min the distance of its closest face
// to the centre.
void a_scaled_copy()
{
  const double s = 1.1;
  const Q::Flat_mesh m = Q::flatten(make_sphere(2, 1.));
  const Q::Metrics r = Q::Reference(m).evaluate(Q::with_positions(m, scaled(m.p, s)));
  SMF_CHECK_NEAR(r.volume_ratio, s * s * s, 1e-12);
  SMF_CHECK_NEAR(r.area_ratio, s * s, 1e-12);
  SMF_CHECK_NEAR(r.normal_error_deg, 0., 1e-5);
  SMF_CHECK_NEAR(r.edge_cv, r.edge_cv_reference, 1e-12);
  SMF_CHECK(r.flipped_faces == 0);
  double d_min = 1.;
  for(std::size_t f = 0; f < m.f.size(); ++f)
    d_min = std::min(d_min, std::sqrt(CGAL::squared_distance(
                                Point(CGAL::ORIGIN), Q::Triangle_3(m.p[m.f[f][0]], m.p[m.f[f][1]], m.p[m.f[f][2]]))));
  const double E = m.mean_edge_length();
  std::cout << "  mean distance " << r.mean_distance * E << " in [" << s - 1. << ", " << s - d_min << "]" << std::endl;
  SMF_CHECK(r.mean_distance * E >= s - 1. - 1e-12 && r.max_distance * E <= s - d_min + 1e-12);
}

// Faces (of m, positions q) whose projection on z = 0 turns clockwise.
std::size_t clockwise_faces(const Q::Flat_mesh& m, const std::vector<Point>& q)
{
  std::size_t n = 0;
  for(const auto& t : m.f)
  {
    const K::Point_2 a(q[t[0]].x(), q[t[0]].y()), b(q[t[1]].x(), q[t[1]].y()), c(q[t[2]].x(), q[t[2]].y());
    n += CGAL::orientation(a, b, c) == CGAL::CLOCKWISE;
  }
  return n;
}

// A vertex of a flat patch pushed past a neighbour folds some of its faces.
// Against the flat patch they are flipped faces, not at creases of the
// reference; with the roles swapped (the folded patch as the reference) the
// same faces are flipped, and all of them lie at a crease of the reference.
void a_fold()
{
  const Q::Flat_mesh flat = Q::flatten(make_patch(8, [](double, double) { return 0.; }));
  const std::size_t v = 4 * 9 + 4, u = v + 1;  // the centre and its right-hand neighbour
  std::vector<Point> q = flat.p;
  q[v] = q[v] + 1.5 * (q[u] - q[v]);
  const Q::Flat_mesh folded = Q::with_positions(flat, q);
  const std::size_t expected = clockwise_faces(flat, q);
  SMF_CHECK(clockwise_faces(flat, flat.p) == 0 && expected > 0);

  const Q::Metrics r = Q::Reference(flat).evaluate(folded);
  std::cout << "  " << r.flipped_faces << " flipped, expected " << expected << "; " << r.flipped_creased_faces
            << " at creases; " << r.new_folds << " new folds" << std::endl;
  SMF_CHECK(r.flipped_faces == expected && r.flipped_boundary_faces == 0 && r.flipped_creased_faces == 0);
  SMF_CHECK(r.new_folds > 0);

  const Q::Metrics back = Q::Reference(folded).evaluate(flat);
  SMF_CHECK(back.flipped_faces == expected && back.flipped_creased_faces == expected && back.new_folds == 0);
}

int main()
{
  return run_tests({{"a mesh against itself", a_mesh_against_itself},
                    {"a scaled copy", a_scaled_copy},
                    {"a fold, and the fold as the reference", a_fold}});
}
