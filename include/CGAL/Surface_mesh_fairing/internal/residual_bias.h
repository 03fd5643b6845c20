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
    : rc_(rc), adj_(adj), x0_(rc.x.size()), r_(rc.x.size()), mean_(rc.x.size())
  {
    if(rc.x.empty())
      return;
    Vector_3d lo = rc.x[0], hi = rc.x[0];
    for(const Vector_3d& p : rc.x)
      lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    centre_ = (lo + hi) / 2.;
    for(std::size_t v = 0; v < x0_.size(); ++v)
      x0_[v] = (rc.x[v] - centre_).cast<float>();
  }

  /// The residuals at `x` along the field `N`, and their means.
  void measure(const std::vector<Vector_3d>& x, const std::vector<Field_normal>& N,
               const Sweep_executor<ConcurrencyTag>& executor)
  {
    executor.for_each(x.size(), [&](std::size_t v) {
      r_[v] = float((centre_ + x0_[v].cast<double>() - x[v]).dot(vertex_normal(Index(v), x, N)));
    });
    mean_ = r_;
    std::vector<float> next(r_.size());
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

  /// Moves each moving surface vertex of `x`, as last measured with `N`, along
  /// its normal by its mean residual less `threshold` times the RMS of the
  /// residuals (none within it).
  void remove(std::vector<Vector_3d>& x, const std::vector<Field_normal>& N, double threshold) const
  {
    const double tau = threshold * rms(r_);
    // x must not change while the normals are read; a step is noise-sized
    std::vector<Eigen::Vector3f> step(rc_.surface_moving.size(), Eigen::Vector3f::Zero());
    for(std::size_t i = 0; i < step.size(); ++i)
    {
      const Index v = rc_.surface_moving[i];
      const double m = mean_[v];
      if(std::fabs(m) > tau)
        step[i] = ((m > 0. ? m - tau : m + tau) * vertex_normal(v, x, N)).template cast<float>();
    }
    for(std::size_t i = 0; i < step.size(); ++i)
      x[rc_.surface_moving[i]] += step[i].cast<double>();
  }

private:
  // The unit sum of the area-weighted field normals of the faces at v.
  Vector_3d vertex_normal(Index v, const std::vector<Vector_3d>& x, const std::vector<Field_normal>& N) const
  {
    const Vertex_incidence& fans = adj_.fans();
    Vector_3d s = Vector_3d::Zero();
    for(Index i = fans.first[v]; i < fans.first[v + 1]; ++i)
      s += adj_.area_normal(x, fans.incident[i]).norm() * N[fans.incident[i]].cast<double>();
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

  double rms(const std::vector<float>& a) const
  {
    double s = 0.;
    for(Index v : rc_.surface_moving)
      s += double(a[v]) * a[v];
    return rc_.surface_moving.empty() ? 0. : std::sqrt(s / double(rc_.surface_moving.size()));
  }

  const Ring_complex& rc_;
  const Face_adjacency& adj_;
  Vector_3d centre_ = Vector_3d::Zero();  // of the input's bounding box
  std::vector<Eigen::Vector3f> x0_;       // the input points from centre_: single precision holds a noise-sized residual
  std::vector<float> r_, mean_;
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_RESIDUAL_BIAS_H
