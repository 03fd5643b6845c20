// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature curves of a noisy mesh, for fair_mesh()'s edge_is_constrained_map.

#ifndef CGAL_SURFACE_MESH_FAIRING_DETECT_FEATURE_CURVES_H
#define CGAL_SURFACE_MESH_FAIRING_DETECT_FEATURE_CURVES_H

#include <CGAL/Surface_mesh_fairing/parameters.h>
#include <CGAL/Surface_mesh_fairing/internal/check_face_graph.h>
#include <CGAL/Surface_mesh_fairing/internal/find_feature_edges.h>
#include <CGAL/Surface_mesh_fairing/internal/read_named_parameters.h>
#include <CGAL/Surface_mesh_fairing/internal/throw_precondition.h>

#include <CGAL/tags.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {

/// \ingroup PkgSurfaceMeshFairingRef
/// What `detect_feature_curves()` found.
struct Feature_curves_report
{
  /// Edges marked as features.
  std::size_t feature_edges = 0;
  /// Vertices where three or more feature edges meet.
  std::size_t corners = 0;
};

namespace internal {

/// Counts what was marked and writes the corners.
template <typename TriangleMesh, typename CornerMap>
Feature_curves_report report_feature_curves(const TriangleMesh& tm, const Feature_mesh& m,
                                            const std::vector<char>& kept, CornerMap corner)
{
  Feature_curves_report r;
  for(char k : kept)
    r.feature_edges += k != 0;
  const std::vector<unsigned int> valence = kept_valence(m, kept);
  std::size_t i = 0;
  for(auto v : vertices(tm))
  {
    r.corners += valence[i] >= 3;
    put(corner, v, valence[i++] >= 3);
  }
  return r;
}

} // namespace internal

