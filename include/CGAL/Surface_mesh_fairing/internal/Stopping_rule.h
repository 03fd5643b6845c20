// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 10: when to stop, judged once per cycle of the schedule.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_STOPPING_RULE_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_STOPPING_RULE_H

#include <CGAL/Surface_mesh_fairing/Fairing_statistics.h>

#include <cstddef>
#include <optional>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// Cycles over which `minimal_move_decrease` compares the average move.
constexpr std::size_t convergence_window = 10;

/// The average vertex move is taken over a whole cycle of the schedule: an
/// irregularity iteration moves the vertices far less than a curvature one
/// (by 2 lambda_u U), so that step 10 judged after each iteration would stop
/// a run at its first irregularity iteration for any threshold that ever
/// stops it. With one criterion a cycle, this is step 10 as printed.
/// Two rules, either of which stops: the paper's (the cycle's average move is
/// below theta_mov) and convergence (the average move fell by less than
/// `decrease` of itself over the last `convergence_window` cycles: the
/// fairing has reached the slow drift that diffusion keeps up forever).
class Stopping_rule
{
public:
  Stopping_rule(std::size_t cycle, double theta_mov, double decrease)
    : cycle_(cycle), theta_mov_(theta_mov), decrease_(decrease)
  {}

  /// Takes the average move of one more iteration; says why to stop, if so.
  std::optional<Stop_reason> after_iteration(double average_move)
  {
    sum_ += average_move;
    if(++in_cycle_ < cycle_)
      return std::nullopt;
    const double mean = sum_ / double(cycle_);
    sum_ = 0.;
    in_cycle_ = 0;
    means_.push_back(mean);
    if(mean < theta_mov_)
      return Stop_reason::MINIMAL_AVERAGE_MOVE;
    const std::size_t c = means_.size() - 1;
    if(decrease_ > 0. && c >= convergence_window && mean > (1. - decrease_) * means_[c - convergence_window])
      return Stop_reason::CONVERGED;
    return std::nullopt;
  }

  /// The average move over the last complete cycle (0 before the first).
  double last_cycle_average_move() const { return means_.empty() ? 0. : means_.back(); }

private:
  std::size_t cycle_;
  double theta_mov_, decrease_;
  double sum_ = 0.;
  std::size_t in_cycle_ = 0;
  std::vector<double> means_;
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_STOPPING_RULE_H
