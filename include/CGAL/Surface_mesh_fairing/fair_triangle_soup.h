// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// fair_mesh() for a triangle soup: no halfedge structure, hence no need for
// an orientation (non-orientable surfaces are faired as they are).

#ifndef CGAL_SURFACE_MESH_FAIRING_FAIR_TRIANGLE_SOUP_H
#define CGAL_SURFACE_MESH_FAIRING_FAIR_TRIANGLE_SOUP_H

#include <CGAL/Surface_mesh_fairing/internal/extract_from_soup.h>
#include <CGAL/Surface_mesh_fairing/internal/fair_ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/point_conversion.h>
#include <CGAL/Surface_mesh_fairing/internal/read_named_parameters.h>

#include <cstddef>
#include <iterator>

namespace CGAL {
namespace Surface_mesh_fairing {

/*!
\ingroup PkgSurfaceMeshFairingRef

Fairs the surface given by `points` and `triangles` exactly as `fair_mesh()`
does, without requiring a consistent orientation: a vertex whose link (the
edges opposite it in its triangles) is one cycle is inner, and the chains of
edges on one triangle are the boundary loops. This is the entry for
non-orientable surfaces (a Möbius strip), which no halfedge structure holds.
Vertices where sheets meet stay fixed; the boundary chains between them are
faired as open curves, as where boundary loops touch on a mesh.

\tparam ConcurrencyTag as for `fair_mesh()`
\tparam PointRange a model of `Range` with random access whose value type is `%Point_3` of a \cgal Kernel
\tparam TriangleRange a model of `Range` whose value type is a range of three vertex indices
\tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

\param points the vertex positions, overwritten with the faired ones
\param triangles the triangles, as indices into `points`
\param np the named parameters of `fair_mesh()`; `vertex_is_constrained_map`
  and `vertex_rigidity_map` take the vertex index (`std::size_t`) as key, `edge_is_constrained_map` the
  edge as a `std::pair<std::size_t, std::size_t>` of vertex indices, the smaller
  first; `vertex_point_map` is not used

\returns the statistics of the call
\throws CGAL::Precondition_exception if a triangle has an index out of range
  or twice, if an edge is on more than two triangles, or on the conditions of `fair_mesh()`.
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename PointRange, typename TriangleRange,
          typename NamedParameters = parameters::Default_named_parameters>
Fairing_statistics fair_triangle_soup(PointRange& points, const TriangleRange& triangles,
                                      const NamedParameters& np = parameters::default_values())
{
  typedef typename std::iterator_traits<typename PointRange::iterator>::value_type Point;
  auto p = internal::read_indexed_parameters(np);
  internal::Ring_complex rc = internal::read_triangle_soup(points, triangles, p.input);
  internal::prepare(rc, p.settings);
  const Fairing_statistics stats = internal::run_fairing<ConcurrencyTag>(rc, p.settings, p.policies);
  internal::write_back_moved<Point>(rc, [&](std::size_t i, const Point& q) { points[i] = q; });
  return stats;
}

} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_FAIR_TRIANGLE_SOUP_H
