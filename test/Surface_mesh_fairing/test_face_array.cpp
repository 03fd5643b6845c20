// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Ring_complex read straight from a face array is the one read_face_graph()
// reads from the Surface_mesh that add_face() builds from the array, array for
// array and bit for bit (so a front end on arrays gives fair_mesh()'s results),
// on CGAL's bunny00, on meshes with boundaries, held and rigid vertices; and it
// declines the arrays whose halfedge structure is not unique.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/internal/extract_from_face_array.h>
#include <CGAL/Surface_mesh_fairing/internal/extract_from_face_graph.h>
#include <CGAL/Surface_mesh_fairing/internal/read_named_parameters.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstring>

using namespace smf_test;
namespace I = CGAL::Surface_mesh_fairing::internal;

struct Arrays
{
  std::vector<Point> points;
  I::Face_array faces;
};

Arrays arrays_of(const Mesh& m)
{
  Arrays a{positions(m), {}};
  for(const Triangle& t : triangles_of(m))
    a.faces.push_back({I::Ring_complex::Index(t[0]), I::Ring_complex::Index(t[1]), I::Ring_complex::Index(t[2])});
  return a;
}

/// The mesh add_face() builds from `a`, face by face in the order of the array.
Mesh mesh_of(const Arrays& a)
{
  Mesh m;
  for(const Point& p : a.points)
    m.add_vertex(p);
  for(const auto& t : a.faces)
    SMF_CHECK(m.add_face(Mesh::Vertex_index(t[0]), Mesh::Vertex_index(t[1]), Mesh::Vertex_index(t[2])) !=
              Mesh::null_face());
  return m;
}

std::optional<I::Ring_complex> read_arrays(const Arrays& a, const std::vector<std::uint8_t>& held,
                                           const std::vector<double>& rigidity)
{
  const I::Vertex_incidence at(a.faces, a.points.size());
  const auto twin = I::corner_twins(a.faces, at);
  if(!twin)
    return std::nullopt;
  std::vector<CGAL::Surface_mesh_fairing::Vector_3d> x;
  for(const Point& p : a.points)
    x.emplace_back(p.x(), p.y(), p.z());
  return I::Face_array_reader(std::move(x), a.faces, at, *twin).read(held, rigidity);
}

template <typename T>
bool same(const std::vector<T>& u, const std::vector<T>& v)
{
  return u.size() == v.size() && (u.empty() || std::memcmp(u.data(), v.data(), u.size() * sizeof(T)) == 0);
}

void check_same(const I::Ring_complex& a, const I::Ring_complex& b)
{
  SMF_CHECK(same(a.x, b.x));
  SMF_CHECK(same(a.ring_begin, b.ring_begin));
  SMF_CHECK(same(a.ring, b.ring));
  SMF_CHECK(same(a.has_ring, b.has_ring));
  SMF_CHECK(same(a.on_surface, b.on_surface));
  SMF_CHECK(same(a.surface_moving, b.surface_moving));
  SMF_CHECK(same(a.surface_neighbours, b.surface_neighbours));
  SMF_CHECK(same(a.curve_begin, b.curve_begin));
  SMF_CHECK(same(a.slot_vertex, b.slot_vertex));
  SMF_CHECK(same(a.slot_prev, b.slot_prev));
  SMF_CHECK(same(a.slot_next, b.slot_next));
  SMF_CHECK(same(a.slot_is_end, b.slot_is_end));
  SMF_CHECK(same(a.slot_moving, b.slot_moving));
  SMF_CHECK(same(a.slot_estimated, b.slot_estimated));
  SMF_CHECK(same(a.triangles, b.triangles));
  SMF_CHECK(same(a.rigidity, b.rigidity));
  SMF_CHECK(std::memcmp(&a.mean_edge_length, &b.mean_edge_length, sizeof(double)) == 0);
  SMF_CHECK(a.units.scale() == b.units.scale());
  SMF_CHECK(a.number_of_boundary_loops == b.number_of_boundary_loops);
  SMF_CHECK(a.number_of_corners == b.number_of_corners);
}

/// The values of a vector as a vertex property map.
template <typename T>
struct By_vertex
{
  typedef Mesh::Vertex_index key_type;
  typedef T value_type;
  typedef T reference;
  typedef boost::readable_property_map_tag category;
  const std::vector<T>* values;
  friend T get(const By_vertex& m, Mesh::Vertex_index v) { return (*m.values)[std::size_t(v)]; }
};

