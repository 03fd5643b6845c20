// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A second curvature model for Alg. 2: the mean-curvature normal of a
// weighted Laplacian (cotangent, Meyer et al. 2003, or uniform) with the
// step-4 move along its direction. Boundary loops keep the paper's eq. (4)
// and Alg. 1 step 4.

#ifndef CGAL_SURFACE_MESH_FAIRING_LAPLACIAN_CURVATURE_TRAITS_H
#define CGAL_SURFACE_MESH_FAIRING_LAPLACIAN_CURVATURE_TRAITS_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>
#include <CGAL/Surface_mesh_fairing/Kostliva_curvature_traits.h>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Surface_mesh_fairing {

/// \ingroup PkgSurfaceMeshFairingTraits
/// The edge weights of `Laplacian_curvature_traits`.
enum class Laplacian_weights
{
  /// \f$ w_i = \max(0, \frac12(\cot\alpha_i + \cot\beta_i)) \f$.
  COTANGENT,
  /// \f$ w_i = 1 \f$ (the umbrella operator).
  UNIFORM
};

/// \ingroup PkgSurfaceMeshFairingTraits
/// What `Laplacian_curvature_traits` diffuses.
enum class Laplacian_magnitude
{
  /// The mean curvature (a reciprocal length), as the paper does.
  CURVATURE,
  /// The length \f$ |x - c| \f$ of the umbrella vector, as the iterated
  /// umbrella operator does: no per-vertex normalisation.
  UMBRELLA_LENGTH,
  /// The former name of `UMBRELLA_LENGTH`.
  LENGTH [[deprecated("use Laplacian_magnitude::UMBRELLA_LENGTH")]] = UMBRELLA_LENGTH
};

/// \ingroup PkgSurfaceMeshFairingTraits
/// \cgalModels `FairingCurvatureTraits`
///
/// The mean-curvature normal of a weighted Laplacian in place of eq. (10),
/// with the same diffusion of its magnitude (eq. (8)) and a step-4 move along
/// its direction. Optional: the paper's `Kostliva_curvature_traits` stays the default.
///
/// <b>Surface.</b> With the weights \f$ w_i \f$ of the edges \f$ (x, x_i) \f$
/// (`Laplacian_weights`; cotangent weights of an obtuse pair are clamped at 0
/// so that the centre below stays in the ring's hull),
/// \f$ W = \sum w_i \f$ and the weighted centre \f$ c = \sum w_i x_i / W \f$,
/// the flow points from \f$ c \f$ to \f$ x \f$:
/// - cotangent: the mean-curvature normal \f$ \mathbf{H} = \frac{3}{2A} \sum w_i (x - x_i) = \frac{3W}{2A}(x - c) \f$,
///   \f$ A \f$ the area of the ring's triangles (\f$ A/3 \f$ is the vertex's barycentric area);
/// - uniform: \f$ \mathbf{H} = 2 (x - c) / \bar{e}^2 \f$, \f$ \bar{e}^2 \f$ the mean
///   squared length of the edges \f$ (x, x_i) \f$ (the sagitta of a regular ring).
///
/// Both have norm \f$ 1/r \f$ at the vertices of a fine regular tessellation of a
/// sphere of radius \f$ r \f$ (property (2) of the paper).
///
/// <b>Length</b> (`Laplacian_magnitude::UMBRELLA_LENGTH`): the flow is \f$ x - c \f$ itself, so that
/// step 3 diffuses the length of the umbrella vector, as the iterated umbrella
/// operator (bi-Laplacian) does, instead of a curvature. The normalisations above
/// depend on the noisy ring of each vertex, and diffusing them carries that
/// noise into the targets (see `presets::accurate()`, \ref SMF_usage_choosing). The moves
/// are the same; \f$ H_{avg} \f$ of the `Iteration_report` is then a length (in
/// engine units) rather than a curvature.
///
/// <b>Step 4.</b> The vertex moves on the line \f$ x(t) = c + t\,(x - c) \f$.
/// Holding the weights and the normalisation at their values at \f$ x \f$
/// (they vary to second order with a move along the normal), \f$ H(t) = t H \f$,
/// so the signed target \f$ H' \f$ is reached at \f$ t = H'/H \f$: a weighted Laplacian step of length \f$ (1 - H'/H) \f$
/// towards \f$ c \f$. As with the paper's ascending branch, the move is
/// admissible while the vertex stays within the height at which a pyramid
/// over the ring has its peak curvature, \f$ |t|\,|x - c| \le \bar{a} \f$ with
/// \f$ \bar{a} \f$ the mean distance of the ring to \f$ c \f$; beyond it the
/// vertex is kept (`Move_status::NO_ADMISSIBLE_ROOT`). A ring of zero area or
/// without a positive weight, and \f$ x = c \f$ with a non-zero target, are
/// `Move_status::DEGENERATE`.
///
/// <b>Normal-only moves</b> (`normal_moves = true`): the flow and the line of
/// step 4 are projected onto the unit normal \f$ n \f$ of the ring (the sum of its
/// triangles' normals): \f$ \mathbf{H} \leftarrow (\mathbf{H} \cdot n) n \f$ and
/// \f$ x(t) = x + (t - 1)((x - c) \cdot n) n \f$, so that the curvature step never
/// slides the vertex along the surface and the tangential part of the
/// Laplacian (noise, irregular valences) does not inflate the magnitudes that
/// are diffused; tangential regularisation is left to the irregularity iterations.
///
/// Everything is relative to the ring: the moves are equivariant under
/// translation, rotation and uniform scaling (an `UMBRELLA_LENGTH` flow scales with the
/// mesh, a curvature with its inverse).
class Laplacian_curvature_traits
{
public:
  /// What step 2 computes and step 4 needs. On a curve, the paper's estimate
  /// (eq. (4), `Kostliva_curvature_traits::Move_line`), marked `on_curve`. At an
  /// inner vertex, the flow `H`, the line of step 4 as `w` \f$ = x - c \f$ (its
  /// normal part for normal moves) and `reach` \f$ = \bar{a} \f$; `rho` and
  /// `one_minus_rho` are not used.
  struct Curvature : Kostliva_curvature_traits::Move_line
  {
    double reach = 0.;      ///< \f$ \bar{a} \f$ at an inner vertex
    bool on_curve = false;  ///< whether it is the estimate of a curve vertex, moved as the paper's
  };

