// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_FAIRING_FAIRING_VISITOR_BASE_H
#define CGAL_SURFACE_MESH_FAIRING_FAIRING_VISITOR_BASE_H

#include <CGAL/Surface_mesh_fairing/Fairing_statistics.h>

namespace CGAL {
namespace Surface_mesh_fairing {

/// \ingroup PkgSurfaceMeshFairingRef
/// \cgalModels `FairingVisitor`
///
/// A visitor that does nothing; derive from it and hide the functions you need.
struct Fairing_visitor_base
{
  /// Called after each iteration.
  void after_iteration(const Iteration_report&, const Vertex_positions&) {}
};

} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_FAIRING_VISITOR_BASE_H
