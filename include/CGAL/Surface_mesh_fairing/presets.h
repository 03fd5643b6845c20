// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameter packs for the settings the manual documents (section
// "Choosing parameters").

#ifndef CGAL_SURFACE_MESH_FAIRING_PRESETS_H
#define CGAL_SURFACE_MESH_FAIRING_PRESETS_H

#include <CGAL/Surface_mesh_fairing/Laplacian_curvature_traits.h>
#include <CGAL/Surface_mesh_fairing/parameters.h>

namespace CGAL {
namespace Surface_mesh_fairing {

/// \ingroup PkgSurfaceMeshFairingRef
/// Parameter packs for the settings of the user manual's section
/// \ref SMF_usage_choosing. Each starts a chain: parameters given after it
/// take precedence, e.g. `presets::noise().number_of_iterations(40)`.
namespace presets {

/// \ingroup PkgSurfaceMeshFairingRef
/// The paper's parameters, \f$ \lambda = 0.1 \f$, \f$ \lambda_u = 0.01 \f$: the defaults.
inline auto paper()
{
  return parameters::default_values();
}

/// \ingroup PkgSurfaceMeshFairingRef
/// Noisy input at the paper's iteration counts:
/// \f$ \lambda = 0.3 \f$, \f$ \lambda_u = 0.1 \f$, and a long run stops
/// once the moves fell by less than 20 % over 10 cycles (`minimal_move_decrease(0.2)`).
inline auto noise()
{
  return parameters::curvature_diffusion_rate(0.3).irregularity_diffusion_rate(0.1).minimal_move_decrease(0.2);
}

/// \ingroup PkgSurfaceMeshFairingRef
/// Regularity of clean scans: \f$ \lambda_u = 0.1 \f$.
inline auto regularity()
{
  return parameters::irregularity_diffusion_rate(0.1);
}

/// \ingroup PkgSurfaceMeshFairingRef
/// Accuracy on noisy scans: the curvature step of
/// `Laplacian_curvature_traits` with uniform weights, normal-only moves and the
/// umbrella length as the diffused magnitude (`Laplacian_magnitude::UMBRELLA_LENGTH`),
/// \f$ \lambda = 0.5 \f$, \f$ \lambda_u = 0.1 \f$, 40 iterations. Not the paper's
/// curvature estimate: see the manual's \ref SMF_usage_choosing.
inline auto accurate()
{
  return parameters::curvature_diffusion_rate(0.5)
      .irregularity_diffusion_rate(0.1)
      .curvature_traits(
          Laplacian_curvature_traits(Laplacian_weights::UNIFORM, true, Laplacian_magnitude::UMBRELLA_LENGTH))
      .number_of_iterations(40);
}

/// \ingroup PkgSurfaceMeshFairingRef
/// Noisy mechanical parts, with no feature curve given: the rates of `noise()` but
/// \f$ \lambda_u = 0.28 \f$, `use_normal_guidance(true)`, the stop rule of `noise()`
/// and at most 200 iterations.
inline auto cad()
{
  return parameters::curvature_diffusion_rate(0.3)
      .irregularity_diffusion_rate(0.28)
      .minimal_move_decrease(0.2)
      .use_normal_guidance(true)
      .number_of_iterations(200);
}

} // namespace presets
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_PRESETS_H
