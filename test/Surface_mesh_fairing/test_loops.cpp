// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Small boundary loops keep their size (preserve_curve_area, the default):
// holes of 3 to 20 vertices punched in a noisy sphere keep their enclosed
// area; Alg. 1 as printed collapses the smallest ones.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <set>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace P = SMF::parameters;

// The border cycles of m, as vertex sequences.
std::vector<std::vector<Mesh::Vertex_index> > loops_of(const Mesh& m)
{
  std::vector<std::vector<Mesh::Vertex_index> > loops;
  std::set<Mesh::Halfedge_index> seen;
  for(auto h : halfedges(m))
    if(m.is_border(h) && !seen.count(h))
    {
      loops.emplace_back();
      for(auto g : CGAL::halfedges_around_face(h, m))
      {
        seen.insert(g);
        loops.back().push_back(target(g, m));
      }
    }
  return loops;
}

// |1/2 sum (p_i - c) x (p_{i+1} - c)|, the enclosed vector area.
double enclosed_area(const Mesh& m, const std::vector<Mesh::Vertex_index>& loop)
{
  Vector c(0, 0, 0), a(0, 0, 0);
  for(auto v : loop)
    c = c + (m.point(v) - CGAL::ORIGIN);
  c = c / double(loop.size());
  for(std::size_t i = 0; i < loop.size(); ++i)
    a = a + CGAL::cross_product(m.point(loop[i]) - CGAL::ORIGIN - c,
                                m.point(loop[(i + 1) % loop.size()]) - CGAL::ORIGIN - c);
  return 0.5 * std::sqrt(a.squared_length());
}

// A sphere with holes: one face, the fans of two vertices (5 and 6
// vertices), and the faces of a cap (a loop of about 20 vertices), with noise.
Mesh sphere_with_holes()
{
  const Mesh s = make_sphere(3, 1.);
  std::set<Mesh::Face_index> removed;
  removed.insert(*faces(s).begin());
  for(Mesh::Vertex_index v : {Mesh::Vertex_index(0), Mesh::Vertex_index(200)})  // valence 5, 6
    for(auto f : faces_around_target(halfedge(v, s), s))
      removed.insert(f);
  for(auto f : faces(s))
  {
    bool cap = true;
    for(auto v : vertices_around_face(halfedge(f, s), s))
      cap = cap && s.point(v).z() < -0.88;
    if(cap)
      removed.insert(f);
  }
  const std::vector<Triangle> all = triangles_of(s);  // in the order of faces(s)
  std::vector<Triangle> t;
  for(auto f : faces(s))
    if(!removed.count(f))
      t.push_back(all[std::size_t(f)]);
  Mesh m = make_mesh(positions(s), t);
  add_noise(m, 0.2 * mean_edge_length(m), 31);
  return m;
}

void small_loops_keep_their_area()
{
  const Mesh input = sphere_with_holes();
  const auto loops = loops_of(input);
  std::multiset<std::size_t> sizes;
  for(const auto& l : loops)
    sizes.insert(l.size());
  SMF_CHECK(loops.size() == 4 && sizes.count(3) == 1 && sizes.count(5) == 1 && sizes.count(6) == 1 &&
            *sizes.rbegin() >= 15);
  Mesh kept = input, printed = input;
  SMF::fair_mesh(kept, P::number_of_iterations(20));
  SMF::fair_mesh(printed, P::number_of_iterations(20).preserve_curve_area(false));
  for(const auto& l : loops)
  {
    const double a = enclosed_area(input, l), k = enclosed_area(kept, l) / a, p = enclosed_area(printed, l) / a;
    std::cout << "  loop of " << l.size() << " vertices: area ratio " << k << " (as printed " << p << ")" << std::endl;
    SMF_CHECK(std::abs(k - 1.) < 0.02);
    if(l.size() <= 4)
      SMF_CHECK(k == 1.);  // held
    if(l.size() == 3)
      SMF_CHECK(p < 0.5);
  }
}

int main()
{
  return run_tests({{"small loops keep their area", small_loops_keep_their_area}});
}
