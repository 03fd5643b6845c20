// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Kernel points to the engine's Vector_3d and back, for points of dimension
// 2 (a polyline in the plane, z = 0) or 3, whatever the number type: the one
// conversion of every entry (mesh, soup, polyline), read and write-back.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_POINT_CONVERSION_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_POINT_CONVERSION_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>

#include <CGAL/Dimension.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/number_utils.h>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

template <typename Point>
constexpr bool is_planar_point() { return CGAL::Ambient_dimension<Point>::value == 2; }

/// `p` through the coordinate functors of `gt` (a 3D kernel).
template <typename Point, typename GeomTraits>
Vector_3d to_vector_3d(const Point& p, const GeomTraits& gt)
{
  return Vector_3d(CGAL::to_double(gt.compute_x_3_object()(p)), CGAL::to_double(gt.compute_y_3_object()(p)),
                   CGAL::to_double(gt.compute_z_3_object()(p)));
}

/// `p` (a `Point_2` or `Point_3`) through its own kernel.
template <typename Point>
Vector_3d to_vector_3d(const Point& p)
{
  if constexpr(is_planar_point<Point>())
    return Vector_3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), 0.);
  else
    return to_vector_3d(p, typename CGAL::Kernel_traits<Point>::Kernel());
}

/// Calls `put(i, point)` for every vertex `i` (in the input's numbering) that
/// the engine moved, with its position in mesh units built by `gt` (a 3D
/// kernel): the write-back of every entry.
template <typename Point, typename GeomTraits, typename F>
void write_back_moved(const Ring_complex& rc, const GeomTraits& gt, const F& put)
{
  const auto construct = gt.construct_point_3_object();
  rc.units.for_each_moved(rc.x, [&](std::size_t i, const Vector_3d& v) { put(i, Point(construct(v[0], v[1], v[2]))); });
}

/// The same for a `Point_2` or `Point_3`, through its own kernel.
template <typename Point, typename F>
void write_back_moved(const Ring_complex& rc, const F& put)
{
  if constexpr(is_planar_point<Point>())
    rc.units.for_each_moved(rc.x, [&](std::size_t i, const Vector_3d& v) { put(i, Point(v[0], v[1])); });
  else
    write_back_moved<Point>(rc, typename CGAL::Kernel_traits<Point>::Kernel(), put);
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_POINT_CONVERSION_H
