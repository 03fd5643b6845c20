// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The mesh as the fairing engine sees it: positions, ordered one-rings, and
// the curves that Alg. 1 fairs (boundary loops, feature curves, a region's
// border), as index sequences in flat arrays.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_RING_COMPLEX_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_RING_COMPLEX_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>
#include <CGAL/Surface_mesh_fairing/internal/Engine_units.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// Flat arrays of everything an iteration reads besides the traits.
///
/// Vertices have one of three roles. A *surface* vertex (closed one-ring, on
/// no curve) is moved by Alg. 2 and its curvature enters the \f$ \bar{H} \f$
/// of its surface neighbours. A *curve* vertex is an inner slot of one curve
/// and is moved by Alg. 1 along it; for the surface it acts as a boundary
/// (Sec. 4). Every other vertex is fixed: constrained vertices, vertices out
/// of the region, corners (ends of open curves), isolated vertices.
/// A curve is a sequence of slots, each holding a vertex; a closed curve
/// wraps around, an open one ends at two fixed slots.
struct Ring_complex
{
  typedef std::uint32_t Index;

  std::vector<Vector_3d> x;        // positions, by vertex index
  std::vector<Index> ring_begin;   // size nv+1; ring of v = ring[ring_begin[v], ring_begin[v+1])
  std::vector<Index> ring;         // ordered one-rings of the vertices with a closed fan, empty for the others
  std::vector<std::uint8_t> has_ring;    // closed fan: the ring is stored
  std::vector<std::uint8_t> on_surface;  // has_ring and on no curve: enters H_bar (Sec. 4)
  std::vector<Index> surface_moving;     // surface vertices Alg. 2 moves
  std::vector<Index> surface_neighbours; // surface vertices not moving whose curvature a moving one reads

  std::vector<Index> curve_begin;  // size curves+1; curve c = slots [curve_begin[c], curve_begin[c+1])
  std::vector<Index> slot_vertex;  // the vertex of each slot
  std::vector<Index> slot_prev, slot_next;  // neighbour slots along the curve (an end is its own)
  std::vector<std::uint8_t> slot_is_end;    // first or last slot of an open curve: no estimate
  std::vector<Index> slot_moving;           // slots Alg. 1 moves
  std::vector<Index> slot_estimated;        // slots with a curve estimate (not ends)

  std::vector<std::array<Index, 3> > triangles;  // the faces with a moving vertex, for the flip test
  std::vector<double> rigidity;     // r of vertex_rigidity_map by vertex; empty: every r is 0
  Engine_units units;               // scale, numbering and moved flags towards the mesh
  double mean_edge_length = 0.;     // E_avg, engine units
  std::size_t number_of_boundary_loops = 0;
  std::size_t number_of_corners = 0;

  std::size_t number_of_vertices() const { return x.size(); }
  std::size_t number_of_curves() const { return curve_begin.size() - 1; }

  Ring ring_of(Index v, const std::vector<Vector_3d>& points) const
  {
    return Ring(points.data(), ring.data() + ring_begin[v], ring_begin[v + 1] - ring_begin[v]);
  }
};

/// E_avg of the edges added, each from its end points: the one mean of every entry.
class Mean_edge_length
{
public:
  void add(const Vector_3d& a, const Vector_3d& b)
  {
    sum_ += (a - b).norm();
    ++count_;
  }
  double value() const { return count_ == 0 ? 0. : sum_ / double(count_); }

private:
  double sum_ = 0.;
  std::size_t count_ = 0;
};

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
