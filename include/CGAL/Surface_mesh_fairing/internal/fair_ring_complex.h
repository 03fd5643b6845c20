// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What every entry does once it has a Ring_complex and its settings: prepare
// the complex for the engine, run the engine, or measure the criteria. Plain
// values in, no named parameter: a front end of its own (a binding that
// builds the complex from arrays) calls the same three functions.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_FAIR_RING_COMPLEX_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_FAIR_RING_COMPLEX_H

#include <CGAL/Surface_mesh_fairing/Fairing_statistics.h>
#include <CGAL/Surface_mesh_fairing/internal/Engine_settings.h>
#include <CGAL/Surface_mesh_fairing/internal/Fairing_engine.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/assign_roles.h>
#include <CGAL/Surface_mesh_fairing/internal/cache_order.h>
#include <CGAL/Surface_mesh_fairing/internal/throw_precondition.h>

#include <CGAL/tags.h>

#include <array>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// Readies `rc`, as an extraction left it, for the engine with `settings`:
/// checks the positions and theta_mov, numbers the vertices in cache order
/// (fairing and measuring alike, so that fairing_criteria() and the first
/// report add the same values in the same order), holds the closed curves
/// `preserve_curve_area` holds, and drops the faces only the safety reads.
/// \throws CGAL::Precondition_exception for a non-finite position or theta_mov
inline void prepare(Ring_complex& rc, const Engine_settings& settings)
{
  for(const Vector_3d& p : rc.x)
    if(!p.allFinite())
      throw_precondition("finite coordinates", "the input has a NaN or infinite coordinate");
  minimal_average_move_in_engine_units(settings, rc);
  renumber(rc, morton_order(rc.x));
  if(settings.preserve_curve_area)
    hold_small_closed_curves(rc);
  if(!settings.use_safety_constraints)
    std::vector<std::array<Ring_complex::Index, 3> >().swap(rc.triangles);
}

/// The engine for `rc`, `settings` and `policies`, passed to `f`.
template <typename ConcurrencyTag, typename Policies, typename F>
auto with_engine(Ring_complex& rc, const Engine_settings& settings, Policies& policies, const F& f)
{
  typedef std::remove_reference_t<decltype(policies.visitor)> Visitor;
  Fairing_engine<decltype(policies.curvature_traits), decltype(policies.irregularity_traits),
                 decltype(policies.move_filter), Visitor, ConcurrencyTag>
      engine(rc, settings, policies.curvature_traits, policies.irregularity_traits, policies.move_filter,
             policies.visitor);
  return f(engine);
}

/// Fairs the prepared `rc` in place; its positions stay in engine units (`rc.units` converts them).
template <typename ConcurrencyTag, typename Policies>
Fairing_statistics run_fairing(Ring_complex& rc, const Engine_settings& settings, Policies& policies)
{
  return with_engine<ConcurrencyTag>(rc, settings, policies, [](auto& engine) { return engine.run(); });
}

/// The criteria of the prepared `rc`, as the traits of `policies` measure them.
template <typename Policies>
Fairing_criteria measure_criteria(Ring_complex& rc, const Engine_settings& settings, Policies& policies)
{
  return with_engine<CGAL::Sequential_tag>(rc, settings, policies, [](auto& engine) { return engine.criteria(); });
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_FAIR_RING_COMPLEX_H
