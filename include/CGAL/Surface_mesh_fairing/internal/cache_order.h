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
/// in the bounding box (2^10 cells a side, enough to keep neighbours close in
/// memory), ties by the old index. A stable radix sort of the 30-bit codes,
/// 3 passes of 10 bits: linear, where CGAL::hilbert_sort sorts in n log n
/// for an order the iterations run no faster on (measured by
/// benchmark/Surface_mesh_fairing/compare/cache_order.cpp).
/// \pre finite positions
inline std::vector<Ring_complex::Index> morton_order(const std::vector<Vector_3d>& x)
{
  typedef Ring_complex::Index Index;
  const std::size_t nv = x.size();
  Vector_3d lo = Vector_3d::Zero(), hi = Vector_3d::Zero();
  if(nv > 0)
    lo = hi = x[0];
  for(const Vector_3d& p : x)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = (hi - lo).maxCoeff();
  const double cells = extent > 0. ? 1023. / extent : 0.;
  std::vector<std::uint32_t> code(nv);
  for(std::size_t v = 0; v < nv; ++v)
  {
    const Vector_3d q = (x[v] - lo) * cells;
    code[v] = std::uint32_t(spread_bits(std::uint64_t(q[0])) | spread_bits(std::uint64_t(q[1])) << 1 |
                            spread_bits(std::uint64_t(q[2])) << 2);
  }
  std::vector<Index> order(nv), next(nv);
  for(std::size_t v = 0; v < nv; ++v)
    order[v] = Index(v);
  for(int shift = 0; shift < 30; shift += 10)
  {
    std::vector<Index> start(1025, 0);
    for(Index v : order)
      ++start[((code[v] >> shift) & 1023) + 1];
    for(std::size_t b = 1; b < start.size(); ++b)
      start[b] += start[b - 1];
    for(Index v : order)
      next[start[(code[v] >> shift) & 1023]++] = v;
    order.swap(next);
  }
  std::vector<Index> new_of_old(nv);
  for(std::size_t n = 0; n < nv; ++n)
    new_of_old[order[n]] = Index(n);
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

// The vertices of `list` (no repeats) renumbered, in increasing order: linear, no sort.
inline void in_new_order(std::vector<Ring_complex::Index>& list, const std::vector<Ring_complex::Index>& new_of_old)
{
  std::vector<std::uint8_t> in(new_of_old.size(), 0);
  for(Ring_complex::Index v : list)
    in[new_of_old[v]] = 1;
  std::vector<Ring_complex::Index> sorted;
  sorted.reserve(list.size());  // exactly: the list lives as long as the engine
  for(std::size_t n = 0; n < in.size(); ++n)
    if(in[n])
      sorted.push_back(Ring_complex::Index(n));
  list.swap(sorted);
}

// The triangles renumbered, by their smallest new vertex (a counting sort).
inline void sort_by_first_vertex(std::vector<std::array<Ring_complex::Index, 3> >& triangles,
                                 const std::vector<Ring_complex::Index>& new_of_old)
{
  typedef Ring_complex::Index Index;
  std::vector<Index> start(new_of_old.size() + 1, 0);
  for(std::array<Index, 3>& t : triangles)
  {
    for(Index& v : t)
      v = new_of_old[v];
    ++start[*std::min_element(t.begin(), t.end()) + 1];
  }
  for(std::size_t n = 1; n < start.size(); ++n)
    start[n] += start[n - 1];
  std::vector<std::array<Index, 3> > sorted(triangles.size());
  for(const std::array<Index, 3>& t : triangles)
    sorted[start[*std::min_element(t.begin(), t.end())]++] = t;
  triangles.swap(sorted);
}

/// Vertex v of `rc` becomes vertex `new_of_old[v]`. Each ring keeps its
/// rotation, so every per-vertex quantity is computed as before, bit for bit;
/// the lists of vertices are sorted, so that sweeps walk the memory in order.
inline void renumber(Ring_complex& rc, std::vector<Ring_complex::Index> new_of_old)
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
  if(!rc.rigidity.empty())
    permute(rc.rigidity, new_of_old);
  for(Index& v : rc.slot_vertex)
    v = new_of_old[v];
  in_new_order(rc.surface_moving, new_of_old);
  in_new_order(rc.surface_neighbours, new_of_old);
  sort_by_first_vertex(rc.triangles, new_of_old);
  rc.units.renumber(std::move(new_of_old));
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_CACHE_ORDER_H
