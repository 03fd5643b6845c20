// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The elements (edges, triangles) around each vertex, as a compressed
// adjacency: the one CSR construction of the extraction.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_VERTEX_INCIDENCE_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_VERTEX_INCIDENCE_H

#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>

#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// The elements incident to each vertex `v`: `incident[first[v]]` to
/// `incident[first[v + 1] - 1]`, in increasing order.
struct Vertex_incidence
{
  typedef Ring_complex::Index Index;
  std::vector<Index> first, incident;

  Vertex_incidence() = default;

  /// `elements[i]` is an edge (a pair of indices) or a triangle (three indices) of the `nv` vertices.
  template <typename Element>
  Vertex_incidence(const std::vector<Element>& elements, std::size_t nv) : first(nv + 1, 0)
  {
    for(const Element& t : elements)
      for_each_vertex(t, [&](Index v) { ++first[v + 1]; });
    for(std::size_t v = 0; v < nv; ++v)
      first[v + 1] += first[v];
    incident.resize(first[nv]);
    std::vector<Index> fill(first.begin(), first.end() - 1);
    for(Index i = 0; i < elements.size(); ++i)
      for_each_vertex(elements[i], [&](Index v) { incident[fill[v]++] = i; });
  }

  Index count(Index v) const { return first[v + 1] - first[v]; }

private:
  template <typename F>
  static void for_each_vertex(const std::pair<Index, Index>& e, const F& f)
  {
    f(e.first);
    f(e.second);
  }
  template <typename Triangle, typename F>
  static void for_each_vertex(const Triangle& t, const F& f)
  {
    for(Index v : t)
      f(v);
  }
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_VERTEX_INCIDENCE_H
