// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Per-loop quality of a faired mesh against its input (same connectivity).
// For each boundary loop p_0 ... p_{n-1}, c its centroid:
//  enclosed vector area  |1/2 sum (p_i - c) x (p_{i+1} - c)|, faired / input
//  mean radius           mean |p_i - c|, faired / input
//  degenerate created    triangles with a vertex on the loop whose area is
//                        below 1e-12 E^2 or whose minimum angle is below 1
//                        degree, and were not so in the input (E: the input's
//                        mean edge length)
// The perimeter is not a size measure here: fairing also removes the zig-zag
// of a clean boundary.
//
// Where two loops touch (a vertex with four border edges, 51 of them on the
// range scan bun000) the split into loops is not given by the faces alone:
// the border cycles of a halfedge graph are one split; the holes traced
// through the faces around the vertex, as fair_mesh() fairs them, keep the
// edges of each hole a user sees.
#ifndef SMF_BENCH_LOOPS_H
#define SMF_BENCH_LOOPS_H

#include <smf_bench/metrics.h>

#include <set>
#include <stdexcept>
#include <vector>

namespace smf_bench {

typedef std::vector<Vertex> Loop;

/// The loops of `m`: the holes traced through the faces (`traced`: from each
/// border halfedge, the next is the first border halfedge met turning around
/// its target through the faces), or the border cycles of the halfedge graph.
inline std::vector<Loop> boundary_loops(const Mesh& m, bool traced)
{
  std::vector<char> seen(num_halfedges(m), 0);
  std::vector<Loop> loops;
  for(Mesh::Halfedge_index h : halfedges(m))
  {
    if(!is_border(h, m) || seen[h]) continue;
    Loop loop;
    for(Mesh::Halfedge_index g = h; !seen[g];)
    {
      seen[g] = 1;
      loop.push_back(target(g, m));
      if(!traced)
      {
        g = next(g, m);
        continue;
      }
      Mesh::Halfedge_index o = opposite(g, m);  // in the face on g's edge, leaving target(g)
      while(!is_border(o, m)) o = opposite(prev(o, m), m);
      g = o;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

inline Point loop_centroid(const Mesh& m, const Loop& loop)
{
  Vector s(0, 0, 0);
  for(Vertex v : loop) s = s + (m.point(v) - CGAL::ORIGIN);
  return CGAL::ORIGIN + s / double(loop.size());
}

/// |1/2 sum (p_i - c) x (p_{i+1} - c)|.
inline double enclosed_area(const Mesh& m, const Loop& loop)
{
  const Point c = loop_centroid(m, loop);
  Vector a(0, 0, 0);
  for(std::size_t i = 0; i < loop.size(); ++i)
    a = a + CGAL::cross_product(m.point(loop[i]) - c, m.point(loop[(i + 1) % loop.size()]) - c);
  return 0.5 * std::sqrt(a.squared_length());
}

/// Mean distance of the loop's points to their centroid.
inline double mean_radius(const Mesh& m, const Loop& loop)
{
  const Point c = loop_centroid(m, loop);
  double s = 0.;
  for(Vertex v : loop) s += std::sqrt(CGAL::squared_distance(m.point(v), c));
  return s / double(loop.size());
}

/// Whether `f` has an area below 1e-12 E^2 or a minimum angle below 1 degree.
inline bool is_degenerate(const Mesh& m, Face f, double E)
{
  return face_area(m, f) < 1e-12 * E * E || minimum_angle(m, f) < 1.;
}

struct Loop_quality
{
  std::size_t vertices = 0;
  double area_ratio = 1., radius_ratio = 1.;
  std::size_t degenerate_created = 0;
};

/// The `loops` of `input` compared with the same vertices in `faired`, a copy of it with other positions.
inline std::vector<Loop_quality> loop_quality(const Mesh& input, const Mesh& faired, const std::vector<Loop>& loops)
{
  if(num_vertices(input) != num_vertices(faired) || num_faces(input) != num_faces(faired))
    throw std::runtime_error("loop_quality(): the meshes do not have the same connectivity");
  const double E = smf_test::mean_edge_length(input);
  std::vector<Loop_quality> r;
  for(const Loop& loop : loops)
  {
    std::set<Face> created;
    for(Vertex v : loop)
      for(Face f : CGAL::faces_around_target(halfedge(v, input), input))
        if(f != Mesh::null_face() && is_degenerate(faired, f, E) && !is_degenerate(input, f, E)) created.insert(f);
    r.push_back({loop.size(), enclosed_area(faired, loop) / enclosed_area(input, loop),
                 mean_radius(faired, loop) / mean_radius(input, loop), created.size()});
  }
  return r;
}

} // namespace smf_bench

#endif // SMF_BENCH_LOOPS_H
