// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The public entry of the package: reads the named parameters, reads the
// mesh into flat arrays, runs the engine on them and writes the result back.

#ifndef CGAL_SURFACE_MESH_FAIRING_FAIR_MESH_H
#define CGAL_SURFACE_MESH_FAIRING_FAIR_MESH_H

#include <CGAL/Surface_mesh_fairing/internal/extract_from_face_graph.h>
#include <CGAL/Surface_mesh_fairing/internal/fair_ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/read_named_parameters.h>

#include <boost/graph/graph_traits.hpp>

#include <type_traits>

namespace CGAL {
namespace Surface_mesh_fairing {

/*!
\ingroup PkgSurfaceMeshFairingRef

Fairs a triangle mesh with the method of Kostlivá, Šára and Matýsková,
"Fairing of Discrete Surfaces with Boundary that Preserves Size and
Qualitative Shape" (ISVC 2008): the scalar curvature \f$ H \f$ and the
irregularity \f$ U \f$ are diffused, and each vertex is moved to the position
that has the diffused value. The surface neither shrinks nor loses its
qualitative shape (convex, concave, elliptic, hyperbolic), and the triangles
become more regular.

<b>Algorithm.</b> Each iteration diffuses one criterion over the vertices of
`faces`, following the swap schedule:
- inner surface vertices (closed one-ring, on no curve) follow Alg. 2:
  curvature flow by eq. (10), target
  \f$ H^{k+1} = (1-\lambda) H^k + \lambda \bar{H}^k \f$, position by the
  quadratic of step 4; or irregularity by steps 6-8;
- each curve is faired by Alg. 1 (eq. (4), (6)), reading only its own
  vertices: the surface never moves a curve. The curves are the boundary
  loops, the feature curves of `edge_is_constrained_map`, and, with
  `fair_region_border`, the border between `faces` and the rest of the mesh;
  they are cut at their corners (vertices with one, or three or more, curve
  edges: ends, junctions, where a feature meets a boundary), which never move,
  so a curve is either closed or open between two fixed corners;
- (Sec. 4) \f$ \bar{H} \f$ of a surface vertex averages only its surface
  neighbours: for the surface, a curve acts like a boundary.
It stops after \f$ k_{max} \f$ iterations, or earlier (step 10) when the
vertices move by less than \f$ \theta_{mov} \f$ on average over a cycle of
the schedule, or when that average no longer decreases (`minimal_move_decrease`),
or when the visitor asks to or the time limit is reached; the mesh then holds
the last completed iteration.

Only vertices of `faces` move; those also on a face out of `faces` (the
region's border) stay in place unless `fair_region_border` is `true`.
What the paper leaves open (update order, signs, roots, degenerate rings,
fixed vertices, ...) is decided as the user manual says where it describes
each step and parameter, summed up in \ref SMF_decisions.

The mesh is read once into flat arrays and written once at the end: if the
function throws, the mesh is unchanged. Only vertices whose position changed
are written. The arrays number the vertices along a Morton curve of their
positions, for cache locality: the result depends on the numbering of the
mesh only to rounding (the order in which sums over a ring add up).

\tparam ConcurrencyTag enables sequential versus parallel sweeps: `CGAL::Sequential_tag` (default),
  `CGAL::Parallel_tag` (needs TBB; a static assertion fails without it) or
  `CGAL::Parallel_if_available_tag`. The result is bit-identical for all of them and any number of threads.
\tparam TriangleMesh a model of `FaceListGraph` and `MutableFaceGraph`
\tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

\tparam FaceRange a model of `ConstRange` with `boost::graph_traits<TriangleMesh>::%face_descriptor` as value type

\param faces the faces to fair: the region
\param tm the triangle mesh to fair
\param np an optional sequence of named parameters among the ones listed below;
  the package's own are in `CGAL::Surface_mesh_fairing::parameters`, which
  also gives access to CGAL's

\cgalNamedParamsBegin
  \cgalParamNBegin{number_of_iterations}
    \cgalParamDescription{\f$ k_{max} \f$, the maximal number of iterations (of either criterion; those
      of `use_normal_guidance`'s normal field come on top)}
    \cgalParamType{unsigned int}
    \cgalParamDefault{`default_number_of_iterations` (20)}
  \cgalParamNEnd
  \cgalParamNBegin{curvature_diffusion_rate}
    \cgalParamDescription{\f$ \lambda \f$ of eq. (1) and (8), in (0, 1)}
    \cgalParamType{double}
    \cgalParamDefault{0.1}
  \cgalParamNEnd
  \cgalParamNBegin{irregularity_diffusion_rate}
    \cgalParamDescription{\f$ \lambda_u \f$ of eq. (7) and (13), in (0, 1)}
    \cgalParamType{double}
    \cgalParamDefault{0.01}
  \cgalParamNEnd
  \cgalParamNBegin{minimal_average_move}
    \cgalParamDescription{\f$ \theta_{mov} \f$ in mesh units: step 10 stops when the average vertex move
      per iteration over the last cycle of the schedule is smaller; takes precedence over
      `relative_minimal_average_move`}
    \cgalParamType{double}
    \cgalParamDefault{`relative_minimal_average_move` times \f$ E_{avg} \f$}
  \cgalParamNEnd
  \cgalParamNBegin{relative_minimal_average_move}
    \cgalParamDescription{\f$ \theta_{mov} \f$ relative to the mean edge length \f$ E_{avg} \f$ of the input}
    \cgalParamType{double}
    \cgalParamDefault{1e-5}
  \cgalParamNEnd
  \cgalParamNBegin{minimal_move_decrease}
    \cgalParamDescription{a fraction \f$ r \in [0, 1) \f$: the fairing stops, converged, once the average vertex
      move per iteration over a cycle of the schedule fell by less than \f$ r \f$ of itself over the last 10
      cycles; 0 disables this rule (see \ref SMF_usage_parameters)}
    \cgalParamType{double}
    \cgalParamDefault{`default_minimal_move_decrease` (0.1)}
  \cgalParamNEnd
  \cgalParamNBegin{fairing_schedule}
    \cgalParamDescription{how many curvature iterations, then how many irregularity iterations, a cycle runs}
    \cgalParamType{`Fairing_schedule`}
    \cgalParamDefault{`Fairing_schedule{1, 1}`: the criteria alternate}
  \cgalParamNEnd
  \cgalParamNBegin{use_safety_constraints}
    \cgalParamDescription{if `true`, no move folds the surface: the moves of a face that `move_filter` refuses
      are halved, up to three times, then undone (see \ref SMF_usage_parameters); `false` is the paper's
      algorithm as printed}
    \cgalParamType{Boolean}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{move_filter}
    \cgalParamDescription{with `use_safety_constraints`, the test of a face's moves that decides which moves are
      shortened}
    \cgalParamType{a model of `FairingMoveFilter`}
    \cgalParamDefault{`Fold_move_filter`: the moves must not fold the surface}
  \cgalParamNEnd
  \cgalParamNBegin{preserve_curve_area}
    \cgalParamDescription{if `true`, every closed curve (boundary loop, closed feature curve) keeps its enclosed
      vector area, and closed curves of 3 or 4 vertices are held (see \ref SMF_usage_parameters); `false` is
      Alg. 1 as printed}
    \cgalParamType{Boolean}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{use_normal_guidance}
    \cgalParamDescription{if `true`, beyond the paper: the inner vertices first follow a guided filter of the face
      normals, then are faired in its tangent frames, so that sharp features survive with no feature curve given
      (see \ref SMF_usage_guidance); curves and boundary loops are faired by Alg. 1 as before}
    \cgalParamType{Boolean}
    \cgalParamDefault{`false`}
  \cgalParamNEnd
  \cgalParamNBegin{normal_filter_sigma}
    \cgalParamDescription{with `use_normal_guidance`, \f$ \sigma_r \f$ of the guided normal filter: the difference
      of unit normals (0 to 2) across which faces still smooth each other, positive}
    \cgalParamType{double}
    \cgalParamDefault{`default_normal_filter_sigma` (0.35)}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{a property map associating points to the vertices of `tm`}
    \cgalParamType{a class model of `ReadWritePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                   as key type and `%Point_3` as value type}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{an instance of a geometric traits class, used to read and construct points}
    \cgalParamType{a class model of `Kernel`}
    \cgalParamDefault{a \cgal Kernel deduced from the point type}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_is_constrained_map}
    \cgalParamDescription{a property map telling which vertices never move; they still count as neighbours}
    \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                   as key type and `bool` as value type}
    \cgalParamDefault{no vertex is constrained}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_rigidity_map}
    \cgalParamDescription{the rigidity \f$ r \in [0, 1] \f$ of each vertex, the weighting the paper's Sec. 6
      proposes: every move of a vertex is scaled by \f$ 1 - r \f$ (see \ref SMF_usage_rigidity)}
    \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                   as key type and a value type convertible to `double`}
    \cgalParamDefault{every vertex has rigidity 0}
  \cgalParamNEnd
  \cgalParamNBegin{edge_is_constrained_map}
    \cgalParamDescription{a property map telling which edges are features (sharp edges, creases), which Alg. 1
      fairs as curves and the surface treats as a boundary}
    \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%edge_descriptor`
                   as key type and `bool` as value type}
    \cgalParamDefault{no edge is a feature}
  \cgalParamNEnd
  \cgalParamNBegin{fair_region_border}
    \cgalParamDescription{if `true`, the border between `faces` and the rest of the mesh is faired as a curve,
      like a boundary; if `false`, its vertices stay in place}
    \cgalParamType{Boolean}
    \cgalParamDefault{`false`}
  \cgalParamNEnd
  \cgalParamNBegin{curvature_traits}
    \cgalParamDescription{the curvature estimate and the move that reaches a target curvature}
    \cgalParamType{a model of `FairingCurvatureTraits`}
    \cgalParamDefault{`Kostliva_curvature_traits`}
  \cgalParamNEnd
  \cgalParamNBegin{irregularity_traits}
    \cgalParamDescription{the irregularity estimate and its update}
    \cgalParamType{a model of `FairingIrregularityTraits`}
    \cgalParamDefault{`Kostliva_irregularity_traits`}
  \cgalParamNEnd
  \cgalParamNBegin{visitor}
    \cgalParamDescription{called after each iteration with its report and the positions, and stops the fairing if
      it returns `false`; pass `std::ref(v)` to keep its state}
    \cgalParamType{a model of `FairingVisitor`}
    \cgalParamDefault{`Fairing_visitor_base`}
  \cgalParamNEnd
  \cgalParamNBegin{maximum_running_time}
    \cgalParamDescription{a time limit in seconds, checked after each iteration, after which the fairing stops
      (`Stop_reason::MAXIMUM_RUNNING_TIME`)}
    \cgalParamType{double}
    \cgalParamDefault{no limit}
  \cgalParamNEnd
  \cgalParamNBegin{measure_fairing_criteria}
    \cgalParamDescription{if `true`, `Fairing_statistics::criteria_before` and `criteria_after` hold the
      criteria of the input and of the output, as `fairing_criteria()` measures them}
    \cgalParamType{Boolean}
    \cgalParamDefault{`false`}
  \cgalParamNEnd
  \cgalParamNBegin{report_both_criteria}
    \cgalParamDescription{if `true`, every `Iteration_report` holds both \f$ H_{avg} \f$ and \f$ U_{avg} \f$; if
      `false`, only the criterion its iteration diffuses, the other being 0}
    \cgalParamType{Boolean}
    \cgalParamDefault{`true` if a `visitor` is given, else `false`}
  \cgalParamNEnd
  \cgalParamNBegin{store_curvature_estimates}
    \cgalParamDescription{if `true`, step 4 reads the curvature estimates step 2 stored; if `false`, it computes
      them again, with the same result in less memory and more time (see \ref SMF_usage_parameters)}
    \cgalParamType{Boolean}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the statistics of the call

\throws CGAL::Precondition_exception if the halfedge structure of `tm` is
  inconsistent (as `CGAL::is_valid_polygon_mesh()` checks, but isolated vertices are
  allowed), if `tm` is not a triangle mesh, has a non-finite coordinate, or a parameter is out of range (\f$ \lambda,
  \lambda_u \notin (0,1) \f$, negative \f$ \theta_{mov} \f$, empty schedule, a rigidity out of [0, 1] or NaN,
  a negative running time).
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename FaceRange, typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , typename = std::enable_if_t<!internal::is_named_parameter_pack<TriangleMesh>::value>
#endif
          >
Fairing_statistics fair_mesh(const FaceRange& faces, TriangleMesh& tm,
                             const NamedParameters& np = parameters::default_values())
{
  auto p = internal::read_fair_mesh_parameters(tm, np);
  internal::Face_graph_complex<TriangleMesh> mesh = internal::read_face_graph(faces, tm, p.input);
  internal::prepare(mesh.rc, p.settings);
  const Fairing_statistics stats = internal::run_fairing<ConcurrencyTag>(mesh.rc, p.settings, p.policies);
  internal::write_back(mesh, p.input);
  return stats;
}

/// \ingroup PkgSurfaceMeshFairingRef
/// Fairs all of `tm`: `fair_mesh(faces(tm), tm, np)`.
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , typename = std::enable_if_t<internal::is_named_parameter_pack<NamedParameters>::value>
#endif
          >
Fairing_statistics fair_mesh(TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  return fair_mesh<ConcurrencyTag>(faces(tm), tm, np);
}

} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_FAIR_MESH_H
