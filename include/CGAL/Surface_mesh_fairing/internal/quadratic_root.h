// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The quadratic of Alg. 1 and Alg. 2, step 4 (Kostlivá, Šára, Matýsková,
// ISVC 2008), solved without cancellation, and the choice of its root on the
// ascending interval of the curvature.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_QUADRATIC_ROOT_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_QUADRATIC_ROOT_H

#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// The real roots of `a x^2 + b x + c = 0`, at most two.
struct Quadratic_roots
{
  std::size_t count = 0;
  double root[2] = {0., 0.};
};

/// Solves `a x^2 + b x + c = 0` in the form that loses no digits when
/// `b^2 >> 4ac` (Press et al., Numerical Recipes, Sec. 5.6):
/// `q = -(b + sign(b) sqrt(b^2 - 4ac)) / 2`, roots `q / a` and `c / q`.
/// With `a == 0` the equation is linear and has one root `-c / b`.
/// A tiny but non-zero `a` needs no special case: `c / q` stays accurate and
/// `q / a` is far away.
inline Quadratic_roots solve_quadratic(double a, double b, double c)
{
  Quadratic_roots r;
  if(a == 0.)
  {
    if(b != 0.)
    {
      r.count = 1;
      r.root[0] = -c / b;
    }
    return r;
  }
  const double discriminant = b * b - 4. * a * c;
  if(!(discriminant >= 0.)) // also rejects NaN
    return r;
  const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
  if(q == 0.) // b == 0 and c == 0: the double root 0
  {
    r.count = 1;
    return r;
  }
  r.count = 2;
  r.root[0] = c / q;
  r.root[1] = q / a;
  return r;
}

/// The root of `a x^2 + b x + c = 0` in the open interval
/// `(centre - half_width, centre + half_width)`.
///
/// In step 4 this interval is the ascending branch of the curvature along the
/// move line, on which the signed curvature is monotonic: at most one root lies
/// in it. Should rounding put both roots inside, the one nearer the centre
/// (the smaller curvature change of direction) is taken.
/// Returns `false` and leaves `alpha` alone when no root lies inside.
inline bool admissible_root(double a, double b, double c,
                            double centre, double half_width,
                            double& alpha)
{
  const Quadratic_roots r = solve_quadratic(a, b, c);
  bool found = false;
  double best_distance = 0.;
  for(std::size_t i = 0; i < r.count; ++i)
  {
    const double distance = std::abs(r.root[i] - centre);
    if(!(distance < half_width) || !std::isfinite(r.root[i]))
      continue;
    if(!found || distance < best_distance)
    {
      found = true;
      best_distance = distance;
      alpha = r.root[i];
    }
  }
  return found;
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_QUADRATIC_ROOT_H
