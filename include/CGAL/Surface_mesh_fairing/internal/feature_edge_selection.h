// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Candidate feature edges from robust face normals: the dihedral angle of
// each edge, a hysteresis threshold as in Canny's edge detector (an edge
// above the low angle is kept only if a chain of such edges leads to one
// above the high angle, so that noise alone starts no curve but a curve runs
// on where its angle dips), and a thinning that leaves bands one edge wide.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_FEATURE_EDGE_SELECTION_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_FEATURE_EDGE_SELECTION_H

#include <CGAL/Surface_mesh_fairing/internal/Feature_mesh.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// The angle in degrees between the normals of the two faces of each edge, 0 on the border.
inline std::vector<double> dihedral_angles(const Feature_mesh& m, const std::vector<Vector_3d>& normal)
{
  const double to_degrees = 180. / CGAL_PI;
  std::vector<double> a(m.edges.size(), 0.);
  for(Feature_mesh::Index e = 0; e < m.edges.size(); ++e)
    if(!m.is_border(e))
    {
      const double c = normal[m.edges[e].face[0]].dot(normal[m.edges[e].face[1]]);
      a[e] = std::acos(std::max(-1., std::min(1., c))) * to_degrees;
    }
  return a;
}

/// The dihedral angle of each edge less the larger, over its two faces, of the
/// smaller angle of the face's other two edges. A crease between flat parts
/// keeps its angle: next to it, a face has at least one flat edge. A curved
/// part tessellated coarsely has a large angle on every edge and loses it.
inline std::vector<double> crease_contrast(const Feature_mesh& m, const std::vector<double>& angle)
{
  typedef Feature_mesh::Index Index;
  const std::vector<std::array<Index, 3> > face_edge = face_edges(m);
  std::vector<double> c(angle);
  for(Index e = 0; e < m.edges.size(); ++e)
  {
    double side = 0.;
    for(Index f : m.edges[e].face)
    {
      if(f == Feature_mesh::none)
        continue;
      double smaller = HUGE_VAL;
      for(Index g : face_edge[f])
        if(g != e)
          smaller = std::min(smaller, angle[g]);
      side = std::max(side, smaller);
    }
    c[e] = angle[e] - side;
  }
  return c;
}

/// The edges at or above `low`, connected through such edges to one at or above `high`.
inline std::vector<char> hysteresis(const Feature_mesh& m, const std::vector<double>& angle, double high, double low)
{
  typedef Feature_mesh::Index Index;
  std::vector<char> kept(m.edges.size(), 0);
  std::vector<Index> stack;
  for(Index e = 0; e < m.edges.size(); ++e)
    if(angle[e] >= high)
      kept[e] = 1, stack.push_back(e);
  while(!stack.empty())
  {
    const Index e = stack.back();
    stack.pop_back();
    for(Index v : m.edges[e].vertex)
      for(Index g : m.edges_at(v))
        if(!kept[g] && angle[g] >= low)
          kept[g] = 1, stack.push_back(g);
  }
  return kept;
}

/// Removes, weakest first, a kept edge of each face whose three edges are kept:
/// a band two edges wide, where the filtered normals turn over two edges,
/// becomes one.
inline void thin(const Feature_mesh& m, const std::vector<double>& angle, std::vector<char>& kept)
{
  typedef Feature_mesh::Index Index;
  const std::vector<std::array<Index, 3> > face_edge = face_edges(m);
  std::vector<Index> order;
  for(Index e = 0; e < m.edges.size(); ++e)
    if(kept[e])
      order.push_back(e);
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return angle[a] < angle[b]; });
  for(Index e : order)
    for(Index f : m.edges[e].face)
    {
      if(f == Feature_mesh::none || !kept[e])
        continue;
      const auto& fe = face_edge[f];
      if(kept[fe[0]] && kept[fe[1]] && kept[fe[2]])
        kept[e] = 0;
    }
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_FEATURE_EDGE_SELECTION_H
