// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 2 of Alg. 1 and Alg. 2 over a Ring_complex: the curvature estimates a
// curvature iteration reads, at x^k, through the traits.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_CURVATURE_ESTIMATES_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_CURVATURE_ESTIMATES_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_batch.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/Sweep_executor.h>
#include <CGAL/Surface_mesh_fairing/internal/surface_estimator.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// What step 3 reads of the estimate of a surface vertex.
struct Flow
{
  Vector_3d flow = Vector_3d::Zero();  // the curvature flow H
  double H = 0.;                       // its magnitude, computed once
};

/// The estimates of step 2: at the moving surface vertices and their surface
/// neighbours (what H_bar reads, `Flow` and `in_H_bar`), at the estimated curve slots (with
/// the binormal step 3 compares), and, if stored, the full estimates and ring
/// normals of the moving surface vertices that step 4 reads.
template <typename CurvatureTraits, typename ConcurrencyTag>
class Curvature_estimates
{
  typedef Ring_complex::Index Index;
  typedef Surface_estimator<CurvatureTraits> Estimator;

public:
  typedef typename CurvatureTraits::Curvature Curvature;
  static constexpr std::size_t lanes = Estimator::lanes;

  /// With `stored`, the estimates step 4 reads are kept, else made again by for_each_moving().
  Curvature_estimates(const Ring_complex& rc, const CurvatureTraits& traits, bool stored)
    : rc_(rc), traits_(traits), stored_(stored), flow_(rc.number_of_vertices()), in_H_bar_(rc.number_of_vertices(), 0), curve_(rc.slot_vertex.size()),
      binormal_(rc.slot_vertex.size()), surface_(stored ? rc.surface_moving.size() : 0),
      ring_normal_(surface_.size())
  {}

  /// Step 2 at x^k for every vertex whose curvature a moving vertex reads,
  /// the surface vertices a batch of `lanes` at a time.
  void estimate(const Sweep_executor<ConcurrencyTag>& executor)
  {
    const std::size_t bm = batches(rc_.surface_moving.size()), bs = bm + batches(rc_.surface_neighbours.size());
    executor.for_each(bs + rc_.slot_estimated.size(), [&](std::size_t i) {
      if(i < bm)
        return estimate_surface_batch(rc_.surface_moving, i, true);
      if(i < bs)
        return estimate_surface_batch(rc_.surface_neighbours, i - bm, false);
      estimate_curve_slot(rc_.slot_estimated[i - bs]);
    }, std::max<std::size_t>(1, Sweep_executor<ConcurrencyTag>::block_size / lanes));
  }

  const std::vector<Flow>& flows() const { return flow_; }
  /// Whether each vertex counts in its neighbours' H_bar: a surface vertex estimated, not degenerate.
  const std::vector<std::uint8_t>& in_H_bar() const { return in_H_bar_; }
  const std::vector<Curvature>& curve_estimates() const { return curve_; }
  /// The turning axis of each curve slot: d1 x d2 scaled to the sine of the angle between the two edges.
  const std::vector<Vector_3d>& binormals() const { return binormal_; }

  /// Calls `f(i, estimate, ring_normal)` for the moving surface vertices i in
  /// [b, e), in order, with the estimates of the last estimate(): stored, or
  /// made again from the same positions. `b` is a multiple of `lanes`, so that
  /// the batches are those of estimate().
  template <typename F>
  void for_each_moving(std::size_t b, std::size_t e, const F& f) const
  {
    if(stored_)
    {
      for(std::size_t i = b; i < e; ++i)
        f(i, surface_[i], ring_normal_[i]);
      return;
    }
    for(std::size_t first = b; first < e; first += lanes)
    {
      const std::size_t n = std::min(lanes, e - first);
      Ring_batch<lanes> batch;
      gather(rc_.surface_moving, first, n, batch);
      Curvature S[lanes];
      Vector_3d normal[lanes];
      estimate_batch(batch, rc_.surface_moving[first], S);
      ring_normals(batch, normal);
      for(std::size_t l = 0; l < n; ++l)
        f(first + l, S[l], normal[l]);
    }
  }

private:
  static std::size_t batches(std::size_t n) { return (n + lanes - 1) / lanes; }

  // The rings of vertices[first, first + n), n <= lanes, into `batch`.
  void gather(const std::vector<Index>& vertices, std::size_t first, std::size_t n, Ring_batch<lanes>& batch) const
  {
    for(std::size_t l = 0; l < n; ++l)
      batch.add(rc_.x[vertices[first + l]], rc_.ring_of(vertices[first + l], rc_.x));
    batch.close();
  }

  // The traits' estimates of the rings of `batch`, whose first vertex is v.
  void estimate_batch(const Ring_batch<lanes>& batch, Index v, Curvature* S) const
  {
    Estimator::estimate(traits_, batch, rc_.x[v], rc_.ring_of(v, rc_.x), S);
  }

  // Step 2 at the b-th batch of `vertices`; for moving vertices, with stored
  // estimates, also what step 4 reads of them.
  void estimate_surface_batch(const std::vector<Index>& vertices, std::size_t b, bool moving)
  {
    const std::size_t first = b * lanes, n = std::min(lanes, vertices.size() - first);
    const bool store = moving && stored_;
    Ring_batch<lanes> batch;
    if(Estimator::reads_batch || store)
      gather(vertices, first, n, batch);
    Curvature S[lanes];
    estimate_batch(batch, vertices[first], S);
    Vector_3d normal[lanes];
    if(store)
      ring_normals(batch, normal);
    for(std::size_t l = 0; l < n; ++l)
    {
      const Index v = vertices[first + l];
      // fabs: |H|, also for a NaN
      flow_[v] = Flow{S[l].flow(), std::fabs(S[l].flow().norm())};
      in_H_bar_[v] = rc_.on_surface[v] && !S[l].is_degenerate();
      if(store)
      {
        surface_[first + l] = S[l];
        ring_normal_[first + l] = normal[l];
      }
    }
  }

  // Step 2 at curve slot j, and the axis about which the curve turns there.
  void estimate_curve_slot(Index j)
  {
    const Vector_3d &p = rc_.x[rc_.slot_vertex[rc_.slot_prev[j]]], &x = rc_.x[rc_.slot_vertex[j]],
                    &n = rc_.x[rc_.slot_vertex[rc_.slot_next[j]]];
    curve_[j] = traits_.curve_curvature(p, x, n);
    const Vector_3d d1 = x - p, d2 = x - n;
    const double scale = d1.norm() * d2.norm();
    binormal_[j] = scale > 0. ? Vector_3d(d1.cross(d2) / scale) : Vector_3d::Zero();
  }

  const Ring_complex& rc_;
  const CurvatureTraits& traits_;
  bool stored_;
  std::vector<Flow> flow_;              // by vertex: the moving surface vertices and their surface neighbours
  std::vector<std::uint8_t> in_H_bar_;  // by vertex
  std::vector<Curvature> curve_;        // by slot: the estimated ones
  std::vector<Vector_3d> binormal_;     // by slot
  std::vector<Curvature> surface_;      // by moving surface vertex, if stored
  std::vector<Vector_3d> ring_normal_;  // the same
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_CURVATURE_ESTIMATES_H
