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
// of a clean boundary. Independent of the fairing package.
//
// Where two loops touch (a vertex with four border edges, 51 of them on the
// range scan bun000) the split into loops is not given by the faces alone:
// border_cycles() takes the one of a halfedge graph; boundary_loops() of a
// Flat_mesh picks one; traced_holes() follows the faces around the vertex, as
// fair_mesh() does, so that each hole a user sees keeps its own edges.
#ifndef SMF_BENCH_LOOPS_H
#define SMF_BENCH_LOOPS_H

#include <smf_bench/flat_mesh.h>

#include <array>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

namespace smf_bench {

typedef std::vector<std::size_t> Loop;

/// The boundary loops of `m`, each as its vertices in the order of the border
/// (opposite to the faces'). A vertex where two loops touch is in both.
inline std::vector<Loop> boundary_loops(const Flat_mesh& m)
{
  std::set<std::pair<std::size_t, std::size_t> > border;
  for(const auto& e : m.boundary_edges) border.insert({e[0], e[1]});
  // border halfedges b -> a of the face edges a -> b that have one face
  std::multimap<std::size_t, std::size_t> next;
  for(const auto& t : m.f)
    for(int k = 0; k < 3; ++k)
    {
      const std::size_t a = t[k], b = t[(k + 1) % 3];
      if(border.count({std::min(a, b), std::max(a, b)})) next.emplace(b, a);
    }
  std::vector<Loop> loops;
  while(!next.empty())
  {
    Loop loop;
    auto it = next.begin();
    const std::size_t start = it->first;
    std::size_t v = start;
    do
    {
      loop.push_back(v);
      const std::size_t w = it->second;
      next.erase(it);
      v = w;
      it = next.find(v);
    } while(v != start && it != next.end());
    if(v != start) throw std::runtime_error("boundary_loops(): a border that does not close");
    loops.push_back(std::move(loop));
  }
  return loops;
}

/// The border cycles of a halfedge graph, vertices numbered in the order of
/// `vertices(tm)` (as flatten() does).
template <typename TriangleMesh>
std::vector<Loop> border_cycles(const TriangleMesh& tm)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  std::map<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, std::size_t> id;
  for(auto v : vertices(tm)) id.emplace(v, id.size());
  std::set<halfedge_descriptor> seen;
  std::vector<Loop> loops;
  for(halfedge_descriptor h : halfedges(tm))
    if(is_border(h, tm) && seen.insert(h).second)
    {
      Loop loop;
      for(halfedge_descriptor g : CGAL::halfedges_around_face(h, tm))
      {
        seen.insert(g);
        loop.push_back(id.at(target(g, tm)));
      }
      loops.push_back(std::move(loop));
    }
  return loops;
}

/// The holes a user sees: from each border halfedge, the next is the first
/// border halfedge met turning around its target through the faces.
template <typename TriangleMesh>
std::vector<Loop> traced_holes(const TriangleMesh& tm)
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
      halfedge_descriptor o = opposite(g, tm);  // in the face on g's edge, leaving target(g)
      while(!is_border(o, tm)) o = opposite(prev(o, tm), tm);
      g = o;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

/// The mean of the loop's points.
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
  const std::vector<double> angle = minimum_angles(m);
  std::vector<char> d(m.f.size(), 0);
  for(std::size_t fi = 0; fi < m.f.size(); ++fi)
    d[fi] = m.face_area(fi) < 1e-12 * E * E || angle[fi] < 1.;
  return d;
}

struct Loop_quality
{
  std::size_t vertices = 0;
  double area_ratio = 1., radius_ratio = 1.;
  std::size_t degenerate_created = 0;  // around this loop
};

struct Loops_quality
{
  std::vector<Loop_quality> loops;
  std::size_t degenerate_created = 0;  // each face once, over all loops
  /// Of each of those faces: minimum angle (degrees) and area / E^2, in the input and faired.
  std::vector<std::array<double, 4> > created;
};

/// The loops of `input` (its boundary loops, or border_cycles() of the mesh it
/// was flattened from), compared with the same vertices in `faired`.
inline Loops_quality loop_quality(const Flat_mesh& input, const Flat_mesh& faired,
                                  const std::vector<Loop>& loops)
{
  if(input.p.size() != faired.p.size() || input.f != faired.f)
    throw std::runtime_error("loop_quality(): the meshes do not have the same connectivity");
  const double E = input.mean_edge_length();
  const std::vector<char> before = degenerate_faces(input, E), after = degenerate_faces(faired, E);
  std::vector<std::vector<std::size_t> > faces_of(input.p.size());
  for(std::size_t fi = 0; fi < input.f.size(); ++fi)
    for(std::size_t v : input.f[fi]) faces_of[v].push_back(fi);

  Loops_quality r;
  std::set<std::size_t> created;
  for(const Loop& loop : loops)
  {
    Loop_quality q;
    q.vertices = loop.size();
    q.area_ratio = enclosed_area(faired.p, loop) / enclosed_area(input.p, loop);
    q.radius_ratio = mean_radius(faired.p, loop) / mean_radius(input.p, loop);
    std::set<std::size_t> near;
    for(std::size_t v : loop)
      for(std::size_t fi : faces_of[v])
        if(after[fi] && !before[fi]) near.insert(fi);
    q.degenerate_created = near.size();
    created.insert(near.begin(), near.end());
    r.loops.push_back(q);
  }
  r.degenerate_created = created.size();
  const std::vector<double> angle_before = minimum_angles(input), angle_after = minimum_angles(faired);
  for(std::size_t fi : created)
    r.created.push_back({angle_before[fi], input.face_area(fi) / (E * E), angle_after[fi], faired.face_area(fi) / (E * E)});
  return r;
}

inline Loops_quality loop_quality(const Flat_mesh& input, const Flat_mesh& faired)
{
  return loop_quality(input, faired, boundary_loops(input));
}

} // namespace smf_bench

#endif // SMF_BENCH_LOOPS_H
