// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The command line of fair-mesh: its options, their checks and --help.

#ifndef SMF_CLI_TOOL_OPTIONS_H
#define SMF_CLI_TOOL_OPTIONS_H

#include "arguments.h"
#include "cgal_data.h"
#include "file_checks.h"
#include "numbers.h"
#include "settings.h"
#include "text.h"

#include <CGAL/Surface_mesh_fairing/presets.h>
#include <CGAL/Surface_mesh_fairing/version.h>

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace smf_cli {

/// Threads fair-mesh may use: all cores with TBB, one without.
inline std::size_t available_threads()
{
#ifdef CGAL_LINKED_WITH_TBB
  return std::max(1u, std::thread::hardware_concurrency());
#else
  return 1;
#endif
}

/// What the command line asks for.
struct Tool_options
{
  std::string input;
  std::string output;
  std::string report;
  Requested_settings requested;
  std::size_t threads = available_threads();
  bool no_repair = false;
  std::string rigidity;  // a PLY vertex property, empty for none
  bool rigidity_invert = false;
  bool progress = false;
  bool quiet = false;
  bool help = false;
  bool version = false;
};

/// `faired_NAME.EXT` in the working directory for the input `NAME.EXT`.
inline std::string default_output(const std::string& input)
{
  return "faired_" + std::filesystem::path(input).filename().string();
}

/// The list of the presets' names: "paper, noise, regularity".
inline std::string preset_list()
{
  std::string list;
  for(const char* name : SMF::presets::names())
    list += (list.empty() ? "" : ", ") + std::string(name);
  return list;
}

inline std::string to_text(double x)
{
  std::ostringstream os;
  os << x;
  return os.str();
}

/// The options of fair-mesh, setting `o`; the help states the defaults.
inline std::vector<Option> tool_options(Tool_options& o)
{
  Requested_settings& r = o.requested;
  const std::size_t max_threads = 1024;
  return {
      {"--iterations", "N", "maximal number of iterations, 0 to " + std::to_string(maximum_iterations) +
                                " (default " + std::to_string(SMF::default_number_of_iterations) + ")",
       [&](const std::string& v) { r.iterations = to_iterations("--iterations", v); }},
      {"--curvature-rate", "L", "curvature diffusion rate lambda, in (0, 1) (default " +
                                    to_text(SMF::default_curvature_diffusion_rate) + ")",
       [&](const std::string& v) { r.curvature_rate = to_rate("--curvature-rate", v); }},
      {"--irregularity-rate", "LU", "irregularity diffusion rate lambda_u, in (0, 1) (default " +
                                        to_text(SMF::default_irregularity_diffusion_rate) + ")",
       [&](const std::string& v) { r.irregularity_rate = to_rate("--irregularity-rate", v); }},
      {"--schedule", "C:I", "C curvature iterations, then I irregularity iterations, and again (default " +
                                 schedule_text(SMF::Fairing_schedule()) + ")",
       [&](const std::string& v) { r.schedule = to_schedule("--schedule", v); }},
      {"--min-move", "X", "stop once the vertices move by less than X mean edge lengths on average over a cycle "
                          "of the schedule (default " + to_text(SMF::default_relative_minimal_average_move) + ")",
       [&](const std::string& v) { r.relative_min_move = to_non_negative("--min-move", v); }},
      {"--min-decrease", "R", "stop once that average fell by less than the fraction R, in [0, 1), over the last "
                              "10 cycles; 0 never (default " + to_text(SMF::default_minimal_move_decrease) +
                              ", the noise preset 0.2)",
       [&](const std::string& v) { r.min_decrease = to_fraction("--min-decrease", v); }},
      {"--no-safety", "", "let moves fold faces, as the paper does (default: shorten or undo such moves)",
       [&](const std::string&) { r.no_safety = true; }},
      {"--constrain-boundary", "", "keep the boundary vertices in place (default: boundary loops are faired too)",
       [&](const std::string&) { r.constrain_boundary = true; }},
      {"--features", "auto|DEG", "detect feature curves with detect_feature_curves() and fair them as curves: "
                                 "auto at its default angle (" + to_text(SMF::default_feature_angle) +
                                 " degrees), DEG at that dihedral angle (default: none; the cad preset: auto)",
       [&](const std::string& v) { r.feature_angle = v == "auto" ? SMF::default_feature_angle : to_angle("--features", v); }},
      {"--sharp-angle", "DEG", "the same as --features DEG",
       [&](const std::string& v) { r.feature_angle = to_angle("--sharp-angle", v); }},
      {"--preset", "NAME", "start from the parameters of a preset: " + preset_list() +
                               " (default paper); the options above override it",
       [&](const std::string& v) {
         if(!SMF::presets::with_preset(v, [](const auto&) {}))
           throw Usage_error("unknown preset '" + v + "' (choose from " + preset_list() + ")");
         r.preset = v;
       }},
      {"--threads", "N", "threads, 1 to " + std::to_string(max_threads) + " (default " +
                             std::to_string(available_threads()) + ", the cores of this machine)",
       [&, max_threads](const std::string& v) {
         o.threads = to_count("--threads", v, 1, max_threads);
#ifndef CGAL_LINKED_WITH_TBB
         if(o.threads > 1)
           throw Usage_error("--threads must be 1: this fair-mesh was built without TBB");
#endif
       }},
      {"--no-repair", "", "refuse an input that is not a triangle mesh (default: triangulate its polygons and "
                          "repair it with CGAL's soup repair, and say so)",
       [&](const std::string&) { o.no_repair = true; }},
      {"--rigidity", "PROPERTY[:invert]", "how rigid each vertex is, from a vertex property of a PLY input "
                                          "(confidence, quality, ...) rescaled from its [min, max] to [0, 1]: "
                                          "vertices at the maximum stay in place, at the minimum move freely, "
                                          "between them move less; :invert makes the minimum rigid (default: none)",
       [&](const std::string& v) {
         const std::size_t colon = v.find(':');
         o.rigidity = v.substr(0, colon);
         o.rigidity_invert = colon != std::string::npos;
         if(o.rigidity.empty() || (colon != std::string::npos && v.substr(colon + 1) != "invert"))
           throw Usage_error("--rigidity takes PROPERTY or PROPERTY:invert, not '" + v + "'");
       }},
      {"--report", "FILE.json", "also write everything measured, iteration by iteration, as JSON (default: none)",
       [&](const std::string& v) { o.report = v; }},
      {"--progress", "", "show the progress on stderr: a bar on a terminal, a line per 5 % otherwise",
       [&](const std::string&) { o.progress = true; }},
      {"--quiet", "", "print no summary on stdout (errors still go to stderr)",
       [&](const std::string&) { o.quiet = true; }},
      {"--help", "", "print this help and exit", [&](const std::string&) { o.help = true; }},
      {"--version", "", "print the version and exit", [&](const std::string&) { o.version = true; }}};
}

/// Whether `a` and `b` name the same file, which need not exist.
inline bool same_file_name(const std::string& a, const std::string& b)
{
  std::error_code ec;
  return std::filesystem::weakly_canonical(std::filesystem::absolute(a), ec) ==
         std::filesystem::weakly_canonical(std::filesystem::absolute(b), ec);
}

/// The command line of fair-mesh, checked: usage errors throw `Usage_error`.
inline Tool_options parse_tool_options(int argc, char* argv[])
{
  Tool_options o;
  const std::vector<std::string> files = parse_arguments(argc, argv, tool_options(o), 2, "INPUT and OUTPUT");
  o.input = files.size() > 0 ? files[0] : default_input();
  o.output = files.size() > 1 ? files[1] : default_output(o.input);
  if(!o.report.empty() && same_file_name(o.report, o.output))
    throw Usage_error("--report " + o.report + " is the OUTPUT too");
  if(!o.rigidity.empty() && extension_of(o.input) != "ply")
    throw Usage_error("--rigidity needs a .ply INPUT, whose vertex property it reads");
  return o;
}

/// One line per preset with the values it runs with.
inline void print_presets(std::ostream& os)
{
  for(const char* name : SMF::presets::names())
    SMF::presets::with_preset(name, [&](const auto& preset) {
      Requested_settings r;
      r.preset = name;
      const Fairing_settings s = settings_of(preset, r, 1);
      os << "  " << std::left << std::setw(12) << name << " lambda " << s.curvature_rate << ", lambda_u "
         << s.irregularity_rate << ", " << s.iterations << " iterations, schedule " << schedule_text(s.schedule)
         << ", min decrease " << s.min_decrease << "\n";
    });
}

inline void print_tool_help(std::ostream& os)
{
  Tool_options o;
  os << "Usage: fair-mesh [OPTIONS] [INPUT [OUTPUT]]\n"
     << "Fairs a triangle mesh: removes noise and makes the triangles more regular, without shrinking the\n"
     << "surface or changing its shape (Kostliva, Sara, Matyskova, ISVC 2008). Boundary loops are faired as\n"
     << "curves.\n\n"
     << "  INPUT   the triangle mesh to fair, default " << default_input() << "\n"
     << "  OUTPUT  where the result goes, default faired_INPUT in the working directory\n"
     << "Formats (from the extension, for INPUT and OUTPUT): " << mesh_format_list() << "\n\n"
     << "Options:\n";
  print_options(os, tool_options(o));
  os << "\nPresets:\n";
  print_presets(os);
  os << "\nThe summary goes to stdout, the progress and errors to stderr.\n" << exit_codes_help();
}

inline void print_version(std::ostream& os)
{
  os << "fair-mesh " << CGAL_SURFACE_MESH_FAIRING_VERSION << " (Surface_mesh_fairing, CGAL " << CGAL_VERSION_STR
#ifdef CGAL_LINKED_WITH_TBB
     << ", TBB"
#endif
     << ")\n";
}

} // namespace smf_cli

#endif // SMF_CLI_TOOL_OPTIONS_H
