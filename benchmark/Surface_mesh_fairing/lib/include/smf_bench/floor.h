// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// "The floor" of the speed benchmark: one Jacobi uniform-Laplacian pass over
// CSR flat arrays (read every 1-ring neighbour, write one position), what no
// one-ring method beats.
#ifndef SMF_BENCH_FLOOR_H
#define SMF_BENCH_FLOOR_H

#include <smf_bench/parallel.h>

#include <smf_test/meshes.h>

#include <array>
#include <cstdint>
#include <vector>

namespace smf_bench {

struct Csr_mesh
{
  std::vector<std::array<double, 3>> x, y;
  std::vector<std::uint32_t> begin;  // size nv+1
  std::vector<std::uint32_t> nbr;    // 1-ring neighbours (any order)
};

inline Csr_mesh make_csr(const smf_test::Mesh& m)
{
  Csr_mesh f;
  const auto vim = get(CGAL::vertex_index, m);
  f.x.reserve(num_vertices(m));
  f.begin.reserve(num_vertices(m) + 1);
  f.begin.push_back(0);
  for(auto v : vertices(m))
  {
    const smf_test::Point& p = m.point(v);
    f.x.push_back({p.x(), p.y(), p.z()});
    if(halfedge(v, m) != smf_test::Mesh::null_halfedge())
      for(auto h : CGAL::halfedges_around_target(v, m)) f.nbr.push_back(std::uint32_t(get(vim, source(h, m))));
    f.begin.push_back(std::uint32_t(f.nbr.size()));
  }
  f.y = f.x;
  return f;
}

/// One Jacobi pass y = x/2 + mean(neighbours)/2, then swap.
template <typename ConcurrencyTag>
void floor_pass(Csr_mesh& f)
{
  const std::array<double, 3>* x = f.x.data();
  std::array<double, 3>* y = f.y.data();
  const std::uint32_t* b = f.begin.data();
  const std::uint32_t* nb = f.nbr.data();
  for_each_index<ConcurrencyTag>(f.x.size(), [=](std::size_t v) {
    const std::uint32_t e = b[v + 1];
    double s0 = 0., s1 = 0., s2 = 0.;
    for(std::uint32_t k = b[v]; k < e; ++k)
    {
      const std::array<double, 3>& q = x[nb[k]];
      s0 += q[0];
      s1 += q[1];
      s2 += q[2];
    }
    const std::uint32_t n = e - b[v];
    if(n == 0)
    {
      y[v] = x[v];
      return;
    }
    const double w = 0.5 / double(n);
    y[v] = {0.5 * x[v][0] + w * s0, 0.5 * x[v][1] + w * s1, 0.5 * x[v][2] + w * s2};
  });
  f.x.swap(f.y);
}

} // namespace smf_bench

#endif // SMF_BENCH_FLOOR_H
