// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The quality benchmark's metrics (benchmark/Surface_mesh_fairing/lib,
// smf_bench/metrics.h) on cases whose values are known: a mesh against
// itself, a scaled copy, and a fold made by moving one vertex of a flat
// patch, with the flipped faces counted independently by CGAL's 2D
// orientation predicate; and the per-loop metrics (smf_bench/loops.h) on an
// annulus whose inner loop is scaled or collapsed.
#include <smf_test/meshes.h>
#include <smf_bench/loops.h>
#include <smf_bench/metrics.h>

#include <CGAL/Kernel/global_functions_2.h>

using namespace smf_test;
namespace Q = smf_bench;

// `m` with the positions `p`.
Mesh moved(Mesh m, const std::vector<Point>& p)
{
  for(auto v : vertices(m))
    m.point(v) = p[v];
  return m;
}

Mesh scaled(const Mesh& m, double s)
{
  std::vector<Point> q;
  for(const Point& x : positions(m))
    q.push_back(CGAL::ORIGIN + s * (x - CGAL::ORIGIN));
  return moved(m, q);
}

void a_mesh_against_itself()
{
  const Mesh m = make_sphere(2, 1.);
  const Q::Metrics r = Q::Reference(m)(m);
  SMF_CHECK(r.closed && r.flipped_faces == 0);
  SMF_CHECK(r.mean_distance == 0. && r.max_distance == 0. && r.hausdorff == 0.);
  SMF_CHECK_NEAR(r.normal_error_deg, 0., 1e-12);
  SMF_CHECK_NEAR(r.volume_ratio, 1., 1e-14);
  SMF_CHECK_NEAR(r.area_ratio, 1., 1e-14);
  SMF_CHECK(r.edge_cv > 0. && r.thin_share == 0. && std::isnan(r.boundary_length_ratio));
  SMF_CHECK(r.K_agreement == 1. && r.H_agreement == 1.);
}

// Scaling by s about the centre: volume s^3, area s^2, the same normals and
// edge-length variation; every vertex at radius s lies between s - 1 and
// s - d_min from the unit polyhedron, d_min the distance of its closest face
// to the centre.
void a_scaled_copy()
{
  const double s = 1.1;
  const Mesh m = make_sphere(2, 1.);
  const Q::Metrics r = Q::Reference(m)(scaled(m, s));
  const double cv = Q::Reference(m)(m).edge_cv;
  SMF_CHECK_NEAR(r.volume_ratio, s * s * s, 1e-12);
  SMF_CHECK_NEAR(r.area_ratio, s * s, 1e-12);
  SMF_CHECK_NEAR(r.normal_error_deg, 0., 1e-5);
  SMF_CHECK_NEAR(r.edge_cv, cv, 1e-12);
  SMF_CHECK(r.flipped_faces == 0 && r.K_agreement == 1. && r.H_agreement == 1.);
  double d_min = 1.;
  const std::vector<Point> p = positions(m);
  for(const Triangle& t : triangles_of(m))
    d_min = std::min(d_min, std::sqrt(CGAL::squared_distance(Point(CGAL::ORIGIN), K::Triangle_3(p[t[0]], p[t[1]], p[t[2]]))));
  const double E = mean_edge_length(m);
  std::cout << "  mean distance " << r.mean_distance * E << " in [" << s - 1. << ", " << s - d_min << "]" << std::endl;
  SMF_CHECK(r.mean_distance * E >= s - 1. - 1e-12 && r.max_distance * E <= s - d_min + 1e-12);
}

// Faces (of m, positions q) whose projection on z = 0 turns clockwise.
std::size_t clockwise_faces(const Mesh& m, const std::vector<Point>& q)
{
  std::size_t n = 0;
  for(const Triangle& t : triangles_of(m))
  {
    const K::Point_2 a(q[t[0]].x(), q[t[0]].y()), b(q[t[1]].x(), q[t[1]].y()), c(q[t[2]].x(), q[t[2]].y());
    n += CGAL::orientation(a, b, c) == CGAL::CLOCKWISE;
  }
  return n;
}

