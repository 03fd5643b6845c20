// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Kernel points to the engine's Vector_3d and back, for points of dimension
// 2 (a polyline in the plane, z = 0) or 3, whatever the number type.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_POINT_CONVERSION_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_POINT_CONVERSION_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>

#include <CGAL/Dimension.h>
#include <CGAL/number_utils.h>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

template <typename Point>
constexpr bool is_planar_point() { return CGAL::Ambient_dimension<Point>::value == 2; }

template <typename Point>
Vector_3d to_vector_3d(const Point& p)
{
  if constexpr(is_planar_point<Point>())
    return Vector_3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), 0.);
  else
    return Vector_3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

template <typename Point>
Point from_vector_3d(const Vector_3d& v)
{
  if constexpr(is_planar_point<Point>())
    return Point(v[0], v[1]);
  else
    return Point(v[0], v[1], v[2]);
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_POINT_CONVERSION_H
