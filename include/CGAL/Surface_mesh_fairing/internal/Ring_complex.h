// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The mesh as the fairing engine sees it: positions, ordered one-rings of the
// inner vertices and boundary loops as index sequences, in flat arrays,
// extracted once from any BGL face graph.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_RING_COMPLEX_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_RING_COMPLEX_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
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
  double mean_edge_length = 0.;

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

/// Reads `tm` into a `Ring_complex`, numbering vertices in the order of
/// `vertices(tm)`. Each one-ring starts at its neighbour of smallest index, so
/// that two data structures holding the same mesh give the same arrays.
///
/// Roles: a vertex with a closed fan and no boundary edge is inner; a vertex
/// on a boundary loop of at least 3 vertices that it visits once is a curve
/// vertex; all others (isolated vertices, vertices where boundary loops
/// touch, loops of 1 or 2 edges) are fixed.
template <typename TriangleMesh, typename VertexPointMap, typename VertexConstraintMap,
          typename GeomTraits>
Ring_complex extract_ring_complex(
    const TriangleMesh& tm, VertexPointMap vpm, VertexConstraintMap vcm, const GeomTraits& gt,
    std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& vertex_of)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef Ring_complex::Index Index;

  Ring_complex rc;
  vertex_of.assign(vertices(tm).begin(), vertices(tm).end());
  const std::size_t nv = vertex_of.size();
  if(nv >= std::size_t(UINT32_MAX))
    throw std::length_error("Surface_mesh_fairing: more than 2^32 - 1 vertices");

  typedef CGAL::dynamic_vertex_property_t<Index> Vertex_index_tag;
  auto vid = get(Vertex_index_tag(), const_cast<TriangleMesh&>(tm));
  rc.x.resize(nv);
  rc.is_inner.assign(nv, 0);
  typename GeomTraits::Compute_x_3 x_3 = gt.compute_x_3_object();
  typename GeomTraits::Compute_y_3 y_3 = gt.compute_y_3_object();
  typename GeomTraits::Compute_z_3 z_3 = gt.compute_z_3_object();
  for(Index i = 0; i < nv; ++i)
  {
    put(vid, vertex_of[i], i);
    const auto& p = get(vpm, vertex_of[i]);
    rc.x[i] = Vector_3d(CGAL::to_double(x_3(p)), CGAL::to_double(y_3(p)), CGAL::to_double(z_3(p)));
  }

  // Ordered one-rings of inner vertices.
  rc.ring_begin.assign(nv + 1, 0);
  std::vector<Index> fan;
  for(Index i = 0; i < nv; ++i)
  {
    rc.ring_begin[i] = Index(rc.ring.size());
    const vertex_descriptor v = vertex_of[i];
    const halfedge_descriptor h = halfedge(v, tm);
    if(h == GT::null_halfedge() || CGAL::is_border(v, tm))
      continue;
    fan.clear();
    for(halfedge_descriptor g : halfedges_around_target(h, tm))
      fan.push_back(get(vid, source(g, tm)));
    std::rotate(fan.begin(), std::min_element(fan.begin(), fan.end()), fan.end());
    rc.ring.insert(rc.ring.end(), fan.begin(), fan.end());
    rc.is_inner[i] = 1;
    rc.inner.push_back(i);
    if(!get(vcm, v))
      rc.inner_moving.push_back(i);
  }
  rc.ring_begin[nv] = Index(rc.ring.size());

  // Boundary loops, each walked along its border halfedges.
  std::vector<std::uint8_t> visits(nv, 0);
  auto hseen = get(CGAL::dynamic_halfedge_property_t<bool>(), const_cast<TriangleMesh&>(tm));
  for(halfedge_descriptor h : halfedges(tm))
    put(hseen, h, false);
  rc.loop_begin.push_back(0);
  for(halfedge_descriptor h : halfedges(tm))
  {
    if(!CGAL::is_border(h, tm) || get(hseen, h))
      continue;
    for(halfedge_descriptor g : halfedges_around_face(h, tm))
    {
      put(hseen, g, true);
      const Index t = get(vid, target(g, tm));
      rc.loop.push_back(t);
      if(visits[t] < 2)
        ++visits[t];
    }
    rc.loop_begin.push_back(Index(rc.loop.size()));
  }
  for(std::size_t l = 0; l + 1 < rc.loop_begin.size(); ++l)
  {
    if(rc.loop_begin[l + 1] - rc.loop_begin[l] < 3)
      continue;
    for(Index j = rc.loop_begin[l]; j < rc.loop_begin[l + 1]; ++j)
      if(visits[rc.loop[j]] == 1 && !get(vcm, vertex_of[rc.loop[j]]))
        rc.slot_moving.push_back(j);
  }

  // E_avg, the scale of relative thresholds.
  double sum = 0.;
  std::size_t ne = 0;
  for(auto e : edges(tm))
  {
    const halfedge_descriptor h = halfedge(e, tm);
    sum += (rc.x[get(vid, target(h, tm))] - rc.x[get(vid, source(h, tm))]).norm();
    ++ne;
  }
  rc.mean_edge_length = ne == 0 ? 0. : sum / double(ne);
  return rc;
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_RING_COMPLEX_H
