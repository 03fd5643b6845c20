// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The mesh as the feature detector reads it: points, triangles and edges
// numbered once, each edge with its two faces, so that the filter and the
// chain rules work on plain indices whatever the face graph.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_FEATURE_MESH_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_FEATURE_MESH_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>
#include <CGAL/Surface_mesh_fairing/internal/point_conversion.h>
#include <CGAL/Surface_mesh_fairing/internal/vertex_incidence.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/range/iterator_range.hpp>

#include <array>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

struct Feature_mesh
{
  typedef Vertex_incidence::Index Index;  // 32 bits, as the engine's
  static constexpr Index none = std::numeric_limits<Index>::max();

  struct Edge
  {
    std::array<Index, 2> vertex;
    std::array<Index, 2> face;  // face[1] == none on the border
  };

  std::vector<Vector_3d> points;
  std::vector<std::array<Index, 3> > triangles;
  std::vector<Edge> edges;
  Vertex_incidence vertex_edges;  // the edges at each vertex, in increasing order
  double mean_edge_length = 0.;

  /// The edges at vertex `v`.
  boost::iterator_range<const Index*> edges_at(Index v) const
  {
    const Index* e = vertex_edges.incident.data();
    return boost::make_iterator_range(e + vertex_edges.first[v], e + vertex_edges.first[v + 1]);
  }

  bool is_border(Index e) const { return edges[e].face[1] == none; }
  /// The vertex of edge `e` other than `v`.
  Index other(Index e, Index v) const { return edges[e].vertex[0] == v ? edges[e].vertex[1] : edges[e].vertex[0]; }
};

/// Twice the area of triangle `t` at the points `x`, along its normal.
inline Vector_3d area_normal(const std::vector<Vector_3d>& x, const std::array<Feature_mesh::Index, 3>& t)
{
  return (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]);
}

/// The three edges of each face.
inline std::vector<std::array<Feature_mesh::Index, 3> > face_edges(const Feature_mesh& m)
{
  std::vector<std::array<Feature_mesh::Index, 3> > fe(m.triangles.size());
  std::vector<unsigned char> count(m.triangles.size(), 0);
  for(Feature_mesh::Index e = 0; e < m.edges.size(); ++e)
    for(Feature_mesh::Index f : m.edges[e].face)
      if(f != Feature_mesh::none)
        fe[f][count[f]++] = e;
  return fe;
}

/// Reads `tm` (a triangle mesh), numbering vertices, faces and edges in the
/// order of `vertices(tm)`, `faces(tm)` and `edges(tm)`.
template <typename TriangleMesh, typename VertexPointMap, typename GeomTraits>
Feature_mesh read_feature_mesh(const TriangleMesh& tm, VertexPointMap vpm, const GeomTraits& gt)
{
  typedef Feature_mesh::Index Index;
  Feature_mesh m;
  // Dynamic maps are scratch space: they do not change the mesh's data.
  TriangleMesh& scratch = const_cast<TriangleMesh&>(tm);
  auto vid = get(CGAL::dynamic_vertex_property_t<Index>(), scratch);
  auto fid = get(CGAL::dynamic_face_property_t<Index>(), scratch);
  for(auto v : vertices(tm))
  {
    put(vid, v, Index(m.points.size()));
    m.points.push_back(to_vector_3d(get(vpm, v), gt));
  }
  for(auto f : faces(tm))
  {
    put(fid, f, Index(m.triangles.size()));
    std::array<Index, 3> t;
    std::size_t i = 0;
    for(auto v : vertices_around_face(halfedge(f, tm), tm))
      t[i++] = get(vid, v);
    m.triangles.push_back(t);
  }
  double length = 0.;
  for(auto e : edges(tm))
  {
    const auto h = halfedge(e, tm), o = opposite(h, tm);
    Feature_mesh::Edge fe{{{get(vid, source(h, tm)), get(vid, target(h, tm))}},
                          {{Feature_mesh::none, Feature_mesh::none}}};
    if(!CGAL::is_border(h, tm))
      fe.face[0] = get(fid, face(h, tm));
    if(!CGAL::is_border(o, tm))
      fe.face[fe.face[0] == Feature_mesh::none ? 0 : 1] = get(fid, face(o, tm));
    length += (m.points[fe.vertex[0]] - m.points[fe.vertex[1]]).norm();
    m.edges.push_back(fe);
  }
  m.mean_edge_length = m.edges.empty() ? 0. : length / double(m.edges.size());
  std::vector<std::array<Index, 2> > ends(m.edges.size());
  for(std::size_t e = 0; e < ends.size(); ++e)
    ends[e] = m.edges[e].vertex;
  m.vertex_edges = Vertex_incidence(ends, m.points.size());
  return m;
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_FEATURE_MESH_H
