// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// From the edges Alg. 1 fairs (boundary, features, a faired region border)
// and the vertices allowed to move, the roles of all vertices and the curves
// as slot sequences. Shared by every entry, so that a mesh, a soup and a
// polyline are cut into curves by the same rules.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_ASSIGN_ROLES_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_ASSIGN_ROLES_H

#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/vertex_incidence.h>

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

typedef std::pair<Ring_complex::Index, Ring_complex::Index> Curve_edge;

/// The curve edges around each vertex, as a CSR adjacency over sorted, unique edges.
class Curve_graph
{
public:
  typedef Ring_complex::Index Index;

  Curve_graph(std::vector<Curve_edge> edges, std::size_t nv) : edges_(sorted_unique(std::move(edges))), at_(edges_, nv) {}

  std::size_t number_of_edges() const { return edges_.size(); }
  Index valence(Index v) const { return at_.count(v); }
  /// The `i`-th curve edge at `v`.
  Index edge(Index v, Index i) const { return at_.incident[at_.first[v] + i]; }
  Index other(Index e, Index v) const { return edges_[e].first == v ? edges_[e].second : edges_[e].first; }

private:
  // The edges as (smaller, larger), sorted, without repeats or loops.
  static std::vector<Curve_edge> sorted_unique(std::vector<Curve_edge> edges)
  {
    for(Curve_edge& e : edges)
      if(e.first > e.second)
        std::swap(e.first, e.second);
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    edges.erase(std::remove_if(edges.begin(), edges.end(), [](const Curve_edge& e) { return e.first == e.second; }),
                edges.end());
    return edges;
  }

  std::vector<Curve_edge> edges_;
  Vertex_incidence at_;
};

/// A vertex where curves end: one edge (an end), or three or more (a corner,
/// where a feature meets a boundary, or where boundary loops touch).
inline bool is_corner(const Curve_graph& g, Ring_complex::Index v) { return g.valence(v) != 0 && g.valence(v) != 2; }

/// Walks the curve from vertex `v` along edge `e` until a corner (an open
/// curve, which may end at the corner it started from), or back to the start
/// (a closed curve); appends its vertices, both ends of an open one, to `slots`.
inline void walk_curve(const Curve_graph& g, Ring_complex::Index v, Ring_complex::Index e,
                       std::vector<std::uint8_t>& walked, std::vector<Ring_complex::Index>& slots)
{
  const Ring_complex::Index start = v;
  slots.push_back(v);
  for(;;)
  {
    walked[e] = 1;
    v = g.other(e, v);
    if(is_corner(g, v))
    {
      slots.push_back(v);
      return;
    }
    if(v == start)
      return;
    slots.push_back(v);
    e = g.edge(v, 0) == e ? g.edge(v, 1) : g.edge(v, 0);  // a vertex on a curve has two edges
  }
}

/// Appends one curve of `slots` (open: its first and last slots are its fixed
/// ends) with its neighbour slots, and which slots move and are estimated.
inline void add_curve(Ring_complex& rc, const std::vector<Ring_complex::Index>& slots, bool closed,
                      const std::vector<std::uint8_t>& movable)
{
  typedef Ring_complex::Index Index;
  const Index first = Index(rc.slot_vertex.size()), n = Index(slots.size());
  const bool fairable = n >= 3;  // a closed curve of 1 or 2 edges has no shape, an open one of 1 edge no inner slot
  for(Index i = 0; i < n; ++i)
  {
    const Index j = first + i;
    const bool end = !closed && (i == 0 || i + 1 == n);
    rc.slot_vertex.push_back(slots[i]);
    rc.slot_prev.push_back(end ? j : (i == 0 ? first + n - 1 : j - 1));
    rc.slot_next.push_back(end ? j : (i + 1 == n ? first : j + 1));
    rc.slot_is_end.push_back(end ? 1 : 0);
    if(!fairable || end)
      continue;
    rc.slot_estimated.push_back(j);
    if(movable[slots[i]])
      rc.slot_moving.push_back(j);
  }
  rc.curve_begin.push_back(Index(rc.slot_vertex.size()));
}

