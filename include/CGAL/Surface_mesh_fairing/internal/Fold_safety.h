// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The safety of use_safety_constraints, beyond the paper: the move filter
// (by default Fold_move_filter, the moves must not fold the surface) refuses
// the moves of some faces. A refused face sends its moved inner vertices
// half-way back to x^k (its curve vertices if none of those moved, so that
// the surface constrains the curves as little as it can, Sec. 4); a move
// halved max_move_halvings times is undone. Rounds repeat until the filter
// accepts every face. Halving, not undoing at once, keeps the vertices of a
// noisy region moving: undone moves leave them where the noise put them.
// After the first round, only the faces of the vertices the last round
// changed can have changed. With use_normal_guidance, a move that turns a
// face against its normal in the field is refused too: the field is what the
// surface follows, and a face turned against it folds a little each
// iteration, which no single move shows to the filter.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_FOLD_SAFETY_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_FOLD_SAFETY_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>
#include <CGAL/Surface_mesh_fairing/Fold_move_filter.h>
#include <CGAL/Surface_mesh_fairing/internal/Guided_normal_field.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_batch.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/Sweep_executor.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// How often the safety halves a move that folds a face before undoing it.
constexpr std::uint8_t max_move_halvings = 3;

/// The orientation of the surface around face `f` at `rc.x`: the ring normals
/// of its corners, each oriented like the face where the ring passes through
/// it; none if no corner has a ring.
inline std::optional<Vector_3d> surface_normal(const Ring_complex& rc, const std::array<Ring_complex::Index, 3>& f)
{
  Vector_3d around = Vector_3d::Zero();
  bool any = false;
  for(int k = 0; k < 3; ++k)
  {
    const Ring_complex::Index u = f[k], a = f[(k + 1) % 3], b = f[(k + 2) % 3];
    if(!rc.has_ring[u])
      continue;
    const Ring ring = rc.ring_of(u, rc.x);
    const std::size_t m = ring.size();
    double side = 0.;
    for(std::size_t i = 0; i < m; ++i)
    {
      const std::size_t j = i + 1 == m ? 0 : i + 1;
      if(ring.index(i) == a && ring.index(j) == b)
        side = 1.;  // the triangle (u, ring[i], ring[j]) is the face, same order
      else if(ring.index(i) == b && ring.index(j) == a)
        side = -1.;
    }
    if(side != 0.)
      around += side * ring_normal(rc.x[u], ring);
    any = any || side != 0.;
  }
  if(!any)
    return std::nullopt;
  return around;
}

/// The rounds of the safety over the faces of `rc.triangles` (those with a
/// moving vertex), from x^k in `rc.x` to the proposed x^{k+1} in `x_next`.
template <typename MoveFilter, typename ConcurrencyTag>
class Fold_safety
{
  typedef Ring_complex::Index Index;

public:
  /// The safety of `rc`; if not `enabled`, only tally_moves() without halvings may be called.
  Fold_safety(const Ring_complex& rc, const MoveFilter& filter, Sweep_executor<ConcurrencyTag>& executor, bool enabled)
    : rc_(rc), filter_(filter), executor_(executor), marked_(enabled ? rc.number_of_vertices() : 0),
      halvings_(marked_.size()), changed_(marked_.size())
  {}

  /// Also refuses the moves that turn a face against its normal in `field`.
  void guard_by(const Field_orientation& field) { field_ = &field; }

  /// Asks the filter about the faces, all in the `first` round of an
  /// iteration, else those of the vertices the last round changed; marks the
  /// vertices to shorten; returns how many faces it refused.
  std::size_t refuse_faces(const std::vector<Vector_3d>& x_next, bool first)
  {
    return executor_.sum(rc_.triangles.size(), [&](std::size_t f, Sweep_tally& s) {
      s.refused_faces += mark_if_refused(Index(f), x_next, first);
    }).refused_faces;
  }

