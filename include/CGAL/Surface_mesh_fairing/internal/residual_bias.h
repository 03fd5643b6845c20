// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The size keeping of use_normal_guidance, beyond the paper. Noise has no
// mean, so the input points should lie on both sides of a faired surface
// alike. The residual of a vertex is its input point's offset from it along
// the field's normal, r = (x^0 - x) . n; averaged over a few rings (five
// sweeps of ring means) the noise cancels and what is left is bias: where
// fitting faces to a normal field flattens a curved part or cuts a crease,
// the mean residual is positive there. The bias ratio, RMS of the mean
// residual over RMS of the residual, stops the filtering of the field when
// it grows (a discrepancy principle: filter until the fit departs from the
// points more than noise does), and the bias removal moves each vertex by its
// mean residual beyond a threshold, so that the surface keeps to the points.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_RESIDUAL_BIAS_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_RESIDUAL_BIAS_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>
#include <CGAL/Surface_mesh_fairing/internal/Guided_normal_field.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/Sweep_executor.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// Sweeps of ring means that average a residual into its bias.
constexpr unsigned int residual_mean_sweeps = 5;

/// The residuals of the surface vertices against the input points `x0`.
template <typename ConcurrencyTag>
class Residual_bias
{
  typedef Ring_complex::Index Index;

public:
  Residual_bias(const Ring_complex& rc, const Face_adjacency& adj)
    : rc_(rc), adj_(adj), x0_(rc.x), normal_(rc.x.size()), r_(rc.x.size()), mean_(rc.x.size())
  {
  }

  /// The residuals at `x` along the field `N`, and their means.
  void measure(const std::vector<Vector_3d>& x, const std::vector<Vector_3d>& N,
               const Sweep_executor<ConcurrencyTag>& executor)
  {
    executor.for_each(x.size(), [&](std::size_t v) {
      normal_[v] = vertex_normal(Index(v), x, N);
      r_[v] = (x0_[v] - x[v]).dot(normal_[v]);
    });
    mean_ = r_;
    std::vector<double> next(r_.size());
    for(unsigned int sweep = 0; sweep < residual_mean_sweeps; ++sweep)
    {
      executor.for_each(x.size(), [&](std::size_t v) { next[v] = ring_mean(Index(v)); });
      mean_.swap(next);
    }
  }

  /// RMS of the mean residuals over RMS of the residuals, of the moving surface vertices.
  double ratio() const
  {
    const double r = rms(r_);
    return r > 0. ? rms(mean_) / r : 0.;
  }

  /// Moves each moving surface vertex of `x` along its normal by its mean
  /// residual less `threshold` times the RMS of the residuals (none within it).
  void remove(std::vector<Vector_3d>& x, double threshold) const
  {
    const double tau = threshold * rms(r_);
    for(Index v : rc_.surface_moving)
    {
      const double m = mean_[v];
      if(std::fabs(m) > tau)
        x[v] += (m > 0. ? m - tau : m + tau) * normal_[v];
    }
  }

private:
  // The unit sum of the area-weighted field normals of the faces at v.
  Vector_3d vertex_normal(Index v, const std::vector<Vector_3d>& x, const std::vector<Vector_3d>& N) const
  {
    const Vertex_incidence& fans = adj_.fans();
    Vector_3d s = Vector_3d::Zero();
    for(Index i = fans.first[v]; i < fans.first[v + 1]; ++i)
    {
      const auto& t = adj_.triangles()[fans.incident[i]];
      s += (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm() * N[fans.incident[i]];
    }
    const double l = s.norm();
    return l > 0. ? Vector_3d(s / l) : Vector_3d::Zero();
  }

  // The mean of the residual means of v and its ring; v's own without a ring.
  double ring_mean(Index v) const
  {
    if(!rc_.has_ring[v])
      return mean_[v];
    double s = mean_[v];
    for(Index i = rc_.ring_begin[v]; i < rc_.ring_begin[v + 1]; ++i)
      s += mean_[rc_.ring[i]];
    return s / double(1 + rc_.ring_begin[v + 1] - rc_.ring_begin[v]);
  }

  double rms(const std::vector<double>& a) const
  {
    double s = 0.;
    for(Index v : rc_.surface_moving)
      s += a[v] * a[v];
    return rc_.surface_moving.empty() ? 0. : std::sqrt(s / double(rc_.surface_moving.size()));
  }

  const Ring_complex& rc_;
  const Face_adjacency& adj_;
  std::vector<Vector_3d> x0_;      // the input points, engine units
  std::vector<Vector_3d> normal_;  // of the last measure
  std::vector<double> r_, mean_;
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_RESIDUAL_BIAS_H
