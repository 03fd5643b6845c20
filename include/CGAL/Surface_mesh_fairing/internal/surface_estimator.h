// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How the engine calls step 2 of a curvature traits at surface vertices: one
// vertex at a time through the concept's surface_curvature(), except for the
// package's own Kostliva_curvature_traits, whose estimate runs four rings in
// lanes (kostliva_surface_lanes.h). A class derived from it is a model of its
// own and is called one vertex at a time.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_SURFACE_ESTIMATOR_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_SURFACE_ESTIMATOR_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>
#include <CGAL/Surface_mesh_fairing/Kostliva_curvature_traits.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_batch.h>
#include <CGAL/Surface_mesh_fairing/internal/kostliva_surface_lanes.h>

#include <cstddef>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

template <typename CurvatureTraits>
struct Surface_estimator
{
  /// The rings estimated together.
  static constexpr std::size_t lanes = 1;
  /// Whether `estimate()` reads the batch (else the rings themselves).
  static constexpr bool reads_batch = false;

  /// The estimate `out[0]` at `x` with `ring`, the one ring of a batch.
  static void estimate(const CurvatureTraits& traits, const Ring_batch<1>&, const Vector_3d& x, const Ring& ring,
                       typename CurvatureTraits::Curvature* out)
  {
    out[0] = traits.surface_curvature(x, ring);
  }
};

template <>
struct Surface_estimator<Kostliva_curvature_traits>
{
  static constexpr std::size_t lanes = 4;
  static constexpr bool reads_batch = true;

  /// The estimates `out[l]` of the rings of `batch`.
  static void estimate(const Kostliva_curvature_traits&, const Ring_batch<lanes>& batch, const Vector_3d&, const Ring&,
                       Kostliva_curvature_traits::Curvature* out)
  {
    kostliva_surface_lanes<Kostliva_curvature_traits>(batch, out);
  }
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_SURFACE_ESTIMATOR_H
