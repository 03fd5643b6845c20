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
#include <CGAL/Surface_mesh_fairing/internal/read_rigidity.h>

#include <CGAL/property_map.h>

#include <boost/range/irange.hpp>

#include <array>
#include <utility>
#include <vector>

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
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef internal::Ring_complex::Index Index;
  typedef typename std::iterator_traits<typename PointRange::iterator>::value_type Point;

  const std::size_t nv = points.size();
  const auto vcm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_is_constrained),
                                    CGAL::Static_boolean_property_map<std::size_t, false>());
  std::vector<double> rigidity = internal::read_rigidity(np, boost::irange(std::size_t(0), nv));
  std::vector<Vector_3d> x(nv);
  std::vector<std::uint8_t> constrained(nv);
  for(std::size_t i = 0; i < nv; ++i)
  {
    x[i] = internal::to_vector_3d(points[i]);
    constrained[i] = get(vcm, i) || internal::is_rigid(rigidity, i) ? 1 : 0;
  }
  std::vector<std::array<Index, 3> > faces;
  for(const auto& t : triangles)
  {
    std::array<Index, 3> f;
    std::size_t k = 0;
    for(const auto& i : t)
    {
      if(k == 3 || std::size_t(i) >= nv)
        internal::throw_precondition("valid triangle", "a triangle has more than 3 or invalid indices");
      f[k++] = Index(i);
    }
    if(k != 3 || f[0] == f[1] || f[1] == f[2] || f[0] == f[2])
      internal::throw_precondition("valid triangle", "a triangle needs three distinct indices");
    faces.push_back(f);
  }
  const internal::Soup_edges edges(faces);
  for(std::uint32_t c : edges.count)
    if(c > 2)
      internal::throw_precondition("manifold edges", "an edge is shared by more than two triangles");

  const auto ecm = choose_parameter(get_parameter(np, CGAL::internal_np::edge_is_constrained),
                                    CGAL::Static_boolean_property_map<std::pair<std::size_t, std::size_t>, false>());
  std::vector<std::uint8_t> feature(edges.edge.size());
  for(std::size_t e = 0; e < edges.edge.size(); ++e)
    feature[e] = edges.count[e] == 2 && get(ecm, std::pair<std::size_t, std::size_t>(edges.edge[e])) ? 1 : 0;
  internal::Ring_complex rc = internal::ring_complex_from_soup(std::move(x), faces, edges, feature, constrained);
  rc.rigidity = std::move(rigidity);
  const Fairing_statistics stats = internal::fair_ring_complex<ConcurrencyTag>(rc, np);
  internal::write_back_moved<Point>(rc, [&](std::size_t i, const Point& p) { points[i] = p; });
  return stats;
}

} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_FAIR_TRIANGLE_SOUP_H
