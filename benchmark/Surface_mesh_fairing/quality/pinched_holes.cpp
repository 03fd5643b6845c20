// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The area of each hole a user sees, before and after fair_mesh() at the
// defaults. A hole is traced by turning around each of its vertices through
// the faces, so that where holes touch at a vertex (a pinched boundary) each
// keeps its own edges, whatever the border cycles of the halfedge structure.
// Usage: pinched_holes MESH.off [ITERATIONS]
// Prints every hole's area ratio (faired / input) below 0.9 and a summary.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <vector>

typedef CGAL::Simple_cartesian<double> K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Halfedge_index Halfedge;
namespace SMF = CGAL::Surface_mesh_fairing;

// The border halfedges of each hole, turning through the faces at each vertex.
std::vector<std::vector<Halfedge> > holes(const Mesh& m)
{
  std::set<Halfedge> seen;
  std::vector<std::vector<Halfedge> > result;
  for(Halfedge h : m.halfedges())
  {
    if(!m.is_border(h) || seen.count(h))
      continue;
    std::vector<Halfedge> hole;
    for(Halfedge g = h; seen.insert(g).second;)
    {
      hole.push_back(g);
      Halfedge o = m.opposite(g);  // in the face on the hole's edge, leaving target(g)
      while(!m.is_border(o))
        o = m.opposite(m.prev(o));
      g = o;
    }
    result.push_back(hole);
  }
  return result;
}

double area(const Mesh& m, const std::vector<Halfedge>& hole)
{
  K::Vector_3 c(0, 0, 0), a(0, 0, 0);
  for(Halfedge h : hole)
    c = c + (m.point(m.target(h)) - CGAL::ORIGIN);
  c = c / double(hole.size());
  for(Halfedge h : hole)
    a = a + CGAL::cross_product(m.point(m.source(h)) - CGAL::ORIGIN - c, m.point(m.target(h)) - CGAL::ORIGIN - c);
  return 0.5 * std::sqrt(a.squared_length());
}

int main(int argc, char** argv)
{
  if(argc < 2)
  {
    std::cerr << "usage: pinched_holes MESH.off [ITERATIONS]\n";
    return 2;
  }
  Mesh m;
  std::ifstream in(argv[1]);
  if(!(in >> m))
    return 2;
  const std::vector<std::vector<Halfedge> > hs = holes(m);
  std::vector<double> before;
  for(const auto& h : hs)
    before.push_back(area(m, h));
  SMF::fair_mesh(m, SMF::parameters::number_of_iterations(argc > 2 ? std::atoi(argv[2]) : 20));
  std::size_t below = 0;
  double smallest = 1e300;
  for(std::size_t i = 0; i < hs.size(); ++i)
  {
    const double r = area(m, hs[i]) / before[i];
    smallest = std::min(smallest, r);
    if(r < 0.9)
    {
      ++below;
      std::cout << "hole " << i << " (" << hs[i].size() << " edges): " << r << "\n";
    }
  }
  std::cout << hs.size() << " holes, " << below << " below 0.9 of their area, smallest ratio " << smallest << "\n";
}
