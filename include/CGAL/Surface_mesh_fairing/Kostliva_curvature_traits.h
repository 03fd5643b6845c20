// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The curvature of Kostlivá, Šára, Matýsková (ISVC 2008): eq. (4) for curves,
// eq. (10) for surfaces, and the moves of Alg. 1 and Alg. 2, step 4.

#ifndef CGAL_SURFACE_MESH_FAIRING_KOSTLIVA_CURVATURE_TRAITS_H
#define CGAL_SURFACE_MESH_FAIRING_KOSTLIVA_CURVATURE_TRAITS_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_batch.h>
#include <CGAL/Surface_mesh_fairing/internal/kostliva_surface_lanes.h>
#include <CGAL/Surface_mesh_fairing/internal/quadratic_root.h>

#include <cmath>

namespace CGAL {
namespace Surface_mesh_fairing {

/// \ingroup PkgSurfaceMeshFairingTraits
/// \cgalModels `FairingCurvatureTraits`
///
/// The curvature of the paper, computed as printed in Alg. 2 step 2 and
/// Alg. 1 step 2, with every quantity taken relative to the vertex so that
/// the result does not depend on where the mesh sits in space.
///
/// <b>Surface</b> (eq. (10)). With the ring \f$ x_1, \dots, x_n \f$,
/// \f$ b_i = x_i - x_{i+1} \f$, \f$ B_i = b_i^2 E - b_i b_i^T \f$,
/// \f$ B = \sum B_i \f$, \f$ \hat{x} = \sum B_i (x - x_i) \f$,
/// \f$ q = \hat{x}^T B^{-1} \hat{x} \f$ and
/// \f$ d = \min_y \sum (y - x_i)^T B_i (y - x_i) \f$, the curvature flow is
/// \f$ \mathbf{H} = \frac{3}{2} \hat{x} / (q + d) \f$.
/// \f$ d \f$ is evaluated as the sum at its minimiser \f$ y = x - B^{-1}\hat{x} \f$
/// (always \f$ \geq 0 \f$, no cancellation) rather than as \f$ c - b^T B^{-1} b \f$.
/// Step 4 moves \f$ x' = x + \alpha B^{-1} \hat{x} \f$ with \f$ \alpha \f$ the root of
/// \f$ \alpha^2 H' P + \alpha (2 H' P - H) + H' - H = 0 \f$,
/// \f$ P = q / (q + d) \f$, on \f$ (-1 - \sqrt{d/q}, -1 + \sqrt{d/q}) \f$.
///
/// <b>Curve</b> (eq. (4)). With \f$ d_1 = x - x_{i-1} \f$,
/// \f$ d_2 = x - x_{i+1} \f$: \f$ \mathbf{H} = 2 (d_1 + d_2) / (d_1^2 + d_2^2) \f$.
/// Step 4 moves \f$ x' = x + \alpha (d_1 + d_2) \f$ with \f$ \alpha \f$ the root of
/// \f$ \alpha^2 (2H' + 4H'P) + \alpha (2H' + 4H'P - 2H) + H' - H = 0 \f$,
/// \f$ P = d_1^T d_2 / (d_1^2 + d_2^2) \f$, on
/// \f$ -\frac12 \pm \frac12 \sqrt{(Q - 2\cos\phi)/(Q + 2\cos\phi)} \f$.
///
/// <b>One line, one quadratic.</b> In both cases the vertex moves on the line
/// \f$ x(t) = c + t\,w \f$ through its current position \f$ x = x(1) \f$:
/// for the surface \f$ c = x - B^{-1}\hat{x} \f$, \f$ w = B^{-1}\hat{x} \f$,
/// \f$ t = 1 + \alpha \f$; for the curve \f$ c = (x_{i-1} + x_{i+1})/2 \f$,
/// \f$ w = x - c \f$, \f$ t = 1 + 2\alpha \f$. Along it the curvature is
/// \f$ H(t) = H\,t / (\rho\,t^2 + 1 - \rho) \f$ with \f$ \rho = q/(q+d) \f$
/// (surface) or \f$ \rho = |d_1 + d_2|^2 / (2(d_1^2 + d_2^2)) \f$ (curve).
/// Substituting \f$ t \f$ into either printed quadratic gives exactly
/// \f$ H'\rho\,t^2 - H\,t + H'(1 - \rho) = 0 \f$, and the printed interval
/// becomes \f$ |t| < \sqrt{(1-\rho)/\rho} \f$, the ascending branch. The
/// package solves this form: \f$ \rho \f$ and \f$ 1 - \rho \f$ are computed
/// separately (\f$ d/(q+d) \f$, \f$ |d_1 - d_2|^2 / (2(d_1^2+d_2^2)) \f$),
/// so a vertex far beyond the peak (\f$ t \approx 0 \f$, \f$ \alpha \approx -1 \f$)
/// or almost flat (\f$ \rho \approx 0 \f$, nearly linear) loses no digits,
/// which the \f$ \alpha \f$ form would.
///
/// <b>Targets.</b> `H_target` is signed: positive keeps the curvature on the
/// side of the current flow, negative asks the vertex to pass through its
/// neighbours (\f$ t < 0 \f$). A target beyond the peak curvature
/// \f$ H / (2\sqrt{\rho(1-\rho)}) \f$ of the line has no admissible root: the
/// vertex is kept (`Move_status::NO_ADMISSIBLE_ROOT`); sending it to the peak
/// instead diverges on open scans.
///
/// <b>Degenerate neighbourhoods</b> (`Move_status::DEGENERATE`, vertex kept):
/// \f$ B \f$ singular or ill-conditioned (\f$ \det B \le \epsilon_B (\mathrm{tr}\,B/3)^3 \f$,
/// all \f$ b_i \f$ nearly parallel or of zero length), \f$ d \le \epsilon_d (\sum b_i^2)^2 \f$,
/// a curve vertex whose two edges have zero length or whose two neighbours
/// coincide, and a vertex with no move direction (\f$ \hat{x} = 0 \f$,
/// resp. \f$ d_1 + d_2 = 0 \f$) asked for a non-zero target.
/// The flow of a degenerate neighbourhood is zero.
class Kostliva_curvature_traits
{
public:
  /// Relative threshold \f$ \epsilon_B \f$ below which \f$ B \f$ counts as singular.
  static constexpr double singular_B_tolerance = 1e-10;
  /// Relative threshold \f$ \epsilon_d \f$ below which \f$ d \f$ counts as zero.
  static constexpr double zero_d_tolerance = 1e-14;

