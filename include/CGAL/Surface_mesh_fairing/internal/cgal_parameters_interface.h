// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one place that reads CGAL's internal list of named parameters,
// CGAL/STL_Extension/internal/parameters_interface.h, an undocumented header.
// No include guard: it is expanded once for the members of Fairing_parameters
// and once for the free functions. The includer defines
//   CGAL_SMF_cgal_parameter(X, Z, Stored, Arg, wrap)
// which declares function Z for CGAL's tag CGAL::internal_np::X, storing a
// `Stored` built as `wrap(k)` from an argument `Arg k`, where Stored and Arg
// name the template parameter K.
//
// CGAL 5.5 lists every parameter with CGAL_add_named_parameter; from 5.6 on,
// four more macros list those that Mesh_3 also takes Boost-style, some of them
// kept by reference. Defining all five serves every version, so no version
// test is needed: a macro a version does not use is simply never expanded.

#define CGAL_add_named_parameter(X, Y, Z) \
  CGAL_SMF_cgal_parameter(X, Z, K, const K&, )
#define CGAL_add_named_parameter_with_compatibility(X, Y, Z) \
  CGAL_SMF_cgal_parameter(X, Z, K, const K&, )
#define CGAL_add_extra_named_parameter_with_compatibility(X, Y, Z) \
  CGAL_SMF_cgal_parameter(X, Z, K, const K&, )
#define CGAL_add_named_parameter_with_compatibility_cref_only(X, Y, Z) \
  CGAL_SMF_cgal_parameter(X, Z, std::reference_wrapper<const K>, const K&, std::cref)
#define CGAL_add_named_parameter_with_compatibility_ref_only(X, Y, Z) \
  CGAL_SMF_cgal_parameter(X, Z, std::reference_wrapper<K>, K&, std::ref)

#include <CGAL/STL_Extension/internal/parameters_interface.h>

#undef CGAL_add_named_parameter
#undef CGAL_add_named_parameter_with_compatibility
#undef CGAL_add_extra_named_parameter_with_compatibility
#undef CGAL_add_named_parameter_with_compatibility_cref_only
#undef CGAL_add_named_parameter_with_compatibility_ref_only
