// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The iterations of Alg. 1 (curves) and Alg. 2 (inner vertices), coupled as
// in Sec. 4, on the flat arrays of a Ring_complex: the driver, which runs the
// steps of each iteration and decides when to stop, and the moves. The steps
// live in their own files: step 2 in Curvature_estimates.h, step 3 in
// diffusion_targets.h, what follows the moves (the area of closed curves,
// the safety) in Move_settling.h, step 10 in Stopping_rule.h,
// use_normal_guidance in Normal_guidance.h.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_FAIRING_ENGINE_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_FAIRING_ENGINE_H

#include <CGAL/Surface_mesh_fairing/Fairing_statistics.h>
#include <CGAL/Surface_mesh_fairing/Fairing_types.h>
#include <CGAL/Surface_mesh_fairing/internal/Curvature_estimates.h>
#include <CGAL/Surface_mesh_fairing/internal/Engine_settings.h>
#include <CGAL/Surface_mesh_fairing/internal/Move_settling.h>
#include <CGAL/Surface_mesh_fairing/internal/Normal_guidance.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/Stopping_rule.h>
#include <CGAL/Surface_mesh_fairing/internal/Sweep_executor.h>
#include <CGAL/Surface_mesh_fairing/internal/diffusion_targets.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// Jacobi sweeps: every quantity of iteration k is read from the positions
/// x^k and the new positions are written to a second buffer, so the result
/// does not depend on the order in which vertices are visited, nor on the
/// number of threads (sums are added in a fixed block order).
template <typename CurvatureTraits, typename IrregularityTraits, typename MoveFilter, typename Visitor,
          typename ConcurrencyTag>
class Fairing_engine
{
  typedef Ring_complex::Index Index;
  typedef typename CurvatureTraits::Curvature Curvature;

public:
  /// The engine for `rc`, prepared (fair_ring_complex.h); the traits, filter and visitor must outlive it.
  Fairing_engine(Ring_complex& rc, const Engine_settings& settings, const CurvatureTraits& ct,
                 const IrregularityTraits& it, const MoveFilter& filter, Visitor& visitor)
    : rc_(rc), settings_(settings), theta_mov_(minimal_average_move_in_engine_units(settings, rc)), ct_(ct), it_(it),
      visitor_(visitor),
      executor_(std::max({rc.number_of_vertices(), rc.slot_vertex.size(), rc.triangles.size()})),
      estimates_(rc, ct, settings.store_curvature_estimates),
      settling_(rc, settings, filter, executor_), x_next_(rc.x),
      largest_coordinate_(rc.units.largest_coordinate()), rigid_(!rc.rigidity.empty())
  {
    if(settings.use_normal_guidance)
      guidance_.emplace(rc, settings.normal_filter_sigma);
  }

  /// Runs Alg. 1 and 2 until step 10 stops them; positions end in `rc.x`.
  Fairing_statistics run()
  {
    Fairing_statistics stats = statistics_of_input();
    if(number_of_moving() == 0)  // nothing can move: step 10 holds at once
    {
      stats.stop_reason = Stop_reason::MINIMAL_AVERAGE_MOVE;
      return stats;
    }
    Stopping_rule stop(cycle(), theta_mov_, settings_.minimal_move_decrease);
    const std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    for(std::size_t k = 1; k <= last_iteration(); ++k)
    {
      double average_move = 0.;  // engine units
      const Iteration_report report = iterate(k, stats, average_move);
      const bool go_on = visit(report);
      std::optional<Stop_reason> reason;
      if(report.criterion != Fairing_criterion::NORMAL_FIELD)
        reason = stop.after_iteration(average_move);  // step 10
      stats.last_cycle_average_move = rc_.units.length_to_mesh(stop.last_cycle_average_move());
      if(!go_on)
        reason = Stop_reason::VISITOR_REQUEST;
      else if(!reason && k < last_iteration() && seconds_since(start) >= settings_.maximum_running_time)
        reason = Stop_reason::MAXIMUM_RUNNING_TIME;
      if(reason)
      {
        stats.stop_reason = *reason;
        break;
      }
    }
    if(settings_.measure_fairing_criteria)
    {
      stats.criteria_after = criteria();
      if(stats.number_of_iterations == 0)  // k_max = 0: the output is the input
        stats.criteria_before = stats.criteria_after;
    }
    return stats;
  }

