// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The mesh type of fair-mesh and its reading and writing. CGAL's readers
// and writers of every format take most of the tool's build time, so they
// are compiled apart (fair_mesh_tool_io.cpp), beside the fairing.

#ifndef SMF_FAIR_MESH_TOOL_IO_H
#define SMF_FAIR_MESH_TOOL_IO_H

#include "cli/pending_file.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

/// `smf_cli::read_triangle_mesh()` for `Mesh`.
void read_tool_mesh(const std::string& path, Mesh& mesh);

/// `smf_cli::write_mesh()` for `Mesh`.
void write_tool_mesh(const smf_cli::Pending_file& file, const Mesh& mesh);

#endif // SMF_FAIR_MESH_TOOL_IO_H
