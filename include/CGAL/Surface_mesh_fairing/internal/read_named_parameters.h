// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one place that reads named parameters: each public entry calls one
// function here at its top and gets plain values (Engine_settings.h,
// Feature_settings.h) and the property maps and policies it needs; nothing
// below it sees a pack.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_READ_NAMED_PARAMETERS_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_READ_NAMED_PARAMETERS_H

#include <CGAL/Surface_mesh_fairing/Fairing_visitor_base.h>
#include <CGAL/Surface_mesh_fairing/Fold_move_filter.h>
#include <CGAL/Surface_mesh_fairing/Kostliva_curvature_traits.h>
#include <CGAL/Surface_mesh_fairing/Kostliva_irregularity_traits.h>
#include <CGAL/Surface_mesh_fairing/parameters.h>
#include <CGAL/Surface_mesh_fairing/internal/Engine_settings.h>
#include <CGAL/Surface_mesh_fairing/internal/Feature_settings.h>
#include <CGAL/Surface_mesh_fairing/internal/rigidity.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

using CGAL::parameters::choose_parameter;
using CGAL::parameters::get_parameter;
using CGAL::parameters::get_parameter_reference;
using CGAL::parameters::is_default_parameter;

template <typename NamedParameters>
Engine_settings read_engine_settings(const NamedParameters& np)
{
  Engine_settings s;
  s.number_of_iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations),
                                            s.number_of_iterations);
  s.curvature_diffusion_rate = choose_parameter(get_parameter(np, fairing_np::curvature_diffusion_rate),
                                                s.curvature_diffusion_rate);
  s.irregularity_diffusion_rate = choose_parameter(get_parameter(np, fairing_np::irregularity_diffusion_rate),
                                                   s.irregularity_diffusion_rate);
  s.relative_minimal_average_move = choose_parameter(get_parameter(np, fairing_np::relative_minimal_average_move),
                                                     s.relative_minimal_average_move);
  if(!is_default_parameter<NamedParameters, fairing_np::minimal_average_move_t>::value)
    s.minimal_average_move = double(choose_parameter(get_parameter(np, fairing_np::minimal_average_move), 0.));
  s.minimal_move_decrease = choose_parameter(get_parameter(np, fairing_np::minimal_move_decrease),
                                             s.minimal_move_decrease);
  s.fairing_schedule = choose_parameter(get_parameter(np, fairing_np::fairing_schedule), s.fairing_schedule);
  s.use_safety_constraints = choose_parameter(get_parameter(np, CGAL::internal_np::use_safety_constraints),
                                              s.use_safety_constraints);
  s.preserve_curve_area = choose_parameter(get_parameter(np, fairing_np::preserve_curve_area), s.preserve_curve_area);
  s.maximum_running_time = choose_parameter(get_parameter(np, CGAL::internal_np::maximum_running_time),
                                            s.maximum_running_time);
  s.measure_fairing_criteria = choose_parameter(get_parameter(np, fairing_np::measure_fairing_criteria),
                                                s.measure_fairing_criteria);
  // A visitor is given to read the reports: by default it gets both criteria.
  s.report_both_criteria = choose_parameter(get_parameter(np, fairing_np::report_both_criteria),
                                            !is_default_parameter<NamedParameters, CGAL::internal_np::visitor_t>::value);
  s.store_curvature_estimates = choose_parameter(get_parameter(np, fairing_np::store_curvature_estimates),
                                                 s.store_curvature_estimates);
  check_settings(s);
  return s;
}

/// The traits, move filter and visitor of `np`; a visitor given as `std::ref(v)` is `v` itself.
template <typename NamedParameters>
auto read_fairing_policies(const NamedParameters& np)
{
  typedef typename CGAL::internal_np::Lookup_named_param_def<fairing_np::curvature_traits_t, NamedParameters,
                                                             Kostliva_curvature_traits>::type Curvature_traits;
  typedef typename CGAL::internal_np::Lookup_named_param_def<fairing_np::irregularity_traits_t, NamedParameters,
                                                             Kostliva_irregularity_traits>::type Irregularity_traits;
  typedef typename CGAL::internal_np::Lookup_named_param_def<fairing_np::move_filter_t, NamedParameters,
                                                             Fold_move_filter>::type Move_filter;
  Fairing_visitor_base none;
  typedef std::conditional_t<is_default_parameter<NamedParameters, CGAL::internal_np::visitor_t>::value,
                             Fairing_visitor_base,
                             typename CGAL::internal_np::Lookup_named_param_def<
                                 CGAL::internal_np::visitor_t, NamedParameters, Fairing_visitor_base>::reference>
      Visitor;
  return Fairing_policies<Curvature_traits, Irregularity_traits, Move_filter, Visitor>{
      choose_parameter<Curvature_traits>(get_parameter(np, fairing_np::curvature_traits)),
      choose_parameter<Irregularity_traits>(get_parameter(np, fairing_np::irregularity_traits)),
      choose_parameter<Move_filter>(get_parameter(np, fairing_np::move_filter)),
      choose_parameter(get_parameter_reference(np, CGAL::internal_np::visitor), none)};
}

/// The `vertex_rigidity_map` of `np`, or `No_rigidity_map`.
template <typename NamedParameters>
auto read_rigidity_map(const NamedParameters& np)
{
  return choose_parameter(get_parameter(np, fairing_np::vertex_rigidity_map), No_rigidity_map());
}

/// The geometric traits of `np` for a `TriangleMesh`.
template <typename TriangleMesh, typename NamedParameters>
auto read_geom_traits(const NamedParameters& np)
{
  typedef typename GetGeomTraits<std::remove_const_t<TriangleMesh>, NamedParameters>::type Geom_traits;
  return choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
}

