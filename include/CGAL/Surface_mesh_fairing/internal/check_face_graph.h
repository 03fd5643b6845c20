// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What every entry on a face graph checks of its input before reading it:
// a consistent halfedge structure of triangles.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_CHECK_FACE_GRAPH_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_CHECK_FACE_GRAPH_H

#include <CGAL/Surface_mesh_fairing/internal/throw_precondition.h>

#include <CGAL/boost/graph/helpers.h>

#include <boost/graph/graph_traits.hpp>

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

/// \throws CGAL::Precondition_exception unless `tm` is a consistent triangle mesh.
template <typename TriangleMesh>
void check_triangle_mesh(const TriangleMesh& tm)
{
  if(!is_consistent_face_graph(tm))
    throw_precondition("consistent halfedge structure", "the halfedge structure of the mesh is invalid");
  if(!CGAL::is_triangle_mesh(tm))
    throw_precondition("is_triangle_mesh(tm)", "the mesh has a face that is not a triangle");
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_CHECK_FACE_GRAPH_H