// A vertex of a flat patch pushed past a neighbour folds some of its faces:
// they are the flipped faces against the flat patch, and the same faces with
// the roles swapped (the folded patch as the reference).
void a_fold()
{
  const Mesh flat = make_patch(8, [](double, double) { return 0.; });
  const std::size_t v = 4 * 9 + 4, u = v + 1;  // the centre and its right-hand neighbour
  std::vector<Point> q = positions(flat);
  q[v] = q[v] + 1.5 * (q[u] - q[v]);
  const Mesh folded = moved(flat, q);
  const std::size_t expected = clockwise_faces(flat, q);
  SMF_CHECK(clockwise_faces(flat, positions(flat)) == 0 && expected > 0);

  const Q::Metrics r = Q::Reference(flat)(folded);
  std::cout << "  " << r.flipped_faces << " flipped, expected " << expected << std::endl;
  SMF_CHECK(r.flipped_faces == expected && r.normal_error_deg > 0.);
  SMF_CHECK(Q::Reference(folded)(flat).flipped_faces == expected);
}

// A flat annulus: a regular n-gon of radius 1 inside one of radius 2,
// vertices 0..n-1 inside, n..2n-1 outside, two triangles per sector.
Mesh annulus(std::size_t n)
{
  std::vector<Point> p;
  std::vector<Triangle> t;
  for(double r : {1., 2.})
    for(std::size_t k = 0; k < n; ++k)
      p.emplace_back(r * std::cos(2 * CGAL_PI * k / n), r * std::sin(2 * CGAL_PI * k / n), 0.);
  for(std::size_t k = 0; k < n; ++k)
  {
    const std::size_t l = (k + 1) % n;
    t.push_back({k, n + k, n + l});
    t.push_back({k, n + l, l});
  }
  return make_mesh(p, t);
}

// The inner n-gon scaled by s about its centre: area ratio s^2, radius ratio
// s; the outer loop, unchanged, 1 and 1; no degenerate triangle.
void loops_of_a_scaled_hole()
{
  const std::size_t n = 9;
  const double s = 0.7;
  const Mesh a = annulus(n);
  std::vector<Point> q = positions(a);
  for(std::size_t k = 0; k < n; ++k) q[k] = CGAL::ORIGIN + s * (q[k] - CGAL::ORIGIN);
  const std::vector<Q::Loop> loops = Q::boundary_loops(a, true);
  SMF_CHECK(loops.size() == 2 && loops[0].size() == n && loops[1].size() == n);
  SMF_CHECK(Q::boundary_loops(a, false) == loops);  // no two loops touch: the same split
  SMF_CHECK_NEAR(Q::enclosed_area(a, loops[0]), 0.5 * n * std::sin(2 * CGAL_PI / n) * (std::size_t(loops[0][0]) < n ? 1. : 4.),
                 1e-12);
  const std::vector<Q::Loop_quality> r = Q::loop_quality(a, moved(a, q), loops);
  SMF_CHECK(r.size() == 2);
  for(std::size_t i = 0; i < 2; ++i)
  {
    const bool inner = std::size_t(loops[i][0]) < n;
    std::cout << "  loop " << i << (inner ? " (inner)" : " (outer)") << ": area ratio " << r[i].area_ratio
              << ", radius ratio " << r[i].radius_ratio << std::endl;
    SMF_CHECK(r[i].vertices == n && r[i].degenerate_created == 0);
    SMF_CHECK_NEAR(r[i].area_ratio, inner ? s * s : 1., 1e-12);
    SMF_CHECK_NEAR(r[i].radius_ratio, inner ? s : 1., 1e-12);
  }
}

// One inner vertex moved onto its neighbour: the one triangle with both
// becomes degenerate (zero area), and both loops touch it.
void a_degenerate_triangle_near_a_loop()
{
  const std::size_t n = 8;
  const Mesh a = annulus(n);
  const std::vector<Q::Loop> loops = Q::boundary_loops(a, true);
  std::vector<Point> q = positions(a);
  q[0] = q[1];
  const std::vector<Q::Loop_quality> r = Q::loop_quality(a, moved(a, q), loops);
  SMF_CHECK(r.size() == 2 && r[0].degenerate_created == 1 && r[1].degenerate_created == 1);
  // against itself, nothing is created
  for(const Q::Loop_quality& l : Q::loop_quality(moved(a, q), moved(a, q), loops))
    SMF_CHECK(l.degenerate_created == 0);
}

int main()
{
  return run_tests({{"a mesh against itself", a_mesh_against_itself},
                    {"a scaled copy", a_scaled_copy},
                    {"a fold, and the fold as the reference", a_fold},
                    {"loops of a scaled hole", loops_of_a_scaled_hole},
                    {"a degenerate triangle near a loop", a_degenerate_triangle_near_a_loop}});
}
