// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What one run of the engine is told, as plain values: the numbers
// (Engine_settings) and the policies (Fairing_policies). The named parameters
// of every entry are read into them by read_named_parameters.h; a front end
// without named parameters fills them itself and calls fair_ring_complex.h.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_ENGINE_SETTINGS_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_ENGINE_SETTINGS_H

#include <CGAL/Surface_mesh_fairing/parameters.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/throw_precondition.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// The numbers of a run, named and defaulted as the named parameters of `fair_mesh()`.
struct Engine_settings
{
  std::size_t number_of_iterations = default_number_of_iterations;                // k_max
  double curvature_diffusion_rate = default_curvature_diffusion_rate;             // lambda, eq. (1), (8)
  double irregularity_diffusion_rate = default_irregularity_diffusion_rate;       // lambda_u, eq. (7), (13)
  double relative_minimal_average_move = default_relative_minimal_average_move;   // theta_mov / E_avg
  std::optional<double> minimal_average_move;  // theta_mov in mesh units, read instead of the relative one if set
  double minimal_move_decrease = default_minimal_move_decrease;
  Fairing_schedule fairing_schedule;
  bool use_safety_constraints = true;
  bool preserve_curve_area = true;
  double maximum_running_time = std::numeric_limits<double>::infinity();  // seconds, of the iterations
  bool measure_fairing_criteria = false;  // fill criteria_before and criteria_after
  bool report_both_criteria = false;      // every report has H_avg and U_avg, not only the diffused one
  bool store_curvature_estimates = true;  // keep step 2's estimates for step 4, or estimate again there
};

/// The traits, the move filter and the visitor of a run; `Visitor` may be a reference type.
template <typename CurvatureTraits, typename IrregularityTraits, typename MoveFilter, typename Visitor>
struct Fairing_policies
{
  CurvatureTraits curvature_traits;
  IrregularityTraits irregularity_traits;
  MoveFilter move_filter;
  Visitor visitor;
};

/// \throws CGAL::Precondition_exception for a setting out of range (theta_mov is checked by
/// minimal_average_move_in_engine_units(), once the mesh's units are known)
inline void check_settings(const Engine_settings& s)
{
  if(!(s.curvature_diffusion_rate > 0. && s.curvature_diffusion_rate < 1.))
    throw_precondition("0 < curvature_diffusion_rate < 1", "lambda must lie in (0, 1), eq. (1)");
  if(!(s.irregularity_diffusion_rate > 0. && s.irregularity_diffusion_rate < 1.))
    throw_precondition("0 < irregularity_diffusion_rate < 1", "lambda_u must lie in (0, 1), eq. (7)");
  if(!(s.minimal_move_decrease >= 0. && s.minimal_move_decrease < 1.))
    throw_precondition("0 <= minimal_move_decrease < 1", "the minimal decrease of the moves must lie in [0, 1)");
  if(s.fairing_schedule.curvature_iterations + s.fairing_schedule.irregularity_iterations == 0)
    throw_precondition("schedule not empty", "the schedule must run at least one iteration a cycle");
  if(!(s.maximum_running_time >= 0.))
    throw_precondition("maximum_running_time >= 0", "the maximum running time must be non-negative");
}

/// theta_mov in the engine units of `rc`: an absolute one is divided by the scale, a relative one multiplies
/// E_avg, which is in engine units already.
/// \throws CGAL::Precondition_exception unless it is finite and non-negative
inline double minimal_average_move_in_engine_units(const Engine_settings& s, const Ring_complex& rc)
{
  const double theta = s.minimal_average_move ? rc.units.length_to_engine(*s.minimal_average_move)
                                              : s.relative_minimal_average_move * rc.mean_edge_length;
  if(!(theta >= 0.) || !std::isfinite(theta))
    throw_precondition("minimal_average_move >= 0", "theta_mov must be finite and non-negative");
  return theta;
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_ENGINE_SETTINGS_H
