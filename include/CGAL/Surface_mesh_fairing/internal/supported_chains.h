// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The last step of detect_feature_curves(): a chain is kept only if the noisy
// points support it. Filtered normals turn as fast across a fillet a few rows
// wide, or across the row next to a crease, as across the crease itself, and
// no per-edge angle tells them apart at a third of an edge of noise. A model
// does: near a true crease, a copy faired with the chain as a feature curve
// fits the noisy points much better than a copy faired without (which rounds
// the crease); near a false one, both fit alike.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_SUPPORTED_CHAINS_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_SUPPORTED_CHAINS_H

#include <CGAL/Surface_mesh_fairing/internal/Feature_mesh.h>
#include <CGAL/Surface_mesh_fairing/internal/faired_points.h>
#include <CGAL/Surface_mesh_fairing/internal/feature_chains.h>
#include <CGAL/Surface_mesh_fairing/presets.h>

#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

// The iterations of the two models, faired with presets::noise(): without
// features, as many as noise() runs; with them, more, since a model whose
// creases are held can be faired longer without rounding them.
constexpr unsigned int iterations_without_curves = 20;
constexpr unsigned int iterations_with_curves = 50;

/// The area-weighted normal of each vertex of `m` at the points `x`.
inline std::vector<Vector_3d> vertex_normals(const Feature_mesh& m, const std::vector<Vector_3d>& x)
{
  std::vector<Vector_3d> n(x.size(), Vector_3d::Zero());
  for(const auto& t : m.triangles)
  {
    const Vector_3d a = area_normal(x, t);
    for(Feature_mesh::Index v : t)
      n[v] += a;
  }
  for(Vector_3d& v : n)
    if(v.squaredNorm() > 0.)
      v.normalize();
  return n;
}

/// The vertices of the edges of `chain` and their neighbours.
inline std::vector<Feature_mesh::Index> chain_neighbourhood(const Feature_mesh& m, const Feature_chain& chain,
                                                            std::vector<char>& seen)
{
  std::vector<Feature_mesh::Index> near;
  for(Feature_mesh::Index e : chain.edges)
    for(Feature_mesh::Index v : m.edges[e].vertex)
      if(!seen[v])
        seen[v] = 1, near.push_back(v);
  const std::size_t on_chain = near.size();
  for(std::size_t i = 0; i < on_chain; ++i)
    for(Feature_mesh::Index e : m.edges_at(near[i]))
    {
      const Feature_mesh::Index u = m.other(e, near[i]);
      if(!seen[u])
        seen[u] = 1, near.push_back(u);
    }
  for(Feature_mesh::Index v : near)
    seen[v] = 0;
  return near;
}

/// Unmarks each chain of `kept` near which the copy faired with the chains
/// (x1) does not lower the squared normal residual of the noisy points, over
/// `x0`, the copy faired without (`iterations_without_curves`), by at least
/// `minimal_decrease` of it.
template <typename ConcurrencyTag>
void drop_unsupported_chains(const Feature_mesh& m, const std::vector<Vector_3d>& x0, double minimal_decrease,
                                    std::vector<char>& kept)
{
  if(minimal_decrease <= 0.)
    return;
  const std::vector<Feature_chain> chains = feature_chains(m, kept);
  if(chains.empty())
    return;
  const std::vector<Vector_3d> x1 = faired_points<ConcurrencyTag>(m, presets::noise().number_of_iterations(iterations_with_curves), kept);
  const std::vector<Vector_3d> normal = vertex_normals(m, x0);
  std::vector<char> seen(m.points.size(), 0);
  for(const Feature_chain& chain : chains)
  {
    double r0 = 0., r1 = 0.;
    for(Feature_mesh::Index v : chain_neighbourhood(m, chain, seen))
    {
      const double d0 = normal[v].dot(m.points[v] - x0[v]), d1 = normal[v].dot(m.points[v] - x1[v]);
      r0 += d0 * d0;
      r1 += d1 * d1;
    }
    if(r0 - r1 < minimal_decrease * r0)
      for(Feature_mesh::Index e : chain.edges)
        kept[e] = 0;
  }
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_SUPPORTED_CHAINS_H
