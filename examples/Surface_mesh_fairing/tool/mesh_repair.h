// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The triangle mesh of a polygon soup, repaired with CGAL where it is not
// one: each vertex and face of the result knows the input record it comes
// from, so that the attributes follow it.

#ifndef SMF_CLI_MESH_REPAIR_H
#define SMF_CLI_MESH_REPAIR_H

#include "attribute_file.h"
#include "errors.h"
#include "repair_counts.h"

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cstddef>
#include <cstring>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <set>
#include <utility>
#include <string>
#include <unordered_map>
#include <vector>

namespace smf_cli {

namespace PMP = CGAL::Polygon_mesh_processing;

/// Counts what orient_polygon_soup() does.
struct Orientation_counter : PMP::Default_orientation_visitor
{
  explicit Orientation_counter(Repair_counts& c)
    : counts(&c), edges(std::make_shared<std::set<std::pair<std::size_t, std::size_t> > >())
  {}
  void non_manifold_edge(std::size_t a, std::size_t b, std::size_t)  // once per face on it
  {
    counts->non_manifold_edges += edges->insert(std::make_pair(std::min(a, b), std::max(a, b))).second;
  }
  void non_manifold_vertex(std::size_t, std::size_t) { ++counts->non_manifold_vertices; }
  void duplicated_vertex(std::size_t, std::size_t) { ++counts->duplicated_vertices; }
  void polygon_orientation_reversed(std::size_t) { ++counts->reoriented_polygons; }
  Repair_counts* counts;
  std::shared_ptr<std::set<std::pair<std::size_t, std::size_t> > > edges;  // shared by the visitor's copies
};

/// The input indices of the points of a repaired soup, found by their coordinates:
/// of input points at the same place, the first.
class Point_sources
{
public:
  explicit Point_sources(const std::vector<File_point>& input)
  {
    first_.reserve(input.size());
    for(std::size_t i = 0; i < input.size(); ++i)
      first_.emplace(key(input[i]), i);
  }
  std::size_t operator()(const File_point& p) const
  {
    const auto it = first_.find(key(p));
    return it == first_.end() ? no_source : it->second;
  }

private:
  typedef std::array<std::uint64_t, 3> Key;
  struct Hash
  {
    std::size_t operator()(const Key& k) const
    {
      return std::hash<std::uint64_t>()(k[0] ^ (k[1] * 0x9E3779B97F4A7C15ull) ^ (k[2] * 0xC2B2AE3D27D4EB4Full));
    }
  };
  static Key key(const File_point& p)
  {
    Key k;
    const double xyz[3] = {p.x(), p.y(), p.z()};
    std::memcpy(k.data(), xyz, sizeof(xyz));
    return k;
  }
  std::unordered_map<Key, std::size_t, Hash> first_;
};

/// A face's input vertices, canonical and sorted: the key to find its input face again after a repair.
inline std::vector<std::size_t> face_key(const std::vector<std::size_t>& polygon, const std::vector<File_point>& points,
                                         const Point_sources& sources)
{
  std::vector<std::size_t> k;
  for(std::size_t v : polygon)
    k.push_back(sources(points[v]));
  std::sort(k.begin(), k.end());
  return k;
}

/// Repairs the soup in place; `vertex_source` and `face_source` get the input record of each point and polygon.
inline void repair_soup(std::vector<File_point>& points, File_polygons& polygons, Repair_counts& c,
                        std::vector<std::size_t>& vertex_source, std::vector<std::size_t>& face_source)
{
  const Point_sources sources(points);
  std::map<std::vector<std::size_t>, std::size_t> input_face;
  for(std::size_t f = 0; f < polygons.size(); ++f)
    input_face.emplace(face_key(polygons[f], points, sources), f);
  const std::vector<File_point> input = points;

  c.duplicate_points = PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
  const std::size_t merged_points = points.size(), merged_polygons = polygons.size();
  PMP::repair_polygon_soup(points, polygons);
  c.isolated_points = merged_points - points.size();
  c.removed_polygons = merged_polygons - polygons.size();
  PMP::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(Orientation_counter(c)));

  vertex_source.resize(points.size());
  for(std::size_t i = 0; i < points.size(); ++i)
    vertex_source[i] = sources(points[i]);
  face_source.resize(polygons.size());
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    const auto it = input_face.find(face_key(polygons[f], points, sources));
    face_source[f] = it == input_face.end() ? no_source : it->second;
    c.faces_without_source += it == input_face.end();
  }
}

