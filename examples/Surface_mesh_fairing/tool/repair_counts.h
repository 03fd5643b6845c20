// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What fair-mesh repaired in its input (mesh_repair.h), for the summary and the report.

#ifndef SMF_CLI_REPAIR_COUNTS_H
#define SMF_CLI_REPAIR_COUNTS_H

#include <cstddef>

namespace smf_cli {

/// Every repair made to the input, with counts.
struct Repair_counts
{
  std::size_t input_vertices = 0;
  std::size_t input_faces = 0;
  std::size_t duplicate_points = 0;     // merged into one vertex
  std::size_t removed_polygons = 0;     // degenerate or duplicate
  std::size_t isolated_points = 0;      // referenced by no face, removed
  std::size_t non_manifold_edges = 0;   // their faces were separated
  std::size_t non_manifold_vertices = 0;
  std::size_t duplicated_vertices = 0;  // copies made to separate them
  std::size_t reoriented_polygons = 0;
  std::size_t triangulated_polygons = 0;
  std::size_t faces_without_source = 0;  // made by a repair from no input face

  bool soup_repaired() const
  {
    return duplicate_points + removed_polygons + isolated_points + non_manifold_edges + non_manifold_vertices +
               duplicated_vertices + reoriented_polygons > 0;
  }
  bool any() const { return soup_repaired() || triangulated_polygons > 0; }
};

} // namespace smf_cli

#endif // SMF_CLI_REPAIR_COUNTS_H
