// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Holes that touch at a vertex (a pinched boundary) are faired as the holes a
// user sees, whichever way the halfedge structure pairs the border halfedges
// at that vertex: each keeps its area, and the result does not depend on
// the pairing.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <set>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;

typedef Mesh::Vertex_index Vertex;
typedef Mesh::Face_index Face;
typedef Mesh::Halfedge_index Halfedge;

// Up to `size` faces from `seed` on, across edges away from `v`, none at `v`
// but the seed, none in `taken`.
std::vector<Face> grow_hole(const Mesh& m, Face seed, Vertex v, std::size_t size, const std::set<Face>& taken)
{
  std::vector<Face> hole{seed};
  for(std::size_t i = 0; i < hole.size() && hole.size() < size; ++i)
    for(Halfedge h : CGAL::halfedges_around_face(m.halfedge(hole[i]), m))
    {
      const Face f = m.face(m.opposite(h));
      if(f == Mesh::null_face() || taken.count(f) || std::find(hole.begin(), hole.end(), f) != hole.end() ||
         hole.size() == size)
        continue;
      bool at_v = false;
      for(Vertex u : CGAL::vertices_around_face(m.halfedge(f), m))
        at_v = at_v || u == v;
      if(!at_v)
        hole.push_back(f);
    }
  return hole;
}

// A noisy curved patch with holes of `size` faces that touch at the vertex
// `pinched`: in the interior, two holes grown from opposite faces of its fan;
// on the patch's border, one hole grown from a face of its fan on no border
// edge, which touches the border there.
Mesh pinched_patch(std::size_t size, bool on_border, Vertex& pinched)
{
  Mesh m = make_patch(10, [](double x, double y) { return 0.3 * std::cos(x) * std::cos(y); });
  add_noise(m, 0.02, 7);
  pinched = on_border ? Vertex(4) : Vertex(5 * 11 + 5);  // at (-0.2, -1) or (0, 0), see make_patch()
  std::vector<Face> fan, seeds;
  for(Face f : CGAL::faces_around_target(m.halfedge(pinched), m))
    if(f != Mesh::null_face())
      fan.push_back(f);
  auto on_no_border_edge = [&](Face f) {
    for(Halfedge h : CGAL::halfedges_around_face(m.halfedge(f), m))
      if(m.is_border(m.opposite(h)))
        return false;
    return true;
  };
  if(on_border)
    seeds.push_back(*std::find_if(fan.begin(), fan.end(), on_no_border_edge));
  else
    seeds = {fan[0], fan[fan.size() / 2]};
  std::set<Face> taken;
  std::vector<Face> removed;
  for(Face seed : seeds)
    for(Face f : grow_hole(m, seed, pinched, size, taken))
      if(taken.insert(f).second)
        removed.push_back(f);
  for(Face f : removed)
    CGAL::Euler::remove_face(m.halfedge(f), m);
  return m;
}

// The border cycles of the halfedge structure, as vertex sequences.
std::vector<std::vector<Vertex> > border_cycles(const Mesh& m)
{
  std::vector<std::vector<Vertex> > cycles;
  std::set<Halfedge> seen;
  for(Halfedge h : halfedges(m))
    if(m.is_border(h) && seen.insert(h).second)
    {
      cycles.emplace_back(1, m.target(h));
      for(Halfedge g = m.next(h); g != h; g = m.next(g))
      {
        seen.insert(g);
        cycles.back().push_back(m.target(g));
      }
    }
  return cycles;
}

// Pairs the border halfedges at `v` the other way: each incoming one is
// followed by the outgoing one of the other hole (a valid halfedge structure).
void swap_pairing(Mesh& m, Vertex v)
{
  std::vector<Halfedge> in, out;
  for(Halfedge h : CGAL::halfedges_around_target(m.halfedge(v), m))
    if(m.is_border(h))
      in.push_back(h);
  SMF_CHECK(in.size() == 2);
  for(Halfedge h : in)
    out.push_back(m.next(h));
  m.set_next(in[0], out[1]);
  m.set_next(in[1], out[0]);
}

double enclosed_area(const Mesh& m, const std::vector<Vertex>& loop)
{
  Vector c(0, 0, 0), a(0, 0, 0);
  for(Vertex v : loop)
    c = c + (m.point(v) - CGAL::ORIGIN) / double(loop.size());
  for(std::size_t i = 0; i < loop.size(); ++i)
    a = a + CGAL::cross_product(m.point(loop[i]) - CGAL::ORIGIN - c,
                                m.point(loop[(i + 1) % loop.size()]) - CGAL::ORIGIN - c);
  return 0.5 * std::sqrt(a.squared_length());
}

// Both pairings at the pinched vertex give the same result, in which every
// hole keeps at least 0.9 of its area.
void holes_keep_their_area(std::size_t size, bool on_border)
{
  Vertex v;
  const Mesh input = pinched_patch(size, on_border, v);
  const std::vector<std::vector<Vertex> > holes = border_cycles(input);
  SMF_CHECK(holes.size() == (on_border ? 2 : 3));  // with the patch's border; they touch at v
  Mesh swapped = input;
  swap_pairing(swapped, v);
  SMF_CHECK(border_cycles(swapped).size() == holes.size() - 1);  // one cycle through two holes
  std::vector<std::vector<Point> > results;
  for(Mesh m : {input, swapped})
  {
    const SMF::Fairing_statistics stats = SMF::fair_mesh(m);
    SMF_CHECK(stats.number_of_boundary_loops == holes.size());
    for(const std::vector<Vertex>& hole : holes)
      SMF_CHECK(enclosed_area(m, hole) >= 0.9 * enclosed_area(input, hole));
    results.push_back(positions(m));
  }
  SMF_CHECK(results[0] == results[1]);
}

int main()
{
  return run_tests({{"two triangular holes touching at a vertex", [] { holes_keep_their_area(1, false); }},
                    {"two holes of 4 faces touching at a vertex", [] { holes_keep_their_area(4, false); }},
                    {"a triangular hole touching the border", [] { holes_keep_their_area(1, true); }},
                    {"a hole of 3 faces touching the border", [] { holes_keep_their_area(3, true); }}});
}
