// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A feature-preserving peer: bilateral normal filtering (Zheng, Fu, Au, Tai,
// "Bilateral normal filtering for mesh denoising", IEEE TVCG 2011), its local
// iterative scheme in repeated passes. A pass filters the face normals once
// (their Eq. 5),
//   n_i <- normalise( sum_{j in N(i)} A_j W_c(|c_i - c_j|) W_s(|n_i - n_j|) n_j ),
// N(i) the faces sharing a vertex with face i (itself excluded), A_j areas,
// c_j centroids, W(x) = exp(-x^2 / (2 sigma^2)), sigma_c the mean centroid
// distance of neighbouring faces, sigma_s given; then fits the vertices to the
// filtered normals 10 times (their Eq. 9, Sun et al. 2007),
//   x_i += 1/|F_i| sum_{f in F_i} n_f (n_f . (c_f - x_i)).
// These passes are not the published scheme (normal_filtering.h has it, and
// guided filtering, at the authors' defaults). Per coordinate, noise of 0.3 E
// turns about 800 of fandisk's faces over in their plane, and the vertex
// update, which moves along face normals, keeps most of them turned: one
// pass of 20 normal iterations, as published, leaves about 700 (15 degrees;
// 3.4 with the noise along the normal, results/cad.md); re-deriving the
// normals from the moved points at each pass unturns more. Border vertices
// stay, as with every peer of smf_bench/peers.h. The package's detector
// filters its normals alike (internal/bilateral_normal_filter.h, with the
// face itself in the sum) but keeps its points private.
#ifndef SMF_BENCH_BILATERAL_H
#define SMF_BENCH_BILATERAL_H

#include <smf_bench/metrics.h>
#include <smf_bench/peers.h>

#include <smf_test/meshes.h>

#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace smf_bench {
namespace bilateral {

inline std::vector<Point> centroids(const Mesh& m)
{
  std::vector<Point> c(num_faces(m));
  for(Face f : faces(m))
  {
    const auto h = halfedge(f, m);
    c[f] = CGAL::centroid(m.point(target(h, m)), m.point(target(next(h, m), m)), m.point(source(h, m)));
  }
  return c;
}

/// One normal iteration from the face normals of the current points.
inline std::vector<Vector> filtered_normals(const Mesh& m, const std::vector<std::vector<Face> >& N, double sigma_s)
{
  const std::vector<Point> c = centroids(m);
  std::vector<Vector> n(num_faces(m)), filtered(num_faces(m));
  std::vector<double> A(num_faces(m));
  for(Face f : faces(m)) A[f] = face_area(m, f), n[f] = unit(face_normal(m, f));
  double sigma_c = 0.;
  std::size_t pairs = 0;
  for(Face f : faces(m))
    for(Face g : N[f]) sigma_c += std::sqrt(CGAL::squared_distance(c[f], c[g])), ++pairs;
  sigma_c /= double(std::max<std::size_t>(1, pairs));
  for(Face f : faces(m))
  {
    Vector sum(0, 0, 0);
    for(Face g : N[f])
    {
      const double wc = std::exp(-CGAL::squared_distance(c[f], c[g]) / (2. * sigma_c * sigma_c));
      const double ws = std::exp(-(n[f] - n[g]).squared_length() / (2. * sigma_s * sigma_s));
      sum = sum + A[g] * wc * ws * n[g];
    }
    filtered[f] = sum.squared_length() > 0. ? unit(sum) : n[f];
  }
  return filtered;
}

/// `passes` passes of one normal iteration and 10 vertex iterations.
inline void filter(Mesh& m, double sigma_s, unsigned int passes)
{
  std::vector<std::vector<Face> > N(num_faces(m));  // the faces sharing a vertex with each face
  for(Face f : faces(m))
  {
    for(auto v : vertices_around_face(halfedge(f, m), m))
      for(Face g : faces_around_target(halfedge(v, m), m))
        if(g != Mesh::null_face() && g != f) N[f].push_back(g);
    std::sort(N[f].begin(), N[f].end());
    N[f].erase(std::unique(N[f].begin(), N[f].end()), N[f].end());
  }
  for(unsigned int pass = 0; pass < passes; ++pass)
  {
    const std::vector<Vector> n = filtered_normals(m, N, sigma_s);
    for(int it = 0; it < 10; ++it)
    {
      const std::vector<Point> c = centroids(m);
      std::vector<Point> x(num_vertices(m));
      for(auto v : vertices(m))
      {
        x[v] = m.point(v);
        if(CGAL::is_border(v, m)) continue;
        Vector d(0, 0, 0);
        std::size_t k = 0;
        for(Face f : faces_around_target(halfedge(v, m), m)) d = d + (n[f] * (c[f] - m.point(v))) * n[f], ++k;
        if(k) x[v] = m.point(v) + d / double(k);
      }
      for(auto v : vertices(m)) m.point(v) = x[v];
    }
  }
}

} // namespace bilateral

/// The peer at one sigma_s; its count is the number of passes (a fresh run on the input for each).
inline Peer bilateral_peer(double sigma_s)
{
  std::ostringstream setting;
  setting << "sigma_s=" << sigma_s << ", passes of 1 normal and 10 vertex iterations, border fixed";
  Peer p{"bilateral normal filtering, repeated passes", setting.str(), [sigma_s](smf_test::Mesh& m, unsigned int n) { bilateral::filter(m, sigma_s, n); }};
  p.restart = true;
  return p;
}

} // namespace smf_bench

#endif // SMF_BENCH_BILATERAL_H