/// Reads `a` both ways, with the vertices `held` constrained and the rigidity `rigidity`, and compares.
void check_reads_alike(const Arrays& a, const std::vector<std::uint8_t>& held = {}, const std::vector<double>& rigidity = {})
{
  const Mesh m = mesh_of(a);
  const std::vector<std::uint8_t> h = held.empty() ? std::vector<std::uint8_t>(a.points.size(), 0) : held;
  const By_vertex<std::uint8_t> vcm{&h};
  auto ecm = CGAL::Static_boolean_property_map<Mesh::Edge_index, false>();
  const std::vector<double> r = rigidity.empty() ? std::vector<double>(a.points.size(), 0.) : rigidity;
  const I::Face_graph_input<decltype(get(CGAL::vertex_point, m)), K, By_vertex<std::uint8_t>, decltype(ecm),
                            By_vertex<double> >
      input{get(CGAL::vertex_point, m), K(), vcm, ecm, false, By_vertex<double>{&r}};
  const I::Ring_complex expected = I::read_face_graph(faces(m), m, input).rc;
  const std::optional<I::Ring_complex> read = read_arrays(a, held, rigidity);
  SMF_CHECK(read.has_value());
  check_same(*read, expected);
}

Arrays bunny()
{
  Mesh m;
  SMF_CHECK(CGAL::IO::read_polygon_mesh(CGAL::data_file_path("meshes/bunny00.off"), m));
  return arrays_of(m);
}

/// A grid patch with a square hole inside (its middle vertex left without a face) and the faces in a shuffled order.
Arrays holed_patch()
{
  Arrays a = arrays_of(make_patch(12, [](double x, double y) { return 0.3 * x * y; }));
  const auto inside_hole = [&](const std::array<I::Ring_complex::Index, 3>& t) {
    for(I::Ring_complex::Index v : t)
    {
      const double x = a.points[v].x(), y = a.points[v].y();
      if(std::abs(x) > 0.34 || std::abs(y) > 0.34)
        return false;
    }
    return true;
  };
  a.faces.erase(std::remove_if(a.faces.begin(), a.faces.end(), inside_hole), a.faces.end());
  std::shuffle(a.faces.begin(), a.faces.end(), std::mt19937(5));
  return a;
}

void test_bunny()
{
  const Arrays a = bunny();
  check_reads_alike(a);
}

void test_bunny_held_and_rigid()
{
  const Arrays a = bunny();
  std::vector<std::uint8_t> held(a.points.size(), 0);
  std::vector<double> rigidity(a.points.size(), 0.);
  for(std::size_t i = 0; i < a.points.size(); ++i)
  {
    held[i] = i % 17 == 0;
    rigidity[i] = i % 5 == 0 ? 1. : double(i % 7) / 7.;
  }
  check_reads_alike(a, held, rigidity);
}

void test_boundaries()
{
  const Arrays a = holed_patch();
  SMF_CHECK(read_arrays(a, {}, {})->number_of_boundary_loops == 2);
  check_reads_alike(a);
  // The bunny with faces taken out here and there (no two removed faces share a vertex, so no boundaries touch).
  Arrays b = bunny();
  std::vector<std::uint8_t> used(b.points.size(), 0);
  I::Face_array kept;
  for(std::size_t t = 0; t < b.faces.size(); ++t)
  {
    const auto& f = b.faces[t];
    const bool remove = t % 97 == 0 && !used[f[0]] && !used[f[1]] && !used[f[2]];
    for(I::Ring_complex::Index v : f)
      used[v] = used[v] || remove;
    if(!remove)
      kept.push_back(f);
  }
  b.faces = kept;
  SMF_CHECK(read_arrays(b, {}, {})->number_of_boundary_loops > 100);
  check_reads_alike(b);
}

void test_declines_what_is_not_unique()
{
  const std::vector<Point> p{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(-1, 0, 0), Point(0, -1, 0),
                             Point(0, 0, 1), Point(1, 1, 1)};
  // Two triangles touching at vertex 0: two boundaries meet there.
  SMF_CHECK(!read_arrays({p, {{0, 1, 2}, {0, 3, 4}}}, {}, {}).has_value());
  // An edge on three faces, and an edge twice in one direction: no halfedge structure.
  auto has_twins = [&](const I::Face_array& f) { return I::corner_twins(f, I::Vertex_incidence(f, p.size())).has_value(); };
  SMF_CHECK(!has_twins({{0, 1, 2}, {1, 0, 3}, {0, 1, 5}}));
  SMF_CHECK(!has_twins({{0, 1, 2}, {0, 1, 3}}));
  SMF_CHECK(has_twins({{0, 1, 2}, {1, 0, 3}}));
  // A closed fan around vertex 0 and a second sheet there.
  SMF_CHECK(!read_arrays({p, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {0, 5, 6}}}, {}, {}).has_value());
  // Without the second sheet, the same fan reads.
  SMF_CHECK(read_arrays({p, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}}}, {}, {}).has_value());
}

int main()
{
  return run_tests({{"bunny00 from arrays reads as from its Surface_mesh", test_bunny},
                    {"held and rigid vertices read alike", test_bunny_held_and_rigid},
                    {"boundaries read alike", test_boundaries},
                    {"arrays without a unique halfedge structure are declined", test_declines_what_is_not_unique}});
}
