// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What one call of fair_mesh() reports: per iteration to the visitor, and in
// total as its return value.

#ifndef CGAL_SURFACE_MESH_FAIRING_FAIRING_STATISTICS_H
#define CGAL_SURFACE_MESH_FAIRING_FAIRING_STATISTICS_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <utility>

namespace CGAL {
namespace Surface_mesh_fairing {
/// \ingroup PkgSurfaceMeshFairingRef
/// The criterion an iteration diffuses (Alg. 1 and 2, step 1).
enum class Fairing_criterion
{
  CURVATURE,    ///< steps 2-4: curvature diffusion, eq. (1) and (8)
  IRREGULARITY  ///< steps 6-8: irregularity diffusion, eq. (7) and (13)
};

/// \ingroup PkgSurfaceMeshFairingRef
/// Why `fair_mesh()` stopped (step 10).
enum class Stop_reason
{
  /// \f$ k_{max} \f$ iterations were run.
  MAXIMUM_NUMBER_OF_ITERATIONS,
  /// The average move over the last cycle of the schedule was smaller than
  /// \f$ \theta_{mov} \f$ (step 10), or no vertex can move (then no iteration runs).
  MINIMAL_AVERAGE_MOVE,
  /// The fairing converged: the average move over a cycle of the schedule fell
  /// by less than `minimal_move_decrease` over the last 10 cycles.
  CONVERGED,
  /// The visitor's `after_iteration()` returned `false`.
  VISITOR_REQUEST,
  /// The iterations took longer than `maximum_running_time`.
  MAXIMUM_RUNNING_TIME
};

/// \ingroup PkgSurfaceMeshFairingRef
/// What the visitor is told after each iteration.
struct Iteration_report
{
  std::size_t iteration = 0;                                   ///< The iteration just run, from 1.
  Fairing_criterion criterion = Fairing_criterion::CURVATURE;  ///< The criterion it diffused.
  /// \f$ H_{avg} \f$: mean of the curvature magnitude \f$ H \f$ over the moving vertices
  /// (surface and curves) at the start of the iteration; 0 in an irregularity iteration
  /// unless `report_both_criteria`.
  double H_avg = 0.;
  /// \f$ U_{avg} \f$: mean of the irregularity magnitude \f$ U \f$ over the moving vertices
  /// at the start of the iteration; 0 in a curvature iteration unless `report_both_criteria`.
  double U_avg = 0.;
  double average_move = 0.;  ///< Mean distance moved by the moving vertices in this iteration.
};

/// \ingroup PkgSurfaceMeshFairingRef
/// The positions of the vertices after an iteration, in mesh units, as the
/// visitor is given them: `positions[i]` is vertex `i` in the order of
/// `vertices(tm)`, resp. of the soup's or the polyline's points. A view of
/// the engine's arrays, valid during the visitor's call only; the mesh itself
/// is written when `fair_mesh()` returns.
class Vertex_positions
{
public:
#ifndef DOXYGEN_RUNNING
  /// The view of `n` positions `x`, in engine units: vertex `i` is `x[index[i]]`
  /// (`x[i]` without `index`), times `scale`.
  Vertex_positions(const Vector_3d* x, const std::uint32_t* index, std::size_t n, double scale)
    : x_(x), index_(index), n_(n), scale_(scale)
  {}
#endif

