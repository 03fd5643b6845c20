// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A Ring_complex from a triangle soup. Unlike a halfedge structure, a soup
// needs no orientation: each one-ring is ordered by walking the link of its
// vertex, so non-orientable surfaces (Moebius strip, Klein bottle) work.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_EXTRACT_FROM_SOUP_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_EXTRACT_FROM_SOUP_H

#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/assign_roles.h>
#include <CGAL/Surface_mesh_fairing/internal/point_conversion.h>
#include <CGAL/Surface_mesh_fairing/internal/rigidity.h>
#include <CGAL/Surface_mesh_fairing/internal/throw_precondition.h>

#include <boost/range/irange.hpp>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// The edges of a soup, each with the number of triangles on it.
struct Soup_edges
{
  typedef Ring_complex::Index Index;
  std::vector<std::pair<Index, Index> > edge;  // (smaller, larger), sorted, unique
  std::vector<std::uint32_t> count;

  explicit Soup_edges(const std::vector<std::array<Index, 3> >& triangles)
  {
    std::vector<std::pair<Index, Index> > all;
    all.reserve(3 * triangles.size());
    for(const auto& t : triangles)
      for(int i = 0; i < 3; ++i)
        all.push_back(std::minmax(t[i], t[(i + 1) % 3]));
    std::sort(all.begin(), all.end());
    for(std::size_t i = 0; i < all.size(); ++i)
    {
      if(i == 0 || all[i] != all[i - 1])
      {
        edge.push_back(all[i]);
        count.push_back(0);
      }
      ++count.back();
    }
  }
};

/// The link of `v`, the edges opposite `v` in its triangles, walked as one
/// cycle. Returns false (and leaves `ring` partial) if it is not one cycle:
/// `v` is then on the boundary or where surface sheets meet.
inline bool ordered_link(Ring_complex::Index v, const std::vector<std::array<Ring_complex::Index, 3> >& triangles,
                         const std::vector<Ring_complex::Index>& incident,
                         std::vector<Ring_complex::Index>& ring)
{
  typedef Ring_complex::Index Index;
  std::vector<std::pair<Index, Index> > link;
  for(Index t : incident)
  {
    const auto& f = triangles[t];
    const int i = f[0] == v ? 0 : f[1] == v ? 1 : 2;
    link.push_back(std::make_pair(f[(i + 1) % 3], f[(i + 2) % 3]));
  }
  ring.clear();
  if(link.size() < 3)
    return false;
  std::vector<std::uint8_t> used(link.size(), 0);
  ring.push_back(link[0].first);
  Index current = link[0].second;
  used[0] = 1;
  while(current != ring.front())
  {
    ring.push_back(current);
    std::size_t next = link.size();
    for(std::size_t e = 0; e < link.size() && next == link.size(); ++e)
      if(!used[e] && (link[e].first == current || link[e].second == current))
        next = e;
    if(next == link.size())
      return false;  // an open path: a boundary vertex
    used[next] = 1;
    current = link[next].first == current ? link[next].second : link[next].first;
  }
  return ring.size() == link.size();  // one cycle through every link edge
}

/// The number of connected components of the boundary edges.
inline std::size_t number_of_boundary_components(const Soup_edges& edges, std::size_t nv)
{
  std::vector<Ring_complex::Index> root(nv);
  for(std::size_t v = 0; v < nv; ++v)
    root[v] = Ring_complex::Index(v);
  auto find = [&](Ring_complex::Index v) {
    while(root[v] != v)
      v = root[v] = root[root[v]];
    return v;
  };
  std::size_t components = 0;
  std::vector<std::uint8_t> on_boundary(nv, 0);
  for(std::size_t e = 0; e < edges.edge.size(); ++e)
  {
    if(edges.count[e] != 1)
      continue;
    for(Ring_complex::Index v : {edges.edge[e].first, edges.edge[e].second})
      if(!on_boundary[v])
      {
        on_boundary[v] = 1;
        ++components;
      }
    const Ring_complex::Index a = find(edges.edge[e].first), b = find(edges.edge[e].second);
    if(a != b)
    {
      root[a] = b;
      --components;
    }
  }
  return components;
}

