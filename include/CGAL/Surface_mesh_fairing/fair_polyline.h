// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Alg. 1 on its own: a closed or open polyline in the plane or in space.

#ifndef CGAL_SURFACE_MESH_FAIRING_FAIR_POLYLINE_H
#define CGAL_SURFACE_MESH_FAIRING_FAIR_POLYLINE_H

#include <CGAL/Surface_mesh_fairing/internal/assign_roles.h>
#include <CGAL/Surface_mesh_fairing/internal/fair_ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/point_conversion.h>
#include <CGAL/Surface_mesh_fairing/internal/read_named_parameters.h>
#include <CGAL/Surface_mesh_fairing/internal/rigidity.h>

#include <boost/range/irange.hpp>

#include <cstddef>
#include <iterator>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// Whether the polyline is closed: its first point is repeated as its last.
template <typename PointRange>
bool is_closed_polyline(const PointRange& polyline)
{
  return std::distance(polyline.begin(), polyline.end()) > 1 && *polyline.begin() == *std::prev(polyline.end());
}

/// The polyline as a Ring_complex of one curve, closed if is_closed_polyline() (the repeat is not a vertex
/// of its own), its vertices held and rigid as `input` (an `Indexed_input`, read_named_parameters.h) says.
/// \throws CGAL::Precondition_exception for a rigidity out of [0, 1]
template <typename PointRange, typename Input>
Ring_complex read_polyline(const PointRange& polyline, const Input& input)
{
  typedef Ring_complex::Index Index;
  const bool closed = is_closed_polyline(polyline);
  const std::size_t n = std::size_t(std::distance(polyline.begin(), polyline.end())) - (closed ? 1 : 0);
  std::vector<double> rigidity = rigidity_values(input.vertex_rigidity, boost::irange(std::size_t(0), n));
  Ring_complex rc;
  for(const auto& p : polyline)
    rc.x.push_back(to_vector_3d(p));
  if(closed)
    rc.x.pop_back();
  const Index nv = Index(rc.x.size());
  rc.units.normalize(rc.x);
  rc.ring_begin.assign(nv + 1, 0);
  rc.has_ring.assign(nv, 0);
  std::vector<Curve_edge> edges;
  Mean_edge_length mean;
  for(Index i = 0; i + 1 < nv + (closed ? 1 : 0); ++i)
  {
    edges.emplace_back(i, (i + 1) % nv);
    mean.add(rc.x[(i + 1) % nv], rc.x[i]);
  }
  rc.mean_edge_length = mean.value();
  std::vector<std::uint8_t> movable(nv);
  for(Index i = 0; i < nv; ++i)
    movable[i] = get(input.vertex_is_constrained, std::size_t(i)) || is_rigid(rigidity, i) ? 0 : 1;
  assign_roles(rc, {}, std::move(edges), movable, {});
  rc.rigidity = std::move(rigidity);
  return rc;
}

} // namespace internal

/*!
\ingroup PkgSurfaceMeshFairingRef

Fairs a polyline by Alg. 1 of the paper, the curve fairing that `fair_mesh()`
applies to boundary loops and feature curves: the scalar curvature of eq. (4)
and the irregularity of eq. (6) are diffused, and each vertex moves along its
curvature flow (step 4), resp. along the chord of its neighbours (step 8).
The polyline neither shrinks nor loses its inflection points (Sec. 2.1,
property (6)), and its vertices become evenly spaced.

Following \cgal's convention, the polyline is closed when its first point is
repeated as its last; it is then faired as a closed curve and its last point
stays equal to its first. An open polyline keeps its two ends. The decisions
the paper leaves open are those of `fair_mesh()` (\ref SMF_decisions).

\tparam ConcurrencyTag as for `fair_mesh()`
\tparam PointRange a model of `Range` whose value type is `%Point_2` or
  `%Point_3` of a \cgal Kernel, with a random access, mutable iterator
\tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

\param polyline the points of the polyline, overwritten with the faired ones
\param np the named parameters of `fair_mesh()` that concern curves:
  `number_of_iterations`, `curvature_diffusion_rate`,
  `irregularity_diffusion_rate`, `minimal_average_move`,
  `relative_minimal_average_move`, `fairing_schedule`, `curvature_traits`,
  `irregularity_traits`, `visitor` (`Iteration_report::position()` takes the
  index of a point, the repeated last point of a closed polyline excluded),
  `maximum_running_time`, `measure_fairing_criteria`,
  `vertex_is_constrained_map` and `vertex_rigidity_map` (both with the index
  `std::size_t` of a point as key)

\returns the statistics of the call, as for `fair_mesh()`
\throws CGAL::Precondition_exception on a non-finite coordinate or a parameter out of range
*/
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
Fairing_statistics fair_polyline(PointRange& polyline, const NamedParameters& np = parameters::default_values())
{
  typedef typename std::iterator_traits<typename PointRange::iterator>::value_type Point;
  auto p = internal::read_indexed_parameters(np);
  internal::Ring_complex rc = internal::read_polyline(polyline, p.input);
  internal::prepare(rc, p.settings);
  const Fairing_statistics stats = internal::run_fairing<ConcurrencyTag>(rc, p.settings, p.policies);
  const bool closed = internal::is_closed_polyline(polyline);
  internal::write_back_moved<Point>(rc, [&](std::size_t i, const Point& q) { polyline.begin()[i] = q; });
  if(closed)
    *std::prev(polyline.end()) = *polyline.begin();
  return stats;
}

} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_FAIR_POLYLINE_H