  /// The weights, whether step 4 moves along the ring normal only, and what is diffused.
  explicit Laplacian_curvature_traits(Laplacian_weights weights = Laplacian_weights::COTANGENT,
                                      bool normal_moves = false,
                                      Laplacian_magnitude magnitude = Laplacian_magnitude::CURVATURE)
    : weights_(weights), magnitude_(magnitude), normal_moves_(normal_moves)
  {}

  /// The mean-curvature normal at `x` with ordered one-ring `ring`.
  Curvature surface_curvature(const Vector_3d& x, const Ring& ring) const
  {
    Curvature k;
    const std::size_t n = ring.size();
    if(n < 3)
      return k;
    double W = 0., area2 = 0., e2 = 0.;
    Vector_3d weighted = Vector_3d::Zero(), normal = Vector_3d::Zero();
    for(std::size_t i = 0; i < n; ++i)
    {
      const Vector_3d& prev = ring[(i + n - 1) % n];
      const Vector_3d& xi = ring[i];
      const Vector_3d& next = ring[(i + 1) % n];
      const double w = weights_ == Laplacian_weights::UNIFORM
                           ? 1.
                           : std::max(0., 0.5 * (cot(x, prev, xi) + cot(x, next, xi)));
      W += w;
      e2 += (xi - x).squaredNorm();
      weighted += w * (xi - x);
      const Vector_3d face = (xi - x).cross(next - x);
      normal += face;
      area2 += face.norm();
    }
    if(!(W > 0.) || !(area2 > 0.) || !(normal.norm() > 0.) || !std::isfinite(W))
      return k;
    k.w = -weighted / W;  // x - c, without the cancellation of x - (x + ...)
    const Vector_3d c = x - k.w;
    if(magnitude_ == Laplacian_magnitude::UMBRELLA_LENGTH)
      k.H = k.w;
    else
      k.H = weights_ == Laplacian_weights::UNIFORM ? Vector_3d((-2. * double(n) / (W * e2)) * weighted)
                                                   : Vector_3d((-3. / area2) * weighted);  // 2A = area2
    if(normal_moves_)
    {
      const Vector_3d u = normal.normalized();
      k.H = k.H.dot(u) * u;
      k.w = k.w.dot(u) * u;
    }
    for(std::size_t i = 0; i < n; ++i)
      k.reach += (ring[i] - c).norm();
    k.reach /= double(n);
    k.degenerate = !std::isfinite(k.H.squaredNorm());
    return k;
  }

  /// Alg. 1 step 2, as in `Kostliva_curvature_traits`.
  Curvature curve_curvature(const Vector_3d& prev, const Vector_3d& x, const Vector_3d& next) const
  {
    Curvature k;
    static_cast<Kostliva_curvature_traits::Move_line&>(k) = kostliva_.curve_curvature(prev, x, next);
    k.on_curve = true;
    return k;
  }

  /// Step 4: at an inner vertex on the line \f$ x(t) = x + (t - 1)\,\f$`k.w` at
  /// \f$ t = H'/H \f$, on a curve as in `Kostliva_curvature_traits`.
  Move_result move(const Vector_3d& x, const Curvature& k, double H_target) const
  {
    if(k.on_curve)
      return kostliva_.move(x, k, H_target);
    if(k.degenerate)
      return Move_result::kept(Move_status::DEGENERATE);
    const double H = k.H.norm();
    if(!(H > 0.))
      return H_target == 0. ? Move_result::moved(x) : Move_result::kept(Move_status::DEGENERATE);
    const double t = H_target / H;
    if(!(std::abs(t) * k.w.norm() <= k.reach))
      return Move_result::kept(Move_status::NO_ADMISSIBLE_ROOT);
    return Move_result::moved(x + (t - 1.) * k.w);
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
  Laplacian_weights weights_;
  Laplacian_magnitude magnitude_;
  bool normal_moves_;
};

} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_LAPLACIAN_CURVATURE_TRAITS_H
