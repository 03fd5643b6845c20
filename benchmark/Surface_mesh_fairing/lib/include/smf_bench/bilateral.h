// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A feature-preserving peer: bilateral normal filtering (Zheng, Fu, Au, Tai,
// "Bilateral normal filtering for mesh denoising", IEEE TVCG 2011), its local
// iterative scheme.
//  1. Face normals, `normal_iterations` times (their Eq. 5):
//       n_i <- normalise( sum_{j in N(i)} A_j W_c(|c_i - c_j|) W_s(|n_i - n_j|) n_j )
//     N(i) the faces sharing a vertex with face i, A_j areas, c_j centroids,
//     W(x) = exp(-x^2 / (2 sigma^2)); sigma_c the mean centroid distance of
//     neighbouring faces, sigma_s given (normal differences, 0 to 2).
//  2. Vertices, `vertex_iterations` times (their Eq. 9, Sun et al. 2007):
//       x_i += 1/|F_i| sum_{f in F_i} n_f (n_f . (c_f - x_i)),
//     c_f from the current positions, n_f the filtered normals.
// That is one pass, the scheme as published. With `passes` > 1 the two steps
// are repeated, the normals taken from the mesh of the previous pass: on
// fandisk with noise 0.3 E a single pass keeps much of the noise (the noisy
// normals differ from their neighbours by more than sigma_s, so they are kept
// like features), repeated passes of one normal iteration do better.
// Border vertices stay, as with every peer of smf_bench/peers.h.
#ifndef SMF_BENCH_BILATERAL_H
#define SMF_BENCH_BILATERAL_H

#include <smf_bench/peers.h>

#include <smf_test/meshes.h>

#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <sstream>
#include <vector>

