// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The visitor of fair-mesh: records each iteration and shows the progress.

#ifndef SMF_CLI_FAIRING_LOG_H
#define SMF_CLI_FAIRING_LOG_H

#include "interrupt.h"
#include "progress.h"
#include "run_result.h"

#include <CGAL/Surface_mesh_fairing/Fairing_visitor_base.h>

#include <cstddef>
#include <vector>

namespace smf_cli {

/// A `FairingVisitor`; pass it as `visitor(std::ref(log))` so that it keeps its records.
class Fairing_log : public SMF::Fairing_visitor_base
{
public:
  /// Timing starts here: construct it just before `fair_mesh()`.
  Fairing_log(Progress& progress, std::size_t max_iterations) : progress_(progress), max_iterations_(max_iterations)
  {
    progress_.update(0, max_iterations_, 0.);
  }

  /// False, to stop the run, once SIGINT came.
  bool after_iteration(const SMF::Iteration_report& r, const SMF::Vertex_positions&)
  {
    Iteration_record record;
    record.report = r;  // for the averages
    const double now = clock_.seconds();
    record.seconds = now - last_;
    last_ = now;
    records_.push_back(record);
    progress_.update(r.iteration, max_iterations_, now);
    return !interrupt_requested;
  }

  const std::vector<Iteration_record>& records() const { return records_; }

private:
  Progress& progress_;
  std::size_t max_iterations_;
  Stopwatch clock_;
  double last_ = 0.;
  std::vector<Iteration_record> records_;
};

} // namespace smf_cli

#endif // SMF_CLI_FAIRING_LOG_H
