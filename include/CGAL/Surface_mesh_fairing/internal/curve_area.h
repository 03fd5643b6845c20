// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Beyond the paper (preserve_curve_area): each closed curve is scaled about
// its centroid to the enclosed vector area it had at x^k. The step-4 root on
// the ascending branch pulls every vertex sharper than 90 degrees towards its
// chord, so small loops (a triangle, a noisy pentagon) collapse under Alg. 1
// as printed. A curve that would keep less than a quarter of its area (a
// collapse, which no scaling undoes: the regular triangle's vertices all go
// to its centre) stays at x^k for this iteration. Curves that enclose almost
// nothing for their length (area below 1 % of the circle of the same
// perimeter) are left alone.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_CURVE_AREA_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_CURVE_AREA_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>

#include <CGAL/number_type_config.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// The closed curves of `rc` whose areas are kept: those of 3 slots or more.
inline std::vector<Ring_complex::Index> closed_curves(const Ring_complex& rc)
{
  std::vector<Ring_complex::Index> closed;
  for(Ring_complex::Index c = 0; c < rc.number_of_curves(); ++c)
    if(rc.curve_begin[c + 1] - rc.curve_begin[c] >= 3 && !rc.slot_is_end[rc.curve_begin[c]])
      closed.push_back(c);
  return closed;
}

/// The centroid of the points `p` of the slots [b, e).
inline Vector_3d curve_centroid(const Ring_complex& rc, Ring_complex::Index b, Ring_complex::Index e,
                                const std::vector<Vector_3d>& p)
{
  Vector_3d c = Vector_3d::Zero();
  for(Ring_complex::Index j = b; j < e; ++j)
    c += p[rc.slot_vertex[j]];
  return c / double(e - b);
}

/// |1/2 sum (p_j - c) x (p_{j+1} - c)| over the closed curve of slots [b, e).
inline double enclosed_area(const Ring_complex& rc, Ring_complex::Index b, Ring_complex::Index e,
                            const std::vector<Vector_3d>& p, const Vector_3d& c)
{
  Vector_3d a = Vector_3d::Zero();
  for(Ring_complex::Index j = b; j < e; ++j)
    a += (p[rc.slot_vertex[j]] - c).cross(p[rc.slot_vertex[rc.slot_next[j]]] - c);
  return 0.5 * a.norm();
}

/// Scales the closed curve c (of 3 slots or more) in `x_next` back to the
/// area it encloses at `rc.x`, about its slots `held(j)` if there are any,
/// which then stay (exactly so for one), else about its centroid. Calls
/// `moved(v)` for each vertex it writes; returns whether it changed a position.
template <typename Held, typename Moved>
bool keep_curve_area(const Ring_complex& rc, Ring_complex::Index c, std::vector<Vector_3d>& x_next, const Held& held,
                     const Moved& moved)
{
  const Ring_complex::Index b = rc.curve_begin[c], e = rc.curve_begin[c + 1];
  double perimeter = 0.;
  for(Ring_complex::Index j = b; j < e; ++j)
    perimeter += (rc.x[rc.slot_vertex[rc.slot_next[j]]] - rc.x[rc.slot_vertex[j]]).norm();
  const Vector_3d c_new = curve_centroid(rc, b, e, x_next);
  const double a_old = enclosed_area(rc, b, e, rc.x, curve_centroid(rc, b, e, rc.x));
  const double a_new = enclosed_area(rc, b, e, x_next, c_new);
  if(!(a_old >= 0.01 * perimeter * perimeter / (4. * CGAL_PI)))
    return false;
  const bool collapse = !(a_new > 0.25 * a_old);
  const double f = collapse ? 1. : std::sqrt(a_old / a_new);
  Vector_3d centre = Vector_3d::Zero();
  std::size_t n_held = 0;
  for(Ring_complex::Index j = b; j < e; ++j)
    if(held(j))
    {
      centre += x_next[rc.slot_vertex[j]];
      ++n_held;
    }
  centre = n_held == 0 ? c_new : Vector_3d(centre / double(n_held));
  for(Ring_complex::Index j = b; j < e; ++j)
  {
    if(held(j))
      continue;
    const Ring_complex::Index v = rc.slot_vertex[j];
    x_next[v] = collapse ? rc.x[v] : Vector_3d(centre + f * (x_next[v] - centre));
    moved(v);
  }
  return n_held < std::size_t(e - b);
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_CURVE_AREA_H
