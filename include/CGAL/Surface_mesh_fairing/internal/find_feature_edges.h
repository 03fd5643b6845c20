// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The steps of detect_feature_curves() on the indexed mesh: robust normals,
// dihedral angles with hysteresis, thinning, gap closing, short chains
// dropped, chains the noisy points do not support dropped.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_FIND_FEATURE_EDGES_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_FIND_FEATURE_EDGES_H

#include <CGAL/Surface_mesh_fairing/internal/Feature_mesh.h>
#include <CGAL/Surface_mesh_fairing/internal/Feature_settings.h>
#include <CGAL/Surface_mesh_fairing/internal/bilateral_normal_filter.h>
#include <CGAL/Surface_mesh_fairing/internal/feature_chains.h>
#include <CGAL/Surface_mesh_fairing/internal/feature_edge_selection.h>
#include <CGAL/Surface_mesh_fairing/internal/faired_points.h>
#include <CGAL/Surface_mesh_fairing/internal/supported_chains.h>
#include <CGAL/Surface_mesh_fairing/presets.h>

#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

// The low threshold of the hysteresis and the smallest angle a gap is closed
// along, as fractions of the angle: a curve runs on where its filtered angle
// halves, and a gap is bridged by edges a quarter as sharp.
constexpr double hysteresis_low_fraction = 0.5;
constexpr double gap_angle_fraction = 0.25;
constexpr unsigned int maximal_gap = 3;               // edges
constexpr unsigned int vertex_fits_per_pass = 10;
constexpr unsigned int prefair_iterations = 10;

/// One flag per edge of `m`: whether it is on a feature curve.
template <typename ConcurrencyTag>
std::vector<char> find_feature_edges(const Feature_mesh& m, const Feature_settings& s)
{
  // The pre-fairing is the start of the model without curves of the support test.
  const unsigned int iterations = s.minimal_residual_decrease > 0. ? iterations_without_curves : prefair_iterations;
  std::vector<Vector_3d> prefaired;
  const std::vector<Vector_3d> unconstrained =
      faired_points<ConcurrencyTag>(m, presets::noise().number_of_iterations(iterations), prefair_iterations, prefaired);
  const std::vector<double> angle = crease_contrast(
      m, dihedral_angles(m, Bilateral_normal_filter<ConcurrencyTag>(m, std::move(prefaired), s.filter_sigma)
                                .normals(s.filter_passes, vertex_fits_per_pass)));
  std::vector<char> kept = hysteresis(m, angle, s.angle, hysteresis_low_fraction * s.angle);
  thin(m, angle, kept);
  close_gaps(m, angle, gap_angle_fraction * s.angle, maximal_gap, kept);
  drop_short_chains(m, s.minimal_chain_length, kept);
  drop_unsupported_chains<ConcurrencyTag>(m, unconstrained, s.minimal_residual_decrease, kept);
  drop_short_chains(m, s.minimal_chain_length, kept);
  return kept;
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_FIND_FEATURE_EDGES_H
