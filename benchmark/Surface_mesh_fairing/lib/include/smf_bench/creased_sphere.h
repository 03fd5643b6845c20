// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A sphere with sharp curved creases, irregularly triangulated: the unit ball
// cut by the six planes n . p = 0.75 (n = +-x, +-y, +-z), so that six flat
// discs meet the sphere along six circles of radius 0.66 at 41.4 degrees, and
// no two discs touch. CGAL's Mesh_3 meshes it as an implicit domain whose
// circles are protected polylines (their vertices lie on the creases), with a
// facet size that varies smoothly by a factor `size_ratio` over the surface
// (the edge lengths vary as in a decimated scan). Mesh_3's triangles are
// good, so each vertex off the creases is then moved at random in its
// tangent plane and put back on its disc or on the sphere: that makes the
// thin triangles. With the defaults the mesh has 11,545 vertices, an
// edge-length CV of 0.484 and 4.2 % of its triangles under 20 degrees.
// Mesh_3 runs sequentially with fixed seeds, and the moves have their own
// seed, so the mesh is the same on every run with one version of CGAL.
#ifndef SMF_BENCH_CREASED_SPHERE_H
#define SMF_BENCH_CREASED_SPHERE_H

#include <smf_bench/metrics.h>

#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_domain_with_polyline_features_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/version.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <list>
#include <random>
#include <vector>

namespace smf_bench {

struct Creased_sphere_settings
{
  double plane_offset = 0.75;  // the planes n . p = offset cut the unit sphere
  double size = 0.017;         // the smallest facet size
  double size_ratio = 2.75;    // the largest over the smallest
  double facet_angle = 14.;    // Mesh_3's lower bound on the facets' angles, degrees
  double jitter = 0.32;        // tangential moves of the vertices off the creases, times their mean edge length
  unsigned int seed = 5;
};

/// Moves each vertex of `m` off the creases by up to `s.jitter` times its mean
/// edge length in its tangent plane (uniform in the disc, drawn with `s.seed`),
/// back onto the disc or the sphere it lies on; a move that would turn a
/// triangle over is not made.
inline void jitter_creased_sphere(Mesh& m, const std::array<Vector, 6>& normals, const Creased_sphere_settings& s)
{
  std::mt19937 rng(s.seed);
  std::uniform_real_distribution<double> U(-1., 1.);
  const double tol = 1e-5;
  for(Vertex v : vertices(m))
  {
    const Vector p = m.point(v) - CGAL::ORIGIN;
    const bool on_sphere = std::abs(std::sqrt(p.squared_length()) - 1.) < tol;
    const Vector* flat = nullptr;
    for(const Vector& n : normals)
      if(std::abs(p * n - s.plane_offset) < tol) flat = &n;
    double a = U(rng), b = U(rng);
    while(a * a + b * b > 1.) a = U(rng), b = U(rng);
    if(on_sphere == bool(flat)) continue;  // a crease vertex, or one Mesh_3 left off the surface
    double e = 0.;
    std::size_t k = 0;
    for(Vertex w : vertices_around_target(halfedge(v, m), m)) e += std::sqrt(CGAL::squared_distance(m.point(v), m.point(w))), ++k;
    const Vector n = flat ? *flat : p / std::sqrt(p.squared_length());
    const Vector t1 = unit(CGAL::cross_product(n, std::abs(n.x()) < 0.9 ? Vector(1, 0, 0) : Vector(0, 1, 0)));
    const Vector t2 = CGAL::cross_product(n, t1);
    Vector q = p + s.jitter * e / double(k) * (a * t1 + b * t2);
    q = flat ? q - (q * n - s.plane_offset) * n : q / std::sqrt(q.squared_length());
    std::vector<Vector> before;
    for(Face f : faces_around_target(halfedge(v, m), m))
      if(f != Mesh::null_face()) before.push_back(face_normal(m, f));
    const Point old = m.point(v);
    m.point(v) = CGAL::ORIGIN + q;
    std::size_t i = 0;
    for(Face f : faces_around_target(halfedge(v, m), m))
      if(f != Mesh::null_face() && face_normal(m, f) * before[i++] <= 0.) m.point(v) = old;
  }
}

inline Mesh make_creased_sphere(const Creased_sphere_settings& s = Creased_sphere_settings())
{
  typedef CGAL::Labeled_mesh_domain_3<K> Domain_base;
  typedef CGAL::Mesh_domain_with_polyline_features_3<Domain_base> Domain;
  typedef CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type Tr;
  typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index> C3t3;
  typedef CGAL::Mesh_criteria_3<Tr> Criteria;
  namespace params = CGAL::parameters;
  const std::array<Vector, 6> normals = {{Vector(1, 0, 0), Vector(-1, 0, 0), Vector(0, 1, 0), Vector(0, -1, 0),
                                          Vector(0, 0, 1), Vector(0, 0, -1)}};
  const double d = s.plane_offset;
  auto inside = [normals, d](const Point& p) {
    double f = std::sqrt((p - CGAL::ORIGIN).squared_length()) - 1.;
    for(const Vector& n : normals) f = std::max(f, (p - CGAL::ORIGIN) * n - d);
    return f;
  };
  // CGAL 5.6 moved Mesh_3 from Boost's named parameters to CGAL's.
#if CGAL_VERSION_NR >= 1050601000
  Domain domain = Domain::create_implicit_mesh_domain(inside, K::Sphere_3(CGAL::ORIGIN, 4.),
                                                      params::relative_error_bound(1e-7));
#else
  Domain domain = Domain::create_implicit_mesh_domain(inside, K::Sphere_3(CGAL::ORIGIN, 4.),
                                                      params::relative_error_bound = 1e-7);
#endif
  // the creases: circles of centre d n and radius sqrt(1 - d^2), closed polylines
  std::list<std::vector<Point> > creases;
  const double r = std::sqrt(1. - d * d), pi = std::acos(-1.);
  const int samples = 2048;
  for(const Vector& n : normals)
  {
    const Vector u = std::abs(n.x()) > 0.5 ? Vector(0, 1, 0) : Vector(1, 0, 0), w = CGAL::cross_product(n, u);
    creases.emplace_back();
    for(int i = 0; i <= samples; ++i)
    {
      const double a = 2. * pi * double(i % samples) / double(samples);
      creases.back().push_back(CGAL::ORIGIN + d * n + r * (std::cos(a) * u + std::sin(a) * w));
    }
  }
  domain.add_features(creases.begin(), creases.end());
  // a smooth size field over the sphere, from size to size_ratio * size
  const double h = s.size, ratio = s.size_ratio;
  auto field = [h, ratio](const Point& p, int, const Domain::Index&) {
    const double t = 0.5 + 0.5 * std::sin(2.1 * p.x() + 1.3 * p.y() - 0.7 * p.z() + 0.4);
    return h * std::pow(ratio, t);
  };
#if CGAL_VERSION_NR >= 1050601000
  const Criteria criteria(params::edge_size(field).facet_angle(s.facet_angle).facet_size(field).facet_distance(0.1 * h));
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb().no_exude());
#else
  const Criteria criteria(params::edge_size = field, params::facet_angle = s.facet_angle, params::facet_size = field,
                          params::facet_distance = 0.1 * h);
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude());
#endif
  Mesh m;
  CGAL::facets_in_complex_3_to_triangle_mesh(c3t3, m);
  if(CGAL::Polygon_mesh_processing::volume(m) < 0.) CGAL::Polygon_mesh_processing::reverse_face_orientations(m);
  jitter_creased_sphere(m, normals, s);
  return m;
}

} // namespace smf_bench

#endif // SMF_BENCH_CREASED_SPHERE_H