/// Gives the faces that triangulate_faces() makes the input face of the face they split.
template <typename Mesh>
struct Face_source_copier : PMP::Triangulate_faces::Default_visitor<Mesh>
{
  typedef typename Mesh::template Property_map<typename Mesh::Face_index, std::size_t> Map;
  explicit Face_source_copier(Map m) : map(m) {}
  void before_subface_creations(typename Mesh::Face_index f) { source = map[f]; }
  void after_subface_created(typename Mesh::Face_index f) { map[f] = source; }
  Map map;
  std::size_t source = no_source;
};

/// The refusal of an input that is not a triangle mesh.
inline File_error not_a_mesh(const std::string& path, const Polygon_list& polygons)
{
  return File_error("cannot read " + path + " as a surface: its " + std::to_string(polygons.size()) +
                    " faces do not form a manifold, consistently oriented mesh");
}

/// Triangulates the polygons of more than 3 sides, unless `repair` is false: then they are refused.
template <typename Mesh, typename Face_map>
void triangulate(const std::string& path, Mesh& mesh, bool repair, Face_map face_input, Repair_counts& c)
{
  if(CGAL::is_triangle_mesh(mesh))
    return;
  for(auto f : faces(mesh))
    c.triangulated_polygons += CGAL::is_triangle(halfedge(f, mesh), mesh) ? 0 : 1;
  if(!repair)
    throw File_error("the input " + path + " is not a triangle mesh: " + std::to_string(c.triangulated_polygons) +
                     " of its " + std::to_string(faces(mesh).size()) + " faces have more than 3 sides");
  if(!PMP::triangulate_faces(mesh, CGAL::parameters::visitor(Face_source_copier<Mesh>(face_input))))
    throw File_error("cannot triangulate the polygons of " + path);
}

/// Builds `mesh` face by face as CGAL's readers do, which keeps the vertices
/// where boundaries touch; false if a face does not fit.
template <typename Mesh>
bool add_faces(const std::vector<File_point>& points, const Polygon_list& polygons, Mesh& mesh)
{
  typedef typename Mesh::Vertex_index Vertex;
  mesh.reserve(typename Mesh::size_type(points.size()), typename Mesh::size_type(3 * polygons.size() / 2),
               typename Mesh::size_type(polygons.size()));
  for(const File_point& p : points)
    mesh.add_vertex(p);
  std::vector<Vertex> face;
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    face.clear();
    for(const std::uint32_t* v = polygons.begin(f); v != polygons.end(f); ++v)
      face.push_back(Vertex(typename Mesh::size_type(*v)));
    if(face.size() < 3 || mesh.add_face(face) == Mesh::null_face())
    {
      mesh.clear();
      return false;
    }
  }
  return true;
}

/// Builds `mesh` from the soup, repairing it unless `no_repair`, and adds to
/// it, if it repaired anything, the maps `v:input` and `f:input` of each
/// element's input record (without repairs, the records are in the mesh's order).
template <typename Mesh>
Repair_counts build_mesh(const std::string& path, std::vector<File_point>& points, Polygon_list& polygons,
                         bool repair, Mesh& mesh)
{
  Repair_counts c;
  c.input_vertices = points.size();
  c.input_faces = polygons.size();
  std::vector<std::size_t> vertex_source, face_source;
  if(!add_faces(points, polygons, mesh))
  {
    if(!repair)
      throw not_a_mesh(path, polygons);
    File_polygons soup = polygons.to_vectors();
    repair_soup(points, soup, c, vertex_source, face_source);
    if(!PMP::is_polygon_soup_a_polygon_mesh(soup))
      throw not_a_mesh(path, polygons);
    PMP::polygon_soup_to_polygon_mesh(points, soup, mesh);
  }
  polygons = Polygon_list();
  if(faces(mesh).empty())
    throw File_error("the input " + path + " has no face");
  if(!c.soup_repaired() && CGAL::is_triangle_mesh(mesh))
    return c;
  auto vertex_input = mesh.template add_property_map<typename Mesh::Vertex_index, std::size_t>("v:input").first;
  auto face_input = mesh.template add_property_map<typename Mesh::Face_index, std::size_t>("f:input").first;
  for(auto v : vertices(mesh))
    vertex_input[v] = vertex_source.empty() ? std::size_t(v) : vertex_source[std::size_t(v)];
  for(auto f : faces(mesh))
    face_input[f] = face_source.empty() ? std::size_t(f) : face_source[std::size_t(f)];
  triangulate(path, mesh, repair, face_input, c);
  return c;
}

} // namespace smf_cli

#endif // SMF_CLI_MESH_REPAIR_H
