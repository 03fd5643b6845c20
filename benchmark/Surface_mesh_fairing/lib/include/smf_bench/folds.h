// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Faces folded against the surface around them, and faces at creases.
#ifndef SMF_BENCH_FOLDS_H
#define SMF_BENCH_FOLDS_H

#include <smf_bench/flat_mesh.h>

#include <array>
#include <cmath>
#include <vector>

namespace smf_bench {

/// Faces whose normal points against the mean unit normal of the faces sharing a
/// vertex with them: local folds.
inline std::vector<char> folded_faces(const Flat_mesh& m)
{
  std::vector<std::vector<std::size_t> > vf(m.p.size());
  for(std::size_t fi = 0; fi < m.f.size(); ++fi)
    for(int k = 0; k < 3; ++k) vf[m.f[fi][k]].push_back(fi);
  std::vector<Vector> n(m.f.size());
  for(std::size_t fi = 0; fi < m.f.size(); ++fi)
  {
    const Vector a = m.face_normal(fi);
    const double l = std::sqrt(a.squared_length());
    n[fi] = l > 0. ? a / l : Vector(0, 0, 0);
  }
  std::vector<char> folded(m.f.size(), 0);
  for(std::size_t fi = 0; fi < m.f.size(); ++fi)
  {
    Vector N(0, 0, 0);
    for(int k = 0; k < 3; ++k)
      for(std::size_t g : vf[m.f[fi][k]])
        if(g != fi) N = N + n[g];
    folded[fi] = (N * n[fi] < 0.) ? 1 : 0;
  }
  return folded;
}

/// Faces whose normal points against the normal of a face across one of their
/// (manifold) edges.
inline std::vector<char> creased_faces(const Flat_mesh& m)
{
  std::vector<char> creased(m.f.size(), 0);
  for(const std::array<std::size_t, 2>& ef : m.edge_faces)
    if(ef[1] != Flat_mesh::npos && m.face_normal(ef[0]) * m.face_normal(ef[1]) < 0.)
      creased[ef[0]] = creased[ef[1]] = 1;
  return creased;
}

} // namespace smf_bench

#endif // SMF_BENCH_FOLDS_H
