// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// fair-mesh: fairs a triangle mesh file from the command line and says in
// plain words what it did. `fair-mesh --help` lists the options.
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/detect_feature_curves.h>

#include "mesh_io.h"

#include "errors.h"
#include "fairing_log.h"
#include "file_checks.h"
#include "peak_memory.h"
#include "pending_file.h"
#include "report.h"
#include "tool_presets.h"
#include "summary.h"
#include "tool_options.h"

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <optional>
#include <sstream>
#include <vector>

namespace SMF = CGAL::Surface_mesh_fairing;

namespace {

/// The vertices fair-mesh keeps in place: those on the boundary with --constrain-boundary, else none.
Mesh::Property_map<Mesh::Vertex_index, bool> constrained_vertices(Mesh& mesh, bool constrain_boundary)
{
  auto fixed = mesh.add_property_map<Mesh::Vertex_index, bool>("v:fair_mesh_constrained", false).first;
  if(constrain_boundary)
    for(Mesh::Halfedge_index h : halfedges(mesh))
      if(is_border(h, mesh))
        fixed[target(h, mesh)] = true;
  return fixed;
}

/// The edges of the feature curves detect_feature_curves() finds at
/// `s.feature_angle` degrees; none without --features.
Mesh::Property_map<Mesh::Edge_index, bool> feature_edges(Mesh& mesh, const smf_cli::Fairing_settings& s,
                                                         std::size_t& count)
{
  auto sharp = mesh.add_property_map<Mesh::Edge_index, bool>("e:fair_mesh_sharp", false).first;
  count = 0;
  if(s.feature_angle > 0.)
    count = SMF::detect_feature_curves<CGAL::Parallel_if_available_tag>(
                mesh, sharp, SMF::parameters::feature_angle(s.feature_angle)).feature_edges;
  return sharp;
}

/// How far each vertex is from its input position `input[i]`: the distances
/// without their squares, and their mean as a running mean, neither of which
/// overflows at 1e300 nor underflows at 1e-300.
smf_cli::Displacement displacement(const std::vector<K::Point_3>& input, const Mesh& mesh)
{
  smf_cli::Displacement d;
  std::size_t i = 0;
  for(Mesh::Vertex_index v : vertices(mesh))
  {
    const K::Vector_3 m = mesh.point(v) - input[i++];
    const double distance = std::hypot(m.x(), m.y(), m.z());
    d.mean += (distance - d.mean) / double(i);
    d.max = std::max(d.max, distance);
  }
  return d;
}

/// Runs fair_mesh() with `np`, and the rigidity map if there is one.
template <typename NamedParameters>
SMF::Fairing_statistics fair_with(Mesh& mesh, const NamedParameters& np,
                                  const std::optional<Mesh::Property_map<Mesh::Vertex_index, double> >& rigidity)
{
  if(rigidity)
    return SMF::fair_mesh<CGAL::Parallel_if_available_tag>(mesh, np.vertex_rigidity_map(*rigidity));
  return SMF::fair_mesh<CGAL::Parallel_if_available_tag>(mesh, np);
}

/// Fairs `mesh` with the preset `preset` and the options, filling `r`.
template <typename Preset>
void fair(Mesh& mesh, const Preset& preset, const smf_cli::Tool_options& o,
          const std::optional<Mesh::Property_map<Mesh::Vertex_index, double> >& rigidity, smf_cli::Progress& progress,
          smf_cli::Run_result& r)
{
  r.settings = smf_cli::settings_of(preset, o.requested, o.threads);
  const auto fixed = constrained_vertices(mesh, r.settings.constrain_boundary);
  try
  {
#ifdef CGAL_LINKED_WITH_TBB
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, r.settings.threads);
#endif
    const smf_cli::Stopwatch detection;
    const auto sharp = feature_edges(mesh, r.settings, r.sharp_edges);
    r.time.detect = r.settings.feature_angle > 0. ? detection.seconds() : 0.;
    smf_cli::Stopwatch fairing;
    smf_cli::Fairing_log log(progress, r.settings.iterations);
    r.stats = fair_with(mesh,
                        smf_cli::parameters_of(preset, r.settings)
                            .vertex_is_constrained_map(fixed)
                            .edge_is_constrained_map(sharp)
                            .measure_fairing_criteria(true)
                            .visitor(std::ref(log)),
                        rigidity);
    r.time.fair = fairing.seconds();
    progress.finish(r.stats.number_of_iterations, r.time.fair);
    r.iterations = log.records();
    r.before = r.stats.criteria_before;
    r.after = r.stats.criteria_after;
  }
  catch(const CGAL::Precondition_exception& e)
  {
    throw smf_cli::File_error("fair_mesh() rejected the input " + r.input + ": " + e.message());
  }
}