  /// The line of step 4 and the curvature along it, shared by surface and curve.
  struct Move_line
  {
    Vector_3d H = Vector_3d::Zero();       ///< curvature flow at \f$ x = c + w \f$
    Vector_3d w = Vector_3d::Zero();       ///< \f$ w = x - c \f$, with \f$ c \f$ where \f$ t = 0 \f$
    double rho = 0.;                       ///< \f$ \rho \f$
    double one_minus_rho = 0.;             ///< \f$ 1 - \rho \f$, computed without cancellation
    /// Whether the neighbourhood is degenerate (then `H` is zero and the vertex is kept).
    bool degenerate = true;

    /// The curvature flow, read by the engine for \f$ \bar{H} \f$, the signs \f$ s_i \f$ and \f$ H_{avg} \f$.
    const Vector_3d& flow() const { return H; }
    /// Returns `degenerate`.
    bool is_degenerate() const { return degenerate; }
  };

  /// What step 2 computes and step 4 needs, at inner and curve vertices alike.
  typedef Move_line Curvature;

  /// Alg. 2 step 2 at `x` with ordered one-ring `ring`.
  Curvature surface_curvature(const Vector_3d& x, const Ring& ring) const
  {
    Curvature k;
    internal::kostliva_surface_lanes<Kostliva_curvature_traits>(internal::Ring_batch<1>(x, ring), &k);
    return k;
  }

  /// Alg. 1 step 2 at `x` between curve neighbours `prev` and `next`.
  Curvature curve_curvature(const Vector_3d& prev, const Vector_3d& x, const Vector_3d& next) const
  {
    Move_line k;
    const Vector_3d d1 = x - prev, d2 = x - next;
    const double S = d1.squaredNorm() + d2.squaredNorm();
    const double e2 = (d1 - d2).squaredNorm();  // |x_{i+1} - x_{i-1}|^2
    if(!(S > 0.) || !(e2 > 1e-20 * S))
      return k;
    const Vector_3d s = d1 + d2;
    k.H = 2. * s / S;
    k.w = 0.5 * s;
    k.rho = s.squaredNorm() / (2. * S);
    k.one_minus_rho = e2 / (2. * S);
    k.degenerate = false;
    return k;
  }

  /// Step 4 of Alg. 2 and Alg. 1: the position of `x`, whose estimate is `k`,
  /// at which its curvature is `H_target`: \f$ c + t\,w \f$ with \f$ t \f$ the root of
  /// \f$ H'\rho\,t^2 - H\,t + H'(1 - \rho) = 0 \f$, \f$ |t| < \sqrt{(1-\rho)/\rho} \f$.
  Move_result move(const Vector_3d& x, const Curvature& k, double H_target) const
  {
    if(k.degenerate)
      return Move_result::kept(Move_status::DEGENERATE);
    if(!(k.rho > 0.))  // no move direction
      return H_target == 0. ? Move_result::moved(x) : Move_result::kept(Move_status::DEGENERATE);
    double t = 0.;
    if(!internal::admissible_root(H_target * k.rho, -k.H.norm(), H_target * k.one_minus_rho, 0.,
                                  std::sqrt(k.one_minus_rho / k.rho), t))
      return Move_result::kept(Move_status::NO_ADMISSIBLE_ROOT);
    return Move_result::moved((x - k.w) + t * k.w);
  }
};

} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_KOSTLIVA_CURVATURE_TRAITS_H
