// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What follows the moves of an iteration, before x^{k+1} replaces x^k: the
// closed curves scaled back to their areas (preserve_curve_area,
// curve_area.h), the safety's rounds (use_safety_constraints, Fold_safety.h),
// and the tally of the moves, in as few sweeps as give the same result.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_MOVE_SETTLING_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_MOVE_SETTLING_H

#include <CGAL/Surface_mesh_fairing/internal/Engine_settings.h>
#include <CGAL/Surface_mesh_fairing/internal/Fold_safety.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/Sweep_executor.h>
#include <CGAL/Surface_mesh_fairing/internal/curve_area.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

template <typename MoveFilter, typename ConcurrencyTag>
class Move_settling
{
  typedef Ring_complex::Index Index;

public:
  Move_settling(Ring_complex& rc, const Engine_settings& settings, const MoveFilter& filter,
                Sweep_executor<ConcurrencyTag>& executor)
    : rc_(rc), executor_(executor), safety_(rc, filter, executor, settings.use_safety_constraints),
      use_safety_(settings.use_safety_constraints), keep_areas_(settings.preserve_curve_area),
      curve_moving_(rc.slot_vertex.size(), 0), closed_curves_(closed_curves(rc))
  {
    for(Index j : rc.slot_moving)
      curve_moving_[j] = 1;
  }

  /// Makes the safety also refuse the moves that turn a face against `field`.
  void guard_by(const Field_orientation& field) { safety_.guard_by(field); }

  /// Settles the moves from `rc.x` to `x_next`, of which `moved` vertices
  /// moved (the curves unless `curves_moved` is false; nothing to keep from
  /// folding if nothing moved), and returns their tally: that of the safety's
  /// last vertex sweep, unless no round refused a face or a curve changed after it.
  Sweep_tally settle(std::vector<Vector_3d>& x_next, std::size_t moved, bool curves_moved)
  {
    const bool areas = curves_moved && keep_areas_;
    const std::size_t rescaled = areas ? keep_curve_areas(x_next, false) : 0;
    if(!use_safety_ || (moved == 0 && rescaled == 0))
      return safety_.tally_moves(x_next, false);
    bool first = true, tallied = false;
    Sweep_tally moves;
    for(;;)
    {
      if(safety_.refuse_faces(x_next, first) == 0)
        return tallied ? moves : safety_.tally_moves(x_next, !first);
      moves = safety_.shorten_marked(x_next, first);
      first = false;
      tallied = !areas || moves.shortened_curve_vertices == 0 || keep_curve_areas(x_next, true) == 0;
    }
  }

private:
  // Scales the closed curves back to their areas (curve_area.h); with
  // `after_safety`, only those of which the safety's last round changed a
  // slot, whose slots the safety shortened then stay where it put them (and
  // are marked changed, so that the next round tests their faces). Returns
  // how many curves it changed.
  std::size_t keep_curve_areas(std::vector<Vector_3d>& x_next, bool after_safety)
  {
    if(closed_curves_.empty())
      return 0;
    return executor_.sum(closed_curves_.size(), [&](std::size_t i, Sweep_tally& s) {
      const Index c = closed_curves_[i];
      if(after_safety && std::none_of(rc_.slot_vertex.begin() + rc_.curve_begin[c],
                                      rc_.slot_vertex.begin() + rc_.curve_begin[c + 1],
                                      [&](Index v) { return safety_.changed(v); }))
        return;
      s.rescaled_curves += keep_curve_area(
          rc_, c, x_next,
          [&](Index j) { return !curve_moving_[j] || (after_safety && safety_.halvings(rc_.slot_vertex[j]) > 0); },
          [&](Index v) {
            rc_.units.mark_moved(v);
            if(after_safety)
              safety_.mark_changed(v);
          });
    }).rescaled_curves;
  }

  Ring_complex& rc_;
  Sweep_executor<ConcurrencyTag>& executor_;
  Fold_safety<MoveFilter, ConcurrencyTag> safety_;
  bool use_safety_, keep_areas_;
  std::vector<std::uint8_t> curve_moving_;  // by slot
  std::vector<Index> closed_curves_;        // those whose areas are kept
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_MOVE_SETTLING_H
