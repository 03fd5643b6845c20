// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The named parameters of fair_mesh(). CGAL 5.5.1 fixes the list of chaining
// member functions of a parameter pack, so the package's own parameters are
// free functions that start a pack or prepend to one, and combine() joins
// two packs. Every result is a plain CGAL pack.

#ifndef CGAL_SURFACE_MESH_FAIRING_PARAMETERS_H
#define CGAL_SURFACE_MESH_FAIRING_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

#include <cstddef>

namespace CGAL {
namespace Surface_mesh_fairing {

/// \ingroup PkgSurfaceMeshFairingRef
/// The swap schedule of step 1: an iteration cycle runs
/// `curvature_iterations` curvature iterations, then
/// `irregularity_iterations` irregularity iterations, and starts again.
/// Each of them counts as one iteration towards \f$ k_{max} \f$.
struct Fairing_schedule
{
  /// Curvature iterations (steps 2-4) at the start of each cycle.
  std::size_t curvature_iterations = 1;
  /// Irregularity iterations (steps 6-8) that follow them.
  std::size_t irregularity_iterations = 1;
};

/// Tags of the package's named parameters (not `internal_np`, which would
/// hide CGAL's tags of that name).
namespace fairing_np {
enum curvature_diffusion_rate_t { curvature_diffusion_rate };
enum irregularity_diffusion_rate_t { irregularity_diffusion_rate };
enum minimal_average_move_t { minimal_average_move };
enum relative_minimal_average_move_t { relative_minimal_average_move };
enum fairing_schedule_t { fairing_schedule };
enum curvature_traits_t { curvature_traits };
enum irregularity_traits_t { irregularity_traits };
} // namespace fairing_np

namespace parameters {

// CGAL's own parameters (number_of_iterations, vertex_point_map, geom_traits,
// vertex_is_constrained_map, visitor, ...) are reachable from here too.
using namespace CGAL::parameters;

#define CGAL_SMF_NAMED_PARAMETER(NAME)                                                     \
  template <typename T>                                                                    \
  Named_function_parameters<T, fairing_np::NAME##_t> NAME(const T& value)                  \
  {                                                                                        \
    return Named_function_parameters<T, fairing_np::NAME##_t>(value);                      \
  }                                                                                        \
  template <typename T, typename NP_T, typename NP_Tag, typename NP_Base>                  \
  Named_function_parameters<T, fairing_np::NAME##_t,                                       \
                            Named_function_parameters<NP_T, NP_Tag, NP_Base> >             \
  NAME(const T& value, const Named_function_parameters<NP_T, NP_Tag, NP_Base>& np)         \
  {                                                                                        \
    return Named_function_parameters<T, fairing_np::NAME##_t,                              \
                                     Named_function_parameters<NP_T, NP_Tag, NP_Base> >(   \
        value, np);                                                                        \
  }

CGAL_SMF_NAMED_PARAMETER(curvature_diffusion_rate)
CGAL_SMF_NAMED_PARAMETER(irregularity_diffusion_rate)
CGAL_SMF_NAMED_PARAMETER(minimal_average_move)
CGAL_SMF_NAMED_PARAMETER(relative_minimal_average_move)
CGAL_SMF_NAMED_PARAMETER(fairing_schedule)
CGAL_SMF_NAMED_PARAMETER(curvature_traits)
CGAL_SMF_NAMED_PARAMETER(irregularity_traits)

#undef CGAL_SMF_NAMED_PARAMETER

/// \ingroup PkgSurfaceMeshFairingRef
/// The pack holding the parameters of `np1` followed by those of `np2`;
/// a parameter in both is read from `np1`.
template <typename T1, typename Tag1, typename T2, typename Tag2, typename Base2>
Named_function_parameters<T1, Tag1, Named_function_parameters<T2, Tag2, Base2> >
combine(const Named_function_parameters<T1, Tag1, internal_np::No_property>& np1,
        const Named_function_parameters<T2, Tag2, Base2>& np2)
{
  return Named_function_parameters<T1, Tag1, Named_function_parameters<T2, Tag2, Base2> >(
      np1.v, np2);
}

/// \ingroup PkgSurfaceMeshFairingRef
/// \overload
/// The same for an `np1` of more than one parameter.
template <typename T1, typename Tag1, typename Base1, typename T2, typename Tag2, typename Base2>
auto combine(const Named_function_parameters<T1, Tag1, Base1>& np1,
             const Named_function_parameters<T2, Tag2, Base2>& np2)
{
  auto tail = combine(static_cast<const Base1&>(np1), np2);
  return Named_function_parameters<T1, Tag1, decltype(tail)>(np1.v, tail);
}

} // namespace parameters
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_PARAMETERS_H
