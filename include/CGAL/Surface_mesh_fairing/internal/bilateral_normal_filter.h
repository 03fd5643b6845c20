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
// Each face and each vertex is updated from the previous values only, and
// sigma_c is summed in one order, so the result is the same whatever the
// threads.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_BILATERAL_NORMAL_FILTER_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_BILATERAL_NORMAL_FILTER_H

#include <CGAL/Surface_mesh_fairing/internal/Feature_mesh.h>
#include <CGAL/Surface_mesh_fairing/internal/Sweep_executor.h>
#include <CGAL/Surface_mesh_fairing/internal/vertex_incidence.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

template <typename ConcurrencyTag>
class Bilateral_normal_filter
{
public:
  typedef Feature_mesh::Index Index;

  /// Filters the faces of `m` at the points `x` (one per vertex of `m`).
  Bilateral_normal_filter(const Feature_mesh& m, std::vector<Vector_3d> x, double sigma_s)
      : m_(m), x_(std::move(x)), at_vertex_(m.triangles, m.points.size()),
        fixed_(m.points.size(), 0), sigma_s_(sigma_s), c_(m.triangles.size()), n_(m.triangles.size()),
        A_(m.triangles.size()), executor_(0)
  {
    for(Index e = 0; e < m_.edges.size(); ++e)
      if(m_.is_border(e))
        fixed_[m_.edges[e].vertex[0]] = fixed_[m_.edges[e].vertex[1]] = 1;
    for(Index v = 0; v < x_.size(); ++v)
      fixed_[v] |= at_vertex_.count(v) == 0;
  }

  /// The unit face normals after `passes` passes of `vertex_iterations` fits each.
  std::vector<Vector_3d> normals(unsigned int passes, unsigned int vertex_iterations)
  {
    std::vector<Vector_3d> n(m_.triangles.size());
    filter_normals(n);
    for(unsigned int pass = 1; pass <= passes; ++pass)
    {
      fit_vertices(n, vertex_iterations);
      filter_normals(n);
    }
    return n;
  }

private:
  Vector_3d centroid(std::size_t f) const
  {
    const auto& t = m_.triangles[f];
    return (x_[t[0]] + x_[t[1]] + x_[t[2]]) / 3.;
  }

  /// Calls `f(g)` for each face `g` sharing a vertex with face `t`, `t`
  /// excluded, in increasing order: a merge of the sorted lists of the faces
  /// at its three vertices, so that no list of neighbours is stored.
  template <typename F>
  void for_each_neighbour(Index t, const F& f) const
  {
    const Index end = std::numeric_limits<Index>::max();
    const Index* next[3];
    const Index* last[3];
    for(int k = 0; k < 3; ++k)
    {
      next[k] = at_vertex_.incident.data() + at_vertex_.first[m_.triangles[t][k]];
      last[k] = at_vertex_.incident.data() + at_vertex_.first[m_.triangles[t][k] + 1];
    }
    for(;;)
    {
      Index g = end;
      for(int k = 0; k < 3; ++k)
        if(next[k] != last[k])
          g = std::min(g, *next[k]);
      if(g == end)
        return;
      for(int k = 0; k < 3; ++k)
        if(next[k] != last[k] && *next[k] == g)
          ++next[k];
      if(g != t)
        f(g);
    }
  }

  static Vector_3d unit(const Vector_3d& v, const Vector_3d& fallback)
  {
    const double l = v.norm();
    return l > 0. ? Vector_3d(v / l) : fallback;
  }

  /// One normal iteration (Eq. 5) from the face normals of the current points, into `out`.
  void filter_normals(std::vector<Vector_3d>& out)
  {
    const std::size_t nf = m_.triangles.size();
    executor_.for_each(nf, [&](std::size_t f) {
      c_[f] = centroid(f);
      const Vector_3d an = area_normal(x_, m_.triangles[f]);
      A_[f] = 0.5 * an.norm();
      n_[f] = unit(an, Vector_3d::Zero());
    });
    double sigma_c = 0.;
    std::size_t pairs = 0;
    for(Index f = 0; f < nf; ++f)
      for_each_neighbour(Index(f), [&](Index g) { sigma_c += (c_[f] - c_[g]).norm(), ++pairs; });
    sigma_c = pairs ? sigma_c / double(pairs) : 1.;
    executor_.for_each(nf, [&](std::size_t f) {
      Vector_3d sum = A_[f] * n_[f];
      for_each_neighbour(Index(f), [&](Index g) {
        sum += A_[g] * std::exp(-(c_[f] - c_[g]).squaredNorm() / (2. * sigma_c * sigma_c)) *
               std::exp(-(n_[f] - n_[g]).squaredNorm() / (2. * sigma_s_ * sigma_s_)) * n_[g];
      });
      out[f] = unit(sum, n_[f]);
    });
  }

  /// Eq. 9, `iterations` times; border vertices stay.
  void fit_vertices(const std::vector<Vector_3d>& n, unsigned int iterations)
  {
    std::vector<Vector_3d> moved(x_.size());
    for(unsigned int it = 0; it < iterations; ++it)
    {
      executor_.for_each(c_.size(), [&](std::size_t f) { c_[f] = centroid(f); });
      executor_.for_each(x_.size(), [&](std::size_t v) {
        if(fixed_[v])
        {
          moved[v] = x_[v];
          return;
        }
        Vector_3d d = Vector_3d::Zero();
        for(std::size_t i = at_vertex_.first[v]; i < at_vertex_.first[v + 1]; ++i)
        {
          const Index f = at_vertex_.incident[i];
          d += n[f] * n[f].dot(c_[f] - x_[v]);
        }
        moved[v] = x_[v] + d / double(at_vertex_.count(Index(v)));
      });
      x_.swap(moved);
    }
  }

  const Feature_mesh& m_;
  std::vector<Vector_3d> x_;
  const Vertex_incidence at_vertex_;  // the faces at each vertex
  std::vector<char> fixed_;  // border vertices and vertices of no face
  double sigma_s_;
  std::vector<Vector_3d> c_, n_;  // the centroids and unit normals of the faces at the current points
  std::vector<double> A_;         // their areas
  Sweep_executor<ConcurrencyTag> executor_;
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_BILATERAL_NORMAL_FILTER_H
