// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What every entry on a face graph reads of its named parameters (the
// geometric traits, the vertex point map) and checks of its input.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_FACE_GRAPH_INPUT_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_FACE_GRAPH_INPUT_H

#include <CGAL/Surface_mesh_fairing/internal/throw_precondition.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/graph/graph_traits.hpp>

#include <type_traits>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// The geometric traits of `np` for a `TriangleMesh`.
template <typename TriangleMesh, typename NamedParameters>
auto geom_traits_of(const NamedParameters& np)
{
  typedef typename GetGeomTraits<std::remove_const_t<TriangleMesh>, NamedParameters>::type Geom_traits;
  return CGAL::parameters::choose_parameter<Geom_traits>(
      CGAL::parameters::get_parameter(np, CGAL::internal_np::geom_traits));
}

/// The vertex point map of `np` for `tm`: readable, and writable unless `tm` is const.
template <typename TriangleMesh, typename NamedParameters>
auto vertex_point_map_of(TriangleMesh& tm, const NamedParameters& np)
{
  const auto given = CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point);
  if constexpr(std::is_const<TriangleMesh>::value)
    return CGAL::parameters::choose_parameter(given, get_const_property_map(CGAL::vertex_point, tm));
  else
    return CGAL::parameters::choose_parameter(given, get_property_map(CGAL::vertex_point, tm));
}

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

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_FACE_GRAPH_INPUT_H
