// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What every public entry shares once it has a Ring_complex: reading the
// named parameters, checking them, running the engine.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_FAIR_RING_COMPLEX_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_FAIR_RING_COMPLEX_H

#include <CGAL/Surface_mesh_fairing/Fairing_statistics.h>
#include <CGAL/Surface_mesh_fairing/Fairing_visitor_base.h>
#include <CGAL/Surface_mesh_fairing/Kostliva_curvature_traits.h>
#include <CGAL/Surface_mesh_fairing/Kostliva_irregularity_traits.h>
#include <CGAL/Surface_mesh_fairing/parameters.h>
#include <CGAL/Surface_mesh_fairing/internal/Fairing_engine.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/assign_roles.h>
#include <CGAL/Surface_mesh_fairing/internal/cache_order.h>
#include <CGAL/Surface_mesh_fairing/internal/throw_precondition.h>

#include <cmath>
#include <type_traits>

namespace CGAL {
namespace Surface_mesh_fairing {

namespace internal {

inline void check_settings(const Engine_settings& s)
{
  if(!(s.lambda > 0. && s.lambda < 1.))
    throw_precondition("0 < curvature_diffusion_rate < 1", "lambda must lie in (0, 1), eq. (1)");
  if(!(s.lambda_u > 0. && s.lambda_u < 1.))
    throw_precondition("0 < irregularity_diffusion_rate < 1", "lambda_u must lie in (0, 1), eq. (7)");
  if(!(s.theta_mov >= 0.) || !std::isfinite(s.theta_mov))
    throw_precondition("minimal_average_move >= 0", "theta_mov must be finite and non-negative");
  if(!(s.move_decrease >= 0. && s.move_decrease < 1.))
    throw_precondition("0 <= minimal_move_decrease < 1", "the minimal decrease of the moves must lie in [0, 1)");
  if(s.schedule.curvature_iterations + s.schedule.irregularity_iterations == 0)
    throw_precondition("schedule not empty", "the schedule must run at least one iteration a cycle");
  if(!(s.maximum_running_time >= 0.))
    throw_precondition("maximum_running_time >= 0", "the maximum running time must be non-negative");
}

inline void check_positions(const Ring_complex& rc)
{
  for(const Vector_3d& p : rc.x)
    if(!p.allFinite())
      throw_precondition("finite coordinates", "the input has a NaN or infinite coordinate");
}

template <typename NamedParameters>
Engine_settings read_settings(const NamedParameters& np, double mean_edge_length, const Engine_units& units)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Engine_settings s;
  s.k_max = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), s.k_max);
  s.lambda = choose_parameter(get_parameter(np, fairing_np::curvature_diffusion_rate), s.lambda);
  s.lambda_u = choose_parameter(get_parameter(np, fairing_np::irregularity_diffusion_rate), s.lambda_u);
  // theta_mov in engine units: an absolute one is divided by the scale, a
  // relative one multiplies E_avg, which is in engine units already.
  s.theta_mov = choose_parameter(get_parameter(np, fairing_np::relative_minimal_average_move),
                                 default_relative_minimal_average_move) *
                mean_edge_length;
  if(!CGAL::parameters::is_default_parameter<NamedParameters, fairing_np::minimal_average_move_t>::value)
    s.theta_mov = units.length_to_engine(choose_parameter(get_parameter(np, fairing_np::minimal_average_move), 0.));
  s.move_decrease = choose_parameter(get_parameter(np, fairing_np::minimal_move_decrease), s.move_decrease);
  s.schedule = choose_parameter(get_parameter(np, fairing_np::fairing_schedule), s.schedule);
  s.prevent_flips = choose_parameter(get_parameter(np, CGAL::internal_np::use_safety_constraints), s.prevent_flips);
  s.preserve_curve_area = choose_parameter(get_parameter(np, fairing_np::preserve_curve_area), s.preserve_curve_area);
  s.maximum_running_time =
      choose_parameter(get_parameter(np, CGAL::internal_np::maximum_running_time), s.maximum_running_time);
  s.measure_criteria = choose_parameter(get_parameter(np, fairing_np::measure_fairing_criteria), s.measure_criteria);
  s.store_estimates = choose_parameter(get_parameter(np, fairing_np::store_curvature_estimates), s.store_estimates);
  check_settings(s);
  return s;
}

/// Builds the engine for `rc` with the traits, visitor and settings of `np`
/// and returns `f(engine)`.
template <typename ConcurrencyTag, typename NamedParameters, typename F>
auto with_engine(Ring_complex& rc, const NamedParameters& np, const F& f)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::get_parameter_reference;

  check_positions(rc);  // before anything else: the mesh stays untouched
  // The same order for fairing and measuring, so that fairing_criteria() and
  // the first report add the same values in the same order.
  renumber(rc, morton_order(rc.x));
  const Engine_settings settings = read_settings(np, rc.mean_edge_length, rc.units);
  if(settings.preserve_curve_area)
    hold_small_closed_curves(rc);
  if(!settings.prevent_flips)
    std::vector<std::array<Ring_complex::Index, 3> >().swap(rc.triangles);  // only the safety reads them

  typedef typename CGAL::internal_np::Lookup_named_param_def<
      fairing_np::curvature_traits_t, NamedParameters, Kostliva_curvature_traits>::type Curvature_traits;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
      fairing_np::irregularity_traits_t, NamedParameters, Kostliva_irregularity_traits>::type Irregularity_traits;
  const Curvature_traits ct = choose_parameter<Curvature_traits>(get_parameter(np, fairing_np::curvature_traits));
  const Irregularity_traits it =
      choose_parameter<Irregularity_traits>(get_parameter(np, fairing_np::irregularity_traits));

  typedef typename CGAL::internal_np::Lookup_named_param_def<
      fairing_np::move_filter_t, NamedParameters, Fold_move_filter>::type Move_filter;
  const Move_filter filter = choose_parameter<Move_filter>(get_parameter(np, fairing_np::move_filter));

  Fairing_visitor_base default_visitor;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
      CGAL::internal_np::visitor_t, NamedParameters, Fairing_visitor_base>::reference Visitor_reference;
  Visitor_reference visitor = choose_parameter(get_parameter_reference(np, CGAL::internal_np::visitor),
                                               default_visitor);
  typedef typename std::remove_reference<Visitor_reference>::type Visitor;
  Fairing_engine<Curvature_traits, Irregularity_traits, Move_filter, Visitor, ConcurrencyTag> engine(
      rc, ct, it, filter, visitor, settings);
  return f(engine);
}

/// Fairs `rc` in place with the traits, visitor and settings of `np`; its
/// positions stay in engine units (`rc.units` converts them).
template <typename ConcurrencyTag, typename NamedParameters>
Fairing_statistics fair_ring_complex(Ring_complex& rc, const NamedParameters& np)
{
  return with_engine<ConcurrencyTag>(rc, np, [](auto& engine) { return engine.run(); });
}

/// The criteria of `rc` as the traits of `np` measure them.
template <typename NamedParameters>
Fairing_criteria measure_ring_complex(Ring_complex& rc, const NamedParameters& np)
{
  return with_engine<CGAL::Sequential_tag>(rc, np, [](auto& engine) { return engine.criteria(); });
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_FAIR_RING_COMPLEX_H
