// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The named parameters of the package. CGAL 5.5.1 fixes the chaining members
// of its packs, so the package has a pack type of its own: it derives from
// CGAL's, so that CGAL's lookup and CGAL's functions accept it, and every
// member, CGAL's and the package's, returns the package's type again. Packs
// started from SMF::parameters therefore chain in any order; combine() joins
// a pack started from CGAL::parameters to one of the package.

#ifndef CGAL_SURFACE_MESH_FAIRING_PARAMETERS_H
#define CGAL_SURFACE_MESH_FAIRING_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

#include <cstddef>
#include <functional>
#include <type_traits>

namespace CGAL {
namespace Surface_mesh_fairing {

/// \ingroup PkgSurfaceMeshFairingRef
/// Default \f$ k_{max} \f$: the paper's real stereo data needed 20 iterations.
constexpr std::size_t default_number_of_iterations = 20;
/// \ingroup PkgSurfaceMeshFairingRef
/// Default \f$ \lambda \f$, the paper's value for every experiment.
constexpr double default_curvature_diffusion_rate = 0.1;
/// \ingroup PkgSurfaceMeshFairingRef
/// Default \f$ \lambda_u \f$, the paper's value for every experiment.
constexpr double default_irregularity_diffusion_rate = 0.01;
/// \ingroup PkgSurfaceMeshFairingRef
/// Default \f$ \theta_{mov} \f$ relative to \f$ E_{avg} \f$ (the paper sets no value).
constexpr double default_relative_minimal_average_move = 1e-5;
/// \ingroup PkgSurfaceMeshFairingRef
/// Default `minimal_move_decrease`: a run stops once the average move per
/// iteration fell by less than 10 % over 10 cycles of the schedule.
constexpr double default_minimal_move_decrease = 0.1;
/// \ingroup PkgSurfaceMeshFairingRef
/// The default `feature_angle` of `detect_feature_curves()`, in degrees.
constexpr double default_feature_angle = 60.;
/// \ingroup PkgSurfaceMeshFairingRef
/// The default `minimal_chain_length` of `detect_feature_curves()`, in edges.
constexpr std::size_t default_minimal_chain_length = 5;
/// \ingroup PkgSurfaceMeshFairingRef
/// The default `normal_filter_passes` of `detect_feature_curves()`.
constexpr unsigned int default_normal_filter_passes = 10;
/// \ingroup PkgSurfaceMeshFairingRef
/// The default `normal_filter_sigma` of `detect_feature_curves()`.
constexpr double default_normal_filter_sigma = 0.35;
/// \ingroup PkgSurfaceMeshFairingRef
/// The default `minimal_residual_decrease` of `detect_feature_curves()`.
constexpr double default_minimal_residual_decrease = 0.1;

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

#ifndef DOXYGEN_RUNNING
// Tags of the package's named parameters (not `internal_np`, which would
// hide CGAL's tags of that name).
namespace fairing_np {
#define CGAL_SMF_add_named_parameter(X, Y, Z) enum X { Y };
#include <CGAL/Surface_mesh_fairing/internal/parameters_interface.h>
#undef CGAL_SMF_add_named_parameter
} // namespace fairing_np
#endif

namespace parameters {

// get_parameter(), choose_parameter(), is_default_parameter and the rest of
// CGAL's machinery are reachable from here; the functions below that share a
// name with CGAL's hide them (qualified lookup stops at the first namespace).
using namespace CGAL::parameters;

/*!
\ingroup PkgSurfaceMeshFairingRef

The named parameter pack of the package: a `CGAL::Named_function_parameters`
whose members, \cgal's (`number_of_iterations()`, `vertex_point_map()`,
`vertex_is_constrained_map()`, `visitor()`, `use_safety_constraints()`, ...)
and the package's (`curvature_diffusion_rate()`, `fairing_schedule()`, ...),
all return a `Fairing_parameters` again, so that a pack started from
`CGAL::Surface_mesh_fairing::parameters` takes both kinds in any order
(from \ref Surface_mesh_fairing/fair_parameters_example.cpp):
\snippet Surface_mesh_fairing/fair_parameters_example.cpp chained
Since it is a \cgal pack, \cgal functions accept it and ignore the
package's parameters. Users never name this type.
*/
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Fairing_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
#ifndef DOXYGEN_RUNNING
  typedef CGAL::Named_function_parameters<T, Tag, Base> Cgal_pack;
  typedef Fairing_parameters<T, Tag, Base> self;
  using Cgal_pack::Cgal_pack;

#define CGAL_SMF_cgal_parameter(X, Z, Stored, Arg, wrap)                               \
  template <typename K>                                                                \
  Fairing_parameters<Stored, CGAL::internal_np::X, self> Z(Arg k) const                \
  {                                                                                    \
    return Fairing_parameters<Stored, CGAL::internal_np::X, self>(wrap(k), *this);     \
  }
#include <CGAL/Surface_mesh_fairing/internal/cgal_parameters_interface.h>
#undef CGAL_SMF_cgal_parameter

#define CGAL_SMF_add_named_parameter(X, Y, Z)                                          \
  template <typename K>                                                                \
  Fairing_parameters<K, fairing_np::X, self> Z(const K& k) const                       \
  {                                                                                    \
    return Fairing_parameters<K, fairing_np::X, self>(k, *this);                       \
  }
#include <CGAL/Surface_mesh_fairing/internal/parameters_interface.h>
#undef CGAL_SMF_add_named_parameter
#endif
};

#ifndef DOXYGEN_RUNNING
// The free functions that start a pack, CGAL's parameters and the package's.
#define CGAL_SMF_cgal_parameter(X, Z, Stored, Arg, wrap)                               \
  template <typename K>                                                                \
  Fairing_parameters<Stored, CGAL::internal_np::X> Z(Arg k)                            \
  {                                                                                    \
    return Fairing_parameters<Stored, CGAL::internal_np::X>(wrap(k));                  \
  }
#include <CGAL/Surface_mesh_fairing/internal/cgal_parameters_interface.h>
#undef CGAL_SMF_cgal_parameter

#define CGAL_SMF_add_named_parameter(X, Y, Z)                                          \
  template <typename K>                                                                \
  Fairing_parameters<K, fairing_np::X> Z(const K& k)                                   \
  {                                                                                    \
    return Fairing_parameters<K, fairing_np::X>(k);                                    \
  }
#include <CGAL/Surface_mesh_fairing/internal/parameters_interface.h>
#undef CGAL_SMF_add_named_parameter
#endif

/// \ingroup PkgSurfaceMeshFairingRef
/// The type of `default_values()`.
typedef Fairing_parameters<bool, CGAL::internal_np::all_default_t> Default_named_parameters;

/// \ingroup PkgSurfaceMeshFairingRef
/// The empty pack, to chain from: `default_values().curvature_diffusion_rate(0.2)`.
inline Default_named_parameters default_values()
{
  return Default_named_parameters();
}

/// \ingroup PkgSurfaceMeshFairingRef
/// The pack holding the parameters of `np1` followed by those of `np2`, as a
/// `Fairing_parameters` that chains further; a parameter in both is read from
/// `np1`. This joins a pack started from `CGAL::parameters`, which has no
/// member for the package's parameters, to one of the package.
template <typename T1, typename Tag1, typename T2, typename Tag2, typename Base2>
Fairing_parameters<T1, Tag1, Named_function_parameters<T2, Tag2, Base2> >
combine(const Named_function_parameters<T1, Tag1, CGAL::internal_np::No_property>& np1,
        const Named_function_parameters<T2, Tag2, Base2>& np2)
{
  return Fairing_parameters<T1, Tag1, Named_function_parameters<T2, Tag2, Base2> >(np1.v, np2);
}

/// \ingroup PkgSurfaceMeshFairingRef
/// \overload
/// The same for an `np1` of more than one parameter.
template <typename T1, typename Tag1, typename Base1, typename T2, typename Tag2, typename Base2>
auto combine(const Named_function_parameters<T1, Tag1, Base1>& np1,
             const Named_function_parameters<T2, Tag2, Base2>& np2)
{
  auto tail = combine(static_cast<const Base1&>(np1), np2);
  return Fairing_parameters<T1, Tag1, decltype(tail)>(np1.v, tail);
}

} // namespace parameters

namespace internal {

// Whether T is a named parameter pack: a CGAL function overloaded as
// f(range, mesh, np = defaults) and f(mesh, np) must not take a pack for the mesh.
template <typename T, typename Tag, typename Base>
std::true_type is_pack_test(const CGAL::Named_function_parameters<T, Tag, Base>*);
std::false_type is_pack_test(...);
template <typename T>
struct is_named_parameter_pack : decltype(is_pack_test(static_cast<const T*>(nullptr))) {};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_PARAMETERS_H
