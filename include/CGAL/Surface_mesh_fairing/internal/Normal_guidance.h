// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// use_normal_guidance, beyond the paper: the inner surface follows a normal
// field that keeps sharp features, while the curves stay Alg. 1's. A run
// has two phases.
// 1. The field: each iteration filters the normals of the current faces once
//    (Guided_normal_field.h) and fits the moving surface vertices to them,
//    vertex_fits_per_filter times (normal_fit.h), as guided normal filtering
//    does. It ends when the bias ratio (residual_bias.h) reaches
//    maximal_bias_ratio, or after maximal_filter_iterations: filtering longer
//    flattens what the noise does not hide. The field is then held.
// 2. The fairing: a curvature iteration fits the surface vertices to the
//    held field instead of steps 2-4 (the curves run Alg. 1 as before), an
//    irregularity iteration keeps step 8's moves in the field's tangent
//    frames, and every bias_removal_period iterations the bias is removed.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_NORMAL_GUIDANCE_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_NORMAL_GUIDANCE_H

#include <CGAL/Surface_mesh_fairing/internal/Guided_normal_field.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/Sweep_executor.h>
#include <CGAL/Surface_mesh_fairing/internal/normal_fit.h>
#include <CGAL/Surface_mesh_fairing/internal/residual_bias.h>

#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

template <typename ConcurrencyTag>
class Normal_guidance
{
  typedef Ring_complex::Index Index;

  // The constants of the two phases, stated in the manual's SMF_usage_guidance.
  static constexpr unsigned int maximal_filter_iterations = 30;
  static constexpr double maximal_bias_ratio = 0.12;
  static constexpr unsigned int bias_removal_period = 10;  // iterations of the fairing
  static constexpr double bias_removal_threshold = 0.15;   // times the RMS of the residuals
  static constexpr double crease_threshold = 0.1;          // of Tangent_frame
  static constexpr double cos_guidance_angle = 0.8191520442889918;  // cos 35°, of Guided_normal_field

public:
  /// The fits of the surface vertices to the field after each filter iteration.
  static constexpr unsigned int vertex_fits_per_filter = 10;

  Normal_guidance(const Ring_complex& rc, double sigma_r)
    : rc_(rc), adj_(rc.triangles, rc.number_of_vertices()), field_(adj_, sigma_r, cos_guidance_angle),
      orientation_(adj_, field_.normals()), bias_(rc, adj_)
  {
  }

  /// The field's normals turned to the faces of `rc.triangles`, in both phases.
  const Field_orientation& orientation() const { return orientation_; }

  /// Whether the field is still being filtered (phase 1).
  bool filtering() const { return frames_.empty(); }

  /// One filter iteration of the field at `x` (phase 1).
  void filter(const std::vector<Vector_3d>& x, const Sweep_executor<ConcurrencyTag>& executor)
  {
    field_.filter(x, executor);
    ++filter_iterations_;
  }

  /// Ends phase 1 if the vertices at `x`, fitted to the field, are biased or
  /// the filter has run its iterations: the field and its frames are then held.
  void end_filtering_if_done(const std::vector<Vector_3d>& x, const Sweep_executor<ConcurrencyTag>& executor)
  {
    bias_.measure(x, field_.normals(), executor);
    if(bias_.ratio() < maximal_bias_ratio && filter_iterations_ < maximal_filter_iterations)
      return;
    frames_.resize(rc_.number_of_vertices());
    executor.for_each(frames_.size(), [&](std::size_t v) {
      frames_[v] = Tangent_frame(Index(v), x, field_.normals(), adj_, crease_threshold);
    });
  }

  unsigned int filter_iterations() const { return filter_iterations_; }

  /// The position of surface vertex v fitted to the field, from `x`.
  Vector_3d fitted(Index v, const std::vector<Vector_3d>& x) const
  {
    return fitted_position(v, x, field_.normals(), adj_);
  }

  /// The part of the move `d` of vertex v that keeps to the field (phase 2).
  Vector_3d tangential(Index v, const Vector_3d& d) const { return frames_[v].project(d); }

  /// Whether iteration k of phase 2 (from 1) removes the bias.
  bool removes_bias(std::size_t k) const { return k % bias_removal_period == 0; }

  /// Removes the bias of the moving surface vertices at `x`.
  void remove_bias(std::vector<Vector_3d>& x, const Sweep_executor<ConcurrencyTag>& executor)
  {
    bias_.measure(x, field_.normals(), executor);
    bias_.remove(x, field_.normals(), bias_removal_threshold);
  }

private:
  const Ring_complex& rc_;
  Face_adjacency adj_;
  Guided_normal_field<ConcurrencyTag> field_;
  Field_orientation orientation_;
  Residual_bias<ConcurrencyTag> bias_;
  std::vector<Tangent_frame> frames_;  // by vertex, once the field is held
  unsigned int filter_iterations_ = 0;
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_NORMAL_GUIDANCE_H
