// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The JSON report of fair-mesh (--report): the input, the parameters run
// with, each iteration, the timings and every counter of Fairing_statistics.

#ifndef SMF_CLI_REPORT_H
#define SMF_CLI_REPORT_H

#include "json_writer.h"
#include "run_result.h"

#include <CGAL/Surface_mesh_fairing/version.h>

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace smf_cli {

inline const char* criterion_name(SMF::Fairing_criterion c)
{
  return c == SMF::Fairing_criterion::CURVATURE ? "curvature" : "irregularity";
}

inline const char* stop_reason_name(SMF::Stop_reason r)
{
  return r == SMF::Stop_reason::MINIMAL_AVERAGE_MOVE   ? "minimal_average_move"
         : r == SMF::Stop_reason::CONVERGED            ? "converged"
         : r == SMF::Stop_reason::VISITOR_REQUEST      ? "visitor_request"
         : r == SMF::Stop_reason::MAXIMUM_RUNNING_TIME ? "maximum_running_time"
                                                       : "maximum_number_of_iterations";
}

inline void write_criteria(Json_writer& json, const std::string& key, const SMF::Fairing_criteria& c)
{
  json.key(key).begin_object();
  json.member("H_avg", c.H_avg).member("U_avg", c.U_avg).member("moving_vertices", c.number_of_moving_vertices);
  json.end_object();
}

inline void write_parameters(Json_writer& json, const Run_result& r)
{
  const Fairing_settings& s = r.settings;
  json.key("parameters").begin_object();
  json.member("preset", s.preset)
      .member("iterations", s.iterations)
      .member("curvature_rate", s.curvature_rate)
      .member("irregularity_rate", s.irregularity_rate);
  json.key("schedule").begin_object();
  json.member("curvature_iterations", s.schedule.curvature_iterations)
      .member("irregularity_iterations", s.schedule.irregularity_iterations);
  json.end_object();
  json.member("relative_min_move", s.relative_min_move)
      .member("min_move", r.stats.minimal_average_move)
      .member("min_decrease", s.min_decrease)
      .member("safety", s.safety)
      .member("constrain_boundary", s.constrain_boundary)
      .member("feature_angle", s.feature_angle)
      .member("threads", s.threads);
  if(!r.rigidity.property.empty())
  {
    json.key("rigidity").begin_object();
    json.member("property", r.rigidity.property)
        .member("invert", r.rigidity.invert)
        .member("min", r.rigidity.min)
        .member("max", r.rigidity.max)
        .member("rigid_vertices", r.rigidity.rigid_vertices);
    json.end_object();
  }
  json.end_object();
}

inline void write_iterations(Json_writer& json, const Run_result& r)
{
  json.key("iterations").begin_array();
  for(const Iteration_record& it : r.iterations)
  {
    json.begin_object();
    json.member("iteration", it.report.iteration)
        .member("criterion", criterion_name(it.report.criterion))
        .member("H_avg", it.report.H_avg)
        .member("U_avg", it.report.U_avg)
        .member("average_move", it.report.average_move)
        .member("seconds", it.seconds);
    json.end_object();
  }
  json.end_array();
}

/// Every member of `Fairing_statistics`, by its name.
inline void write_statistics(Json_writer& json, const SMF::Fairing_statistics& s)
{
  json.key("statistics").begin_object();
  json.member("number_of_iterations", s.number_of_iterations)
      .member("stop_reason", stop_reason_name(s.stop_reason))
      .member("last_average_move", s.last_average_move)
      .member("last_cycle_average_move", s.last_cycle_average_move)
      .member("minimal_average_move", s.minimal_average_move)
      .member("mean_edge_length", s.mean_edge_length)
      .member("number_of_no_admissible_root_moves", s.number_of_no_admissible_root_moves)
      .member("number_of_degenerate_moves", s.number_of_degenerate_moves)
      .member("number_of_reverted_moves", s.number_of_reverted_moves)
      .member("number_of_shortened_moves", s.number_of_shortened_moves)
      .member("number_of_moving_inner_vertices", s.number_of_moving_inner_vertices)
      .member("number_of_moving_curve_vertices", s.number_of_moving_curve_vertices)
      .member("number_of_boundary_loops", s.number_of_boundary_loops)
      .member("number_of_curves", s.number_of_curves)
      .member("number_of_corners", s.number_of_corners);
  json.end_object();
}

inline void write_repairs(Json_writer& json, const Repair_counts& c)
{
  json.key("repairs").begin_object();
  json.member("input_vertices", c.input_vertices)
      .member("input_faces", c.input_faces)
      .member("triangulated_polygons", c.triangulated_polygons)
      .member("duplicate_points", c.duplicate_points)
      .member("removed_polygons", c.removed_polygons)
      .member("isolated_points", c.isolated_points)
      .member("non_manifold_edges", c.non_manifold_edges)
      .member("non_manifold_vertices", c.non_manifold_vertices)
      .member("duplicated_vertices", c.duplicated_vertices)
      .member("reoriented_polygons", c.reoriented_polygons)
      .member("faces_without_source", c.faces_without_source);
  json.end_object();
}

inline void write_attributes(Json_writer& json, const Attribute_notes& n)
{
  json.key("attributes").begin_object();
  const std::pair<const char*, const std::vector<std::string>*> lists[] = {
      {"kept", &n.kept}, {"recomputed", &n.recomputed}, {"dropped", &n.dropped}};
  for(const auto& list : lists)
  {
    json.key(list.first).begin_array();
    for(const std::string& item : *list.second)
      json.value(item);
    json.end_array();
  }
  json.end_object();
}

inline void write_report(std::ostream& os, const Run_result& r)
{
  const double edge = r.stats.mean_edge_length;
  Json_writer json(os);
  json.begin_object();
  json.member("tool", "fair-mesh").member("version", CGAL_SURFACE_MESH_FAIRING_VERSION);
  json.key("input").begin_object();
  json.member("file", r.input)
      .member("vertices", r.vertices)
      .member("faces", r.faces)
      .member("boundary_loops", r.stats.number_of_boundary_loops)
      .member("sharp_edges", r.sharp_edges)
      .member("mean_edge_length", edge);
  json.end_object();
  write_repairs(json, r.repairs);
  json.key("output").begin_object().member("file", r.output);
  write_attributes(json, r.attributes);
  json.end_object();
  write_parameters(json, r);
  json.member("stop_reason", stop_reason_name(r.stats.stop_reason));
  write_criteria(json, "criteria_at_start", r.before);
  write_criteria(json, "criteria_at_end", r.after);
  json.key("displacement").begin_object();
  json.member("mean", r.moved.mean)
      .member("max", r.moved.max)
      .member("mean_in_edge_lengths", edge > 0. ? r.moved.mean / edge : 0.)
      .member("max_in_edge_lengths", edge > 0. ? r.moved.max / edge : 0.);
  json.end_object();
  write_iterations(json, r);
  json.key("timings").begin_object();
  json.member("read", r.time.read)
      .member("measure", r.time.measure)
      .member("fair", r.time.fair)
      .member("write", r.time.write)
      .member("total", r.time.total);
  json.end_object();
  json.member("peak_memory_bytes", r.peak_memory)
      .member("peak_memory_bytes_per_vertex", r.vertices > 0 ? double(r.peak_memory) / double(r.vertices) : 0.);
  write_statistics(json, r.stats);
  json.end_object();
}

} // namespace smf_cli

#endif // SMF_CLI_REPORT_H