  /// H_avg and U_avg at the current positions, in mesh units.
  Fairing_criteria criteria()
  {
    Fairing_criteria c;
    c.number_of_moving_vertices = number_of_moving();
    estimates_.estimate(executor_);
    c.H_avg = rc_.units.curvature_to_mesh(H_average());
    c.U_avg = rc_.units.length_to_mesh(mean(irregularity_sweep(false).U));
    return c;
  }

private:
  // What the statistics say before the first iteration; the engine works in
  // engine units, what it reports is in mesh units.
  Fairing_statistics statistics_of_input() const
  {
    Fairing_statistics stats;
    stats.minimal_average_move = rc_.units.length_to_mesh(theta_mov_);
    stats.mean_edge_length = rc_.units.length_to_mesh(rc_.mean_edge_length);
    stats.number_of_moving_inner_vertices = rc_.surface_moving.size();
    stats.number_of_moving_curve_vertices = rc_.slot_moving.size();
    stats.number_of_boundary_loops = rc_.number_of_boundary_loops;
    stats.number_of_curves = rc_.number_of_curves();
    stats.number_of_corners = rc_.number_of_corners;
    return stats;
  }

  std::size_t cycle() const
  {
    return settings_.fairing_schedule.curvature_iterations + settings_.fairing_schedule.irregularity_iterations;
  }

  // k_max: the normal field's iterations come on top of number_of_iterations.
  std::size_t last_iteration() const
  {
    return settings_.number_of_iterations + (guidance_ ? guidance_->filter_iterations() : 0);
  }

  // The criterion of iteration k: the schedule's, after the normal field's iterations.
  Fairing_criterion criterion(std::size_t k) const
  {
    if(guidance_ && guidance_->filtering())
      return Fairing_criterion::NORMAL_FIELD;
    const std::size_t i = k - 1 - (guidance_ ? guidance_->filter_iterations() : 0);
    return i % cycle() < settings_.fairing_schedule.curvature_iterations ? Fairing_criterion::CURVATURE
                                                                        : Fairing_criterion::IRREGULARITY;
  }

  // Iteration k (steps 1-8), its moves settled; adds its counts to `stats`
  // and returns its report, with its average move in engine units in `average_move`.
  Iteration_report iterate(std::size_t k, Fairing_statistics& stats, double& average_move)
  {
    Iteration_report report;
    report.iteration = k;
    report.criterion = criterion(k);
    // The first iteration measures both criteria at x^0 as criteria() does.
    const bool both = settings_.report_both_criteria || (settings_.measure_fairing_criteria && k == 1);
    Sweep_tally t, moves;
    if(report.criterion == Fairing_criterion::NORMAL_FIELD)
    {
      if(both)
        report_both(report);
      moves = normal_field_iteration(t);
      ++stats.number_of_normal_field_iterations;
    }
    else
    {
      t = report.criterion == Fairing_criterion::CURVATURE ? curvature_iteration(report, both)
                                                           : irregularity_iteration(report, both);
      if(guidance_ && guidance_->removes_bias(k - guidance_->filter_iterations()))
        guidance_->remove_bias(x_next_, executor_);
      moves = settling_.settle(x_next_, t.moved, true);
      rc_.x.swap(x_next_);
    }
    average_move = mean(moves.move);
    report.average_move = rc_.units.length_to_mesh(average_move);
    report.H_avg = rc_.units.curvature_to_mesh(report.H_avg);
    report.U_avg = rc_.units.length_to_mesh(report.U_avg);
    if(settings_.measure_fairing_criteria && k == 1)
      stats.criteria_before = Fairing_criteria{report.H_avg, report.U_avg, number_of_moving()};
    stats.number_of_iterations = k;
    stats.last_average_move = report.average_move;
    stats.number_of_no_admissible_root_moves += t.no_root;
    stats.number_of_degenerate_moves += t.degenerate;
    stats.number_of_reverted_moves += moves.reverted;
    stats.number_of_shortened_moves += moves.shortened;
    return report;
  }

  // Calls the visitor with the positions after the iteration; returns false
  // if it asks to stop (a visitor returning void never does).
  bool visit(const Iteration_report& report)
  {
    const Vertex_positions positions(rc_.x.data(), rc_.units.engine_indices(), rc_.units.number_of_vertices(),
                                     rc_.units.scale());
    if constexpr(std::is_void<decltype(visitor_.after_iteration(report, positions))>::value)
    {
      visitor_.after_iteration(report, positions);
      return true;
    }
    else
      return bool(visitor_.after_iteration(report, positions));
  }

  static double seconds_since(std::chrono::steady_clock::time_point start)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  std::size_t number_of_moving() const { return rc_.surface_moving.size() + rc_.slot_moving.size(); }

  double mean(double sum) const { return number_of_moving() == 0 ? 0. : sum / double(number_of_moving()); }

  const Vector_3d& slot_x(Index j) const { return rc_.x[rc_.slot_vertex[j]]; }

