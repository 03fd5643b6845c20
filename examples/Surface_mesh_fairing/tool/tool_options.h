// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The command line of fair-mesh: its options (CLI11 parses them), their
// checks and --help.

#ifndef SMF_CLI_TOOL_OPTIONS_H
#define SMF_CLI_TOOL_OPTIONS_H

#include "cgal_data.h"
#include "file_checks.h"
#include "settings.h"
#include "text.h"
#include "tool_presets.h"

#include <CGAL/Surface_mesh_fairing/version.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

namespace smf_cli {

/// More iterations than any use needs: a typo such as an extra digit, or a
/// negative number, is refused instead of running for hours.
constexpr std::size_t maximum_iterations = 100000;
constexpr std::size_t maximum_threads = 1024;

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

// The values are read with std::from_chars, not CLI11's conversions, which
// take leading blanks, octal and hexadecimal: the whole argument must be a
// decimal number ("10x" and " 3" are refused).

/// `text` as a whole number from `low` to `high`; `what` names it in the error.
inline std::size_t to_count(const std::string& what, const std::string& text, std::size_t low, std::size_t high)
{
  std::size_t n = 0;
  const char* end = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(text.data(), end, n);
  if(text.empty() || r.ptr != end || r.ec != std::errc() || n < low || n > high)
    throw Usage_error(what + " must be a whole number from " + std::to_string(low) + " to " +
                      std::to_string(high) + ", not '" + text + "'");
  return n;
}

/// `text` as a finite number that `in_range` accepts, which `range` describes in the error.
template <typename InRange>
double to_number(const std::string& what, const std::string& text, InRange in_range, const std::string& range)
{
  double x = 0.;
  const char* end = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(text.data(), end, x);
  if(text.empty() || r.ptr != end || r.ec != std::errc() || !std::isfinite(x))
    throw Usage_error(what + " must be a number, not '" + text + "'");
  if(!in_range(x))
    throw Usage_error(what + " must " + range + ", not '" + text + "'");
  return x;
}

/// A diffusion rate, which the paper takes in the open interval (0, 1).
inline double to_rate(const std::string& what, const std::string& text)
{
  return to_number(what, text, [](double x) { return x > 0. && x < 1.; }, "lie strictly between 0 and 1");
}

/// An angle in degrees, strictly between 0 and 180.
inline double to_angle(const std::string& what, const std::string& text)
{
  return to_number(what, text, [](double x) { return x > 0. && x < 180.; },
                   "lie strictly between 0 and 180 degrees");
}

/// A schedule `C:I`: C curvature iterations, then I irregularity
/// iterations, at least one of them.
inline SMF::Fairing_schedule to_schedule(const std::string& what, const std::string& text)
{
  const std::size_t colon = text.find(':');
  if(colon == std::string::npos)
    throw Usage_error(what + " must be C:I (curvature and irregularity iterations a cycle), not '" + text + "'");
  SMF::Fairing_schedule s;
  s.curvature_iterations = to_count(what + " C", text.substr(0, colon), 0, maximum_iterations);
  s.irregularity_iterations = to_count(what + " I", text.substr(colon + 1), 0, maximum_iterations);
  if(s.curvature_iterations + s.irregularity_iterations == 0)
    throw Usage_error(what + " must run at least one iteration a cycle, not '" + text + "'");
  return s;
}

/// `faired_NAME.EXT` in the working directory for the input `NAME.EXT`.
inline std::string default_output(const std::string& input)
{
  return "faired_" + std::filesystem::path(input).filename().string();
}

inline std::string to_text(double x)
{
  std::ostringstream os;
  os << x;
  return os.str();
}

/// The options of fair-mesh as a CLI11 application, with what each one sets
/// in `o` once the command line is parsed; the help states the defaults.
class Tool_command_line
{
public:
  explicit Tool_command_line(Tool_options& o);

  /// Parses and checks the command line into `o`: usage errors throw `Usage_error`.
  void parse(int argc, char* argv[], Tool_options& o);

  std::string help() const { return app_.help(); }

private:
  using Setter = std::function<void(const std::string&)>;

  /// An option that takes a value named `value_name`.
  void value(const std::string& name, const std::string& value_name, const std::string& help, Setter set)
  {
    setters_.emplace_back(app_.add_option(name, help)->type_name(value_name)->expected(0, 1), std::move(set));
  }

