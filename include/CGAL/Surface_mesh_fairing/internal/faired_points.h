// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The feature detector's faired copies: a few iterations of the package's own
// fairing at the rates of presets::noise(), with or without curves. Without,
// it is the first step of the robust normals: noise of a third of an edge
// folds many faces; bilateral filtering takes a folded face's normal for a
// feature and keeps it, the fairing unfolds it (its safety constraints) while
// rounding the creases only a little. Without curves, longer, and with the
// candidate curves, it gives the models a chain is checked against
// (supported_chains.h); the short run is the start of the longer one.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_FAIRED_POINTS_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_FAIRED_POINTS_H

#include <CGAL/Surface_mesh_fairing/Fairing_visitor_base.h>
#include <CGAL/Surface_mesh_fairing/fair_triangle_soup.h>
#include <CGAL/Surface_mesh_fairing/internal/Feature_mesh.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <cstddef>
#include <functional>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// The points of `m` faired with the parameters `np` of `fair_mesh()`, with
/// the edges flagged in `curve_edges` as feature curves (none if empty).
template <typename ConcurrencyTag, typename NamedParameters>
std::vector<Vector_3d> faired_points(const Feature_mesh& m, const NamedParameters& np,
                                     const std::vector<char>& curve_edges = std::vector<char>())
{
  typedef CGAL::Simple_cartesian<double>::Point_3 Point;
  std::vector<Point> x;
  x.reserve(m.points.size());
  for(const Vector_3d& p : m.points)
    x.emplace_back(p[0], p[1], p[2]);
  std::set<std::pair<std::size_t, std::size_t> > curves;
  for(Feature_mesh::Index e = 0; e < curve_edges.size(); ++e)
    if(curve_edges[e])
      curves.insert(std::minmax(m.edges[e].vertex[0], m.edges[e].vertex[1]));
  fair_triangle_soup<ConcurrencyTag>(x, m.triangles, np.edge_is_constrained_map(CGAL::make_boolean_property_map(curves)));
  std::vector<Vector_3d> out;
  out.reserve(x.size());
  for(const Point& p : x)
    out.emplace_back(p.x(), p.y(), p.z());
  return out;
}

/// Copies the positions after each iteration up to `last`: those of a run of
/// `last` iterations, or of the whole run if it stops before.
struct Early_positions : Fairing_visitor_base
{
  std::size_t last;
  std::vector<Vector_3d>& x;

  void after_iteration(const Iteration_report& r, const Vertex_positions& p)
  {
    if(r.iteration > last)
      return;
    x.resize(p.size());
    for(std::size_t i = 0; i < p.size(); ++i)
      x[i] = p[i];
  }
};

/// The points of `m` faired without curves with the parameters `np` of
/// `fair_mesh()`, and in `early` as a run of `early_iterations` (fewer) would
/// leave them: one run for both.
template <typename ConcurrencyTag, typename NamedParameters>
std::vector<Vector_3d> faired_points(const Feature_mesh& m, const NamedParameters& np, std::size_t early_iterations,
                                     std::vector<Vector_3d>& early)
{
  early.clear();
  Early_positions copy{{}, early_iterations, early};
  std::vector<Vector_3d> x = faired_points<ConcurrencyTag>(m, np.visitor(std::ref(copy)).report_both_criteria(false));
  if(early.empty())  // no iteration ran
    early = x;
  return x;
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_FAIRED_POINTS_H
