// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Everything fair-mesh measures in a run, for the summary and the report.

#ifndef SMF_CLI_RUN_RESULT_H
#define SMF_CLI_RUN_RESULT_H

#include "mesh_file.h"
#include "repair_counts.h"
#include "rigidity.h"
#include "settings.h"

#include <CGAL/Surface_mesh_fairing/Fairing_statistics.h>

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace smf_cli {

/// Wall time since construction.
class Stopwatch
{
public:
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// One iteration as the visitor saw it.
struct Iteration_record
{
  SMF::Iteration_report report;  // without its positions, which are gone after the call
  /// Seconds of this iteration (the first includes reading the mesh into the engine).
  double seconds = 0.;
};

/// Wall times in seconds.
struct Timings
{
  double read = 0.;
  /// The displacement (H_avg and U_avg come with the fairing).
  double measure = 0.;
  /// The feature curves of --features (0 without).
  double detect = 0.;
  double fair = 0.;
  double write = 0.;
  double total = 0.;
};

/// How far the vertices moved from the input, in mesh units.
struct Displacement
{
  double mean = 0.;
  double max = 0.;
};

struct Run_result
{
  std::string input;
  std::string output;
  std::size_t vertices = 0;
  std::size_t faces = 0;
  std::size_t sharp_edges = 0;  // the edges --features found
  Repair_counts repairs;
  Rigidity_source rigidity;
  Attribute_notes attributes;
  std::size_t peak_memory = 0;  // bytes, 0 if unknown
  Fairing_settings settings;
  SMF::Fairing_statistics stats;
  SMF::Fairing_criteria before;
  SMF::Fairing_criteria after;
  Displacement moved;
  std::vector<Iteration_record> iterations;
  Timings time;
};

} // namespace smf_cli

#endif // SMF_CLI_RUN_RESULT_H
