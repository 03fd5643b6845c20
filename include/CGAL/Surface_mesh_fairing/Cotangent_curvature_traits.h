// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A second curvature model for Alg. 2: the cotangent mean-curvature normal
// (Meyer et al. 2003) with the step-4 move along its direction. Boundary
// loops keep the paper's eq. (4) and Alg. 1 step 4.

#ifndef CGAL_SURFACE_MESH_FAIRING_COTANGENT_CURVATURE_TRAITS_H
#define CGAL_SURFACE_MESH_FAIRING_COTANGENT_CURVATURE_TRAITS_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>
#include <CGAL/Surface_mesh_fairing/Kostliva_curvature_traits.h>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Surface_mesh_fairing {

/// \ingroup PkgSurfaceMeshFairingTraits
/// \cgalModels `FairingCurvatureTraits`
///
/// The cotangent estimate of the mean curvature in place of eq. (10), with
/// the same diffusion of its magnitude (eq. (8)) and a step-4 move along its
/// direction. Optional: the paper's `Kostliva_curvature_traits` stays the default.
///
/// <b>Surface.</b> With the weights \f$ w_i = \max(0, \frac12(\cot\alpha_i + \cot\beta_i)) \f$
/// of the edges \f$ (x, x_i) \f$ (the angles opposite the edge in its two
/// triangles; obtuse pairs are clamped at 0 so that the centre below stays in
/// the ring's hull), the area \f$ A \f$ of the ring's triangles, and the
/// weighted centre \f$ c = \sum w_i x_i / \sum w_i \f$, the flow is the
/// mean-curvature normal \f$ \mathbf{H} = \frac{3}{2A} \sum w_i (x - x_i) = \frac{3 W}{2A} (x - c) \f$,
/// \f$ W = \sum w_i \f$, whose norm is \f$ 1/r \f$ on a fine sphere of radius \f$ r \f$
/// (\f$ A/3 \f$ is the vertex's barycentric area).
///
/// <b>Step 4.</b> The vertex moves on the line \f$ x(t) = c + t\,(x - c) \f$.
/// Holding the weights and the area at their values at \f$ x \f$ (they vary
/// to second order with a move along the normal), \f$ H(t) = t H \f$, so the
/// signed target \f$ H' \f$ is reached at \f$ t = H'/H \f$: this is a weighted
/// Laplacian step of length \f$ (1 - H'/H) \f$ towards \f$ c \f$. As in the paper's
/// ascending branch, the move is admissible while the vertex stays within the
/// height at which a pyramid over the ring has its peak curvature,
/// \f$ |t|\,|x - c| \le \bar{a} \f$ with \f$ \bar{a} \f$ the mean distance of the
/// ring to \f$ c \f$; beyond it the vertex is kept (`Move_status::NO_ADMISSIBLE_ROOT`).
/// A ring of zero area, no positive weight or \f$ x = c \f$ with a non-zero target is
/// `Move_status::DEGENERATE`.
///
/// <b>Normal-only moves</b> (`normal_moves = true`): the move is projected onto
/// the normal of the ring, so that the curvature step never slides the vertex
/// along the surface; tangential regularisation is left to the irregularity
/// iterations.
///
/// Everything is relative to the ring (equivariant under translation,
/// rotation and uniform scaling).
class Cotangent_curvature_traits
{
public:
  /// What Alg. 2 step 2 computes at an inner vertex and step 4 needs.
  struct Surface_curvature
  {
    Vector_3d H = Vector_3d::Zero();       ///< the flow \f$ \mathbf{H} \f$
    Vector_3d c = Vector_3d::Zero();       ///< the weighted centre \f$ c \f$
    Vector_3d normal = Vector_3d::Zero();  ///< unit normal of the ring
    double reach = 0.;                     ///< \f$ \bar{a} \f$
    bool degenerate = true;                ///< whether the ring is degenerate

    /// The curvature flow.
    const Vector_3d& flow() const { return H; }
    /// Returns `degenerate`.
    bool is_degenerate() const { return degenerate; }
  };
  /// The paper's curve estimate, eq. (4).
  typedef Kostliva_curvature_traits::Curve_curvature Curve_curvature;

  /// Whether step 4 moves along the ring normal only.
  explicit Cotangent_curvature_traits(bool normal_moves = false) : normal_moves_(normal_moves) {}

  /// The mean-curvature normal at `x` with ordered one-ring `ring`.
  Surface_curvature surface_curvature(const Vector_3d& x, const Ring& ring) const
  {
    Surface_curvature k;
    const std::size_t n = ring.size();
    if(n < 3)
      return k;
    double W = 0., area2 = 0.;
    Vector_3d weighted = Vector_3d::Zero(), normal = Vector_3d::Zero();
    for(std::size_t i = 0; i < n; ++i)
    {
      const Vector_3d& prev = ring[(i + n - 1) % n];
      const Vector_3d& xi = ring[i];
      const Vector_3d& next = ring[(i + 1) % n];
      const double w = std::max(0., 0.5 * (cot(x, prev, xi) + cot(x, next, xi)));
      W += w;
      weighted += w * (xi - x);
      const Vector_3d face = (xi - x).cross(next - x);
      normal += face;
      area2 += face.norm();
    }
    if(!(W > 0.) || !(area2 > 0.) || !(normal.norm() > 0.) || !std::isfinite(W))
      return k;
    k.c = x + weighted / W;
    k.H = (3. / area2) * (-weighted);  // 3/(2A) sum w_i (x - x_i), 2A = area2
    k.normal = normal.normalized();
    for(std::size_t i = 0; i < n; ++i)
      k.reach += (ring[i] - k.c).norm();
    k.reach /= double(n);
    k.degenerate = !std::isfinite(k.H.squaredNorm());
    return k;
  }

  /// Alg. 1 step 2, as in `Kostliva_curvature_traits`.
  Curve_curvature curve_curvature(const Vector_3d& prev, const Vector_3d& x, const Vector_3d& next) const
  {
    return kostliva_.curve_curvature(prev, x, next);
  }

  /// Step 4 on the line \f$ x(t) = c + t (x - c) \f$ at \f$ t = H'/H \f$.
  Move_result surface_move(const Vector_3d& x, const Surface_curvature& k, double H_target) const
  {
    if(k.degenerate)
      return Move_result::kept(Move_status::DEGENERATE);
    const double H = k.H.norm();
    if(!(H > 0.))
      return H_target == 0. ? Move_result::moved(x) : Move_result::kept(Move_status::DEGENERATE);
    const double t = H_target / H;
    const Vector_3d offset = x - k.c;
    if(!(std::abs(t) * offset.norm() <= k.reach))
      return Move_result::kept(Move_status::NO_ADMISSIBLE_ROOT);
    const Vector_3d move = (t - 1.) * offset;
    return Move_result::moved(normal_moves_ ? Vector_3d(x + move.dot(k.normal) * k.normal) : Vector_3d(x + move));
  }

  /// Alg. 1 step 4, as in `Kostliva_curvature_traits`.
  Move_result curve_move(const Vector_3d& x, const Curve_curvature& k, double H_target) const
  {
    return kostliva_.curve_move(x, k, H_target);
  }

private:
  // cot of the angle at `apex` in the triangle (a, b, apex).
  static double cot(const Vector_3d& a, const Vector_3d& apex, const Vector_3d& b)
  {
    const Vector_3d u = a - apex, v = b - apex;
    const double s = u.cross(v).norm();
    return s > 0. ? u.dot(v) / s : 0.;
  }

  Kostliva_curvature_traits kostliva_;
  bool normal_moves_;
};

} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_COTANGENT_CURVATURE_TRAITS_H
