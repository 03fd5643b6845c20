// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Input checks that stay on under NDEBUG: bad input must be refused before
// the mesh is touched, in release builds too, so the package throws CGAL's
// precondition exception itself rather than through CGAL_precondition.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_THROW_PRECONDITION_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_THROW_PRECONDITION_H

#include <CGAL/exceptions.h>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

[[noreturn]] inline void throw_precondition(const char* expr, const char* message)
{
  throw CGAL::Precondition_exception("Surface_mesh_fairing", expr, __FILE__, __LINE__, message);
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_THROW_PRECONDITION_H