/// The vertex point map of `np` for `tm`: readable, and writable unless `tm` is const.
template <typename TriangleMesh, typename NamedParameters>
auto read_vertex_point_map(TriangleMesh& tm, const NamedParameters& np)
{
  const auto given = get_parameter(np, CGAL::internal_np::vertex_point);
  if constexpr(std::is_const<TriangleMesh>::value)
    return choose_parameter(given, get_const_property_map(CGAL::vertex_point, tm));
  else
    return choose_parameter(given, get_property_map(CGAL::vertex_point, tm));
}

/// What a face graph entry reads of `np` besides the settings: see Face_graph_reader.
template <typename VertexPointMap, typename GeomTraits, typename VertexConstraintMap, typename EdgeConstraintMap,
          typename RigidityMap>
struct Face_graph_input
{
  VertexPointMap vertex_point_map;
  GeomTraits geom_traits;
  VertexConstraintMap vertex_is_constrained;
  EdgeConstraintMap edge_is_feature;
  bool fair_region_border;
  RigidityMap vertex_rigidity;
};

template <typename TriangleMesh, typename NamedParameters>
auto read_face_graph_input(TriangleMesh& tm, const NamedParameters& np)
{
  typedef boost::graph_traits<std::remove_const_t<TriangleMesh> > GT;
  auto vpm = read_vertex_point_map(tm, np);
  auto gt = read_geom_traits<TriangleMesh>(np);
  auto vcm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_is_constrained),
                                    CGAL::Static_boolean_property_map<typename GT::vertex_descriptor, false>());
  auto ecm = choose_parameter(get_parameter(np, CGAL::internal_np::edge_is_constrained),
                                    CGAL::Static_boolean_property_map<typename GT::edge_descriptor, false>());
  auto rigidity = read_rigidity_map(np);
  return Face_graph_input<decltype(vpm), decltype(gt), decltype(vcm), decltype(ecm), decltype(rigidity)>{
      vpm, gt, vcm, ecm, choose_parameter(get_parameter(np, fairing_np::fair_region_border), false), rigidity};
}

/// Everything an entry reads of `np`: the description of its input, the settings, the policies.
template <typename Input, typename Policies>
struct Entry_parameters
{
  Input input;
  Engine_settings settings;
  Policies policies;
};

template <typename Input, typename NamedParameters>
auto entry_parameters(const Input& input, const NamedParameters& np)
{
  auto policies = read_fairing_policies(np);
  return Entry_parameters<Input, decltype(policies)>{input, read_engine_settings(np), std::move(policies)};
}

/// The parameters of `fair_mesh()` and `fairing_criteria()`.
template <typename TriangleMesh, typename NamedParameters>
auto read_fair_mesh_parameters(TriangleMesh& tm, const NamedParameters& np)
{
  return entry_parameters(read_face_graph_input(tm, np), np);
}

/// What a soup or a polyline entry reads of `np` besides the settings: vertices are keyed by their index,
/// edges (of a soup) by the pair of their vertex indices, the smaller first.
template <typename VertexConstraintMap, typename EdgeConstraintMap, typename RigidityMap>
struct Indexed_input
{
  VertexConstraintMap vertex_is_constrained;
  EdgeConstraintMap edge_is_feature;
  RigidityMap vertex_rigidity;
};

/// The parameters of `fair_triangle_soup()` and `fair_polyline()` (which has no edge map).
template <typename NamedParameters>
auto read_indexed_parameters(const NamedParameters& np)
{
  auto vcm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_is_constrained),
                                    CGAL::Static_boolean_property_map<std::size_t, false>());
  auto ecm = choose_parameter(get_parameter(np, CGAL::internal_np::edge_is_constrained),
                                    CGAL::Static_boolean_property_map<std::pair<std::size_t, std::size_t>, false>());
  auto rigidity = read_rigidity_map(np);
  return entry_parameters(Indexed_input<decltype(vcm), decltype(ecm), decltype(rigidity)>{vcm, ecm, rigidity}, np);
}

/// What `detect_feature_curves()` reads of `np`.
template <typename VertexPointMap, typename GeomTraits, typename CornerMap>
struct Feature_parameters
{
  Feature_settings settings;
  VertexPointMap vertex_point_map;
  GeomTraits geom_traits;
  CornerMap vertex_is_corner;
};

/// The parameters of `detect_feature_curves()`; a number may be given in any arithmetic type.
template <typename TriangleMesh, typename NamedParameters>
auto read_feature_parameters(const TriangleMesh& tm, const NamedParameters& np)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  Feature_settings s;
  s.angle = double(choose_parameter(get_parameter(np, fairing_np::feature_angle), s.angle));
  s.minimal_chain_length =
      std::size_t(choose_parameter(get_parameter(np, fairing_np::minimal_chain_length), s.minimal_chain_length));
  s.filter_passes = unsigned(choose_parameter(get_parameter(np, fairing_np::normal_filter_passes), s.filter_passes));
  s.filter_sigma = double(choose_parameter(get_parameter(np, fairing_np::normal_filter_sigma), s.filter_sigma));
  s.minimal_residual_decrease = double(
      choose_parameter(get_parameter(np, fairing_np::minimal_residual_decrease), s.minimal_residual_decrease));
  check_feature_settings(s);
  auto vpm = read_vertex_point_map(tm, np);
  auto gt = read_geom_traits<TriangleMesh>(np);
  auto corner = choose_parameter(get_parameter(np, fairing_np::vertex_is_corner_map),
                                       CGAL::Constant_property_map<typename GT::vertex_descriptor, bool>(false));
  return Feature_parameters<decltype(vpm), decltype(gt), decltype(corner)>{s, vpm, gt, corner};
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_READ_NAMED_PARAMETERS_H
