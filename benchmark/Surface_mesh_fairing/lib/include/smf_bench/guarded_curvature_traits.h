// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Diagnosis only: a model of FairingCurvatureTraits that wraps the package's
// Kostliva_curvature_traits and changes what step 4 does with the root it
// finds, to test proposals for the core through the public `curvature_traits`
// parameter. Nothing here is used by the default experiments' fair_mesh rows.
//
//   Guard::NONE     the package's move, unchanged (sanity check of the wrapper)
//   Guard::NO_FOLD  the move on the line x(t) = c + t w is clamped to go at most
//                   `fraction` of the way from t = 1 to the first t at which one
//                   of the ring triangles (x(t), x_i, x_{i+1}) would flip against
//                   the ring normal. Each triangle's orientation is affine in t,
//                   so the fold-free interval is exact (for fixed neighbours).
//   Guard::NORMAL   only the component of the move along the ring normal is kept
//                   (the tangential part is left to the irregularity term).
//   Guard::CAP      the move is scaled down to at most `fraction` times the mean
//                   distance from the vertex to its ring (surface) or to its two
//                   loop neighbours (curve).
// Curve moves (boundary loops) are capped by CAP only; the other guards leave
// them unchanged (the traits do not see the inner neighbours of a loop vertex).
#ifndef SMF_BENCH_GUARDED_CURVATURE_TRAITS_H
#define SMF_BENCH_GUARDED_CURVATURE_TRAITS_H

#include <CGAL/Surface_mesh_fairing/Kostliva_curvature_traits.h>

#include <cmath>
#include <limits>
#include <string>

namespace smf_bench {

enum class Guard { NONE, NO_FOLD, NORMAL, CAP };

inline std::string guard_name(Guard g, double fraction)
{
  switch(g)
  {
    case Guard::NONE: return "unguarded wrapper";
    case Guard::NO_FOLD: return "no-fold clamp (" + std::to_string(fraction).substr(0, 4) + " of the way to a fold)";
    case Guard::NORMAL: return "normal component only";
    case Guard::CAP: return "step cap " + std::to_string(fraction).substr(0, 4) + " × ring radius";
  }
  return "";
}

class Guarded_curvature_traits
{
  typedef CGAL::Surface_mesh_fairing::Kostliva_curvature_traits Base;
  typedef CGAL::Surface_mesh_fairing::Vector_3d Vector_3d;
  typedef CGAL::Surface_mesh_fairing::Move_result Move_result;
  typedef CGAL::Surface_mesh_fairing::Move_status Move_status;

public:
  struct Curvature : Base::Move_line
  {
    Vector_3d normal = Vector_3d::Zero();  // unit ring normal (inner vertices)
    double t_lo = -std::numeric_limits<double>::infinity();
    double t_hi = std::numeric_limits<double>::infinity();
    double radius = 0.;  // mean |x_i - x|
    bool on_curve = false;  // only the cap guards curve moves
  };

  Guarded_curvature_traits(Guard g = Guard::NONE, double fraction = 0.5) : guard_(g), fraction_(fraction) {}

  Curvature surface_curvature(const Vector_3d& x, const CGAL::Surface_mesh_fairing::Ring& ring) const
  {
    Curvature k;
    static_cast<Base::Move_line&>(k) = base_.surface_curvature(x, ring);
    const std::size_t n = ring.size();
    if(k.degenerate || n < 3) return k;
    Vector_3d nr = Vector_3d::Zero();
    double r = 0.;
    for(std::size_t i = 0; i < n; ++i)
    {
      nr += (ring[i] - x).cross(ring[(i + 1) % n] - x);
      r += (ring[i] - x).norm();
    }
    k.radius = r / double(n);
    if(nr.norm() > 0.) k.normal = nr.normalized();
    // orientation of (x(t), x_i, x_{i+1}) along n: a - t b
    for(std::size_t i = 0; i < n; ++i)
    {
      const Vector_3d c = x - k.w;  // the line is x(t) = c + t w, x = x(1)
      const Vector_3d P = ring[i] - c, Q = ring[(i + 1) % n] - c;
      const double a = P.cross(Q).dot(k.normal), b = (P - Q).cross(k.w).dot(k.normal);
      if(!(a - b > 0.)) continue;  // already folded at t = 1: no constraint from it
      if(b > 0.) k.t_hi = std::min(k.t_hi, a / b);
      else if(b < 0.) k.t_lo = std::max(k.t_lo, a / b);
    }
    return k;
  }

  Curvature curve_curvature(const Vector_3d& prev, const Vector_3d& x, const Vector_3d& next) const
  {
    Curvature k;
    static_cast<Base::Move_line&>(k) = base_.curve_curvature(prev, x, next);
    k.radius = 0.5 * ((x - prev).norm() + (x - next).norm());
    k.on_curve = true;
    return k;
  }

  Move_result move(const Vector_3d& x, const Curvature& k, double H_target) const
  {
    Move_result r = base_.move(x, k, H_target);
    if(r.status != Move_status::MOVED || guard_ == Guard::NONE) return r;
    if(k.on_curve) return guard_ == Guard::CAP ? Move_result::moved(cap(x, r.position, k.radius)) : r;
    const double ww = k.w.squaredNorm();
    switch(guard_)
    {
      case Guard::NO_FOLD:
      {
        if(!(ww > 0.)) return r;
        const Vector_3d c = x - k.w;
        double t = (r.position - c).dot(k.w) / ww;
        const double lo = 1. - fraction_ * (1. - k.t_lo), hi = 1. + fraction_ * (k.t_hi - 1.);
        t = std::max(lo, std::min(hi, t));
        return Move_result::moved(c + t * k.w);
      }
      case Guard::NORMAL:
      {
        const Vector_3d d = r.position - x;
        return Move_result::moved(x + d.dot(k.normal) * k.normal);
      }
      case Guard::CAP: return Move_result::moved(cap(x, r.position, k.radius));
      default: return r;
    }
  }

private:
  Vector_3d cap(const Vector_3d& x, const Vector_3d& y, double radius) const
  {
    const Vector_3d d = y - x;
    const double len = d.norm(), mx = fraction_ * radius;
    return len > mx && len > 0. ? Vector_3d(x + d * (mx / len)) : y;
  }

  Base base_;
  Guard guard_;
  double fraction_;
};

} // namespace smf_bench

#endif // SMF_BENCH_GUARDED_CURVATURE_TRAITS_H