  /// The number of vertices.
  std::size_t size() const { return n_; }
  /// The position of vertex `i`, `i < size()`.
  Vector_3d operator[](std::size_t i) const { return x_[index_ == nullptr ? i : index_[i]] * scale_; }

private:
  const Vector_3d* x_;
  const std::uint32_t* index_;
  std::size_t n_;
  double scale_;
};

/// \ingroup PkgSurfaceMeshFairingRef
/// The two criteria of the paper averaged over the vertices `fair_mesh()`
/// would move, as `fairing_criteria()` measures them on a mesh: how far it is
/// from being faired (both are 0 on a faired mesh, Sec. 1).
struct Fairing_criteria
{
  /// \f$ H_{avg} \f$: mean curvature magnitude \f$ H \f$ (steps 2 of Alg. 1 and 2), in 1 / mesh units.
  double H_avg = 0.;
  /// \f$ U_{avg} \f$: mean irregularity magnitude \f$ U \f$ (steps 6), in mesh units.
  double U_avg = 0.;
  /// The number of vertices the means are taken over.
  std::size_t number_of_moving_vertices = 0;
};

/// \ingroup PkgSurfaceMeshFairingRef
/// The return value of `fair_mesh()`.
///
/// Vertex counts of the form `number_of_..._moves` add up over all
/// iterations: a vertex kept in place in 3 iterations counts 3 times.
struct Fairing_statistics
{
  /// Iterations run (\f$ k \f$ at termination).
  std::size_t number_of_iterations = 0;
  /// Why the call stopped.
  Stop_reason stop_reason = Stop_reason::MAXIMUM_NUMBER_OF_ITERATIONS;
  /// Average move of the last iteration run (0 if none ran).
  double last_average_move = 0.;
  /// Average move per iteration over the last complete cycle of the schedule,
  /// which step 10 compares (0 if no cycle was completed).
  double last_cycle_average_move = 0.;
  /// The \f$ \theta_{mov} \f$ used, in mesh units.
  double minimal_average_move = 0.;
  /// \f$ E_{avg} \f$, the mean edge length of the input.
  double mean_edge_length = 0.;
  /// Vertex moves skipped because the target curvature had no admissible root.
  std::size_t number_of_no_admissible_root_moves = 0;
  /// Vertex moves skipped because the neighbourhood was degenerate.
  std::size_t number_of_degenerate_moves = 0;
  /// Vertex moves undone because even an eighth of them would have folded a
  /// face (only with `use_safety_constraints`, the default).
  std::size_t number_of_reverted_moves = 0;
  /// Vertex moves halved (once to three times) so as not to fold a face
  /// (only with `use_safety_constraints`, the default).
  std::size_t number_of_shortened_moves = 0;
  /// Inner surface vertices moved by Alg. 2.
  std::size_t number_of_moving_inner_vertices = 0;
  /// Curve vertices moved by Alg. 1: on boundary loops, feature curves and a faired region border.
  std::size_t number_of_moving_curve_vertices = 0;
  /// Boundary loops of the input: the holes a user sees, which at a vertex
  /// where loops touch are traced through the faces around it.
  std::size_t number_of_boundary_loops = 0;
  /// Curves faired by Alg. 1, open and closed.
  std::size_t number_of_curves = 0;
  /// Corners: vertices where curves end or meet, which never move.
  std::size_t number_of_corners = 0;
  /// With `measure_fairing_criteria`, the criteria of the input, as
  /// `fairing_criteria()` measures them (all 0 otherwise).
  Fairing_criteria criteria_before;
  /// With `measure_fairing_criteria`, the criteria of the output, as
  /// `fairing_criteria()` measures them (all 0 otherwise).
  Fairing_criteria criteria_after;
};

/// \ingroup PkgSurfaceMeshFairingRef
/// Why the call stopped, in plain words.
inline const char* stop_reason_text(Stop_reason r)
{
  switch(r)
  {
    case Stop_reason::MINIMAL_AVERAGE_MOVE: return "the vertices moved less than the minimal average move";
    case Stop_reason::CONVERGED: return "the moves no longer decreased (converged)";
    case Stop_reason::VISITOR_REQUEST: return "the visitor asked to stop";
    case Stop_reason::MAXIMUM_RUNNING_TIME: return "the maximum running time was reached";
    case Stop_reason::MAXIMUM_NUMBER_OF_ITERATIONS: break;
  }
  return "the iteration limit was reached";
}

/// \ingroup PkgSurfaceMeshFairingRef
/// Writes the statistics as `name: value` lines, in plain words.
inline std::ostream& operator<<(std::ostream& os, const Fairing_statistics& s)
{
  os << "iterations: " << s.number_of_iterations << "\n"
     << "stopped because: " << stop_reason_text(s.stop_reason) << "\n"
     << "average move of the last iteration: " << s.last_average_move << "\n"
     << "average move over the last cycle: " << s.last_cycle_average_move << "\n"
     << "minimal average move: " << s.minimal_average_move << "\n"
     << "mean edge length: " << s.mean_edge_length << "\n";
  const std::pair<const char*, std::size_t> counts[] = {
      {"vertices moved on the surface", s.number_of_moving_inner_vertices},
      {"vertices moved along curves", s.number_of_moving_curve_vertices},
      {"boundary loops", s.number_of_boundary_loops},
      {"curves (boundaries, features)", s.number_of_curves},
      {"corners", s.number_of_corners},
      {"moves skipped, target curvature out of reach", s.number_of_no_admissible_root_moves},
      {"moves skipped, degenerate neighbourhood", s.number_of_degenerate_moves},
      {"moves undone so as not to fold a face", s.number_of_reverted_moves},
      {"moves shortened so as not to fold a face", s.number_of_shortened_moves}};
  for(const auto& line : counts)
    os << line.first << ": " << line.second << "\n";
  if(s.criteria_before.number_of_moving_vertices > 0)
    os << "H_avg before, after: " << s.criteria_before.H_avg << ", " << s.criteria_after.H_avg << "\n"
       << "U_avg before, after: " << s.criteria_before.U_avg << ", " << s.criteria_after.U_avg << "\n";
  return os;
}

} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_FAIRING_STATISTICS_H
