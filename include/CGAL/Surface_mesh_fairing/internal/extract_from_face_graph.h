// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A Ring_complex from any BGL face graph: read once, through the vertex
// point map, with the fans and border cycles of the halfedge structure.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_EXTRACT_FROM_FACE_GRAPH_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_EXTRACT_FROM_FACE_GRAPH_H

#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/throw_precondition.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// The halfedge structure is consistent: next/prev/opposite are inverse,
/// targets and faces agree along next, every vertex's halfedge points to it.
/// Unlike `CGAL::is_valid_polygon_mesh()`, isolated vertices are allowed:
/// they are degenerate input the fairing leaves in place, not an error.
template <typename TriangleMesh>
bool is_consistent_face_graph(const TriangleMesh& tm)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  for(typename GT::halfedge_descriptor h : halfedges(tm))
    if(next(prev(h, tm), tm) != h || opposite(opposite(h, tm), tm) != h || opposite(h, tm) == h ||
       target(h, tm) != source(next(h, tm), tm) || face(h, tm) != face(next(h, tm), tm) ||
       target(opposite(h, tm), tm) != source(h, tm))
      return false;
  for(typename GT::vertex_descriptor v : vertices(tm))
    if(halfedge(v, tm) != GT::null_halfedge() && target(halfedge(v, tm), tm) != v)
      return false;
  for(typename GT::face_descriptor f : faces(tm))
    if(halfedge(f, tm) == GT::null_halfedge() || face(halfedge(f, tm), tm) != f)
      return false;
  return true;
}

template <typename Point, typename GeomTraits>
Vector_3d to_vector(const Point& p, const GeomTraits& gt)
{
  return Vector_3d(CGAL::to_double(gt.compute_x_3_object()(p)), CGAL::to_double(gt.compute_y_3_object()(p)),
                   CGAL::to_double(gt.compute_z_3_object()(p)));
}

/// Reads `tm` into a `Ring_complex`, numbering vertices in the order of
/// `vertices(tm)` (kept in `vertex_of`). A vertex with a closed fan and no
/// boundary edge is inner; border cycles are the boundary loops.
template <typename TriangleMesh, typename VertexPointMap, typename VertexConstraintMap,
          typename GeomTraits>
Ring_complex extract_ring_complex(
    const TriangleMesh& tm, VertexPointMap vpm, VertexConstraintMap vcm, const GeomTraits& gt,
    std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& vertex_of)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef Ring_complex::Index Index;

  Ring_complex rc;
  vertex_of.assign(vertices(tm).begin(), vertices(tm).end());
  const std::size_t nv = vertex_of.size();
  if(nv >= std::size_t(UINT32_MAX))
    throw std::length_error("Surface_mesh_fairing: more than 2^32 - 1 vertices");

  // Dynamic maps are scratch space: they do not change the mesh's data.
  TriangleMesh& scratch = const_cast<TriangleMesh&>(tm);
  auto vid = get(CGAL::dynamic_vertex_property_t<Index>(), scratch);
  std::vector<std::uint8_t> constrained(nv);
  rc.x.resize(nv);
  for(Index i = 0; i < nv; ++i)
  {
    put(vid, vertex_of[i], i);
    rc.x[i] = to_vector(get(vpm, vertex_of[i]), gt);
    constrained[i] = get(vcm, vertex_of[i]) ? 1 : 0;
  }
  normalize_positions(rc);

  rc.ring_begin.assign(nv + 1, 0);
  rc.is_inner.assign(nv, 0);
  std::vector<Index> fan;
  for(Index i = 0; i < nv; ++i)
  {
    rc.ring_begin[i] = Index(rc.ring.size());
    const halfedge_descriptor h = halfedge(vertex_of[i], tm);
    if(h == GT::null_halfedge() || CGAL::is_border(vertex_of[i], tm))
      continue;
    fan.clear();
    for(halfedge_descriptor g : halfedges_around_target(h, tm))
      fan.push_back(get(vid, source(g, tm)));
    canonical_rotation(fan);
    rc.ring.insert(rc.ring.end(), fan.begin(), fan.end());
    rc.is_inner[i] = 1;
  }
  rc.ring_begin[nv] = Index(rc.ring.size());

  auto walked = get(CGAL::dynamic_halfedge_property_t<bool>(), scratch);
  for(halfedge_descriptor h : halfedges(tm))
    put(walked, h, false);
  rc.loop_begin.assign(1, 0);
  for(halfedge_descriptor h : halfedges(tm))
  {
    if(!CGAL::is_border(h, tm) || get(walked, h))
      continue;
    for(halfedge_descriptor g : halfedges_around_face(h, tm))
    {
      put(walked, g, true);
      rc.loop.push_back(get(vid, target(g, tm)));
    }
    rc.loop_begin.push_back(Index(rc.loop.size()));
  }

  rc.triangles.reserve(num_faces(tm));
  for(auto f : faces(tm))
  {
    std::array<Index, 3> t;
    std::size_t k = 0;
    for(auto v : vertices_around_face(halfedge(f, tm), tm))
      t[k++] = get(vid, v);
    rc.triangles.push_back(t);
  }

  double sum = 0.;
  for(auto e : edges(tm))
    sum += (rc.x[get(vid, target(e, tm))] - rc.x[get(vid, source(e, tm))]).norm();
  rc.mean_edge_length = num_edges(tm) == 0 ? 0. : sum / double(num_edges(tm));

  assign_roles(rc, constrained);
  return rc;
}

/// Checks `tm` and reads it through the vertex point map, geometric traits
/// and constrained vertices of `np`.
/// \throws CGAL::Precondition_exception for an inconsistent halfedge
/// structure or a face that is not a triangle.
template <typename TriangleMesh, typename NamedParameters>
Ring_complex read_face_graph(const TriangleMesh& tm, const NamedParameters& np,
                             std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& vertex_of)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const auto vcm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_is_constrained),
                                    CGAL::Static_boolean_property_map<vertex_descriptor, false>());
  if(!is_consistent_face_graph(tm))
    throw_precondition("consistent halfedge structure", "the halfedge structure of the mesh is invalid");
  if(!CGAL::is_triangle_mesh(tm))
    throw_precondition("is_triangle_mesh(tm)", "the mesh has a face that is not a triangle");
  return extract_ring_complex(tm, vpm, vcm, gt, vertex_of);
}

/// Writes the positions of `rc` (in mesh units) through the vertex point map
/// of `np`, only for the vertices the engine moved, so that the others keep
/// their exact input value.
template <typename TriangleMesh, typename NamedParameters>
void write_back(const Ring_complex& rc,
                const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& vertex_of,
                TriangleMesh& tm, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_property_map(CGAL::vertex_point, tm));
  const auto construct_point = gt.construct_point_3_object();
  for(std::size_t i = 0; i < vertex_of.size(); ++i)
    if(rc.moved[i])
      put(vpm, vertex_of[i], construct_point(rc.x[i][0], rc.x[i][1], rc.x[i][2]));
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_EXTRACT_FROM_FACE_GRAPH_H