/// Reads a soup (positions already converted) into a `Ring_complex`. The
/// curves are the chains of edges on one triangle and the feature edges
/// (`feature[e]` for `edges.edge[e]`).
/// \pre every triangle has three distinct valid indices, no edge is on more
/// than 2 triangles; `edges` are the soup's.
inline Ring_complex ring_complex_from_soup(std::vector<Vector_3d> points,
                                           const std::vector<std::array<Ring_complex::Index, 3> >& triangles,
                                           const Soup_edges& edges, const std::vector<std::uint8_t>& feature,
                                           const std::vector<std::uint8_t>& constrained)
{
  typedef Ring_complex::Index Index;
  Ring_complex rc;
  rc.x = std::move(points);
  rc.units.normalize(rc.x);
  const std::size_t nv = rc.x.size();

  const Vertex_incidence at(triangles, nv);

  rc.ring_begin.assign(nv + 1, 0);
  rc.ring.reserve(3 * triangles.size());  // at most: no reallocation
  rc.has_ring.assign(nv, 0);
  std::vector<std::uint8_t> movable(nv, 0);
  std::vector<Index> ring, around;
  for(Index v = 0; v < nv; ++v)
  {
    rc.ring_begin[v] = Index(rc.ring.size());
    movable[v] = at.count(v) > 0 && !constrained[v];
    around.assign(at.incident.begin() + at.first[v], at.incident.begin() + at.first[v + 1]);
    if(!ordered_link(v, triangles, around, ring))
      continue;
    canonical_rotation(ring);
    rc.ring.insert(rc.ring.end(), ring.begin(), ring.end());
    rc.has_ring[v] = 1;
  }
  rc.ring_begin[nv] = Index(rc.ring.size());

  std::vector<Curve_edge> curve_edges;
  Mean_edge_length mean;
  for(std::size_t e = 0; e < edges.edge.size(); ++e)
  {
    mean.add(rc.x[edges.edge[e].first], rc.x[edges.edge[e].second]);
    if(edges.count[e] == 1 || feature[e])
      curve_edges.push_back(edges.edge[e]);
  }
  rc.mean_edge_length = mean.value();
  rc.number_of_boundary_loops = number_of_boundary_components(edges, nv);
  assign_roles(rc, {}, std::move(curve_edges), movable, triangles);
  return rc;
}

/// The triangles of a soup as index triples.
/// \throws CGAL::Precondition_exception for a triangle without three distinct valid indices
template <typename TriangleRange>
std::vector<std::array<Ring_complex::Index, 3> > soup_triangles(const TriangleRange& triangles, std::size_t nv)
{
  std::vector<std::array<Ring_complex::Index, 3> > faces;
  for(const auto& t : triangles)
  {
    std::array<Ring_complex::Index, 3> f;
    std::size_t k = 0;
    for(const auto& i : t)
    {
      if(k == 3 || std::size_t(i) >= nv)
        throw_precondition("valid triangle", "a triangle has more than 3 or invalid indices");
      f[k++] = Ring_complex::Index(i);
    }
    if(k != 3 || f[0] == f[1] || f[1] == f[2] || f[0] == f[2])
      throw_precondition("valid triangle", "a triangle needs three distinct indices");
    faces.push_back(f);
  }
  return faces;
}

/// Reads the soup of `points` and `triangles` as `input` (an `Indexed_input`, read_named_parameters.h) says.
/// \throws CGAL::Precondition_exception for a rigidity out of [0, 1], a bad triangle, or an edge on more
/// than two triangles
template <typename PointRange, typename TriangleRange, typename Input>
Ring_complex read_triangle_soup(const PointRange& points, const TriangleRange& triangles, const Input& input)
{
  const std::size_t nv = points.size();
  std::vector<double> rigidity = rigidity_values(input.vertex_rigidity, boost::irange(std::size_t(0), nv));
  std::vector<Vector_3d> x(nv);
  std::vector<std::uint8_t> constrained(nv);
  for(std::size_t i = 0; i < nv; ++i)
  {
    x[i] = to_vector_3d(points[i]);
    constrained[i] = get(input.vertex_is_constrained, i) || is_rigid(rigidity, i) ? 1 : 0;
  }
  const std::vector<std::array<Ring_complex::Index, 3> > faces = soup_triangles(triangles, nv);
  const Soup_edges edges(faces);
  for(std::uint32_t c : edges.count)
    if(c > 2)
      throw_precondition("manifold edges", "an edge is shared by more than two triangles");
  std::vector<std::uint8_t> feature(edges.edge.size());
  for(std::size_t e = 0; e < edges.edge.size(); ++e)
    feature[e] =
        edges.count[e] == 2 && get(input.edge_is_feature, std::pair<std::size_t, std::size_t>(edges.edge[e])) ? 1 : 0;
  Ring_complex rc = ring_complex_from_soup(std::move(x), faces, edges, feature, constrained);
  rc.rigidity = std::move(rigidity);
  return rc;
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_EXTRACT_FROM_SOUP_H