  // Calls `surface(b, e, tally)` for the moving surface vertices [b, e) of a
  // block and `curve(j, tally)` for every moving curve slot j, in one sweep,
  // and returns the sum of the tallies: Alg. 2 and Alg. 1 side by side.
  template <typename SurfaceRange, typename Curve>
  Sweep_tally sweep_moving(const SurfaceRange& surface, const Curve& curve)
  {
    const std::size_t ns = rc_.surface_moving.size();
    return executor_.sum_blocks(ns + rc_.slot_moving.size(), [&](std::size_t b, std::size_t e, Sweep_tally& s) {
      if(b < ns)
        surface(b, std::min(e, ns), s);
      for(std::size_t i = std::max(b, ns); i < e; ++i)
        curve(rc_.slot_moving[i - ns], s);
    });
  }

  // H_avg and U_avg at x^k into `report`.
  void report_both(Iteration_report& report)
  {
    estimates_.estimate(executor_);
    report.H_avg = H_average();
    report.U_avg = mean(irregularity_sweep(false).U);
  }

  // Steps 2-4; with `both`, the report also gets U_avg at x^k. With
  // use_normal_guidance the surface vertices are fitted to the field instead,
  // and the surface is estimated only for a report of both criteria.
  Sweep_tally curvature_iteration(Iteration_report& report, bool both)
  {
    if(guidance_ && !both)
      estimates_.estimate_curves(executor_);
    else
      estimates_.estimate(executor_);
    const std::vector<Flow>& flows = estimates_.flows();
    const std::vector<Curvature>& C = estimates_.curve_estimates();
    const double lambda = settings_.curvature_diffusion_rate;
    const Sweep_tally t = sweep_moving(
        [&](std::size_t b, std::size_t e, Sweep_tally& s) {
          if(guidance_)
            return fit_surface(b, e, both, s);
          estimates_.for_each_moving(b, e, [&](std::size_t i, const Curvature& S, const Vector_3d& normal) {
            const Index v = rc_.surface_moving[i];
            s.H += flows[v].H;
            const double target =
                surface_target(flows[v], normal, rc_.ring.data() + rc_.ring_begin[v],
                               rc_.ring_begin[v + 1] - rc_.ring_begin[v], flows, estimates_.in_H_bar(), lambda);
            record(v, move(ct_, rc_.x[v], S, target), s);  // step 4
          });
        },
        [&](Index j, Sweep_tally& s) {
          s.H += C[j].flow().norm();
          const double target = curve_target(rc_, j, C, estimates_.binormals(), lambda);
          record(rc_.slot_vertex[j], move(ct_, slot_x(j), C[j], target), s);
        });
    report.H_avg = mean(t.H);
    if(both)
      report.U_avg = mean(irregularity_sweep(false).U);
    return t;
  }

  // Steps 6-8; with `both`, the report also gets H_avg at x^k.
  Sweep_tally irregularity_iteration(Iteration_report& report, bool both)
  {
    if(both)
    {
      estimates_.estimate(executor_);
      report.H_avg = H_average();
    }
    const Sweep_tally t = irregularity_sweep(true);
    report.U_avg = mean(t.U);
    return t;
  }

  // Steps 6-8; with `moving` false only U is summed (for the report).
  Sweep_tally irregularity_sweep(bool moving)
  {
    const double lambda_u = settings_.irregularity_diffusion_rate;
    return sweep_moving(
        [&](std::size_t b, std::size_t e, Sweep_tally& s) {
          for(std::size_t i = b; i < e; ++i)
          {
            const Index v = rc_.surface_moving[i];
            const auto u = it_.surface_irregularity(rc_.x[v], rc_.ring_of(v, rc_.x));  // step 6
            s.U += u.flow().norm();
            if(moving)
              record(v, guided(v, move(it_, rc_.x[v], u, lambda_u)), s);  // steps 7-8
          }
        },
        [&](Index j, Sweep_tally& s) {
          const auto u = it_.curve_irregularity(slot_x(rc_.slot_prev[j]), slot_x(j), slot_x(rc_.slot_next[j]));
          s.U += u.flow().norm();
          if(moving)
            record(rc_.slot_vertex[j], move(it_, slot_x(j), u, lambda_u), s);
        });
  }

  // H_avg of the last estimates.
  double H_average()
  {
    const std::vector<Flow>& flows = estimates_.flows();
    const std::vector<Curvature>& C = estimates_.curve_estimates();
    return mean(sweep_moving(
                    [&](std::size_t b, std::size_t e, Sweep_tally& s) {
                      for(std::size_t i = b; i < e; ++i)
                        s.H += flows[rc_.surface_moving[i]].H;
                    },
                    [&](Index j, Sweep_tally& s) { s.H += C[j].flow().norm(); })
                    .H);
  }

