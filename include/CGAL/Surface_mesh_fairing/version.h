// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's version; CMake reads it from here, so it is stated once.

#ifndef CGAL_SURFACE_MESH_FAIRING_VERSION_H
#define CGAL_SURFACE_MESH_FAIRING_VERSION_H

/// \ingroup PkgSurfaceMeshFairingRef
/// The major version: incremented on changes that break the API.
#define CGAL_SURFACE_MESH_FAIRING_VERSION_MAJOR 1
/// \ingroup PkgSurfaceMeshFairingRef
/// The minor version: incremented on additions.
#define CGAL_SURFACE_MESH_FAIRING_VERSION_MINOR 0
/// \ingroup PkgSurfaceMeshFairingRef
/// The patch version: incremented on fixes.
#define CGAL_SURFACE_MESH_FAIRING_VERSION_PATCH 0
/// \ingroup PkgSurfaceMeshFairingRef
/// The version as a string, `"MAJOR.MINOR.PATCH"`.
#define CGAL_SURFACE_MESH_FAIRING_VERSION "1.0.0"
/// \ingroup PkgSurfaceMeshFairingRef
/// The version as a number, `MAJOR * 10000 + MINOR * 100 + PATCH`, for `#if` tests.
#define CGAL_SURFACE_MESH_FAIRING_VERSION_NR 10000

#endif // CGAL_SURFACE_MESH_FAIRING_VERSION_H
