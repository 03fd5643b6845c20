// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The two noise models of the CAD comparison, both with a fixed seed and a
// standard deviation sigma given in absolute units (the drivers pass k E, E
// the clean mesh's mean edge length):
//  - along the normal, the noise of the published denoising sets: each vertex
//    moves along its unit vertex normal (the sum of the unit normals of its
//    faces on the clean mesh, as the sets' generator takes it) by N(0, sigma);
//  - per coordinate (smf_test::add_noise): N(0, sigma) on x, y and z.
// Either may touch a share of the vertices only (impulsive noise): that many,
// drawn by a seeded shuffle; the others stay where they are.
#ifndef SMF_BENCH_NOISE_H
#define SMF_BENCH_NOISE_H

#include <smf_bench/metrics.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace smf_bench {

enum class Noise_model { along_normal, per_coordinate };

inline std::string noise_model_name(Noise_model model)
{
  return model == Noise_model::along_normal ? "along the vertex normal" : "per coordinate";
}

/// The unit vertex normals of `m`: the sums of the unit normals of their faces.
inline std::vector<Vector> vertex_normals(const Mesh& m)
{
  std::vector<Vector> n(num_vertices(m), Vector(0, 0, 0));
  for(Face f : faces(m))
  {
    const Vector N = unit(face_normal(m, f));
    for(Vertex v : vertices_around_face(halfedge(f, m), m)) n[v] = n[v] + N;
  }
  for(Vector& v : n) v = unit(v);
  return n;
}

/// Adds noise of the model `model` and standard deviation `sigma` to a share
/// `share` (in (0, 1]) of the vertices of `m`, drawn with `seed`.
inline void add_noise(Mesh& m, Noise_model model, double sigma, unsigned int seed, double share = 1.)
{
  std::mt19937 rng(seed);
  std::vector<Vertex> moved(vertices(m).begin(), vertices(m).end());
  if(share < 1.)
  {
    std::shuffle(moved.begin(), moved.end(), rng);
    moved.resize(std::size_t(std::lround(share * double(moved.size()))));
    std::sort(moved.begin(), moved.end());
  }
  const std::vector<Vector> n = vertex_normals(m);
  std::normal_distribution<double> N(0., sigma);
  for(Vertex v : moved)
  {
    if(model == Noise_model::along_normal)
      m.point(v) = m.point(v) + N(rng) * n[v];
    else
    {
      const double dx = N(rng), dy = N(rng), dz = N(rng);
      m.point(v) = m.point(v) + Vector(dx, dy, dz);
    }
  }
}

} // namespace smf_bench

#endif // SMF_BENCH_NOISE_H
