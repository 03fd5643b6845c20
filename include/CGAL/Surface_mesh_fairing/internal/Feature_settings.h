// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What detect_feature_curves() is told, as plain values, read from its named
// parameters by read_named_parameters.h.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_FEATURE_SETTINGS_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_FEATURE_SETTINGS_H

#include <CGAL/Surface_mesh_fairing/parameters.h>
#include <CGAL/Surface_mesh_fairing/internal/throw_precondition.h>

#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

struct Feature_settings
{
  double angle = default_feature_angle;  // the high threshold of the hysteresis, degrees
  std::size_t minimal_chain_length = default_minimal_chain_length;  // in edges
  unsigned int filter_passes = default_normal_filter_passes;
  double filter_sigma = default_normal_filter_sigma;  // sigma_s of the bilateral filter
  double minimal_residual_decrease = default_minimal_residual_decrease;  // of a chain's model over none
};

/// \throws CGAL::Precondition_exception for a setting out of range
inline void check_feature_settings(const Feature_settings& s)
{
  if(!(s.angle > 0. && s.angle < 180.))
    throw_precondition("0 < feature_angle < 180", "the feature angle must be in (0, 180) degrees");
  if(!(s.filter_sigma > 0. && std::isfinite(s.filter_sigma)))
    throw_precondition("normal_filter_sigma > 0", "the normal filter's sigma must be positive and finite");
  if(!(s.minimal_residual_decrease >= 0. && s.minimal_residual_decrease < 1.))
    throw_precondition("0 <= minimal_residual_decrease < 1", "the minimal residual decrease must be in [0, 1)");
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_FEATURE_SETTINGS_H
