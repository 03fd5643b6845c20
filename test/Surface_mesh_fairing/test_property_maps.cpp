// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// fair_mesh() changes the points of a Surface_mesh and nothing else: every
// other property map (of vertices, faces, edges, halfedges, of any type) and
// the connectivity are as before, and no property map is added or removed.
#include <smf_test/meshes.h>

#include <CGAL/IO/Color.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <string>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace P = SMF::parameters;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Face_index Face;
typedef Mesh::Edge_index Edge;
typedef Mesh::Halfedge_index Halfedge;

template <typename I>
std::vector<std::string> names(const Mesh& m)
{
  return m.properties<I>();
}

// The map `name` of type T holds the same values in `a` and `b`.
template <typename I, typename T, typename Range>
void check_same(const Mesh& a, const Mesh& b, const std::string& name, const Range& keys)
{
  const auto ma = existing_property_map<I, T>(a, name), mb = existing_property_map<I, T>(b, name);
  for(I k : keys)
    SMF_CHECK(ma[k] == mb[k]);
}

void only_points_change()
{
  Mesh m = make_patch(12, [](double x, double y) { return 0.3 * x * y; });
  add_noise(m, 0.2 * mean_edge_length(m), 4);
  auto color = m.add_property_map<Vertex, CGAL::IO::Color>("v:color").first;
  auto quality = m.add_property_map<Vertex, float>("v:quality").first;
  auto rigidity = m.add_property_map<Vertex, double>("v:rigidity").first;
  auto name = m.add_property_map<Vertex, std::string>("v:name").first;
  auto label = m.add_property_map<Face, int>("f:label").first;
  auto weight = m.add_property_map<Edge, double>("e:weight").first;
  auto sharp = m.add_property_map<Edge, bool>("e:sharp").first;
  auto uv = m.add_property_map<Halfedge, std::array<double, 2> >("h:uv").first;
  for(Vertex v : vertices(m))
  {
    const std::size_t i = std::size_t(v);
    color[v] = CGAL::IO::Color((unsigned char)(i % 256), (unsigned char)(3 * i % 256), 7);
    quality[v] = float(i) / 3.f;
    rigidity[v] = double(i % 4) / 4.;
    name[v] = "v" + std::to_string(i);
  }
  for(Face f : faces(m))
    label[f] = int(f) * 7 - 100;
  for(Edge e : edges(m))
  {
    weight[e] = 1. / (1. + double(std::size_t(e)));
    sharp[e] = std::size_t(e) % 9 == 0 && !is_border(e, m);
  }
  for(Halfedge h : halfedges(m))
    uv[h] = {double(std::size_t(h)), -double(std::size_t(h))};

  const Mesh before = m;
  SMF::fair_mesh(m, P::vertex_rigidity_map(rigidity).edge_is_constrained_map(sharp));
  SMF_CHECK(positions(m) != positions(before));

  SMF_CHECK(names<Vertex>(m) == names<Vertex>(before));
  SMF_CHECK(names<Face>(m) == names<Face>(before));
  SMF_CHECK(names<Edge>(m) == names<Edge>(before));
  SMF_CHECK(names<Halfedge>(m) == names<Halfedge>(before));
  check_same<Vertex, CGAL::IO::Color>(m, before, "v:color", vertices(m));
  check_same<Vertex, float>(m, before, "v:quality", vertices(m));
  check_same<Vertex, double>(m, before, "v:rigidity", vertices(m));
  check_same<Vertex, std::string>(m, before, "v:name", vertices(m));
  check_same<Face, int>(m, before, "f:label", faces(m));
  check_same<Edge, double>(m, before, "e:weight", edges(m));
  check_same<Edge, bool>(m, before, "e:sharp", edges(m));
  check_same<Halfedge, std::array<double, 2> >(m, before, "h:uv", halfedges(m));
  check_same<Vertex, bool>(m, before, "v:removed", vertices(m));
  check_same<Face, bool>(m, before, "f:removed", faces(m));
  check_same<Edge, bool>(m, before, "e:removed", edges(m));
  SMF_CHECK(m.number_of_vertices() == before.number_of_vertices() && m.number_of_faces() == before.number_of_faces());
  for(Halfedge h : halfedges(m))
    SMF_CHECK(m.next(h) == before.next(h) && m.opposite(h) == before.opposite(h) &&
              m.target(h) == before.target(h) && m.face(h) == before.face(h));
  for(Vertex v : vertices(m))
    SMF_CHECK(m.halfedge(v) == before.halfedge(v));
  for(Face f : faces(m))
    SMF_CHECK(m.halfedge(f) == before.halfedge(f));
}

int main()
{
  return run_tests({{"fair_mesh() changes the points and no other property map", only_points_change}});
}
