// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The public entry of the package: reads the named parameters, checks the
// input, and hands the mesh to the engine as flat arrays.

#ifndef CGAL_SURFACE_MESH_FAIRING_FAIR_MESH_H
#define CGAL_SURFACE_MESH_FAIRING_FAIR_MESH_H

#include <CGAL/Surface_mesh_fairing/internal/extract_from_face_graph.h>
#include <CGAL/Surface_mesh_fairing/internal/fair_ring_complex.h>

#include <boost/graph/graph_traits.hpp>

#include <vector>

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

<b>Algorithm.</b> Each iteration diffuses one criterion over all vertices,
following the swap schedule:
- inner vertices (closed one-ring, no boundary edge) follow Alg. 2: curvature
  flow by eq. (10), target \f$ H^{k+1} = (1-\lambda) H^k + \lambda \bar{H}^k \f$,
  position by the quadratic of step 4; or irregularity by steps 6-8;
- each boundary loop is faired as a closed curve by Alg. 1 (eq. (4), (6)),
  reading only loop vertices: the inner surface never moves the boundary;
- (Sec. 4) \f$ \bar{H} \f$ of an inner vertex averages only its inner
  neighbours.
It stops after \f$ k_{max} \f$ iterations, or earlier when an iteration moves
the vertices by less than \f$ \theta_{mov} \f$ on average (step 10).

<b>Decisions the paper leaves open</b>
- Update order: Jacobi sweeps. Every quantity of iteration \f$ k \f$ is read
  from \f$ x^k \f$ (as Alg. 1 and 2 index them), so the result does not depend
  on the vertex order.
- Signs \f$ s_i \f$ (step 3): on the surface, the flows of \f$ x \f$ and of
  its neighbour are both compared with the normal \f$ \sum_i (x_i - x) \times
  (x_{i+1} - x) \f$ of the ring of \f$ x \f$: a local orientation, so
  non-orientable surfaces work. On a curve, the neighbour's flow is compared
  with the flow at \f$ x \f$ (sign of the dot product).
- \f$ \bar{H} \f$ leaves out degenerate neighbours (and, on the surface,
  boundary neighbours); with none left, \f$ \bar{H} = H \f$.
- The target \f$ H^{k+1} \f$ is signed (see `Kostliva_curvature_traits`);
  of the two roots the one on the ascending interval is taken. A target with
  no root there, or a degenerate neighbourhood, keeps the vertex in place for
  that iteration; both are counted in the returned statistics.
- Irregularity: the moves of step 8 are as printed, \f$ \lambda_u \mathbf{U} \f$
  on curves and \f$ 2 \lambda_u \mathbf{U} \f$ on the surface.
- Fixed vertices: besides the constrained ones, isolated vertices, vertices
  where boundary loops touch (visited twice by the boundary) and the vertices
  of boundary loops of fewer than 3 vertices never move.
- No NaN or infinite value is written: such a move is counted as degenerate
  and not made; input with a non-finite coordinate is rejected.
- No move folds the surface (unless `use_safety_constraints` is `false`):
  after each sweep, the vertices of a face that agreed with its surroundings
  and whose normal turned by 90 degrees or more go half-way back to their
  previous position; a move halved three times is undone. This repeats until
  no such face is left; faces already folded may unfold. This goes beyond the
  paper, which does not guard against folds.

The mesh is read once into flat arrays and written once at the end: if the
function throws, the mesh is unchanged. Only vertices whose position changed
are written.

\tparam ConcurrencyTag enables sequential versus parallel sweeps: `CGAL::Sequential_tag` (default),
  `CGAL::Parallel_tag` (needs TBB; a static assertion fails without it) or
  `CGAL::Parallel_if_available_tag`. The result is bit-identical for all of them and any number of threads.
\tparam TriangleMesh a model of `FaceListGraph` and `MutableFaceGraph`
\tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

\param tm the triangle mesh to fair
\param np an optional sequence of named parameters among the ones listed below;
  the package's own are in `CGAL::Surface_mesh_fairing::parameters`, which
  also gives access to CGAL's

\cgalNamedParamsBegin
  \cgalParamNBegin{number_of_iterations}
    \cgalParamDescription{\f$ k_{max} \f$, the maximal number of iterations (of either criterion)}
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
    \cgalParamDescription{\f$ \theta_{mov} \f$ in mesh units; takes precedence over `relative_minimal_average_move`}
    \cgalParamType{double}
    \cgalParamDefault{`relative_minimal_average_move` times \f$ E_{avg} \f$}
  \cgalParamNEnd
  \cgalParamNBegin{relative_minimal_average_move}
    \cgalParamDescription{\f$ \theta_{mov} \f$ relative to the mean edge length \f$ E_{avg} \f$ of the input}
    \cgalParamType{double}
    \cgalParamDefault{1e-5}
  \cgalParamNEnd
  \cgalParamNBegin{fairing_schedule}
    \cgalParamDescription{how many curvature iterations, then how many irregularity iterations, a cycle runs}
    \cgalParamType{`Fairing_schedule`}
    \cgalParamDefault{`Fairing_schedule{1, 1}`: the criteria alternate}
  \cgalParamNEnd
  \cgalParamNBegin{use_safety_constraints}
    \cgalParamDescription{if `true`, no move folds the surface: when a face that agreed with the surface
      around it (the normals of the rings of its inner vertices) would turn by 90 degrees or more within one
      iteration, the moves of its inner vertices (of its boundary vertices if none of those moved) are
      halved, and a move halved three times (to an eighth) is undone, until no such face is left. Faces
      folded in the input (by noise) may flip back. Shortened and undone moves are counted in the
      statistics. Shortening rather than undoing keeps noisy regions moving: on the quality benchmark the
      result stays within a few percent of the paper's (`false`) under noise up to
      \f$ \sigma = 2 E_{avg} \f$, with fewer flipped faces on real scans. It costs time: 20 iterations on
      bunny00 took 13 to 23 % longer at \f$ \sigma = E_{avg}/5 \f$, 30 to 44 % at \f$ \sigma = E_{avg} \f$,
      16 to 22 % on a raw range scan (`benchmark/Surface_mesh_fairing/speed/results/safety_cost.md`). Pass `false` for the paper's algorithm as printed.}
    \cgalParamType{Boolean}
    \cgalParamDefault{`true`}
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
    \cgalParamDescription{called after each iteration; pass `std::ref(v)` to keep its state}
    \cgalParamType{a model of `FairingVisitor`}
    \cgalParamDefault{`Fairing_visitor_base`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the statistics of the call

\throws CGAL::Precondition_exception if the halfedge structure of `tm` is
  inconsistent (as `CGAL::is_valid_polygon_mesh()` checks, but isolated vertices are
  allowed), if `tm` is not a triangle mesh, has a non-finite coordinate, or a parameter is out of range (\f$ \lambda,
  \lambda_u \notin (0,1) \f$, negative \f$ \theta_{mov} \f$, empty schedule).
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters>
Fairing_statistics fair_mesh(TriangleMesh& tm,
                             const NamedParameters& np = parameters::default_values())
{
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> vertex_of;
  internal::Ring_complex rc = internal::read_face_graph(tm, np, vertex_of);
  const Fairing_statistics stats = internal::fair_ring_complex<ConcurrencyTag>(rc, np);
  internal::write_back(rc, vertex_of, tm, np);
  return stats;
}

} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_FAIR_MESH_H
