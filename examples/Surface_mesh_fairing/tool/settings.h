// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The parameters fair-mesh runs with: the values of the command line where
// given, else those of the preset, else the library's defaults.

#ifndef SMF_CLI_SETTINGS_H
#define SMF_CLI_SETTINGS_H

#include <CGAL/Surface_mesh_fairing/detect_feature_curves.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/parameters.h>

#include <cstddef>
#include <optional>
#include <string>

namespace smf_cli {

namespace SMF = CGAL::Surface_mesh_fairing;

/// The parameters set on the command line.
struct Requested_settings
{
  std::string preset = "paper";
  std::optional<std::size_t> iterations;
  std::optional<double> curvature_rate;
  std::optional<double> irregularity_rate;
  std::optional<double> relative_min_move;
  std::optional<double> min_decrease;
  std::optional<SMF::Fairing_schedule> schedule;
  bool no_safety = false;
  bool constrain_boundary = false;
  std::optional<double> feature_angle;
  bool store_estimates = false;  // --memory fast
};

/// The parameters of a run, every one with its value.
struct Fairing_settings
{
  std::string preset;
  std::size_t iterations = 0;
  double curvature_rate = 0.;
  double irregularity_rate = 0.;
  /// The stop threshold in mean edge lengths (relative_minimal_average_move).
  double relative_min_move = 0.;
  /// The convergence rule, minimal_move_decrease.
  double min_decrease = 0.;
  SMF::Fairing_schedule schedule;
  bool safety = true;
  bool constrain_boundary = false;
  /// The feature_angle of detect_feature_curves(), in degrees; 0 for no features.
  double feature_angle = 0.;
  /// use_normal_guidance: the preset's, off beside detected curves (the manual's SMF_usage_guidance).
  bool normal_guidance = false;
  /// store_curvature_estimates: true with --memory fast.
  bool store_estimates = false;
  std::size_t threads = 1;
};

/// The value of `tag` in the pack `np`, or `fallback`.
template <typename NamedParameters, typename Tag, typename T>
T value_in(const NamedParameters& np, Tag tag, const T& fallback)
{
  return CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, tag), fallback);
}

/// The settings of the request `r` on top of the pack `preset`.
template <typename Preset>
Fairing_settings settings_of(const Preset& preset, const Requested_settings& r, std::size_t threads)
{
  // --min-move is relative to the mean edge length; an absolute threshold
  // in a preset would take precedence over it (see fair_mesh()).
  static_assert(CGAL::parameters::is_default_parameter<Preset, SMF::fairing_np::minimal_average_move_t>::value,
                "fair-mesh does not handle presets with an absolute minimal_average_move");
  Fairing_settings s;
  s.preset = r.preset;
  s.iterations = r.iterations.value_or(
      value_in(preset, CGAL::internal_np::number_of_iterations, SMF::default_number_of_iterations));
  s.curvature_rate = r.curvature_rate.value_or(
      value_in(preset, SMF::fairing_np::curvature_diffusion_rate, SMF::default_curvature_diffusion_rate));
  s.irregularity_rate = r.irregularity_rate.value_or(
      value_in(preset, SMF::fairing_np::irregularity_diffusion_rate, SMF::default_irregularity_diffusion_rate));
  s.relative_min_move = r.relative_min_move.value_or(value_in(
      preset, SMF::fairing_np::relative_minimal_average_move, SMF::default_relative_minimal_average_move));
  s.min_decrease = r.min_decrease.value_or(
      value_in(preset, SMF::fairing_np::minimal_move_decrease, SMF::default_minimal_move_decrease));
  s.schedule = r.schedule.value_or(value_in(preset, SMF::fairing_np::fairing_schedule, SMF::Fairing_schedule()));
  s.safety = !r.no_safety && value_in(preset, CGAL::internal_np::use_safety_constraints, true);
  s.constrain_boundary = r.constrain_boundary;
  s.feature_angle = r.feature_angle.value_or(0.);
  s.normal_guidance = s.feature_angle == 0. && value_in(preset, SMF::fairing_np::use_normal_guidance, false);
  s.store_estimates = r.store_estimates;
  s.threads = threads;
  return s;
}

/// `preset` followed by every value of `s`, which therefore take precedence.
template <typename Preset>
auto parameters_of(const Preset& preset, const Fairing_settings& s)
{
  return preset.number_of_iterations(s.iterations)
      .curvature_diffusion_rate(s.curvature_rate)
      .irregularity_diffusion_rate(s.irregularity_rate)
      .relative_minimal_average_move(s.relative_min_move)
      .minimal_move_decrease(s.min_decrease)
      .fairing_schedule(s.schedule)
      .use_safety_constraints(s.safety)
      .use_normal_guidance(s.normal_guidance)
      .store_curvature_estimates(s.store_estimates);
}

} // namespace smf_cli

#endif // SMF_CLI_SETTINGS_H
