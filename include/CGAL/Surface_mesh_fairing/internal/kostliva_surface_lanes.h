// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Eq. (10) of Kostliva_curvature_traits at the rings of a Ring_batch, each
// lane doing the operations of the one-vertex estimate in its order, so that
// its result is that estimate's bit for bit (unless the build contracts them
// into fused multiply-adds). The engine runs the package's own model four
// vertices at a time through it (surface_estimator.h).

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_KOSTLIVA_SURFACE_LANES_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_KOSTLIVA_SURFACE_LANES_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_batch.h>

#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// The estimate of a ring of n points from its sums, or a degenerate one.
template <typename Traits>
typename Traits::Curvature kostliva_surface_result(std::size_t n, double det, double mean_eigenvalue, double L2,
                                                   const Vector_3d& x_hat, const Vector_3d& w, double q, double d)
{
  typename Traits::Curvature k;
  if(n < 3 || !(det > Traits::singular_B_tolerance * mean_eigenvalue * mean_eigenvalue * mean_eigenvalue))
    return k;
  k.w = w;
  if(!(d > Traits::zero_d_tolerance * L2 * L2) || !std::isfinite(q))
    return k;
  k.H = 1.5 * x_hat / (q + d);
  k.rho = q / (q + d);
  k.one_minus_rho = d / (q + d);
  k.degenerate = false;
  return k;
}

/// Eq. (10) at every lane of `batch` into `out[l]`, `l < batch.number_of_rings()`. One function,
/// so that the sums stay locals the compiler can keep in vector registers (helpers taking them
/// by reference keep them in memory).
template <typename Traits, std::size_t L>
void kostliva_surface_lanes(const Ring_batch<L>& batch, typename Traits::Curvature* out)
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
    out[l] = kostliva_surface_result<Traits>(batch.ring_size(l), det[l], mean_eigenvalue, L2[l],
                                             Vector_3d(h0[l], h1[l], h2[l]), Vector_3d(w0[l], w1[l], w2[l]), q[l], d[l]);
  }
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_KOSTLIVA_SURFACE_LANES_H
