// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The safety of use_safety_constraints as a policy: the face test that
// decides which moves the engine shortens (a functor on the face's points),
// and its default model.

#ifndef CGAL_SURFACE_MESH_FAIRING_FOLD_MOVE_FILTER_H
#define CGAL_SURFACE_MESH_FAIRING_FOLD_MOVE_FILTER_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>

namespace CGAL {
namespace Surface_mesh_fairing {

/// \ingroup PkgSurfaceMeshFairingRef
/// The three corners of a face at one time of an iteration, as a
/// `FairingMoveFilter` sees them: `points[i]`, `i` = 0, 1, 2 in the face's
/// order, in the engine's units (the mesh's divided by a power of two, so
/// that angles, orientations and length ratios are the mesh's). A view of the
/// engine's arrays, valid during the filter's call.
class Face_points
{
public:
#ifndef DOXYGEN_RUNNING
  /// The corners `x[face[i]]`.
  Face_points(const Vector_3d* x, const std::array<std::uint32_t, 3>& face) : x_(x), face_(face.data()) {}
#endif

  /// Corner `i`, `i` < 3.
  const Vector_3d& operator[](std::size_t i) const { return x_[face_[i]]; }

private:
  const Vector_3d* x_;
  const std::uint32_t* face_;
};

/// \ingroup PkgSurfaceMeshFairingRef
/// \cgalModels `FairingMoveFilter`
///
/// The default filter of `use_safety_constraints`: a move must not fold the
/// surface, nor make a face degenerate. It refuses the moves of a face
/// - whose normal at \f$ x^{k+1} \f$ points against (or loses) its normal at
///   \f$ x^k \f$ while that normal agreed with the surface normal around the
///   face (or no corner has a ring): faces folded by noise may flip back,
///   faces of zero area at \f$ x^k \f$ have no orientation to keep;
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

  /// Whether the moves of the corners of a face from `old_points` (at
  /// \f$ x^k \f$) to `new_points` may be applied together; `surface_normal()`
  /// is the orientation of the surface around the face at \f$ x^k \f$ (see `FairingMoveFilter`).
  template <typename SurfaceNormal>
  bool operator()(const Face_points& old_points, const Face_points& new_points,
                  const SurfaceNormal& surface_normal) const
  {
    const Vector_3d n_old = normal(old_points), n_new = normal(new_points);
    if(!(n_old.squaredNorm() > 0.))
      return true;
    if(n_old.dot(n_new) > 0. && !becomes_sliver(old_points, new_points, n_old, n_new))
      return true;
    // It folds or becomes a sliver: only a face folded at x^k may, on its way back.
    const std::optional<Vector_3d> around = surface_normal();
    return around && !(n_old.dot(*around) > 0.);
  }

private:
  static Vector_3d normal(const Face_points& p) { return (p[1] - p[0]).cross(p[2] - p[0]); }

  // The squared sine of the smallest angle, |n|² / (l1² l2²) with l1, l2 the
  // two longest edges, falls below that of minimal_angle (sine2_, computed
  // once: this runs for every face with a moving corner) and its old value.
  bool becomes_sliver(const Face_points& old_points, const Face_points& new_points, const Vector_3d& n_old,
                      const Vector_3d& n_new) const
  {
    if(!(minimal_angle_ > 0.))
      return false;
    const double new_sine2 = n_new.squaredNorm() / longest_edges_product2(new_points);
    if(!(new_sine2 < sine2_))
      return false;
    const double old_sine2 = n_old.squaredNorm() / longest_edges_product2(old_points);
    return new_sine2 < old_sine2;
  }

  static double longest_edges_product2(const Face_points& p)
  {
    const Vector_3d &a = p[0], &b = p[1], &c = p[2];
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
