// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Uniform-weight (umbrella) Laplacian steps on a Surface_mesh, as a user would
// write them with its property maps: x <- x + f (mean of the 1-ring - x), every
// delta from the same positions (Jacobi), in parallel with CGAL::Parallel_tag.
// One step with f = 0.5 is the uniform Laplacian; a step with lambda then one
// with mu is a Taubin iteration.
#ifndef SMF_BENCH_UMBRELLA_H
#define SMF_BENCH_UMBRELLA_H

#include <smf_test/meshes.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <stdexcept>
#include <type_traits>
#include <vector>

namespace smf_bench {

/// Calls f(i) for i in [0, n), in parallel (TBB) with CGAL::Parallel_tag.
template <typename ConcurrencyTag, typename F>
void for_each_index(std::size_t n, const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value)
    return tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 2048), [&](const tbb::blocked_range<std::size_t>& r) {
      for(std::size_t i = r.begin(); i != r.end(); ++i) f(i);
    });
#endif
  for(std::size_t i = 0; i < n; ++i) f(i);
}

template <typename ConcurrencyTag = CGAL::Sequential_tag>
class Umbrella_smoother
{
  typedef smf_test::Mesh Mesh;
  typedef smf_test::Vector Vector;
  typedef Mesh::Vertex_index Vertex;

public:
  /// With `fix_border`, border vertices keep their positions.
  Umbrella_smoother(Mesh& m, bool fix_border)
    : m_(m), delta_(m.add_property_map<Vertex, Vector>("v:smf_umbrella_delta", CGAL::NULL_VECTOR).first)
  {
    if(m.has_garbage()) throw std::invalid_argument("Umbrella_smoother: collect the garbage first");
    if(fix_border)
      for(Vertex v : vertices(m)) fixed_.push_back(CGAL::is_border(v, m) ? 1 : 0);
  }
  ~Umbrella_smoother() { m_.remove_property_map(delta_); }
  Umbrella_smoother(const Umbrella_smoother&) = delete;
  Umbrella_smoother& operator=(const Umbrella_smoother&) = delete;

  void step(double factor)
  {
    // locals, not members, in the loops: the compiler need not reload them
    Mesh& m = m_;
    auto& delta = delta_;
    const char* fixed = fixed_.empty() ? nullptr : fixed_.data();
    for_each_index<ConcurrencyTag>(num_vertices(m), [&](std::size_t i) {
      const Vertex v(static_cast<Mesh::size_type>(i));
      Vector s = CGAL::NULL_VECTOR;
      std::size_t k = 0;
      if(!(fixed && fixed[i]) && halfedge(v, m) != Mesh::null_halfedge())
        for(auto h : CGAL::halfedges_around_target(v, m))
        {
          s = s + (m.point(source(h, m)) - CGAL::ORIGIN);
          ++k;
        }
      delta[v] = k == 0 ? CGAL::NULL_VECTOR : s / double(k) - (m.point(v) - CGAL::ORIGIN);
    });
    for_each_index<ConcurrencyTag>(num_vertices(m), [&](std::size_t i) {
      const Vertex v(static_cast<Mesh::size_type>(i));
      if(!(fixed && fixed[i])) m.point(v) = m.point(v) + factor * delta[v];
    });
  }

  /// n times: one step per factor, in order.
  void iterate(const std::vector<double>& factors, unsigned int n)
  {
    for(unsigned int i = 0; i < n; ++i)
      for(double f : factors) step(f);
  }

private:
  Mesh& m_;
  Mesh::Property_map<Vertex, Vector> delta_;
  std::vector<char> fixed_;  // empty: every vertex moves
};

} // namespace smf_bench

#endif // SMF_BENCH_UMBRELLA_H
