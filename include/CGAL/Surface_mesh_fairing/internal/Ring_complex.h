// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The mesh as the fairing engine sees it: positions, ordered one-rings of the
// inner vertices and boundary loops as index sequences, in flat arrays.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_RING_COMPLEX_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_RING_COMPLEX_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// Flat arrays of everything an iteration reads besides the traits.
struct Ring_complex
{
  typedef std::uint32_t Index;

  std::vector<Vector_3d> x;        // positions, by vertex index
  std::vector<Index> ring_begin;   // size nv+1; ring of v = ring[ring_begin[v], ring_begin[v+1])
  std::vector<Index> ring;         // ordered one-rings of inner vertices, empty for the others
  std::vector<Index> inner;        // inner vertices: closed one-ring, on no boundary edge
  std::vector<Index> inner_moving; // inner vertices that are not constrained
  std::vector<Index> loop_begin;   // size loops+1; loop l = loop[loop_begin[l], loop_begin[l+1])
  std::vector<Index> loop;         // boundary loops as vertex sequences (slots)
  std::vector<Index> slot_moving;  // slots whose vertex moves with its loop
  std::vector<std::uint8_t> is_inner;
  std::vector<std::array<Index, 3> > triangles;  // for the flip test
  std::vector<std::uint8_t> moved;  // set by the engine: the vertex was moved at least once
  double mean_edge_length = 0.;     // E_avg, engine units
  double scale = 1.;                // a power of two: mesh units = scale * engine units

  std::size_t number_of_vertices() const { return x.size(); }
  std::size_t number_of_loops() const { return loop_begin.size() - 1; }

  Ring ring_of(Index v, const std::vector<Vector_3d>& points) const
  {
    return Ring(points.data(), ring.data() + ring_begin[v], ring_begin[v + 1] - ring_begin[v]);
  }

  // The loop neighbours of slot j.
  Index prev_slot(Index j, Index l) const { return j == loop_begin[l] ? loop_begin[l + 1] - 1 : j - 1; }
  Index next_slot(Index j, Index l) const { return j + 1 == loop_begin[l + 1] ? loop_begin[l] : j + 1; }
};

/// Sorts the vertices by role, once positions, one-rings and loops are in:
/// inner vertices move by Alg. 2 unless constrained; a loop slot moves by
/// Alg. 1 if its loop has at least 3 vertices, its vertex is visited once by
/// all loops together and is not constrained. Every other vertex is fixed
/// (isolated vertices, vertices where loops touch, loops of 1 or 2 edges).
inline void assign_roles(Ring_complex& rc, const std::vector<std::uint8_t>& constrained)
{
  typedef Ring_complex::Index Index;
  const std::size_t nv = rc.number_of_vertices();
  rc.inner.clear();
  rc.inner_moving.clear();
  rc.slot_moving.clear();
  for(Index v = 0; v < nv; ++v)
    if(rc.is_inner[v])
    {
      rc.inner.push_back(v);
      if(!constrained[v])
        rc.inner_moving.push_back(v);
    }
  std::vector<std::uint8_t> visits(nv, 0);
  for(Index v : rc.loop)
    if(visits[v] < 2)
      ++visits[v];
  for(std::size_t l = 0; l < rc.number_of_loops(); ++l)
  {
    if(rc.loop_begin[l + 1] - rc.loop_begin[l] < 3)
      continue;
    for(Index j = rc.loop_begin[l]; j < rc.loop_begin[l + 1]; ++j)
      if(visits[rc.loop[j]] == 1 && !constrained[rc.loop[j]])
        rc.slot_moving.push_back(j);
  }
}

/// Scales the positions by a power of two, which is exact, so that the
/// largest finite |coordinate| lies in [0.5, 1): curvatures (1/length),
/// B (length^2) and its determinant (length^6) then neither overflow nor
/// underflow, whatever the units of the mesh.
inline void normalize_positions(Ring_complex& rc)
{
  double largest = 0.;
  for(const Vector_3d& p : rc.x)
    for(int c = 0; c < 3; ++c)
      if(std::isfinite(p[c]))
        largest = std::max(largest, std::abs(p[c]));
  int exponent = 0;
  if(largest > 0.)
    std::frexp(largest, &exponent);
  exponent = std::min(exponent, std::numeric_limits<double>::max_exponent - 1);  // 2^1024 is inf
  rc.scale = std::ldexp(1., exponent);
  for(Vector_3d& p : rc.x)
    for(int c = 0; c < 3; ++c)
      p[c] = std::ldexp(p[c], -exponent);
  rc.moved.assign(rc.x.size(), 0);
}

/// Back to mesh units.
inline void restore_positions(Ring_complex& rc)
{
  for(Vector_3d& p : rc.x)
    p *= rc.scale;
}

/// Rotates a cyclic sequence to start at its smallest element, so that two
/// data structures holding the same mesh give the same arrays.
inline void canonical_rotation(std::vector<Ring_complex::Index>& cycle)
{
  std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_RING_COMPLEX_H
