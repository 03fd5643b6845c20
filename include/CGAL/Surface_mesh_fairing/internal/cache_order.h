// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Renumbers the vertices of a Ring_complex along a Morton (Z-order) curve of
// their positions, so that the rings an iteration gathers lie close in
// memory whatever the input's numbering (a Loop-subdivided mesh numbers its
// new vertices far from their neighbours).

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_CACHE_ORDER_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_CACHE_ORDER_H

#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

// The 21 low bits of `a`, spread to every third bit.
inline std::uint64_t spread_bits(std::uint64_t a)
{
  a &= 0x1fffff;
  a = (a | a << 32) & 0x1f00000000ffffULL;
  a = (a | a << 16) & 0x1f0000ff0000ffULL;
  a = (a | a << 8) & 0x100f00f00f00f00fULL;
  a = (a | a << 4) & 0x10c30c30c30c30c3ULL;
  a = (a | a << 2) & 0x1249249249249249ULL;
  return a;
}

/// The new index of each vertex: sorted by the Morton code of its position
/// in the bounding box (2^21 cells a side), ties by the old index.
/// \pre finite positions
inline std::vector<Ring_complex::Index> morton_order(const std::vector<Vector_3d>& x)
{
  typedef Ring_complex::Index Index;
  Vector_3d lo = Vector_3d::Constant(0.), hi = Vector_3d::Constant(0.);
  if(!x.empty())
    lo = hi = x[0];
  for(const Vector_3d& p : x)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = (hi - lo).maxCoeff();
  const double cells = extent > 0. ? double(0x1fffff) / extent : 0.;
  std::vector<std::pair<std::uint64_t, Index> > key(x.size());
  for(std::size_t v = 0; v < x.size(); ++v)
  {
    const Vector_3d q = (x[v] - lo) * cells;
    key[v] = {spread_bits(std::uint64_t(q[0])) | spread_bits(std::uint64_t(q[1])) << 1 |
                  spread_bits(std::uint64_t(q[2])) << 2,
              Index(v)};
  }
  std::sort(key.begin(), key.end());
  std::vector<Index> new_of_old(x.size());
  for(std::size_t n = 0; n < key.size(); ++n)
    new_of_old[key[n].second] = Index(n);
  return new_of_old;
}

template <typename T>
void permute(std::vector<T>& a, const std::vector<Ring_complex::Index>& new_of_old)
{
  std::vector<T> b(a.size());
  for(std::size_t v = 0; v < a.size(); ++v)
    b[new_of_old[v]] = a[v];
  a.swap(b);
}

/// Vertex v of `rc` becomes vertex `new_of_old[v]`. Each ring keeps its
/// rotation, so every per-vertex quantity is computed as before, bit for bit;
/// the lists of vertices are sorted, so that sweeps walk the memory in order.
inline void renumber(Ring_complex& rc, const std::vector<Ring_complex::Index>& new_of_old)
{
  typedef Ring_complex::Index Index;
  const std::size_t nv = rc.number_of_vertices();
  std::vector<Index> old_of_new(nv);
  for(std::size_t v = 0; v < nv; ++v)
    old_of_new[new_of_old[v]] = Index(v);
  std::vector<Index> ring_begin(nv + 1, 0), ring;
  ring.reserve(rc.ring.size());
  for(std::size_t n = 0; n < nv; ++n)
  {
    ring_begin[n] = Index(ring.size());
    const Index v = old_of_new[n];
    for(Index i = rc.ring_begin[v]; i < rc.ring_begin[v + 1]; ++i)
      ring.push_back(new_of_old[rc.ring[i]]);
  }
  ring_begin[nv] = Index(ring.size());
  rc.ring_begin.swap(ring_begin);
  rc.ring.swap(ring);
  permute(rc.x, new_of_old);
  permute(rc.has_ring, new_of_old);
  permute(rc.on_surface, new_of_old);
  for(std::vector<Index>* list : {&rc.surface_moving, &rc.surface_estimated, &rc.slot_vertex})
    for(Index& v : *list)
      v = new_of_old[v];
  std::sort(rc.surface_moving.begin(), rc.surface_moving.end());
  std::sort(rc.surface_estimated.begin(), rc.surface_estimated.end());
  for(std::array<Index, 3>& t : rc.triangles)
    for(Index& v : t)
      v = new_of_old[v];
  std::sort(rc.triangles.begin(), rc.triangles.end());
  rc.units.renumber(new_of_old);
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_CACHE_ORDER_H
