// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The public entry of the package: reads the named parameters, checks the
// input, and hands the mesh to the engine as flat arrays.

#ifndef CGAL_SURFACE_MESH_FAIRING_FAIR_MESH_H
#define CGAL_SURFACE_MESH_FAIRING_FAIR_MESH_H

#include <CGAL/Surface_mesh_fairing/Fairing_statistics.h>
#include <CGAL/Surface_mesh_fairing/Fairing_visitor_base.h>
#include <CGAL/Surface_mesh_fairing/Kostliva_curvature_traits.h>
#include <CGAL/Surface_mesh_fairing/Kostliva_irregularity_traits.h>
#include <CGAL/Surface_mesh_fairing/parameters.h>
#include <CGAL/Surface_mesh_fairing/internal/Fairing_engine.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/exceptions.h>
#include <CGAL/property_map.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {

/// \ingroup PkgSurfaceMeshFairingRef
/// Default \f$ k_{max} \f$: the paper's real stereo data needed 20 iterations.
constexpr std::size_t default_number_of_iterations = 20;
/// \ingroup PkgSurfaceMeshFairingRef
/// Default \f$ \lambda \f$, the paper's value for every experiment.
constexpr double default_curvature_diffusion_rate = 0.1;
/// \ingroup PkgSurfaceMeshFairingRef
/// Default \f$ \lambda_u \f$, the paper's value for every experiment.
constexpr double default_irregularity_diffusion_rate = 0.01;
/// \ingroup PkgSurfaceMeshFairingRef
/// Default \f$ \theta_{mov} \f$ relative to \f$ E_{avg} \f$ (the paper sets no value).
constexpr double default_relative_minimal_average_move = 1e-5;

namespace internal {

[[noreturn]] inline void throw_precondition(const char* expr, const char* message)
{
  throw CGAL::Precondition_exception("Surface_mesh_fairing", expr, __FILE__, __LINE__, message);
}

inline void check_settings(const Engine_settings& s)
{
  if(!(s.lambda > 0. && s.lambda < 1.))
    throw_precondition("0 < curvature_diffusion_rate < 1", "lambda must lie in (0, 1), eq. (1)");
  if(!(s.lambda_u > 0. && s.lambda_u < 1.))
    throw_precondition("0 < irregularity_diffusion_rate < 1", "lambda_u must lie in (0, 1), eq. (7)");
  if(!(s.theta_mov >= 0.) || !std::isfinite(s.theta_mov))
    throw_precondition("minimal_average_move >= 0", "theta_mov must be finite and non-negative");
  if(s.schedule.curvature_iterations + s.schedule.irregularity_iterations == 0)
    throw_precondition("schedule not empty", "the schedule must run at least one iteration a cycle");
}

inline void check_positions(const Ring_complex& rc)
{
  for(const Vector_3d& p : rc.x)
    if(!p.allFinite())
      throw_precondition("finite coordinates", "the input has a NaN or infinite coordinate");
}

} // namespace internal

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

The mesh is read once into flat arrays and written once at the end: if the
function throws, the mesh is unchanged. Only vertices whose position changed
are written.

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

\throws CGAL::Precondition_exception if `tm` is not a triangle mesh, has a
  non-finite coordinate, or a parameter is out of range (\f$ \lambda,
  \lambda_u \notin (0,1) \f$, negative \f$ \theta_{mov} \f$, empty schedule).
*/
template <typename TriangleMesh,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Fairing_statistics fair_mesh(TriangleMesh& tm,
                             const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::get_parameter_reference;
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;

  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_property_map(CGAL::vertex_point, tm));
  const auto vcm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_is_constrained),
                                    CGAL::Static_boolean_property_map<vertex_descriptor, false>());

  typedef typename CGAL::internal_np::Lookup_named_param_def<
      fairing_np::curvature_traits_t, NamedParameters, Kostliva_curvature_traits>::type Curvature_traits;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
      fairing_np::irregularity_traits_t, NamedParameters, Kostliva_irregularity_traits>::type Irregularity_traits;
  const Curvature_traits ct = choose_parameter<Curvature_traits>(get_parameter(np, fairing_np::curvature_traits));
  const Irregularity_traits it =
      choose_parameter<Irregularity_traits>(get_parameter(np, fairing_np::irregularity_traits));

  Fairing_visitor_base default_visitor;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
      CGAL::internal_np::visitor_t, NamedParameters, Fairing_visitor_base>::reference Visitor_reference;
  Visitor_reference visitor = choose_parameter(get_parameter_reference(np, CGAL::internal_np::visitor),
                                               default_visitor);

  if(!CGAL::is_triangle_mesh(tm))
    internal::throw_precondition("is_triangle_mesh(tm)", "fair_mesh() needs a triangle mesh");

  std::vector<vertex_descriptor> vertex_of;
  internal::Ring_complex rc = internal::extract_ring_complex(tm, vpm, vcm, gt, vertex_of);
  internal::check_positions(rc);

  internal::Engine_settings settings;
  settings.k_max = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations),
                                    default_number_of_iterations);
  settings.lambda = choose_parameter(get_parameter(np, fairing_np::curvature_diffusion_rate),
                                     default_curvature_diffusion_rate);
  settings.lambda_u = choose_parameter(get_parameter(np, fairing_np::irregularity_diffusion_rate),
                                       default_irregularity_diffusion_rate);
  const double relative_theta = choose_parameter(
      get_parameter(np, fairing_np::relative_minimal_average_move), default_relative_minimal_average_move);
  settings.theta_mov = choose_parameter(get_parameter(np, fairing_np::minimal_average_move),
                                        relative_theta * rc.mean_edge_length);
  settings.schedule = choose_parameter(get_parameter(np, fairing_np::fairing_schedule), Fairing_schedule());
  internal::check_settings(settings);

  const std::vector<Vector_3d> x0 = rc.x;
  typedef typename std::remove_reference<Visitor_reference>::type Visitor;
  internal::Fairing_engine<Curvature_traits, Irregularity_traits, Visitor> engine(rc, ct, it, visitor,
                                                                                   settings);
  const Fairing_statistics stats = engine.run();

  typename Geom_traits::Construct_point_3 construct_point = gt.construct_point_3_object();
  for(std::size_t i = 0; i < vertex_of.size(); ++i)
    if(rc.x[i] != x0[i])
      put(vpm, vertex_of[i], construct_point(rc.x[i][0], rc.x[i][1], rc.x[i][2]));
  return stats;
}

} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_FAIR_MESH_H