  /// An option without a value.
  void flag(const std::string& name, const std::string& help, bool& set)
  {
    setters_.emplace_back(app_.add_flag(name, help), [&set](const std::string&) { set = true; });
  }

  CLI::App app_{"", "fair-mesh"};
  CLI::Option* files_[2];
  std::vector<std::pair<CLI::Option*, Setter> > setters_;
};

/// The whole help text (CLI11 would print its own layout).
class Tool_help : public CLI::Formatter
{
public:
  std::string make_help(const CLI::App* app, std::string, CLI::AppFormatMode) const override;
};

inline Tool_command_line::Tool_command_line(Tool_options& o)
{
  Requested_settings& r = o.requested;
  app_.formatter(std::make_shared<Tool_help>());
  app_.set_help_flag();  // -h and --help are ours, listed in their place
  app_.allow_extras();   // for messages of our own
  app_.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  files_[0] = app_.add_option("INPUT");
  files_[1] = app_.add_option("OUTPUT");
  value("--iterations", "N", "maximal number of iterations, 0 to " + std::to_string(maximum_iterations) +
                                 " (default " + std::to_string(SMF::default_number_of_iterations) + ")",
        [&](const std::string& v) { r.iterations = to_count("--iterations", v, 0, maximum_iterations); });
  value("--curvature-rate", "L", "curvature diffusion rate lambda, in (0, 1) (default " +
                                     to_text(SMF::default_curvature_diffusion_rate) + ")",
        [&](const std::string& v) { r.curvature_rate = to_rate("--curvature-rate", v); });
  value("--irregularity-rate", "LU", "irregularity diffusion rate lambda_u, in (0, 1) (default " +
                                         to_text(SMF::default_irregularity_diffusion_rate) + ")",
        [&](const std::string& v) { r.irregularity_rate = to_rate("--irregularity-rate", v); });
  value("--schedule", "C:I", "C curvature iterations, then I irregularity iterations, and again (default " +
                                 schedule_text(SMF::Fairing_schedule()) + ")",
        [&](const std::string& v) { r.schedule = to_schedule("--schedule", v); });
  value("--min-move", "X", "stop once the vertices move by less than X mean edge lengths on average over a cycle "
                           "of the schedule (default " + to_text(SMF::default_relative_minimal_average_move) + ")",
        [&](const std::string& v) {
          r.relative_min_move = to_number("--min-move", v, [](double x) { return x >= 0.; }, "not be negative");
        });
  value("--min-decrease", "R", "stop once that average fell by less than the fraction R, in [0, 1), over the last "
                               "10 cycles; 0 never (default " + to_text(SMF::default_minimal_move_decrease) +
                               ", the noise preset 0.2)",
        [&](const std::string& v) {
          r.min_decrease = to_number("--min-decrease", v, [](double x) { return x >= 0. && x < 1.; }, "lie in [0, 1)");
        });
  flag("--no-safety", "let moves fold faces, as the paper does (default: shorten or undo such moves)", r.no_safety);
  flag("--constrain-boundary", "keep the boundary vertices in place (default: boundary loops are faired too)",
       r.constrain_boundary);
  value("--features", "auto|DEG", "detect feature curves with detect_feature_curves() and fair them as curves: "
                                  "auto at its default angle (" + to_text(SMF::default_feature_angle) +
                                  " degrees), DEG at that dihedral angle (default: none); the curves turn the cad preset's normal"
                                  " guidance off",
        [&](const std::string& v) {
          r.feature_angle = v == "auto" ? SMF::default_feature_angle : to_angle("--features", v);
        });
  value("--sharp-angle", "DEG", "the same as --features DEG",
        [&](const std::string& v) { r.feature_angle = to_angle("--sharp-angle", v); });
  value("--preset", "NAME", "start from the parameters of a preset: " + preset_list() +
                                " (default paper); the options above override it",
        [&](const std::string& v) {
          if(!with_preset(v, [](const auto&) {}))
            throw Usage_error("unknown preset '" + v + "' (choose from " + preset_list() + ")");
          r.preset = v;
        });
  value("--threads", "N", "threads, 1 to " + std::to_string(maximum_threads) + " (default " +
                              std::to_string(available_threads()) + ", the cores of this machine)",
        [&](const std::string& v) {
          o.threads = to_count("--threads", v, 1, maximum_threads);
#ifndef CGAL_LINKED_WITH_TBB
          if(o.threads > 1)
            throw Usage_error("--threads must be 1: this fair-mesh was built without TBB");
#endif
        });
  value("--memory", "low|fast", "low estimates the curvature again in step 4 instead of storing it; fast "
                                "stores it: the same result with about 70 bytes more per vertex, fairing up "
                                "to a tenth faster (default: low)",
        [&](const std::string& v) {
          if(v != "low" && v != "fast")
            throw Usage_error("--memory takes low or fast, not '" + v + "'");
          r.store_estimates = v == "fast";
        });
  flag("--no-repair", "refuse an input that is not a triangle mesh (default: triangulate its polygons and "
                      "repair it with CGAL's soup repair, and say so)", o.no_repair);
  value("--rigidity", "PROPERTY[:invert]", "how rigid each vertex is, from a vertex property of a PLY input "
                                           "(confidence, quality, ...) rescaled from its [min, max] to [0, 1]: "
                                           "vertices at the maximum stay in place, at the minimum move freely, "
                                           "between them move less; :invert makes the minimum rigid (default: none)",
        [&](const std::string& v) {
          const std::size_t colon = v.find(':');
          o.rigidity = v.substr(0, colon);
          o.rigidity_invert = colon != std::string::npos;
          if(o.rigidity.empty() || (colon != std::string::npos && v.substr(colon + 1) != "invert"))
            throw Usage_error("--rigidity takes PROPERTY or PROPERTY:invert, not '" + v + "'");
        });
  value("--report", "FILE.json", "also write everything measured, iteration by iteration, as JSON (default: none)",
        [&](const std::string& v) { o.report = v; });
  flag("--progress", "show the progress on stderr: a bar on a terminal, a line per 5 % otherwise", o.progress);
  flag("--quiet", "print no summary on stdout (errors still go to stderr)", o.quiet);
  flag("-h,--help", "print this help and exit", o.help);
  flag("--version", "print the version and exit", o.version);
}

/// The option's name with its dashes, `--help` for `-h,--help`.
inline std::string long_name(const CLI::Option* o)
{
  return "--" + o->get_lnames().front();
}

inline void Tool_command_line::parse(int argc, char* argv[], Tool_options& o)
{
  try
  {
    app_.parse(argc, argv);
  }
  catch(const CLI::ParseError& e)
  {
    throw Usage_error(e.what());
  }
  // CLI11 leaves aside what it does not know: an unknown option, a third
  // file name, and the `--` before file names.
  std::vector<std::string> extras = app_.remaining();
  extras.erase(std::remove(extras.begin(), extras.end(), "--"), extras.end());
  if(!extras.empty())
  {
    const std::string& arg = extras.front();
    // A negative number is a file name to CLI11, and so a third one.
    if(arg.size() > 1 && arg[0] == '-' && !std::isdigit(static_cast<unsigned char>(arg[1])))
      throw Usage_error("unknown option '" + arg.substr(0, arg.find('=')) + "'");
    throw Usage_error("too many arguments: '" + arg + "' (expected at most INPUT and OUTPUT)");
  }
  for(const auto& [option, set] : setters_)
  {
    const std::string name = long_name(option);
    if(option->count() > 1)
      throw Usage_error(name + " is given more than once");
    if(option->count() == 0)
      continue;
    const std::string& v = option->results().front();
    const std::string value_name = option->get_type_name();
    if(value_name.empty() && v != "true")  // CLI11 keeps the VALUE of --flag=VALUE
      throw Usage_error(name + " takes no value");
    if(!value_name.empty() && v.empty())  // --name, or --name=, without a value
      throw Usage_error(name + " needs a value " + value_name);
    set(v);
  }
  o.input = files_[0]->count() > 0 ? files_[0]->results().front() : default_input();
  o.output = files_[1]->count() > 0 ? files_[1]->results().front() : default_output(o.input);
}

/// The command line of fair-mesh, checked: usage errors throw `Usage_error`.
inline Tool_options parse_tool_options(int argc, char* argv[])
{
  Tool_options o;
  Tool_command_line(o).parse(argc, argv, o);
  // fair-mesh never replaces its input, nor one output by the other.
  if(same_file(o.output, o.input))
    throw Usage_error("OUTPUT " + o.output + " is the INPUT " + o.input +
                      " (the same file): fair-mesh does not replace its input; give another OUTPUT");
  if(!o.report.empty() && same_file(o.report, o.input))
    throw Usage_error("--report " + o.report + " is the INPUT " + o.input + " (the same file)");
  if(!o.report.empty() && same_file(o.report, o.output))
    throw Usage_error("--report " + o.report + " is the OUTPUT too");
  if(!o.rigidity.empty() && extension_of(o.input) != "ply")
    throw Usage_error("--rigidity needs a .ply INPUT, whose vertex property it reads");
  return o;
}

/// Prints the options of `app`, their help wrapped to 100 columns.
inline void print_options(std::ostream& os, const CLI::App& app)
{
  const std::size_t indent = 27, width = 100;
  for(const CLI::Option* o : app.get_options([](const CLI::Option* o) { return o->nonpositional(); }))
  {
    const std::string value_name = o->get_type_name();
    const std::string head = long_name(o) + (value_name.empty() ? "" : " " + value_name);
    os << "  " << std::left << std::setw(int(indent - 3)) << head << " ";
    std::istringstream words(o->get_description());
    std::size_t column = indent;
    for(std::string word; words >> word; column += word.size())
    {
      if(column > indent && column + 1 + word.size() > width)
      {
        os << "\n" << std::string(indent, ' ');
        column = indent;
      }
      if(column > indent)
      {
        os << ' ';
        ++column;
      }
      os << word;
    }
    os << "\n";
  }
}

/// One line per preset with the values it runs with.
inline void print_presets(std::ostream& os)
{
  for_each_preset([&](const char* name, const auto& preset) {
    Requested_settings r;
    r.preset = name;
    const Fairing_settings s = settings_of(preset, r, 1);
    os << "  " << std::left << std::setw(12) << name << " lambda " << s.curvature_rate << ", lambda_u "
       << s.irregularity_rate << ", " << s.iterations << " iterations, schedule " << schedule_text(s.schedule)
       << ", min decrease " << s.min_decrease << (s.normal_guidance ? ", normal guidance" : "") << "\n";
  });
}

/// What fair-mesh reads, and what it does with its files: the long form is the manual's page.
inline const char* files_help()
{
  return "Files: PLY (ASCII, binary of either byte order; every scalar type, lists with any integer count\n"
         "type, any element), OBJ and OFF (ASCII [ST][C][N][4][n]OFF, binary [ST][N][4]OFF BINARY) are read\n"
         "by fair-mesh and written back with all they hold; STL and TS by CGAL. A record is a line (LF or CRLF;\n"
         "a UTF-8 byte order mark may start the file); every count and index must be a whole number the file\n"
         "holds. Refused: binary COFF, polygons whose sides cross.\n"
         "OUTPUT and --report may be neither INPUT nor each other (the same file, through links too: exit code\n"
         "2; there is no in-place mode), nor a FIFO or device. Each is written whole under a new name beside\n"
         "it, then renamed.\n";
}

inline std::string Tool_help::make_help(const CLI::App* app, std::string, CLI::AppFormatMode) const
{
  std::ostringstream os;
  os << "Usage: fair-mesh [OPTIONS] [INPUT [OUTPUT]]\n"
     << "Fairs a triangle mesh: removes noise and makes the triangles more regular, without shrinking the\n"
     << "surface or changing its shape (Kostliva, Sara, Matyskova, ISVC 2008). Boundary loops are faired as\n"
     << "curves.\n\n"
     << "  INPUT   the triangle mesh to fair, default " << default_input() << "\n"
     << "  OUTPUT  where the result goes, default faired_INPUT in the working directory\n"
     << "Formats (from the extension, for INPUT and OUTPUT): " << mesh_format_list() << "\n"
     << files_help() << "\n"
     << "Options:\n";
  print_options(os, *app);
  os << "\nPresets:\n";
  print_presets(os);
  os << "\nThe summary goes to stdout, the progress and errors to stderr.\n" << exit_codes_help();
  return os.str();
}

inline void print_tool_help(std::ostream& os)
{
  Tool_options o;
  os << Tool_command_line(o).help();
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
