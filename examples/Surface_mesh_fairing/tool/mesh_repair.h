// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The triangle mesh of a polygon soup, repaired with CGAL where it is not
// one: each vertex and face of the result knows the input record it comes
// from, so that the attributes follow it.

#ifndef SMF_CLI_MESH_REPAIR_H
#define SMF_CLI_MESH_REPAIR_H

#include "errors.h"
#include "mesh_file.h"
#include "repair_counts.h"

#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Projection_traits_3.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cstddef>
#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <string>
#include <utility>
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

/// A point of the soup with the input vertex it comes from: CGAL's repair
/// copies it with its coordinates, so each point of the result knows its
/// source (of input points merged into one, the first).
struct Sourced_point : File_point
{
  Sourced_point() = default;
  Sourced_point(const File_point& p, std::size_t s) : File_point(p), source(s) {}
  std::size_t source = no_source;
};

/// A repaired soup, and where each of its points and polygons comes from.
struct Repaired_soup
{
  std::vector<File_point> points;
  File_polygons polygons;
  std::vector<std::size_t> vertex_source;
  std::vector<std::size_t> face_source;
  std::vector<std::size_t> merged_into;  // see Output_mesh
};

/// The input vertices of a polygon, sorted: the key that finds its input polygon after the repair.
inline std::vector<std::size_t> sources_of(const std::vector<std::size_t>& polygon,
                                           const std::vector<Sourced_point>& points)
{
  std::vector<std::size_t> k;
  for(std::size_t v : polygon)
    k.push_back(points[v].source);
  std::sort(k.begin(), k.end());
  return k;
}

/// Repairs `soup` with CGAL, counting the repairs in `c`.
inline Repaired_soup repair_soup(const Soup& soup, Repair_counts& c)
{
  std::vector<Sourced_point> points;
  points.reserve(soup.points.size());
  for(std::size_t i = 0; i < soup.points.size(); ++i)
    points.emplace_back(soup.points[i], i);
  File_polygons polygons = soup.polygons.to_vectors();
  // A polygon through every point records where the merge puts each.
  polygons.emplace_back(points.size());
  std::iota(polygons.back().begin(), polygons.back().end(), std::size_t(0));
  c.duplicate_points = PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
  Repaired_soup r;
  for(std::size_t p : polygons.back())
    r.merged_into.push_back(points[p].source);
  polygons.pop_back();
  // Merged points have the source of the first of them: an input polygon's
  // key is now the key of what the repair makes of it.
  std::map<std::vector<std::size_t>, std::size_t> input_polygon;
  for(std::size_t f = 0; f < polygons.size(); ++f)
    input_polygon.emplace(sources_of(polygons[f], points), f);

  const std::size_t merged_points = points.size(), merged_polygons = polygons.size();
  PMP::repair_polygon_soup(points, polygons);
  c.isolated_points = merged_points - points.size();
  c.removed_polygons = merged_polygons - polygons.size();
  PMP::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(Orientation_counter(c)));

  for(const Sourced_point& p : points)
  {
    r.points.push_back(p);
    r.vertex_source.push_back(p.source);
  }
  for(const std::vector<std::size_t>& polygon : polygons)
  {
    const auto it = input_polygon.find(sources_of(polygon, points));
    r.face_source.push_back(it == input_polygon.end() ? no_source : it->second);
    c.faces_without_source += it == input_polygon.end();
  }
  r.polygons = std::move(polygons);
  return r;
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

/// Whether face `f` of more than 4 sides is a simple polygon in the plane of
/// its normal, where triangulate_faces() triangulates it (a constrained
/// Delaunay triangulation, which loops or dereferences null in CGAL 5.5 on
/// sides that cross or corners that coincide there).
template <typename Mesh>
bool is_simple_in_its_plane(typename Mesh::Face_index f, const Mesh& mesh)
{
  typedef typename CGAL::Kernel_traits<typename Mesh::Point>::Kernel K;
  const typename K::Vector_3 normal = PMP::compute_face_normal(f, mesh);
  if(normal == CGAL::NULL_VECTOR)
    return false;
  const CGAL::Projection_traits_3<K> plane(normal);
  std::vector<typename K::Point_3> corners;
  for(auto v : vertices_around_face(halfedge(f, mesh), mesh))
    corners.push_back(mesh.point(v));
  std::vector<typename K::Point_3> sorted = corners;
  const auto less = plane.less_xy_2_object();
  std::sort(sorted.begin(), sorted.end(), less);
  for(std::size_t i = 1; i < sorted.size(); ++i)
    if(!less(sorted[i - 1], sorted[i]))  // the same point in the plane
      return false;
  return CGAL::is_simple_2(corners.begin(), corners.end(), plane);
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
  for(auto f : faces(mesh))
    if(degree(f, mesh) > 4 && !is_simple_in_its_plane(f, mesh))
      throw File_error("cannot triangulate the polygons of " + path + ": the sides of a polygon of " +
                       std::to_string(degree(f, mesh)) +
                       " corners cross, or two of its corners coincide, in its plane");
  if(!PMP::triangulate_faces(mesh, CGAL::parameters::visitor(Face_source_copier<Mesh>(face_input))))
    throw File_error("cannot triangulate the polygons of " + path);
}