  /// Halves the marked moves (the `first` round also starts the counts of
  /// halvings), and returns the tally of the moves with the curve vertices shortened.
  Sweep_tally shorten_marked(std::vector<Vector_3d>& x_next, bool first)
  {
    return executor_.sum(rc_.number_of_vertices(), [&](std::size_t v, Sweep_tally& s) {
      s.shortened_curve_vertices += shorten_if_marked(Index(v), x_next, first) && !rc_.on_surface[v];
      tally_move(Index(v), x_next, true, s);
    });
  }

  /// The distance moved in this iteration and, if `halved` (the counts of
  /// halvings are this iteration's), the moves undone and those shortened.
  Sweep_tally tally_moves(const std::vector<Vector_3d>& x_next, bool halved)
  {
    return executor_.sum(rc_.number_of_vertices(),
                         [&](std::size_t v, Sweep_tally& s) { tally_move(Index(v), x_next, halved, s); });
  }

  /// Whether the last round shortened the move of v, and how often this iteration has.
  bool changed(Index v) const { return changed_[v] != 0; }
  std::uint8_t halvings(Index v) const { return halvings_[v]; }
  void mark_changed(Index v) { changed_[v] = 1; }

private:
  // Whether the filter or the field refuses the moves of face f; then marks
  // the vertices to shorten. Before the first round every vertex counts as changed.
  bool mark_if_refused(Index f, const std::vector<Vector_3d>& x_next, bool first)
  {
    const std::array<Index, 3>& v = rc_.triangles[f];
    if(!first && !changed_[v[0]] && !changed_[v[1]] && !changed_[v[2]])
      return false;
    const Face_points old_points(rc_.x.data(), v), new_points(x_next.data(), v);
    const bool moved[3] = {old_points[0] != new_points[0], old_points[1] != new_points[1],
                           old_points[2] != new_points[2]};
    if((!moved[0] && !moved[1] && !moved[2]) ||
       (filter_(old_points, new_points, [&] { return surface_normal(rc_, v); }) &&
        !turns_against_field(f, old_points, new_points)))
      return false;
    const bool inner_moved = (moved[0] && rc_.on_surface[v[0]]) || (moved[1] && rc_.on_surface[v[1]]) ||
                             (moved[2] && rc_.on_surface[v[2]]);
    for(int i = 0; i < 3; ++i)
      if(moved[i] && (rc_.on_surface[v[i]] || !inner_moved))
        marked_[v[i]].store(1, std::memory_order_relaxed);
    return true;
  }

  bool turns_against_field(Index f, const Face_points& old_points, const Face_points& new_points) const
  {
    if(field_ == nullptr)
      return false;
    const Vector_3d n = (*field_)(f);
    auto normal = [](const Face_points& p) { return (p[1] - p[0]).cross(p[2] - p[0]); };
    return normal(old_points).dot(n) > 0. && !(normal(new_points).dot(n) > 0.);
  }

  // Halves the move of v if one of its faces marked it, and returns whether it did.
  bool shorten_if_marked(Index v, std::vector<Vector_3d>& x_next, bool first)
  {
    if(first)
      halvings_[v] = 0;
    changed_[v] = marked_[v].load(std::memory_order_relaxed);
    if(!changed_[v])
      return false;
    marked_[v].store(0, std::memory_order_relaxed);
    x_next[v] = ++halvings_[v] > max_move_halvings ? rc_.x[v] : Vector_3d(0.5 * (x_next[v] + rc_.x[v]));
    return true;
  }

  void tally_move(Index v, const std::vector<Vector_3d>& x_next, bool halved, Sweep_tally& s) const
  {
    s.move += (x_next[v] - rc_.x[v]).norm();
    if(!halved || halvings_[v] == 0)
      return;
    if(halvings_[v] > max_move_halvings)
      ++s.reverted;
    else
      ++s.shortened;
  }

  const Ring_complex& rc_;
  const MoveFilter& filter_;
  const Field_orientation* field_ = nullptr;  // with use_normal_guidance
  Sweep_executor<ConcurrencyTag>& executor_;
  std::vector<std::atomic<std::uint8_t> > marked_;  // set by any of a vertex's refused faces
  std::vector<std::uint8_t> halvings_;               // of the vertex's move, this iteration
  std::vector<std::uint8_t> changed_;                // by the safety's last round
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_FOLD_SAFETY_H
