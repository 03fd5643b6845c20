// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Everything that converts between the mesh and the engine: the scale (the
// engine works in units where no coordinate overflows), the vertex numbering
// (the engine may renumber vertices for cache locality) and which vertices
// moved (only those are written back).

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_ENGINE_UNITS_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_ENGINE_UNITS_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

class Engine_units
{
public:
  typedef std::uint32_t Index;

  /// Scales `x` by a power of two, which is exact, so that the largest
  /// finite |coordinate| lies in [0.5, 1): curvatures (1/length), B
  /// (length^2) and its determinant (length^6) then neither overflow nor
  /// underflow, whatever the units of the mesh. Numbers vertices as `x` does.
  void normalize(std::vector<Vector_3d>& x)
  {
    double largest = 0.;
    for(const Vector_3d& p : x)
      for(int c = 0; c < 3; ++c)
        if(std::isfinite(p[c]))
          largest = std::max(largest, std::abs(p[c]));
    exponent_ = 0;
    if(largest > 0.)
      std::frexp(largest, &exponent_);
    exponent_ = std::min(exponent_, std::numeric_limits<double>::max_exponent - 1);  // 2^1024 is inf
    scale_ = std::ldexp(1., exponent_);
    // A product by a power of two is ldexp, correctly rounded, unless the
    // power itself overflows (a mesh of subnormal coordinates).
    const double inverse = std::ldexp(1., -exponent_);
    for(Vector_3d& p : x)
      for(int c = 0; c < 3; ++c)
        p[c] = std::isfinite(inverse) ? p[c] * inverse : std::ldexp(p[c], -exponent_);
    moved_.assign(x.size(), 0);
    engine_of_.clear();
  }

  /// Mesh units = scale() * engine units.
  double scale() const { return scale_; }
  double length_to_mesh(double l) const { return l * scale(); }
  double length_to_engine(double l) const { return l / scale(); }
  double curvature_to_mesh(double H) const { return H / scale(); }
  Vector_3d position_to_mesh(const Vector_3d& p) const { return p * scale(); }
  /// The largest |coordinate| in engine units whose mesh value is finite.
  double largest_coordinate() const { return std::numeric_limits<double>::max() / scale(); }

  /// Vertex `input` of the mesh (or soup) is vertex `engine_index(input)` of the engine.
  Index engine_index(std::size_t input) const { return engine_of_.empty() ? Index(input) : engine_of_[input]; }
  std::size_t number_of_vertices() const { return moved_.size(); }
  /// The engine index of each input vertex, or null if they are the same.
  const Index* engine_indices() const { return engine_of_.empty() ? nullptr : engine_of_.data(); }
  /// The engine renumbers vertex `v` to `new_of_old[v]`.
  void renumber(std::vector<Index> new_of_old)
  {
    std::vector<std::uint8_t> moved(moved_.size());
    for(std::size_t v = 0; v < moved_.size(); ++v)
      moved[new_of_old[v]] = moved_[v];
    moved_.swap(moved);
    if(engine_of_.empty())
      engine_of_ = std::move(new_of_old);
    else
      for(Index& e : engine_of_)
        e = new_of_old[e];
  }

  void mark_moved(Index v) { moved_[v] = 1; }

  /// Calls `put(input, p)` with the position `p` in mesh units of every moved
  /// vertex, `input` its index in the mesh's numbering; the others keep their
  /// exact input value.
  template <typename F>
  void for_each_moved(const std::vector<Vector_3d>& x, const F& put) const
  {
    for(std::size_t i = 0; i < moved_.size(); ++i)
    {
      const Index v = engine_index(i);
      if(moved_[v])
        put(i, position_to_mesh(x[v]));
    }
  }

private:
  int exponent_ = 0;
  double scale_ = 1.;  // 2^exponent_
  std::vector<std::uint8_t> moved_;  // by engine index
  std::vector<Index> engine_of_;     // by input index; empty: the same numbering
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_ENGINE_UNITS_H
