// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The safety of use_safety_constraints as a policy: the face test that
// decides which moves the engine shortens, and its default model.

#ifndef CGAL_SURFACE_MESH_FAIRING_FOLD_MOVE_FILTER_H
#define CGAL_SURFACE_MESH_FAIRING_FOLD_MOVE_FILTER_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>

namespace CGAL {
namespace Surface_mesh_fairing {

/// \ingroup PkgSurfaceMeshFairingRef
/// A face of the mesh and the moves an iteration proposes for its corners,
/// as a `FairingMoveFilter` sees it. Positions are in the engine's units:
/// the mesh's divided by a power of two, so that angles, orientations and
/// length ratios are the mesh's.
class Face_move
{
public:
#ifndef DOXYGEN_RUNNING
  typedef std::array<std::uint32_t, 3> Face;
  typedef std::optional<Vector_3d> (*Surface_normal_function)(const void* context, const Face& face);

  Face_move(const Vector_3d* old_points, const Vector_3d* new_points, const Face& face, const void* context,
            Surface_normal_function surface_normal)
    : old_(old_points), new_(new_points), face_(face), context_(context), surface_normal_(surface_normal)
  {}
#endif

  /// The position \f$ x^k \f$ of corner `i` (0, 1 or 2, in the face's order) before the iteration.
  const Vector_3d& old_point(int i) const { return old_[face_[i]]; }
  /// Its proposed position \f$ x^{k+1} \f$ (equal to `old_point(i)` if it does not move).
  const Vector_3d& new_point(int i) const { return new_[face_[i]]; }
  /// Whether corner `i` moves.
  bool moves(int i) const { return old_point(i) != new_point(i); }

  /// The orientation of the surface around the face at \f$ x^k \f$: the sum,
  /// over the corners with a closed one-ring, of twice the area vector of that
  /// ring, each oriented like the face where the ring passes through it (a
  /// local orientation, valid on non-orientable surfaces). No value if no
  /// corner has a closed one-ring. Computed on each call.
  std::optional<Vector_3d> surface_normal() const { return surface_normal_(context_, face_); }

private:
  const Vector_3d* old_;
  const Vector_3d* new_;
  Face face_;
  const void* context_;
  Surface_normal_function surface_normal_;
};

/// \ingroup PkgSurfaceMeshFairingRef
/// \cgalModels `FairingMoveFilter`
///
/// The default filter of `use_safety_constraints`: a move must not fold the
/// surface, nor make a face degenerate. It refuses the moves of a face
/// - whose normal at \f$ x^{k+1} \f$ points against (or loses) its normal at
///   \f$ x^k \f$ while that normal agreed with `Face_move::surface_normal()`
///   (or no corner has a ring): faces folded by noise may flip back, faces of
///   zero area at \f$ x^k \f$ have no orientation to keep;
/// - or whose smallest angle would fall below `minimal_angle()` degrees, and
///   below its smallest angle at \f$ x^k \f$, under the same condition: a face
///   may not become a sliver, and a sliver may only widen, but a folded face
///   may thin out on its way back. Without this test, straightening a jagged
///   boundary flattens the thin faces next to it.
struct Fold_move_filter
{
  /// A filter that keeps faces from a smallest angle below `minimal_angle`
  /// degrees; 0 tests folds only.
  explicit Fold_move_filter(double minimal_angle = 1.)
    : minimal_angle_(minimal_angle),
      sine2_(std::pow(std::sin(minimal_angle * CGAL_PI / 180.), 2))
  {}

  /// The smallest angle, in degrees, that a move may give a face.
  double minimal_angle() const { return minimal_angle_; }

  /// Whether the moves of the corners of `f` may be applied together.
  bool accept(const Face_move& f) const
  {
    const Vector_3d n_old = (f.old_point(1) - f.old_point(0)).cross(f.old_point(2) - f.old_point(0));
    const Vector_3d n_new = (f.new_point(1) - f.new_point(0)).cross(f.new_point(2) - f.new_point(0));
    if(!(n_old.squaredNorm() > 0.))
      return true;
    if(n_old.dot(n_new) > 0. && !becomes_sliver(f, n_old, n_new))
      return true;
    // It folds or becomes a sliver: only a face folded at x^k may, on its way back.
    const std::optional<Vector_3d> around = f.surface_normal();
    return around && !(n_old.dot(*around) > 0.);
  }

private:
  // The squared sine of the smallest angle, |n|² / (l1² l2²) with l1, l2 the
  // two longest edges, falls below that of minimal_angle (sine2_, computed
  // once: this runs for every face with a moving corner) and its old value.
  bool becomes_sliver(const Face_move& f, const Vector_3d& n_old, const Vector_3d& n_new) const
  {
    if(!(minimal_angle_ > 0.))
      return false;
    const double new_sine2 = n_new.squaredNorm() / longest_edges_product2(f.new_point(0), f.new_point(1), f.new_point(2));
    if(!(new_sine2 < sine2_))
      return false;
    const double old_sine2 = n_old.squaredNorm() / longest_edges_product2(f.old_point(0), f.old_point(1), f.old_point(2));
    return new_sine2 < old_sine2;
  }

  static double longest_edges_product2(const Vector_3d& a, const Vector_3d& b, const Vector_3d& c)
  {
    const double ab = (b - a).squaredNorm(), bc = (c - b).squaredNorm(), ca = (a - c).squaredNorm();
    const double longest = std::max({ab, bc, ca});
    return longest * (ab + bc + ca - longest - std::min({ab, bc, ca}));
  }

  double minimal_angle_;
  double sine2_;
};

} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_FOLD_MOVE_FILTER_H
