// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 3 of Alg. 1 and Alg. 2: the target curvature H' = (1 - lambda) H +
// lambda H_bar of a vertex, eq. (1) on curves and eq. (8) on the surface,
// from the estimates of step 2.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_DIFFUSION_TARGETS_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_DIFFUSION_TARGETS_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>
#include <CGAL/Surface_mesh_fairing/internal/Curvature_estimates.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// sin^2 of the angle at a curve vertex under which its curve counts as straight.
constexpr double straight_curve_sine2 = 1e-12;

inline double sign(double a) { return a < 0. ? -1. : 1.; }

/// Step 3 of Alg. 2 with the coupling of Sec. 4 at the surface vertex whose
/// estimate is `own`, ring normal `normal` and one-ring the `n` vertices of
/// `ring`: H_bar averages the signed curvatures of the surface (not curve),
/// non-degenerate neighbours, those `in_H_bar`. A neighbour's flow is transferred to x by
/// comparing both flows with the normal of x's own ring (a local orientation,
/// valid on non-orientable surfaces). Without such a neighbour H_bar = H, i.e.
/// the target is the current curvature. Reads no position.
inline double surface_target(const Flow& own, const Vector_3d& normal, const Ring_complex::Index* ring, std::size_t n,
                             const std::vector<Flow>& flows, const std::vector<std::uint8_t>& in_H_bar,
                             double lambda)
{
  const double side = sign(own.flow.dot(normal));
  double sum = 0.;
  std::size_t count = 0;
  for(std::size_t k = 0; k < n; ++k)
  {
    if(!in_H_bar[ring[k]])
      continue;
    const Flow& u = flows[ring[k]];
    sum += side * sign(u.flow.dot(normal)) * u.H;
    ++count;
  }
  const double H_bar = count == 0 ? own.H : sum / double(count);
  return (1. - lambda) * own.H + lambda * H_bar;  // eq. (8)
}

/// Step 3 of Alg. 1 at curve slot j: the neighbours' curvatures count
/// positive when the curve turns the same way there, i.e. their binormals
/// agree with x's (the flow transported along the curve); where the curve is
/// nearly straight the flows themselves are compared. Degenerate neighbours
/// and the ends of an open curve, which have no curvature, are left out of H_bar.
template <typename Curvature>
double curve_target(const Ring_complex& rc, Ring_complex::Index j, const std::vector<Curvature>& C,
                    const std::vector<Vector_3d>& binormal, double lambda)
{
  const Vector_3d& Hj = C[j].flow();
  const double H = Hj.norm();
  double sum = 0.;
  std::size_t count = 0;
  for(Ring_complex::Index k : {rc.slot_prev[j], rc.slot_next[j]})
  {
    if(rc.slot_is_end[k] || C[k].is_degenerate())
      continue;
    const bool turning =
        binormal[j].squaredNorm() > straight_curve_sine2 && binormal[k].squaredNorm() > straight_curve_sine2;
    const double s = turning ? sign(binormal[j].dot(binormal[k])) : sign(C[k].flow().dot(Hj));
    sum += s * C[k].flow().norm();
    ++count;
  }
  const double H_bar = count == 0 ? H : sum / double(count);
  return (1. - lambda) * H + lambda * H_bar;  // eq. (1)
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_DIFFUSION_TARGETS_H
