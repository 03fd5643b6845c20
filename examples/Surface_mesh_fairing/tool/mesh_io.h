// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The mesh type of fair-mesh and its reading and writing. CGAL's readers,
// writers and repairs take most of the tool's build time, so they are
// compiled apart (mesh_io.cpp), beside the fairing.

#ifndef SMF_CLI_MESH_IO_H
#define SMF_CLI_MESH_IO_H

#include "mesh_file.h"
#include "pending_file.h"
#include "repair_counts.h"
#include "rigidity.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <memory>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

/// The input as read: its records, for writing it back, and its repairs.
struct Tool_input
{
  std::string path;
  /// Null for a format read by CGAL, which keeps no attribute.
  std::unique_ptr<const smf_cli::Mesh_file> file;
  smf_cli::Repair_counts repairs;
  std::vector<std::size_t> merged_into;  // see smf_cli::Output_mesh
};

/// The tool's own reader of the format of `path` (PLY, OBJ, OFF), which
/// reads the file's `bytes` into `soup`; null for a format read by CGAL.
std::unique_ptr<const smf_cli::Mesh_file> read_mesh_file(const std::string& path, std::string bytes,
                                                         smf_cli::Soup& soup);

/// Reads the mesh at `path`, repaired unless `no_repair` (see `smf_cli::build_mesh()`).
Tool_input read_tool_mesh(const std::string& path, bool no_repair, Mesh& mesh);

/// The map `v:fair_mesh_rigidity` of --rigidity, from the property `s.property` of the input; sets `s`.
Mesh::Property_map<Mesh::Vertex_index, double> read_rigidity(const Tool_input& input, Mesh& mesh,
                                                             smf_cli::Rigidity_source& s);

/// The input position of each vertex of `mesh`, read again from the file (which `input.file` must hold).
std::vector<K::Point_3> input_positions(const Tool_input& input, Mesh& mesh);

/// The faired `mesh` as a writer of `input.file` takes it: its positions, its
/// normals if the file stores some, and after a repair where each element comes from.
smf_cli::Output_mesh output_mesh(Mesh& mesh, const Tool_input& input);

/// Writes `mesh` with the attributes of `input` where the output is of the
/// input's format; returns what was kept, recomputed, changed and dropped.
smf_cli::Attribute_notes write_tool_mesh(const smf_cli::Pending_file& file, Mesh& mesh, const Tool_input& input);

#endif // SMF_CLI_MESH_IO_H
