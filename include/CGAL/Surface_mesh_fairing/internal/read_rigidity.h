// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The rigidities of `vertex_rigidity_map`, read once and checked, for every
// entry (mesh, soup, polyline).

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_READ_RIGIDITY_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_READ_RIGIDITY_H

#include <CGAL/Surface_mesh_fairing/parameters.h>
#include <CGAL/Surface_mesh_fairing/internal/throw_precondition.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// The rigidity r of the vertices, by their keys in the map in the order of
/// `keys`; empty without a map or if every r is 0: such a run is the run
/// without a map, bit for bit.
/// \throws CGAL::Precondition_exception if an r is not in [0, 1] (or NaN)
template <typename NamedParameters, typename KeyRange>
std::vector<double> read_rigidity(const NamedParameters& np, const KeyRange& keys)
{
  std::vector<double> r;
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, fairing_np::vertex_rigidity_map_t>::value)
  {
    const auto map = CGAL::parameters::get_parameter(np, fairing_np::vertex_rigidity_map);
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
  }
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

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_READ_RIGIDITY_H
