// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The summary of fair-mesh on stdout, in plain words.

#ifndef SMF_CLI_SUMMARY_H
#define SMF_CLI_SUMMARY_H

#include "run_result.h"
#include "text.h"

#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace smf_cli {

/// Why the fairing stopped.
inline std::string stop_text(const Run_result& r)
{
  const SMF::Fairing_statistics& s = r.stats;
  if(s.stop_reason == SMF::Stop_reason::MAXIMUM_NUMBER_OF_ITERATIONS)
    return "it reached the iteration limit (" + std::to_string(r.settings.iterations) + ")";
  if(s.number_of_iterations == 0)
    return "no vertex can move (all are constrained, isolated, corners, or on boundary loops of fewer than 5 vertices)";
  if(s.stop_reason == SMF::Stop_reason::CONVERGED)
    return "the moves had settled: their average over a cycle of the schedule fell by less than " +
           short_number(100. * r.settings.min_decrease) + " % over the last 10 cycles";
  return "the vertices moved less than " + length_text(s.minimal_average_move, s.mean_edge_length) +
         " on average over the last cycle of the schedule";
}

/// Before and after, with the change in percent.
inline std::string change_text(double before, double after)
{
  std::string text = short_number(before) + " before, " + short_number(after) + " after";
  if(before > 0.)
    text += " (" + short_number(100. * (after - before) / before) + " %)";
  return text;
}

/// The line on the feature curves --features found, if asked for.
inline std::string features_text(const Run_result& r)
{
  if(r.settings.feature_angle == 0.)
    return "";
  std::ostringstream os;
  os << "Features: " << count_text(r.sharp_edges, "edge") << " on feature curves detected at "
     << r.settings.feature_angle << " degrees in " << duration_text(r.time.detect) << ".\n";
  return os.str();
}

/// The list "a, b and c".
inline std::string list_text(const std::vector<std::string>& items)
{
  std::string text;
  for(std::size_t i = 0; i < items.size(); ++i)
    text += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
  return text;
}

/// The line on the repairs of the input, if any.
inline std::string repairs_text(const Run_result& r)
{
  const Repair_counts& c = r.repairs;
  if(!c.any())
    return "";
  std::vector<std::string> done;
  const auto add = [&](std::size_t n, const char* one, const char* many) {
    if(n > 0)
      done.push_back(std::to_string(n) + " " + (n == 1 ? one : many));
  };
  add(c.triangulated_polygons, "polygon of more than 3 sides triangulated",
      "polygons of more than 3 sides triangulated");
  add(c.duplicate_points, "duplicate point merged", "duplicate points merged");
  add(c.removed_polygons, "degenerate or duplicate face removed", "degenerate or duplicate faces removed");
  add(c.isolated_points, "vertex of no face removed", "vertices of no face removed");
  add(c.non_manifold_edges, "non-manifold edge separated", "non-manifold edges separated");
  add(c.non_manifold_vertices, "non-manifold vertex separated", "non-manifold vertices separated");
  add(c.duplicated_vertices, "vertex duplicated to separate them", "vertices duplicated to separate them");
  add(c.reoriented_polygons, "face reoriented", "faces reoriented");
  add(c.faces_without_source, "new face without attributes of its own", "new faces without attributes of their own");
  std::string text = "Repaired the input with CGAL (--no-repair refuses such input): " + list_text(done) + ".";
  if(c.input_vertices != r.vertices || c.input_faces != r.faces)
    text += " It had " + std::to_string(c.input_vertices) + " vertices and " + std::to_string(c.input_faces) +
            " faces; the faired mesh has " + std::to_string(r.vertices) + " and " + std::to_string(r.faces) + ".";
  return text + "\n";
}

/// The line on --rigidity, if asked for.
inline std::string rigidity_text(const Rigidity_source& s)
{
  if(s.property.empty())
    return "";
  return "Rigidity: vertex property " + s.property + " from " + short_number(s.invert ? s.max : s.min) +
         " (moves freely) to " + short_number(s.invert ? s.min : s.max) + " (stays in place); " +
         std::to_string(s.rigid_vertices) + " vertices stay in place.\n";
}

/// The line on what the output keeps of the input's attributes.
inline std::string attributes_text(const Attribute_notes& n)
{
  std::string text;
  if(!n.kept.empty())
    text += "kept " + list_text(n.kept);
  if(!n.recomputed.empty())
    text += (text.empty() ? "" : "; ") + std::string("recomputed for the faired surface ") + list_text(n.recomputed);
  if(!n.changed.empty())
    text += (text.empty() ? "" : "; ") + std::string("changed ") + list_text(n.changed);
  if(!n.dropped.empty())
    text += (text.empty() ? "" : "; ") + std::string("dropped ") + list_text(n.dropped);
  return text.empty() ? "" : "Attributes: " + text + ".\n";
}

inline void print_summary(std::ostream& os, const Run_result& r)
{
  const SMF::Fairing_statistics& s = r.stats;
  const Fairing_settings& p = r.settings;
  const double edge = s.mean_edge_length;
  os << "Read " << r.input << " in " << duration_text(r.time.read) << ": " << r.vertices << " vertices, " << r.faces
     << " faces, " << count_text(s.number_of_boundary_loops, "boundary loop") << ", mean edge length " << short_number(edge)
     << ".\n"
     << "Parameters: preset " << p.preset << ", curvature rate " << p.curvature_rate << ", irregularity rate "
     << p.irregularity_rate << ", schedule " << schedule_text(p.schedule) << ", fold safety " << (p.safety ? "on" : "off")
     << (p.normal_guidance ? ", normal guidance on" : "") << ", boundary "
     << (p.constrain_boundary ? "kept in place" : "faired") << ".\n"
     << repairs_text(r) << features_text(r) << rigidity_text(r.rigidity)
     << "Ran " << count_text(s.number_of_iterations, "iteration") << " in " << duration_text(r.time.fair) << " on "
     << count_text(p.threads, "thread") << " and stopped because " << stop_text(r) << ".\n"
     << "Vertices free to move: " << s.number_of_moving_inner_vertices << " inside the surface, "
     << s.number_of_moving_curve_vertices << " on " << count_text(s.number_of_curves, "curve")
     << " (boundaries and features), which end at " << count_text(s.number_of_corners, "fixed corner") << ".\n"
     << "Vertices moved from the input by " << length_text(r.moved.mean, edge) << " on average, at most "
     << length_text(r.moved.max, edge) << ".\n"
     << "Mean curvature magnitude (H_avg): " << change_text(r.before.H_avg, r.after.H_avg) << ".\n"
     << "Mean irregularity of the triangles (U_avg): " << change_text(r.before.U_avg, r.after.U_avg) << ".\n"
     << "Vertex moves skipped (a vertex counts once per iteration it stayed in place): "
     << s.number_of_no_admissible_root_moves << " because the target curvature was out of reach, "
     << s.number_of_degenerate_moves << " because their neighbourhood was degenerate.\n"
     << "Moves limited so as not to fold a face: " << s.number_of_shortened_moves << " shortened, "
     << s.number_of_reverted_moves << " undone.\n"
     << "Wrote " << r.output << " in " << duration_text(r.time.write) << "; " << duration_text(r.time.total)
     << " in all.\n"
     << attributes_text(r.attributes);
}

} // namespace smf_cli

#endif // SMF_CLI_SUMMARY_H
