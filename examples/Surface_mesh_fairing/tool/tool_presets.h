// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The presets of --preset: the name a user types for each pack of
// CGAL::Surface_mesh_fairing::presets, in the order of the manual.

#ifndef SMF_CLI_TOOL_PRESETS_H
#define SMF_CLI_TOOL_PRESETS_H

#include <CGAL/Surface_mesh_fairing/presets.h>

#include <string>
#include <tuple>
#include <utility>

namespace smf_cli {

/// The presets by name. Their packs differ in type: a tuple, not an array.
inline auto tool_presets()
{
  namespace P = CGAL::Surface_mesh_fairing::presets;
  return std::make_tuple(std::make_pair("paper", P::paper()), std::make_pair("noise", P::noise()),
                         std::make_pair("regularity", P::regularity()), std::make_pair("accurate", P::accurate()),
                         std::make_pair("cad", P::cad()));
}

/// Calls `f(name, pack)` for each preset, in order.
template <typename F>
void for_each_preset(F&& f)
{
  std::apply([&](const auto&... preset) { (f(preset.first, preset.second), ...); }, tool_presets());
}

/// Calls `f(pack)` with the preset `name`; false for an unknown name.
template <typename F>
bool with_preset(const std::string& name, F&& f)
{
  bool found = false;
  for_each_preset([&](const char* n, const auto& pack) {
    if(name == n)
    {
      found = true;
      f(pack);
    }
  });
  return found;
}

/// The names as a list for messages: "paper, noise, regularity, accurate, cad".
inline std::string preset_list()
{
  std::string list;
  for_each_preset([&](const char* name, const auto&) { list += (list.empty() ? "" : ", ") + std::string(name); });
  return list;
}

} // namespace smf_cli

#endif // SMF_CLI_TOOL_PRESETS_H
