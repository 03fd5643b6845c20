// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The small types through which the fairing engine talks to the curvature
// and irregularity traits.

#ifndef CGAL_SURFACE_MESH_FAIRING_FAIRING_TYPES_H
#define CGAL_SURFACE_MESH_FAIRING_FAIRING_TYPES_H

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>

namespace CGAL {
namespace Surface_mesh_fairing {

/// \ingroup PkgSurfaceMeshFairingRef
/// The point and vector type of the traits concepts: positions are copied
/// once from the vertex point map into flat arrays of this type.
typedef Eigen::Vector3d Vector_3d;

/// \ingroup PkgSurfaceMeshFairingRef
/// A read-only view of the ordered one-ring of an inner vertex:
/// its direct neighbours \f$ x_1, \dots, x_n \f$ in the cyclic order of the
/// faces around the vertex, so that \f$ b_i = x_i - x_{i+1} \f$ is the side
/// of the triangle \f$ (x, x_i, x_{i+1}) \f$ opposite the vertex.
/// The view owns nothing.
class Ring
{
public:
  /// The ring made of `points[indices[0]]`, …, `points[indices[n-1]]`.
  Ring(const Vector_3d* points, const std::uint32_t* indices, std::size_t n)
    : points_(points), indices_(indices), n_(n)
  {}

  /// The number \f$ n \f$ of direct neighbours.
  std::size_t size() const { return n_; }

  /// The neighbour \f$ x_{i+1} \f$, for `i < size()`.
  const Vector_3d& operator[](std::size_t i) const { return points_[indices_[i]]; }

  /// The index of neighbour `i` (`i < size()`) in the engine's vertex numbering.
  std::uint32_t index(std::size_t i) const { return indices_[i]; }

private:
  const Vector_3d* points_;
  const std::uint32_t* indices_;
  std::size_t n_;
};

/// \ingroup PkgSurfaceMeshFairingRef
/// What a traits' move function did with one vertex.
enum class Move_status : std::uint8_t
{
  /// The vertex reaches the target (it may be where it already was).
  MOVED,
  /// The target curvature has no root on the ascending interval
  /// (it exceeds the peak curvature reachable along the move line):
  /// the vertex stays in place for this iteration.
  NO_ADMISSIBLE_ROOT,
  /// The ring or curve neighbourhood is degenerate (zero-length edges,
  /// colinear neighbours, singular \f$ B \f$, \f$ d \approx 0 \f$, no move
  /// direction): the vertex stays in place for this iteration.
  DEGENERATE
};

/// \ingroup PkgSurfaceMeshFairingRef
/// A new position and how it was obtained. `position` is only meaningful when
/// `status == Move_status::MOVED`.
struct Move_result
{
  /// The new position of the vertex.
  Vector_3d position;
  /// What the move did.
  Move_status status;

  /// A successful move to `p`.
  static Move_result moved(const Vector_3d& p) { return Move_result{p, Move_status::MOVED}; }
  /// A vertex left in place for the reason `s`.
  static Move_result kept(Move_status s) { return Move_result{Vector_3d::Zero(), s}; }
};

} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_FAIRING_TYPES_H