namespace smf_bench {

struct Bilateral_settings
{
  double sigma_s = 0.35;
  unsigned int normal_iterations = 10;
  unsigned int vertex_iterations = 20;
  unsigned int passes = 1;
};

namespace bilateral {

typedef smf_test::Mesh Mesh;
typedef smf_test::Point Point;
typedef smf_test::Vector Vector;
typedef Mesh::Face_index Face;

inline Vector unit(const Vector& v)
{
  const double l = std::sqrt(v.squared_length());
  return l > 0. ? v / l : v;
}

inline Point centroid(const Mesh& m, Face f)
{
  Vector s(0, 0, 0);
  for(auto v : vertices_around_face(halfedge(f, m), m)) s = s + (m.point(v) - CGAL::ORIGIN);
  return CGAL::ORIGIN + s / 3.;
}

inline Vector area_normal(const Mesh& m, Face f)  // twice the area, along the normal
{
  const auto h = halfedge(f, m);
  const Point& a = m.point(source(h, m));
  const Point& b = m.point(target(h, m));
  const Point& c = m.point(target(next(h, m), m));
  return CGAL::cross_product(b - a, c - a);
}

/// The faces sharing a vertex with each face, itself excluded.
inline std::vector<std::vector<Face> > vertex_neighbours(const Mesh& m)
{
  std::vector<std::vector<Face> > n(num_faces(m));
  for(Face f : faces(m))
  {
    for(auto v : vertices_around_face(halfedge(f, m), m))
      for(Face g : faces_around_target(halfedge(v, m), m))
        if(g != Mesh::null_face() && g != f) n[f].push_back(g);
    std::sort(n[f].begin(), n[f].end());
    n[f].erase(std::unique(n[f].begin(), n[f].end()), n[f].end());
  }
  return n;
}

/// Step 1: the filtered unit normal of every face.
inline std::vector<Vector> filtered_normals(const Mesh& m, const std::vector<std::vector<Face> >& N,
                                            const Bilateral_settings& s)
{
  std::vector<Point> c(num_faces(m));
  std::vector<Vector> n(num_faces(m));
  std::vector<double> A(num_faces(m));
  for(Face f : faces(m))
  {
    c[f] = centroid(m, f);
    const Vector an = area_normal(m, f);
    A[f] = 0.5 * std::sqrt(an.squared_length());
    n[f] = unit(an);
  }
  double sigma_c = 0.;
  std::size_t pairs = 0;
  for(Face f : faces(m))
    for(Face g : N[f]) sigma_c += std::sqrt(CGAL::squared_distance(c[f], c[g])), ++pairs;
  sigma_c /= double(std::max<std::size_t>(1, pairs));
  for(unsigned int it = 0; it < s.normal_iterations; ++it)
  {
    std::vector<Vector> filtered(n.size());
    for(Face f : faces(m))
    {
      Vector sum(0, 0, 0);
      for(Face g : N[f])
      {
        const double wc = std::exp(-CGAL::squared_distance(c[f], c[g]) / (2. * sigma_c * sigma_c));
        const double ws = std::exp(-(n[f] - n[g]).squared_length() / (2. * s.sigma_s * s.sigma_s));
        sum = sum + A[g] * wc * ws * n[g];
      }
      filtered[f] = sum.squared_length() > 0. ? unit(sum) : n[f];
    }
    n.swap(filtered);
  }
  return n;
}

/// Step 2: the vertices fitted to the filtered normals.
inline void fit_vertices(Mesh& m, const std::vector<Vector>& n, unsigned int iterations)
{
  for(unsigned int it = 0; it < iterations; ++it)
  {
    std::vector<Point> c(num_faces(m));
    for(Face f : faces(m)) c[f] = centroid(m, f);
    std::vector<Point> x(num_vertices(m));
    for(auto v : vertices(m))
    {
      x[v] = m.point(v);
      if(CGAL::is_border(v, m)) continue;
      Vector d(0, 0, 0);
      std::size_t k = 0;
      for(Face f : faces_around_target(halfedge(v, m), m))
        d = d + (n[f] * (c[f] - m.point(v))) * n[f], ++k;
      if(k) x[v] = m.point(v) + d / double(k);
    }
    for(auto v : vertices(m)) m.point(v) = x[v];
  }
}

} // namespace bilateral

inline void bilateral_normal_filtering(smf_test::Mesh& m, const Bilateral_settings& s)
{
  const auto N = bilateral::vertex_neighbours(m);
  for(unsigned int pass = 0; pass < s.passes; ++pass)
    bilateral::fit_vertices(m, bilateral::filtered_normals(m, N, s), s.vertex_iterations);
}

/// The peer at one sigma_s and vertex iteration count; its count is the
/// number of normal iterations (a fresh run on the input for each).
inline Peer bilateral_peer(double sigma_s, unsigned int vertex_iterations)
{
  std::ostringstream setting;
  setting << "sigma_s=" << sigma_s << " vertex iterations=" << vertex_iterations << ", border fixed";
  Peer p{"bilateral", "bilateral normal filtering", setting.str(),
         [sigma_s, vertex_iterations](smf_test::Mesh& m, unsigned int n) {
           bilateral_normal_filtering(m, Bilateral_settings{sigma_s, n, vertex_iterations});
         }};
  p.restart = true;
  return p;
}

/// Repeated passes of one normal iteration and 10 vertex iterations; its count
/// is the number of passes (a fresh run on the input for each).
inline Peer iterated_bilateral_peer(double sigma_s)
{
  std::ostringstream setting;
  setting << "sigma_s=" << sigma_s << ", passes of 1 normal and 10 vertex iterations, border fixed";
  Peer p{"bilateral_passes", "bilateral normal filtering, repeated passes", setting.str(),
         [sigma_s](smf_test::Mesh& m, unsigned int n) {
           bilateral_normal_filtering(m, Bilateral_settings{sigma_s, 1, 10, n});
         }};
  p.restart = true;
  return p;
}

} // namespace smf_bench

#endif // SMF_BENCH_BILATERAL_H