/// Builds `mesh` face by face as CGAL's readers do, which keeps the vertices
/// where boundaries touch; false if a face does not fit.
template <typename Mesh>
bool add_faces(const Soup& soup, Mesh& mesh)
{
  typedef typename Mesh::Vertex_index Vertex;
  const Polygon_list& polygons = soup.polygons;
  mesh.reserve(typename Mesh::size_type(soup.points.size()), typename Mesh::size_type(3 * polygons.size() / 2),
               typename Mesh::size_type(polygons.size()));
  for(const File_point& p : soup.points)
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

/// Whether a polygon of the mesh has a corner twice at the same place:
/// CGAL's triangulation of it builds a degenerate triangulation (undefined
/// behaviour in CGAL 5.5), so it goes through the soup's repair, which merges them.
template <typename Mesh>
bool has_pinched_polygon(const Mesh& mesh)
{
  std::vector<File_point> corners;
  for(auto f : faces(mesh))
  {
    corners.clear();
    for(auto v : vertices_around_face(halfedge(f, mesh), mesh))
      corners.push_back(mesh.point(v));
    std::sort(corners.begin(), corners.end());
    if(corners.size() > 3 && std::adjacent_find(corners.begin(), corners.end()) != corners.end())
      return true;
  }
  return false;
}

/// What build_mesh() did.
struct Built_mesh
{
  Repair_counts repairs;
  std::vector<std::size_t> merged_into;  // see Output_mesh
};

/// Builds `mesh` from the soup, repairing it unless `no_repair`, and adds to
/// it, if it repaired anything, the maps `v:input` and `f:input` of each
/// element's input record (without repairs, the records are in the mesh's order).
template <typename Mesh>
Built_mesh build_mesh(const std::string& path, Soup& soup, bool repair, Mesh& mesh)
{
  Built_mesh b;
  Repair_counts& c = b.repairs;
  c.input_vertices = soup.points.size();
  c.input_faces = soup.polygons.size();
  std::vector<std::size_t> vertex_source, face_source;
  bool built = add_faces(soup, mesh);
  bool triangles = built && CGAL::is_triangle_mesh(mesh);
  if(!built || (repair && !triangles && has_pinched_polygon(mesh)))
  {
    mesh.clear();
    if(!repair)
      throw not_a_mesh(path, soup.polygons);
    Repaired_soup r = repair_soup(soup, c);
    if(!PMP::is_polygon_soup_a_polygon_mesh(r.polygons))
      throw not_a_mesh(path, soup.polygons);
    PMP::polygon_soup_to_polygon_mesh(r.points, r.polygons, mesh);
    vertex_source = std::move(r.vertex_source);
    face_source = std::move(r.face_source);
    b.merged_into = std::move(r.merged_into);
    triangles = CGAL::is_triangle_mesh(mesh);
  }
  soup = Soup();
  if(faces(mesh).empty())
    throw File_error("the input " + path + " has no face");
  if(!c.soup_repaired() && triangles)
    return b;
  auto vertex_input = mesh.template add_property_map<typename Mesh::Vertex_index, std::size_t>("v:input").first;
  auto face_input = mesh.template add_property_map<typename Mesh::Face_index, std::size_t>("f:input").first;
  for(auto v : vertices(mesh))
    vertex_input[v] = vertex_source.empty() ? std::size_t(v) : vertex_source[std::size_t(v)];
  for(auto f : faces(mesh))
    face_input[f] = face_source.empty() ? std::size_t(f) : face_source[std::size_t(f)];
  triangulate(path, mesh, repair, face_input, c);
  return b;
}

} // namespace smf_cli

#endif // SMF_CLI_MESH_REPAIR_H