int fair_mesh_tool(int argc, char* argv[])
{
  const smf_cli::Stopwatch total;
  const smf_cli::Tool_options o = smf_cli::parse_tool_options(argc, argv);
  if(o.help)
  {
    smf_cli::print_tool_help(std::cout);
    return smf_cli::EXIT_DONE;
  }
  if(o.version)
  {
    smf_cli::print_version(std::cout);
    return smf_cli::EXIT_DONE;
  }
  // Every file is checked before the input, which may be large, is read.
  // Both outputs are written under temporary names of their own, made now,
  // and renamed only once both are complete: a failure leaves neither.
  smf_cli::check_input(o.input);
  smf_cli::check_mesh_output(o.output);
  if(!o.report.empty())
    smf_cli::check_writable(o.report);
  smf_cli::Pending_file output(o.output);
  std::optional<smf_cli::Pending_file> report;
  if(!o.report.empty())
    report.emplace(o.report);

  const smf_cli::Interrupt_handler interrupts;
  smf_cli::Progress progress(o.progress);
  smf_cli::Run_result r;
  r.input = o.input;
  r.output = o.output;
  Mesh mesh;
  progress.note("reading " + o.input);
  smf_cli::current_step() = "reading " + o.input;
  const smf_cli::Stopwatch reading;
  const Tool_input input = read_tool_mesh(o.input, o.no_repair, mesh);
  r.repairs = input.repairs;
  r.time.read = reading.seconds();
  r.vertices = num_vertices(mesh);
  r.faces = num_faces(mesh);
  smf_cli::stop_if_interrupted("while reading " + o.input);

  std::optional<Mesh::Property_map<Mesh::Vertex_index, double> > rigidity;
  r.rigidity.property = o.rigidity;
  r.rigidity.invert = o.rigidity_invert;
  if(!o.rigidity.empty())
    rigidity = read_rigidity(input, mesh, r.rigidity);
  // The input positions, for the displacement, are read again from the
  // file after the fairing; only a format read by CGAL keeps a copy.
  std::vector<K::Point_3> start;
  if(input.file != nullptr)
    input.file->release();
  else
    start.assign(mesh.points().begin(), mesh.points().end());
  smf_cli::current_step() = "fairing " + o.input;
  smf_cli::with_preset(o.requested.preset, [&](const auto& preset) { fair(mesh, preset, o, rigidity, progress, r); });
  smf_cli::stop_if_interrupted("after " + smf_cli::count_text(r.stats.number_of_iterations, "iteration"));
  const smf_cli::Stopwatch measuring;
  r.moved = displacement(input.file != nullptr ? input_positions(input, mesh) : start, mesh);
  r.time.measure = measuring.seconds();

  progress.note("writing " + o.output);
  smf_cli::current_step() = "writing " + o.output;
  const smf_cli::Stopwatch writing;
  r.attributes = write_tool_mesh(output, mesh, input);
  r.time.write = writing.seconds();
  r.peak_memory = smf_cli::peak_memory_bytes();
  r.time.total = total.seconds();
  if(report)
  {
    std::ostringstream json;
    smf_cli::write_report(json, r);
    smf_cli::write_text(*report, json.str());
  }
  smf_cli::stop_if_interrupted("while writing " + o.output);
  output.commit();
  if(report)
    report->commit();

  if(!o.quiet)
    smf_cli::print_summary(std::cout, r);
  return smf_cli::EXIT_DONE;
}

} // namespace

int main(int argc, char* argv[])
{
  return smf_cli::run_program("fair-mesh", [&] { return fair_mesh_tool(argc, argv); });
}
