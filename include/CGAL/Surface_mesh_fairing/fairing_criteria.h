// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The paper's two criteria measured on a mesh without moving it.

#ifndef CGAL_SURFACE_MESH_FAIRING_FAIRING_CRITERIA_H
#define CGAL_SURFACE_MESH_FAIRING_FAIRING_CRITERIA_H

#include <CGAL/Surface_mesh_fairing/internal/extract_from_face_graph.h>
#include <CGAL/Surface_mesh_fairing/internal/fair_ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/read_named_parameters.h>


namespace CGAL {
namespace Surface_mesh_fairing {

/*!
\ingroup PkgSurfaceMeshFairingRef

Measures \f$ H_{avg} \f$ and \f$ U_{avg} \f$ of `tm` as `fair_mesh()` with
the same named parameters would at the start of its first iteration, without
moving anything: the values of the paper's Fig. 5, to compare a mesh before
and after fairing.

\tparam TriangleMesh a model of `FaceListGraph`
\param tm the triangle mesh
\param np the named parameters of `fair_mesh()`; those that change the
  measure are `vertex_point_map`, `geom_traits`, `vertex_is_constrained_map`
  (constrained vertices are left out of the means), `curvature_traits` and
  `irregularity_traits`
\throws CGAL::Precondition_exception on the input that `fair_mesh()` rejects
*/
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Fairing_criteria fairing_criteria(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  auto p = internal::read_fair_mesh_parameters(tm, np);
  internal::Face_graph_complex<TriangleMesh> mesh = internal::read_face_graph(faces(tm), tm, p.input);
  internal::prepare(mesh.rc, p.settings);
  return internal::measure_criteria(mesh.rc, p.settings, p.policies);
}

} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_FAIRING_CRITERIA_H