/// Adds the given closed loops, then cuts the curve edges into curves: open
/// ones between corners first, then the closed ones that are left. A vertex
/// on two curves (where loops touch) never moves.
inline void build_curves(Ring_complex& rc, const std::vector<std::vector<Ring_complex::Index> >& loops,
                         const Curve_graph& g, std::vector<std::uint8_t> movable)
{
  typedef Ring_complex::Index Index;
  const Index nv = Index(rc.number_of_vertices());
  std::vector<std::uint8_t> visits(nv, 0);
  for(Index v = 0; v < nv; ++v)
    visits[v] = g.valence(v) > 0 ? 1 : 0;
  for(const std::vector<Index>& loop : loops)
    for(Index v : loop)
      visits[v] = visits[v] < 2 ? visits[v] + 1 : 2;
  rc.number_of_corners = 0;
  for(Index v = 0; v < nv; ++v)
    if(visits[v] == 2 || is_corner(g, v))
    {
      movable[v] = 0;
      ++rc.number_of_corners;
    }
  rc.curve_begin.assign(1, 0);
  for(const std::vector<Index>& loop : loops)
    add_curve(rc, loop, true, movable);
  std::vector<std::uint8_t> walked(g.number_of_edges(), 0);
  std::vector<Index> slots;
  for(Index v = 0; v < nv; ++v)
  {
    if(!is_corner(g, v))
      continue;
    for(Index i = 0; i < g.valence(v); ++i)
      if(!walked[g.edge(v, i)])
      {
        slots.clear();
        walk_curve(g, v, g.edge(v, i), walked, slots);
        add_curve(rc, slots, false, movable);
      }
  }
  for(Index v = 0; v < nv; ++v)
    for(Index i = 0; i < g.valence(v); ++i)
      if(!walked[g.edge(v, i)])
      {
        slots.clear();
        walk_curve(g, v, g.edge(v, i), walked, slots);
        add_curve(rc, slots, true, movable);
      }
}

/// Surface vertices: a closed fan and no curve edge. Those that may move are
/// faired by Alg. 2; the curvature of those they read is estimated too (the
/// neighbours: those of them that do not move).
inline void assign_surface(Ring_complex& rc, const Curve_graph& g, const std::vector<std::uint8_t>& movable)
{
  typedef Ring_complex::Index Index;
  const Index nv = Index(rc.number_of_vertices());
  rc.on_surface.assign(nv, 0);
  for(Index v = 0; v < nv; ++v)
    rc.on_surface[v] = rc.has_ring[v] && g.valence(v) == 0;
  std::vector<std::uint8_t> estimated(nv, 0);
  rc.surface_moving.clear();
  for(Index v = 0; v < nv; ++v)
  {
    if(!rc.on_surface[v] || !movable[v])
      continue;
    rc.surface_moving.push_back(v);
    for(Index k = rc.ring_begin[v]; k < rc.ring_begin[v + 1]; ++k)
      estimated[rc.ring[k]] |= rc.on_surface[rc.ring[k]];
  }
  for(Index v : rc.surface_moving)
    estimated[v] = 0;
  rc.surface_neighbours.clear();
  for(Index v = 0; v < nv; ++v)
    if(estimated[v])
      rc.surface_neighbours.push_back(v);
}

/// Closed curves of fewer vertices are held by `preserve_curve_area`: a
/// regular triangle or square is at or beyond the curvature peak of step 4,
/// whose root on the ascending branch sends its vertices to its centre.
constexpr std::size_t smallest_faired_closed_curve = 5;

/// Takes the slots of closed curves of fewer than `smallest_faired_closed_curve`
/// vertices out of the moving ones.
inline void hold_small_closed_curves(Ring_complex& rc)
{
  auto small = [&](Ring_complex::Index j) {
    const auto c = std::upper_bound(rc.curve_begin.begin(), rc.curve_begin.end(), j) - rc.curve_begin.begin() - 1;
    return !rc.slot_is_end[rc.curve_begin[c]] &&
           rc.curve_begin[c + 1] - rc.curve_begin[c] < smallest_faired_closed_curve;
  };
  rc.slot_moving.erase(std::remove_if(rc.slot_moving.begin(), rc.slot_moving.end(), small), rc.slot_moving.end());
}

/// Assigns the roles of every vertex of `rc`, whose positions and rings are
/// in, from the curves Alg. 1 fairs (closed `loops` given as vertex cycles,
/// and `curve_edges` to be cut into curves) and the vertices allowed to move;
/// keeps the faces of `faces` that have a moving vertex for the flip test,
/// in `faces`' own memory.
inline void assign_roles(Ring_complex& rc, const std::vector<std::vector<Ring_complex::Index> >& loops,
                         std::vector<Curve_edge> curve_edges, const std::vector<std::uint8_t>& movable,
                         std::vector<std::array<Ring_complex::Index, 3> > faces)
{
  const Curve_graph g(std::move(curve_edges), rc.number_of_vertices());
  build_curves(rc, loops, g, movable);
  assign_surface(rc, g, movable);  // the vertices of `loops` are on a boundary: they have no ring
  std::vector<std::uint8_t> moving(rc.number_of_vertices(), 0);
  for(Ring_complex::Index v : rc.surface_moving)
    moving[v] = 1;
  for(Ring_complex::Index j : rc.slot_moving)
    moving[rc.slot_vertex[j]] = 1;
  faces.erase(std::remove_if(faces.begin(), faces.end(),
                             [&](const std::array<Ring_complex::Index, 3>& f) {
                               return !moving[f[0]] && !moving[f[1]] && !moving[f[2]];
                             }),
              faces.end());
  rc.triangles = std::move(faces);
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_ASSIGN_ROLES_H