  // With use_normal_guidance, the move r of a surface vertex v kept in its tangent frame.
  Move_result guided(Index v, Move_result r) const
  {
    if(guidance_ && r.status == Move_status::MOVED)
      r.position = rc_.x[v] + guidance_->tangential(v, r.position - rc_.x[v]);
    return r;
  }

  // The moving surface vertices [b, e) fitted to the normal field; with `with_H`, their H is summed.
  void fit_surface(std::size_t b, std::size_t e, bool with_H, Sweep_tally& s)
  {
    for(std::size_t i = b; i < e; ++i)
    {
      const Index v = rc_.surface_moving[i];
      s.H += with_H ? estimates_.flows()[v].H : 0.;
      record(v, Move_result::moved(guidance_->fitted(v, rc_.x)), s);
    }
  }

  // An iteration of the normal field's phase (Normal_guidance.h): the field
  // filtered once, then the fits of the surface vertices, each a Jacobi sweep
  // settled by the safety while the curves stay; returns the tally of the
  // fits' moves, and adds their counts to `t`.
  Sweep_tally normal_field_iteration(Sweep_tally& t)
  {
    guidance_->filter(rc_.x, executor_);
    Sweep_tally moves;
    for(unsigned int fit = 0; fit < Normal_guidance<ConcurrencyTag>::vertex_fits_per_filter; ++fit)
    {
      const Sweep_tally sweep = sweep_moving([&](std::size_t b, std::size_t e, Sweep_tally& s) { fit_surface(b, e, false, s); },
                                             [&](Index j, Sweep_tally&) { x_next_[rc_.slot_vertex[j]] = slot_x(j); });
      t += sweep;
      moves += settling_.settle(x_next_, sweep.moved, false);
      rc_.x.swap(x_next_);
    }
    guidance_->end_filtering_if_done(rc_.x, executor_);
    if(!guidance_->filtering())
      settling_.guard_by(guidance_->orientation());
    return moves;
  }

  // Step 4 (with the target H') or step 8 (with lambda_u) of either
  // algorithm: a degenerate estimate keeps its vertex, the traits move the others.
  template <typename Traits, typename Estimate>
  static Move_result move(const Traits& traits, const Vector_3d& x, const Estimate& e, double a)
  {
    return e.is_degenerate() ? Move_result::kept(Move_status::DEGENERATE) : traits.move(x, e, a);
  }

  // Writes x^{k+1}_v. A kept vertex keeps x^k_v, and so does a move to a
  // position that is not finite or would not be once back in mesh units
  // (possible with a user's traits, or coordinates near the largest double):
  // it counts as degenerate.
  void record(Index v, const Move_result& r, Sweep_tally& t)
  {
    Move_status status = r.status;
    const Vector_3d position = rigid_ && status == Move_status::MOVED ? damped(v, r.position) : r.position;
    if(status == Move_status::MOVED && !(position.cwiseAbs().maxCoeff() <= largest_coordinate_))
      status = Move_status::DEGENERATE;
    switch(status)
    {
      case Move_status::MOVED:
        x_next_[v] = position;
        rc_.units.mark_moved(v);
        ++t.moved;
        return;
      case Move_status::NO_ADMISSIBLE_ROOT: ++t.no_root; break;
      case Move_status::DEGENERATE: ++t.degenerate; break;
    }
    x_next_[v] = rc_.x[v];
  }

  // Beyond the paper, the vertex weighting its Sec. 6 proposes
  // (vertex_rigidity_map): the move of v to p scaled by 1 - r_v; r_v = 0
  // keeps p exactly, r_v = 1 never gets here (such a vertex is fixed).
  Vector_3d damped(Index v, const Vector_3d& p) const
  {
    const double r = rc_.rigidity[v];
    return r == 0. ? p : Vector_3d(rc_.x[v] + (1. - r) * (p - rc_.x[v]));
  }

  Ring_complex& rc_;
  Engine_settings settings_;
  double theta_mov_;  // engine units
  const CurvatureTraits& ct_;
  const IrregularityTraits& it_;
  Visitor& visitor_;
  Sweep_executor<ConcurrencyTag> executor_;
  Curvature_estimates<CurvatureTraits, ConcurrencyTag> estimates_;
  Move_settling<MoveFilter, ConcurrencyTag> settling_;
  std::vector<Vector_3d> x_next_;           // x^{k+1}, by vertex
  double largest_coordinate_;               // in engine units, so that scale times it is finite
  bool rigid_;                              // some vertex has a rigidity r > 0: moves are damped
  std::optional<Normal_guidance<ConcurrencyTag> > guidance_;  // with use_normal_guidance
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_FAIRING_ENGINE_H
