// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The first step of the feature detector's robust normals: a few iterations
// of the package's own fairing at the rates of presets::noise(), on a copy.
// Noise of a third of an edge folds many faces; bilateral filtering takes a
// folded face's normal for a feature and keeps it, the fairing unfolds it
// (its safety constraints) while rounding the creases only a little.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_PREFAIRED_POINTS_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_PREFAIRED_POINTS_H

#include <CGAL/Surface_mesh_fairing/fair_triangle_soup.h>
#include <CGAL/Surface_mesh_fairing/internal/Feature_mesh.h>

#include <CGAL/Simple_cartesian.h>

#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// The points of `m` after `iterations` iterations of fairing (none for 0).
inline std::vector<Vector_3d> prefaired_points(const Feature_mesh& m, unsigned int iterations)
{
  if(iterations == 0)
    return m.points;
  typedef CGAL::Simple_cartesian<double>::Point_3 Point;
  std::vector<Point> x;
  x.reserve(m.points.size());
  for(const Vector_3d& p : m.points)
    x.emplace_back(p[0], p[1], p[2]);
  fair_triangle_soup(x, m.triangles,
                     parameters::curvature_diffusion_rate(0.3).irregularity_diffusion_rate(0.1).number_of_iterations(
                         iterations));
  std::vector<Vector_3d> out;
  out.reserve(x.size());
  for(const Point& p : x)
    out.emplace_back(p.x(), p.y(), p.z());
  return out;
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_PREFAIRED_POINTS_H
