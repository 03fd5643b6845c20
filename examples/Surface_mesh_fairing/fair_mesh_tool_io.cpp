// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// fair-mesh's reading and writing, in a translation unit of its own.
#include "fair_mesh_tool_io.h"

#include "cli/mesh_io.h"

void read_tool_mesh(const std::string& path, Mesh& mesh)
{
  smf_cli::read_triangle_mesh(path, mesh);
}

void write_tool_mesh(const smf_cli::Pending_file& file, const Mesh& mesh)
{
  smf_cli::write_mesh(file, mesh);
}
