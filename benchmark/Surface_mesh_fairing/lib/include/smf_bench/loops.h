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

#include <map>
#include <set>
#include <stdexcept>
#include <vector>

namespace smf_bench {

typedef std::vector<std::size_t> Loop;

/// The loops of `tm`, vertices numbered in the order of `vertices(tm)` (as
/// flatten() does): the holes traced through the faces (`traced`: from each
/// border halfedge, the next is the first border halfedge met turning around
/// its target through the faces), or the border cycles of the halfedge graph.
template <typename TriangleMesh>
std::vector<Loop> boundary_loops(const TriangleMesh& tm, bool traced)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  std::map<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, std::size_t> id;
  for(auto v : vertices(tm)) id.emplace(v, id.size());
  std::set<halfedge_descriptor> seen;
  std::vector<Loop> loops;
  for(halfedge_descriptor h : halfedges(tm))
  {
    if(!is_border(h, tm) || seen.count(h)) continue;
    Loop loop;
    for(halfedge_descriptor g = h; seen.insert(g).second;)
    {
      loop.push_back(id.at(target(g, tm)));
      if(!traced)
      {
        g = next(g, tm);
        continue;
      }
      halfedge_descriptor o = opposite(g, tm);  // in the face on g's edge, leaving target(g)
      while(!is_border(o, tm)) o = opposite(prev(o, tm), tm);
      g = o;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

inline Point loop_centroid(const std::vector<Point>& p, const Loop& loop)
{
  Vector s(0, 0, 0);
  for(std::size_t v : loop) s = s + (p[v] - CGAL::ORIGIN);
  return CGAL::ORIGIN + s / double(loop.size());
}

/// |1/2 sum (p_i - c) x (p_{i+1} - c)|.
inline double enclosed_area(const std::vector<Point>& p, const Loop& loop)
{
  const Point c = loop_centroid(p, loop);
  Vector a(0, 0, 0);
  for(std::size_t i = 0; i < loop.size(); ++i)
    a = a + CGAL::cross_product(p[loop[i]] - c, p[loop[(i + 1) % loop.size()]] - c);
  return 0.5 * std::sqrt(a.squared_length());
}

/// Mean distance of the loop's points to their centroid.
inline double mean_radius(const std::vector<Point>& p, const Loop& loop)
{
  const Point c = loop_centroid(p, loop);
  double s = 0.;
  for(std::size_t v : loop) s += std::sqrt(CGAL::squared_distance(p[v], c));
  return s / double(loop.size());
}

/// Faces with an area below 1e-12 E^2 or a minimum angle below 1 degree.
inline std::vector<char> degenerate_faces(const Flat_mesh& m, double E)
{
  const std::vector<double> angle = m.minimum_angles();
  std::vector<char> d(m.f.size(), 0);
  for(std::size_t fi = 0; fi < m.f.size(); ++fi) d[fi] = m.face_area(fi) < 1e-12 * E * E || angle[fi] < 1.;
  return d;
}

struct Loop_quality
{
  std::size_t vertices = 0;
  double area_ratio = 1., radius_ratio = 1.;
  std::size_t degenerate_created = 0;
};

/// The `loops` of `input` compared with the same vertices in `faired`.
inline std::vector<Loop_quality> loop_quality(const Flat_mesh& input, const Flat_mesh& faired,
                                              const std::vector<Loop>& loops)
{
  if(input.p.size() != faired.p.size() || input.f != faired.f)
    throw std::runtime_error("loop_quality(): the meshes do not have the same connectivity");
  const double E = input.mean_edge_length();
  const std::vector<char> before = degenerate_faces(input, E), after = degenerate_faces(faired, E);
  std::vector<std::vector<std::size_t> > faces_of(input.p.size());
  for(std::size_t fi = 0; fi < input.f.size(); ++fi)
    for(std::size_t v : input.f[fi]) faces_of[v].push_back(fi);
  std::vector<Loop_quality> r;
  for(const Loop& loop : loops)
  {
    std::set<std::size_t> created;
    for(std::size_t v : loop)
      for(std::size_t fi : faces_of[v])
        if(after[fi] && !before[fi]) created.insert(fi);
    r.push_back({loop.size(), enclosed_area(faired.p, loop) / enclosed_area(input.p, loop),
                 mean_radius(faired.p, loop) / mean_radius(input.p, loop), created.size()});
  }
  return r;
}

} // namespace smf_bench

#endif // SMF_BENCH_LOOPS_H
