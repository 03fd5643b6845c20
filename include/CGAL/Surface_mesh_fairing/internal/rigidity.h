// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The rigidities of `vertex_rigidity_map`, read once from the map and
// checked, for every entry (mesh, soup, polyline).

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_RIGIDITY_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_RIGIDITY_H

#include <CGAL/Surface_mesh_fairing/internal/throw_precondition.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// Stands for a `vertex_rigidity_map` not given: every rigidity is 0.
struct No_rigidity_map {};

/// Without a map, no rigidity: the run without a map.
template <typename KeyRange>
std::vector<double> rigidity_values(const No_rigidity_map&, const KeyRange&)
{
  return {};
}

/// The rigidity r of the vertices, by their keys in `map` in the order of
/// `keys`; empty if every r is 0: such a run is the run without a map, bit
/// for bit.
/// \throws CGAL::Precondition_exception if an r is not in [0, 1] (or NaN)
template <typename RigidityMap, typename KeyRange>
std::vector<double> rigidity_values(const RigidityMap& map, const KeyRange& keys)
{
  std::vector<double> r;
  bool any = false;
  for(const auto& k : keys)
  {
    r.push_back(double(get(map, k)));
    if(!(r.back() >= 0. && r.back() <= 1.))
      throw_precondition("0 <= rigidity <= 1", "a value of vertex_rigidity_map is not in [0, 1]");
    any = any || r.back() > 0.;
  }
  if(!any)
    r.clear();
  return r;
}

/// Whether vertex i never moves by its rigidity (r = 1): it is then held as a
/// constrained vertex is.
inline bool is_rigid(const std::vector<double>& rigidity, std::size_t i)
{
  return !rigidity.empty() && rigidity[i] == 1.;
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_RIGIDITY_H
