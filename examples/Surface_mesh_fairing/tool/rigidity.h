// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// --rigidity: a vertex property of the input, such as a scanner's
// confidence, rescaled to the [0, 1] of vertex_rigidity_map.

#ifndef SMF_CLI_RIGIDITY_H
#define SMF_CLI_RIGIDITY_H

#include "mesh_file.h"
#include "errors.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace smf_cli {

/// How --rigidity was taken from the input.
struct Rigidity_source
{
  std::string property;  // empty: no --rigidity
  bool invert = false;
  double min = 0., max = 0.;
  std::size_t rigid_vertices = 0;  // of the mesh at rigidity 1, which stay in place
};

/// The rigidity of each input vertex: `values` mapped from [min, max] to
/// [0, 1] (or [1, 0] with `invert`), the extreme exactly 1.
inline std::vector<double> rigidities(const Mesh_file& file, const std::string& input, Rigidity_source& s)
{
  std::vector<double> values;
  if(!file.vertex_values(s.property, values))
    throw File_error("--rigidity " + s.property + ": the vertices of " + input + " have no scalar property " +
                     s.property + " (they have " + file.vertex_property_names() + ")");
  if(std::any_of(values.begin(), values.end(), [](double x) { return !std::isfinite(x); }))
    throw File_error("--rigidity " + s.property + ": a value of " + input + " is not a finite number");
  const auto range = std::minmax_element(values.begin(), values.end());
  s.min = values.empty() ? 0. : *range.first;
  s.max = values.empty() ? 0. : *range.second;
  if(!(s.min < s.max))
    throw File_error("--rigidity " + s.property + ": every vertex of " + input + " has the same value, " +
                     std::to_string(s.min) + ", so none is more rigid than another");
  const double rigid = s.invert ? s.min : s.max;
  for(double& x : values)
    x = x == rigid ? 1. : std::clamp(s.invert ? (s.max - x) / (s.max - s.min) : (x - s.min) / (s.max - s.min), 0., 1.);
  return values;
}

} // namespace smf_cli

#endif // SMF_CLI_RIGIDITY_H
