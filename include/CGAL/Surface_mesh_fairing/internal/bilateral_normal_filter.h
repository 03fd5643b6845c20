// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Robust face normals for the feature detector: bilateral normal filtering
// (Zheng, Fu, Au, Tai, "Bilateral normal filtering for mesh denoising",
// IEEE TVCG 2011), its local iterative scheme, run on a copy of the points.
// A pass filters the face normals once (their Eq. 5),
//   n_i <- normalise( sum_{j in N(i)} A_j W_c(|c_i - c_j|) W_s(|n_i - n_j|) n_j ),
// N(i) the faces sharing a vertex with face i, W(x) = exp(-x^2 / (2 sigma^2)),
// sigma_c the mean distance of neighbouring centroids, sigma_s given, then
// fits the vertices to the filtered normals (their Eq. 9),
//   x_i += 1/|F_i| sum_{f in F_i} n_f (n_f . (c_f - x_i)).
// Repeated passes of one normal iteration, each from the previous pass's
// points, remove much more noise than one pass of many normal iterations:
// with noise of a third of an edge, noisy normals differ from their
// neighbours by more than sigma_s and one pass keeps them like features.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_BILATERAL_NORMAL_FILTER_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_BILATERAL_NORMAL_FILTER_H

#include <CGAL/Surface_mesh_fairing/internal/Feature_mesh.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// The faces sharing a vertex with each face, itself excluded.
inline std::vector<std::vector<Feature_mesh::Index> > face_neighbours(const Feature_mesh& m)
{
  typedef Feature_mesh::Index Index;
  std::vector<std::vector<Index> > at_vertex(m.points.size()), n(m.triangles.size());
  for(Index f = 0; f < m.triangles.size(); ++f)
    for(Index v : m.triangles[f])
      at_vertex[v].push_back(f);
  for(Index f = 0; f < m.triangles.size(); ++f)
  {
    for(Index v : m.triangles[f])
      for(Index g : at_vertex[v])
        if(g != f)
          n[f].push_back(g);
    std::sort(n[f].begin(), n[f].end());
    n[f].erase(std::unique(n[f].begin(), n[f].end()), n[f].end());
  }
  return n;
}

class Bilateral_normal_filter
{
public:
  typedef Feature_mesh::Index Index;

  /// Filters the faces of `m` at the points `x` (one per vertex of `m`).
  Bilateral_normal_filter(const Feature_mesh& m, std::vector<Vector_3d> x, double sigma_s)
      : m_(m), x_(std::move(x)), neighbours_(face_neighbours(m)), sigma_s_(sigma_s)
  {
  }

  /// The unit face normals after `passes` passes of `vertex_iterations` fits each.
  std::vector<Vector_3d> normals(unsigned int passes, unsigned int vertex_iterations)
  {
    std::vector<Vector_3d> n = filtered_normals();
    for(unsigned int pass = 1; pass <= passes; ++pass)
    {
      fit_vertices(n, vertex_iterations);
      n = filtered_normals();
    }
    return n;
  }

private:
  Vector_3d centroid(Index f) const
  {
    const auto& t = m_.triangles[f];
    return (x_[t[0]] + x_[t[1]] + x_[t[2]]) / 3.;
  }

  Vector_3d area_normal(Index f) const { return internal::area_normal(x_, m_.triangles[f]); }

  static Vector_3d unit(const Vector_3d& v, const Vector_3d& fallback)
  {
    const double l = v.norm();
    return l > 0. ? Vector_3d(v / l) : fallback;
  }

  /// One normal iteration (Eq. 5) from the face normals of the current points.
  std::vector<Vector_3d> filtered_normals() const
  {
    const std::size_t nf = m_.triangles.size();
    std::vector<Vector_3d> c(nf), n(nf), out(nf);
    std::vector<double> A(nf);
    for(Index f = 0; f < nf; ++f)
    {
      c[f] = centroid(f);
      const Vector_3d an = area_normal(f);
      A[f] = 0.5 * an.norm();
      n[f] = unit(an, Vector_3d::Zero());
    }
    double sigma_c = 0.;
    std::size_t pairs = 0;
    for(Index f = 0; f < nf; ++f)
      for(Index g : neighbours_[f])
        sigma_c += (c[f] - c[g]).norm(), ++pairs;
    sigma_c = pairs ? sigma_c / double(pairs) : 1.;
    for(Index f = 0; f < nf; ++f)
    {
      Vector_3d sum = A[f] * n[f];
      for(Index g : neighbours_[f])
        sum += A[g] * std::exp(-(c[f] - c[g]).squaredNorm() / (2. * sigma_c * sigma_c)) *
               std::exp(-(n[f] - n[g]).squaredNorm() / (2. * sigma_s_ * sigma_s_)) * n[g];
      out[f] = unit(sum, n[f]);
    }
    return out;
  }

  /// Eq. 9, `iterations` times; border vertices stay.
  void fit_vertices(const std::vector<Vector_3d>& n, unsigned int iterations)
  {
    std::vector<std::vector<Index> > faces_at(m_.points.size());
    for(Index f = 0; f < m_.triangles.size(); ++f)
      for(Index v : m_.triangles[f])
        faces_at[v].push_back(f);
    std::vector<char> border(m_.points.size(), 0);
    for(Index e = 0; e < m_.edges.size(); ++e)
      if(m_.is_border(e))
        border[m_.edges[e].vertex[0]] = border[m_.edges[e].vertex[1]] = 1;
    for(unsigned int it = 0; it < iterations; ++it)
    {
      std::vector<Vector_3d> c(m_.triangles.size());
      for(Index f = 0; f < c.size(); ++f)
        c[f] = centroid(f);
      std::vector<Vector_3d> moved = x_;
      for(Index v = 0; v < x_.size(); ++v)
      {
        if(border[v] || faces_at[v].empty())
          continue;
        Vector_3d d = Vector_3d::Zero();
        for(Index f : faces_at[v])
          d += n[f] * n[f].dot(c[f] - x_[v]);
        moved[v] = x_[v] + d / double(faces_at[v].size());
      }
      x_.swap(moved);
    }
  }

  const Feature_mesh& m_;
  std::vector<Vector_3d> x_;
  std::vector<std::vector<Index> > neighbours_;
  double sigma_s_;
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_BILATERAL_NORMAL_FILTER_H
