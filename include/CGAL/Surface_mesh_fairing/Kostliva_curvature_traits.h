// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The curvature of Kostlivá, Šára, Matýsková (ISVC 2008): eq. (4) for curves,
// eq. (10) for surfaces, and the moves of Alg. 1 and Alg. 2, step 4.

#ifndef CGAL_SURFACE_MESH_FAIRING_KOSTLIVA_CURVATURE_TRAITS_H
#define CGAL_SURFACE_MESH_FAIRING_KOSTLIVA_CURVATURE_TRAITS_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>
#include <CGAL/Surface_mesh_fairing/Ring_batch.h>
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

  /// The number of lanes of `surface_curvatures()`.
  static constexpr std::size_t surface_batch_size = 4;

  /// Alg. 2 step 2 at `x` with ordered one-ring `ring`.
  Curvature surface_curvature(const Vector_3d& x, const Ring& ring) const
  {
    Curvature k;
    surface_lanes(Ring_batch<1>(x, ring), &k);
    return k;
  }

  /// Alg. 2 step 2 at the vertices of `batch`, in lanes: `out[l]`, for
  /// `l < batch.number_of_rings()`, is `surface_curvature()` of lane `l`,
  /// bit for bit (every lane does the operations of the scalar estimate in its
  /// order; a build that contracts them into fused multiply-adds may round
  /// lanes and scalar differently).
  void surface_curvatures(const Ring_batch<surface_batch_size>& batch, Curvature* out) const
  {
    surface_lanes(batch, out);
  }

  /// Alg. 1 step 2 at `x` between curve neighbours `prev` and `next`.
  Curvature curve_curvature(const Vector_3d& prev, const Vector_3d& x,
                                  const Vector_3d& next) const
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

private:
  // Eq. (10) at every lane of `batch`: the one estimate behind both members.
  // One function, so that the sums stay locals the compiler can keep in
  // vector registers (helpers taking them by reference keep them in memory).
  template <std::size_t L>
  static void surface_lanes(const Ring_batch<L>& batch, Curvature* out)
  {
    // B = sum B_i (symmetric, six entries), x_hat = -sum B_i y_i and L2 = sum b_i^2,
    // over the ring from its last point down.
    double B00[L] = {}, B01[L] = {}, B02[L] = {}, B11[L] = {}, B12[L] = {}, B22[L] = {}, L2[L] = {};
    double h0[L] = {}, h1[L] = {}, h2[L] = {};
    const std::size_t m = batch.size();
    for(std::size_t i = m; i-- > 0;)
    {
      const double *y = batch.y(i), *y_next = batch.y(i + 1 == m ? 0 : i + 1);
      for(std::size_t l = 0; l < L; ++l)
      {
        const double y0 = y[l], y1 = y[L + l], y2 = y[2 * L + l];
        const double b0 = y0 - y_next[l], b1 = y1 - y_next[L + l], b2 = y2 - y_next[2 * L + l];  // b_i
        const double bb = b0 * b0 + b1 * b1 + b2 * b2, by = b0 * y0 + b1 * y1 + b2 * y2;
        B00[l] += bb - b0 * b0; B01[l] -= b0 * b1; B02[l] -= b0 * b2;
        B11[l] += bb - b1 * b1; B12[l] -= b1 * b2; B22[l] += bb - b2 * b2;
        h0[l] -= bb * y0 - by * b0;
        h1[l] -= bb * y1 - by * b1;
        h2[l] -= bb * y2 - by * b2;
        L2[l] += bb;
      }
    }
    // w = B^{-1} x_hat by cofactors, and q = x_hat^T w.
    double w0[L], w1[L], w2[L], det[L], q[L];
    for(std::size_t l = 0; l < L; ++l)
    {
      const double C00 = B11[l] * B22[l] - B12[l] * B12[l], C01 = B02[l] * B12[l] - B01[l] * B22[l],
                   C02 = B01[l] * B12[l] - B02[l] * B11[l], C11 = B00[l] * B22[l] - B02[l] * B02[l],
                   C12 = B01[l] * B02[l] - B00[l] * B12[l], C22 = B00[l] * B11[l] - B01[l] * B01[l];
      det[l] = B00[l] * C00 + B01[l] * C01 + B02[l] * C02;
      w0[l] = (C00 * h0[l] + C01 * h1[l] + C02 * h2[l]) / det[l];
      w1[l] = (C01 * h0[l] + C11 * h1[l] + C12 * h2[l]) / det[l];
      w2[l] = (C02 * h0[l] + C12 * h1[l] + C22 * h2[l]) / det[l];
      q[l] = h0[l] * w0[l] + h1[l] * w1[l] + h2[l] * w2[l];
    }
    // d at the minimiser c: sum |b_i x (x_i - c)|^2 = sum |b_i x (y_i + w)|^2.
    double d[L] = {};
    for(std::size_t i = m; i-- > 0;)
    {
      const double *y = batch.y(i), *y_next = batch.y(i + 1 == m ? 0 : i + 1);
      for(std::size_t l = 0; l < L; ++l)
      {
        const double b0 = y[l] - y_next[l], b1 = y[L + l] - y_next[L + l], b2 = y[2 * L + l] - y_next[2 * L + l];
        const double u0 = y[l] + w0[l], u1 = y[L + l] + w1[l], u2 = y[2 * L + l] + w2[l];
        const double c0 = b1 * u2 - b2 * u1, c1 = b2 * u0 - b0 * u2, c2 = b0 * u1 - b1 * u0;
        d[l] += c0 * c0 + c1 * c1 + c2 * c2;
      }
    }
    for(std::size_t l = 0; l < batch.number_of_rings(); ++l)
    {
      const double mean_eigenvalue = (B00[l] + B11[l] + B22[l]) / 3.;
      out[l] = surface_result(batch.ring_size(l), det[l], mean_eigenvalue, L2[l], Vector_3d(h0[l], h1[l], h2[l]),
                              Vector_3d(w0[l], w1[l], w2[l]), q[l], d[l]);
    }
  }

  // The estimate of a ring of n points from its sums, or a degenerate one.
  static Move_line surface_result(std::size_t n, double det, double mean_eigenvalue, double L2,
                                  const Vector_3d& x_hat, const Vector_3d& w, double q, double d)
  {
    Move_line k;
    if(n < 3 || !(det > singular_B_tolerance * mean_eigenvalue * mean_eigenvalue * mean_eigenvalue))
      return k;
    k.w = w;
    if(!(d > zero_d_tolerance * L2 * L2) || !std::isfinite(q))
      return k;
    k.H = 1.5 * x_hat / (q + d);
    k.rho = q / (q + d);
    k.one_minus_rho = d / (q + d);
    k.degenerate = false;
    return k;
  }
};

} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_KOSTLIVA_CURVATURE_TRAITS_H