/*!
\ingroup PkgSurfaceMeshFairingRef

Marks the edges of `tm` that form feature curves (sharp edges, creases), for
the `edge_is_constrained_map` of `fair_mesh()`, on a mesh that may be noisy.
A dihedral-angle test on the noisy face normals marks false edges all over a
noisy surface and breaks the true ones; here the face normals are filtered
first, then the curves are cleaned up:
1. robust face normals: bilateral normal filtering (Zheng et al. 2011) of a
   copy faired first for 10 iterations with `presets::noise()` (the start of
   step 6's fairing without features), in `normal_filter_passes` passes of
   one normal iteration and ten vertex updates each;
2. the dihedral angle of each edge between the filtered normals, with
   hysteresis: an edge at or above `feature_angle` starts a curve, which runs
   on through edges at or above half of it;
3. the curves are thinned to one edge wide (of the three edges of a face, the
   weakest is dropped);
4. small gaps (up to three edges) from a free end to another curve are closed
   along the sharpest edges;
5. spurs (a chain from a junction to a free end) and isolated chains of fewer
   than `minimal_chain_length` edges are dropped;
6. a chain is kept only if the noisy points support it: two copies of the
   mesh are faired with `presets::noise()`, 20 iterations without features
   and 50 with the chains as feature curves, and near the chain (its vertices
   and their neighbours) the sum of the squared distances of the input points
   to the second copy, along the normals of the first, must be smaller by at
   least `minimal_residual_decrease` of the same sum to the first. A fairing
   without features rounds a true crease, away from the points, while a
   fillet or the row beside a crease, on which the filtered normals turn as
   fast, is fitted as well without. The short chains this leaves are dropped
   as in step 5.
Corners are the vertices where three or more marked edges meet.

Border edges are never marked: `fair_mesh()` fairs the border as a curve anyway.
`tm` is not changed, except for the property maps given.

\tparam ConcurrencyTag as for `fair_mesh()`: the normal filter and the fairings of steps 1 and 6 run in
  parallel with `CGAL::Parallel_tag`; the result is the same for all tags and any number of threads.
\tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
\tparam EdgeIsFeatureMap a model of `WritablePropertyMap` with
  `boost::graph_traits<TriangleMesh>::%edge_descriptor` as key type and `bool` as value type
\tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

\param tm a triangle mesh
\param edge_is_feature_map receives `true` for the feature edges, `false` for the others
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{feature_angle}
    \cgalParamDescription{the dihedral angle, in degrees, at or above which an edge of the filtered normals starts
      a feature curve, in (0, 180)}
    \cgalParamType{double}
    \cgalParamDefault{`default_feature_angle` (60)}
  \cgalParamNEnd
  \cgalParamNBegin{minimal_chain_length}
    \cgalParamDescription{spurs and isolated chains of fewer edges are dropped; 0 or 1 keeps them all}
    \cgalParamType{std::size_t}
    \cgalParamDefault{`default_minimal_chain_length` (5)}
  \cgalParamNEnd
  \cgalParamNBegin{normal_filter_passes}
    \cgalParamDescription{the strength of the normal filter: passes of bilateral normal filtering; 0 filters the
      normals of the input once, without moving its vertices}
    \cgalParamType{unsigned int}
    \cgalParamDefault{`default_normal_filter_passes` (10)}
  \cgalParamNEnd
  \cgalParamNBegin{normal_filter_sigma}
    \cgalParamDescription{\f$ \sigma_s \f$ of the bilateral normal filter: the difference of unit normals (0 to 2)
      across which faces still smooth each other, positive}
    \cgalParamType{double}
    \cgalParamDefault{`default_normal_filter_sigma` (0.35)}
  \cgalParamNEnd
  \cgalParamNBegin{minimal_residual_decrease}
    \cgalParamDescription{the least relative decrease, in [0, 1), of the squared residual of the points near a
      chain that fairing with the chain must bring over fairing without (step 6); 0 keeps every chain and
      skips the two fairings}
    \cgalParamType{double}
    \cgalParamDefault{`default_minimal_residual_decrease` (0.1)}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_is_corner_map}
    \cgalParamDescription{receives `true` for the corners, `false` for the other vertices}
    \cgalParamType{a class model of `WritablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                   as key type and `bool` as value type}
    \cgalParamDefault{corners are not written}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{the points of the vertices of `tm`, read only}
    \cgalParamType{a `ReadablePropertyMap` from vertex descriptors to `%Point_3`}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{the geometric traits that read the points}
    \cgalParamType{a class model of `Kernel`}
    \cgalParamDefault{a \cgal Kernel deduced from the point type}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns what was found

\throws CGAL::Precondition_exception if the halfedge structure of `tm` is inconsistent, if `tm` is not a
  triangle mesh or has a non-finite coordinate, or if `feature_angle` is not in (0, 180) or
  `normal_filter_sigma` is not positive, or `minimal_residual_decrease` is not in [0, 1);
  `edge_is_feature_map` is not written then.
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh, typename EdgeIsFeatureMap,
          typename NamedParameters = parameters::Default_named_parameters>
Feature_curves_report detect_feature_curves(const TriangleMesh& tm, EdgeIsFeatureMap edge_is_feature_map,
                                            const NamedParameters& np = parameters::default_values())
{
  const auto p = internal::read_feature_parameters(tm, np);
  internal::check_triangle_mesh(tm);
  const internal::Feature_mesh m = internal::read_feature_mesh(tm, p.vertex_point_map, p.geom_traits);
  for(const Vector_3d& x : m.points)
    if(!x.allFinite())
      internal::throw_precondition("finite coordinates", "the mesh has a non-finite coordinate");
  const std::vector<char> kept = internal::find_feature_edges<ConcurrencyTag>(m, p.settings);
  std::size_t i = 0;
  for(auto e : edges(tm))
    put(edge_is_feature_map, e, kept[i++] != 0);
  return internal::report_feature_curves(tm, m, kept, p.vertex_is_corner);
}

} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_DETECT_FEATURE_CURVES_H
