// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The irregularity of Kostlivá, Šára, Matýsková (ISVC 2008): eq. (6) for
// curves, eq. (12) for surfaces, and the moves of Alg. 1 and Alg. 2, step 8.

#ifndef CGAL_SURFACE_MESH_FAIRING_KOSTLIVA_IRREGULARITY_TRAITS_H
#define CGAL_SURFACE_MESH_FAIRING_KOSTLIVA_IRREGULARITY_TRAITS_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>

namespace CGAL {
namespace Surface_mesh_fairing {

/// \ingroup PkgSurfaceMeshFairingTraits
/// \cgalModels `FairingIrregularityTraits`
///
/// The irregularity of the paper.
///
/// <b>Curve</b> (eq. (6)): \f$ \mathbf{U}_i = -\frac12 \mathbf{P}_i (d_1 + d_2) \f$,
/// \f$ \mathbf{P}_i = b_i b_i^T / b_i^2 \f$, \f$ b_i = x_{i+1} - x_{i-1} \f$;
/// Alg. 1 step 8 moves \f$ x \leftarrow x + \lambda_u \mathbf{U}_i \f$, which
/// gives exactly \f$ U^{k+1} = (1 - \lambda_u) U^k \f$ (eq. (7)).
///
/// <b>Surface</b> (eq. (12), Alg. 2 step 6):
/// \f$ \mathbf{U} = \frac12(-\mathbf{P} x + p_1 + p_2)
///   = \frac{1}{2n} \sum_i \mathbf{P}_{d_i} ((x_{i-1} - x) + (x_{i+1} - x)) \f$,
/// \f$ \mathbf{P}_{d_i} = d_i d_i^T / d_i^2 \f$, \f$ d_i = x_{i+1} - x_{i-1} \f$.
/// Alg. 2 step 8 moves \f$ x \leftarrow x + \lambda_u (-\mathbf{P} x + p_1 + p_2)
/// = x + 2 \lambda_u \mathbf{U} \f$, as printed: twice the curve's step.
/// This gives \f$ U^{k+1} = (E - \lambda_u \mathbf{P}) U^k \f$, which is
/// \f$ (1 - \lambda_u) U^k \f$ where \f$ \mathbf{P} \f$ acts as the identity on
/// \f$ \mathbf{U} \f$ (close to it on regular rings).
///
/// Terms with \f$ d_i = 0 \f$ (resp. \f$ b_i = 0 \f$) have no direction and
/// are left out; a neighbourhood where all are left out is degenerate and
/// its vertex is kept.
class Kostliva_irregularity_traits
{
public:
  /// The irregularity at one vertex, inner or on a curve, and the move of step 8.
  struct Irregularity
  {
    Vector_3d U = Vector_3d::Zero();     ///< irregularity flow \f$ \mathbf{U} \f$
    /// The move of step 8 for \f$ \lambda_u = 1 \f$: \f$ 2\mathbf{U} \f$ at an inner vertex
    /// (eq. (13)), \f$ \mathbf{U} \f$ on a curve (eq. (7)).
    Vector_3d step = Vector_3d::Zero();
    /// Whether no term had a direction (the vertex is then kept).
    bool degenerate = true;

    /// The flow \f$ \mathbf{U} \f$, read by the engine for \f$ U_{avg} \f$.
    const Vector_3d& flow() const { return U; }
    /// Returns `degenerate`.
    bool is_degenerate() const { return degenerate; }
  };

  /// Alg. 2 step 6 at `x` with ordered one-ring `ring`.
  Irregularity surface_irregularity(const Vector_3d& x, const Ring& ring) const
  {
    Irregularity u;
    const std::size_t n = ring.size();
    if(n < 3)
      return u;
    Vector_3d y_prev = ring[n - 1] - x, y = ring[0] - x;
    for(std::size_t i = 0; i < n; ++i)
    {
      const Vector_3d y_next = ring[i + 1 == n ? 0 : i + 1] - x;
      const Vector_3d d = y_next - y_prev;  // d_i = x_{i+1} - x_{i-1}
      const double dd = d.squaredNorm();
      if(dd > 0.)
      {
        u.U += (d.dot(y_prev + y_next) / dd) * d;
        u.degenerate = false;
      }
      y_prev = y;
      y = y_next;
    }
    u.U /= 2. * double(n);
    u.step = 2. * u.U;
    return u;
  }

  /// Alg. 1 step 6 at curve vertex `x` between `prev` and `next`.
  Irregularity curve_irregularity(const Vector_3d& prev, const Vector_3d& x,
                                  const Vector_3d& next) const
  {
    Irregularity u;
    const Vector_3d b = next - prev;
    const double bb = b.squaredNorm();
    if(!(bb > 0.))
      return u;
    // -1/2 P_i (d_1 + d_2) with d_1 + d_2 = (x - prev) + (x - next)
    u.U = (-0.5 * b.dot((x - prev) + (x - next)) / bb) * b;
    u.step = u.U;
    u.degenerate = false;
    return u;
  }

  /// Steps 7 and 8 of Alg. 2 and Alg. 1: \f$ x + \lambda_u \f$ `u.step`.
  Move_result move(const Vector_3d& x, const Irregularity& u, double lambda_u) const
  {
    if(u.degenerate)
      return Move_result::kept(Move_status::DEGENERATE);
    return Move_result::moved(x + lambda_u * u.step);
  }
};

} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_KOSTLIVA_IRREGULARITY_TRAITS_H
