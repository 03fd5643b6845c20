// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The JSON report of fair-mesh (--report): the input, the parameters run
// with, each iteration, the timings and every counter of Fairing_statistics.

#ifndef SMF_CLI_REPORT_H
#define SMF_CLI_REPORT_H

#include "run_result.h"

#include <CGAL/Surface_mesh_fairing/version.h>

#include <nlohmann/json.hpp>

#include <ostream>

// The report is an ordered_json, which keeps the members in the order given.
// SMF_JSON_MEMBERS of nlohmann::json 3.11.2 converts to
// nlohmann::json alone, whose members are sorted: this one does the same
// for ordered_json, with the helper macros of nlohmann::json.
#define SMF_JSON_MEMBERS(Type, ...)                                                    \
  inline void to_json(nlohmann::ordered_json& nlohmann_json_j, const Type& nlohmann_json_t) \
  {                                                                                     \
    NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(NLOHMANN_JSON_TO, __VA_ARGS__))            \
  }

// The conversions are found by argument-dependent lookup, in the namespace of each type.
namespace CGAL {
namespace Surface_mesh_fairing {

NLOHMANN_JSON_SERIALIZE_ENUM(Fairing_criterion, {{Fairing_criterion::CURVATURE, "curvature"},
                                                 {Fairing_criterion::IRREGULARITY, "irregularity"},
                                                 {Fairing_criterion::NORMAL_FIELD, "normal_field"}})
NLOHMANN_JSON_SERIALIZE_ENUM(Stop_reason, {{Stop_reason::MAXIMUM_NUMBER_OF_ITERATIONS, "maximum_number_of_iterations"},
                                           {Stop_reason::MINIMAL_AVERAGE_MOVE, "minimal_average_move"},
                                           {Stop_reason::CONVERGED, "converged"},
                                           {Stop_reason::VISITOR_REQUEST, "visitor_request"},
                                           {Stop_reason::MAXIMUM_RUNNING_TIME, "maximum_running_time"}})

inline void to_json(nlohmann::ordered_json& j, const Fairing_criteria& c)
{
  j = {{"H_avg", c.H_avg}, {"U_avg", c.U_avg}, {"moving_vertices", c.number_of_moving_vertices}};
}

SMF_JSON_MEMBERS(Fairing_statistics, number_of_iterations, stop_reason, last_average_move,
                                   last_cycle_average_move, minimal_average_move, mean_edge_length,
                                   number_of_no_admissible_root_moves, number_of_degenerate_moves,
                                   number_of_reverted_moves, number_of_shortened_moves,
                                   number_of_moving_inner_vertices, number_of_moving_curve_vertices,
                                   number_of_boundary_loops, number_of_curves, number_of_corners,
                                   number_of_normal_field_iterations)

} // namespace Surface_mesh_fairing
} // namespace CGAL

namespace smf_cli {

SMF_JSON_MEMBERS(Repair_counts, input_vertices, input_faces, triangulated_polygons, duplicate_points,
                                   removed_polygons, isolated_points, non_manifold_edges, non_manifold_vertices,
                                   duplicated_vertices, reoriented_polygons, faces_without_source)
SMF_JSON_MEMBERS(Attribute_notes, kept, recomputed, changed, dropped)
SMF_JSON_MEMBERS(Timings, read, measure, detect, fair, write, total)

inline void to_json(nlohmann::ordered_json& j, const Iteration_record& it)
{
  j = {{"iteration", it.report.iteration},
           {"criterion", it.report.criterion},
           {"H_avg", it.report.H_avg},
           {"U_avg", it.report.U_avg},
           {"average_move", it.report.average_move},
           {"seconds", it.seconds}};
}

inline nlohmann::ordered_json parameters_json(const Run_result& r)
{
  const Fairing_settings& s = r.settings;
  nlohmann::ordered_json j = {
      {"preset", s.preset},
      {"iterations", s.iterations},
      {"curvature_rate", s.curvature_rate},
      {"irregularity_rate", s.irregularity_rate},
      {"schedule",
       {{"curvature_iterations", s.schedule.curvature_iterations},
        {"irregularity_iterations", s.schedule.irregularity_iterations}}},
      {"relative_min_move", s.relative_min_move},
      {"min_move", r.stats.minimal_average_move},
      {"min_decrease", s.min_decrease},
      {"safety", s.safety},
      {"normal_guidance", s.normal_guidance},
      {"constrain_boundary", s.constrain_boundary},
      {"memory", s.store_estimates ? "fast" : "low"},
      {"feature_angle", s.feature_angle},
      {"threads", s.threads}};
  const Rigidity_source& g = r.rigidity;
  if(!g.property.empty())
    j["rigidity"] = {{"property", g.property}, {"invert", g.invert}, {"min", g.min}, {"max", g.max},
                     {"rigid_vertices", g.rigid_vertices}};
  return j;
}

inline void write_report(std::ostream& os, const Run_result& r)
{
  const double edge = r.stats.mean_edge_length;
  const nlohmann::ordered_json j = {
      {"tool", "fair-mesh"},
      {"version", CGAL_SURFACE_MESH_FAIRING_VERSION},
      {"input",
       {{"file", r.input},
        {"vertices", r.vertices},
        {"faces", r.faces},
        {"boundary_loops", r.stats.number_of_boundary_loops},
        {"sharp_edges", r.sharp_edges},
        {"mean_edge_length", edge}}},
      {"repairs", r.repairs},
      {"output", {{"file", r.output}, {"attributes", r.attributes}}},
      {"parameters", parameters_json(r)},
      {"stop_reason", r.stats.stop_reason},
      {"criteria_at_start", r.before},
      {"criteria_at_end", r.after},
      {"displacement",
       {{"mean", r.moved.mean},
        {"max", r.moved.max},
        {"mean_in_edge_lengths", edge > 0. ? r.moved.mean / edge : 0.},
        {"max_in_edge_lengths", edge > 0. ? r.moved.max / edge : 0.}}},
      {"iterations", r.iterations},
      {"timings", r.time},
      {"peak_memory_bytes", r.peak_memory},
      {"peak_memory_bytes_per_vertex", r.vertices > 0 ? double(r.peak_memory) / double(r.vertices) : 0.},
      {"statistics", r.stats}};
  // A file name that is not UTF-8 is written with U+FFFD in place of its bad bytes.
  os << j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
}

} // namespace smf_cli

#undef SMF_JSON_MEMBERS

#endif // SMF_CLI_REPORT_H
