// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The kept edges as chains: maximal paths between nodes (vertices where the
// number of kept edges is not 2) or closed loops. Small gaps between a chain's
// end and another chain are closed along the sharpest edges, spurs (short
// chains from a junction to a free end) and short isolated chains are
// dropped, and the corners are the vertices where three or more chains meet.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_FEATURE_CHAINS_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_FEATURE_CHAINS_H

#include <CGAL/Surface_mesh_fairing/internal/Feature_mesh.h>

#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

inline std::vector<unsigned int> kept_valence(const Feature_mesh& m, const std::vector<char>& kept)
{
  std::vector<unsigned int> n(m.points.size(), 0);
  for(Feature_mesh::Index e = 0; e < m.edges.size(); ++e)
    if(kept[e])
      ++n[m.edges[e].vertex[0]], ++n[m.edges[e].vertex[1]];
  return n;
}

/// From each free end, walks at most `max_gap` edges along the sharpest edge
/// at or above `gap_angle` that leaves away from the chain; if the walk meets
/// a kept vertex, its edges are kept.
inline void close_gaps(const Feature_mesh& m, const std::vector<double>& angle, double gap_angle, unsigned int max_gap,
                       std::vector<char>& kept)
{
  typedef Feature_mesh::Index Index;
  const std::vector<unsigned int> valence = kept_valence(m, kept);
  std::vector<char> on_curve(m.points.size(), 0);
  for(Index v = 0; v < m.points.size(); ++v)
    on_curve[v] = valence[v] > 0;
  for(Index end = 0; end < m.points.size(); ++end)
  {
    if(valence[end] != 1)
      continue;
    Index last = Feature_mesh::none;
    for(Index e : m.edges_at(end))
      if(kept[e])
        last = e;
    std::vector<Index> path;
    Index v = end;
    for(unsigned int step = 0; step < max_gap; ++step)
    {
      const Vector_3d from = m.points[v] - m.points[m.other(last, v)];
      Index best = Feature_mesh::none;
      for(Index e : m.edges_at(v))
        if(!kept[e] && angle[e] >= gap_angle && from.dot(m.points[m.other(e, v)] - m.points[v]) > 0. &&
           (best == Feature_mesh::none || angle[e] > angle[best]))
          best = e;
      if(best == Feature_mesh::none)
        break;
      path.push_back(best);
      last = best;
      v = m.other(best, v);
      if(on_curve[v])
      {
        for(Index e : path)
          kept[e] = 1;
        break;
      }
    }
  }
}

/// One chain: its edges in order, how many of its ends are free (valence 1),
/// and whether one of them is a junction (valence 3 or more).
struct Feature_chain
{
  std::vector<Feature_mesh::Index> edges;
  unsigned int free_ends = 0;
  bool touches_junction = false;
};

/// The chains of the kept edges.
inline std::vector<Feature_chain> feature_chains(const Feature_mesh& m, const std::vector<char>& kept)
{
  typedef Feature_mesh::Index Index;
  const std::vector<unsigned int> valence = kept_valence(m, kept);
  std::vector<char> done(m.edges.size(), 0);
  std::vector<Feature_chain> chains;
  auto trace = [&](Index v, Index e) {
    Feature_chain c;
    c.free_ends = valence[v] == 1;
    c.touches_junction = valence[v] >= 3;
    for(;;)
    {
      done[e] = 1;
      c.edges.push_back(e);
      v = m.other(e, v);
      if(valence[v] != 2)
        break;
      Index next = Feature_mesh::none;
      for(Index g : m.edges_at(v))
        if(kept[g] && !done[g])
          next = g;
      if(next == Feature_mesh::none)  // a closed loop
        break;
      e = next;
    }
    c.free_ends += valence[v] == 1;
    c.touches_junction = c.touches_junction || valence[v] >= 3;
    chains.push_back(c);
  };
  for(Index v = 0; v < m.points.size(); ++v)
    if(valence[v] != 2 && valence[v] != 0)
      for(Index e : m.edges_at(v))
        if(kept[e] && !done[e])
          trace(v, e);
  for(Index e = 0; e < m.edges.size(); ++e)
    if(kept[e] && !done[e])
      trace(m.edges[e].vertex[0], e);
  return chains;
}

/// Drops, until none is left, the chains of fewer than `min_length` edges
/// that end freely: spurs off a junction, and isolated short chains.
inline void drop_short_chains(const Feature_mesh& m, std::size_t min_length, std::vector<char>& kept)
{
  for(bool changed = true; changed;)
  {
    changed = false;
    for(const Feature_chain& c : feature_chains(m, kept))
    {
      if(c.edges.size() < min_length && (c.free_ends > 0 || !c.touches_junction))
      {
        for(Feature_mesh::Index e : c.edges)
          kept[e] = 0;
        changed = true;
      }
    }
  }
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_FEATURE_CHAINS_H
