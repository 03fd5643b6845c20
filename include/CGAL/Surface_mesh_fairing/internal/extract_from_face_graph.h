// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A Ring_complex from any BGL face graph: read once, through the vertex
// point map, with the fans and border cycles of the halfedge structure.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_EXTRACT_FROM_FACE_GRAPH_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_EXTRACT_FROM_FACE_GRAPH_H

#include <CGAL/Surface_mesh_fairing/parameters.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/assign_roles.h>
#include <CGAL/Surface_mesh_fairing/internal/point_conversion.h>
#include <CGAL/Surface_mesh_fairing/internal/read_rigidity.h>
#include <CGAL/Surface_mesh_fairing/internal/throw_precondition.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// The halfedge structure is consistent: next/prev/opposite are inverse,
/// targets and faces agree along next, every vertex's halfedge points to it.
/// Unlike `CGAL::is_valid_polygon_mesh()`, isolated vertices are allowed:
/// they are degenerate input the fairing leaves in place, not an error.
template <typename TriangleMesh>
bool is_consistent_face_graph(const TriangleMesh& tm)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  for(typename GT::halfedge_descriptor h : halfedges(tm))
    if(next(prev(h, tm), tm) != h || opposite(opposite(h, tm), tm) != h || opposite(h, tm) == h ||
       target(h, tm) != source(next(h, tm), tm) || face(h, tm) != face(next(h, tm), tm) ||
       target(opposite(h, tm), tm) != source(h, tm))
      return false;
  for(typename GT::vertex_descriptor v : vertices(tm))
    if(halfedge(v, tm) != GT::null_halfedge() && target(halfedge(v, tm), tm) != v)
      return false;
  for(typename GT::face_descriptor f : faces(tm))
    if(halfedge(f, tm) == GT::null_halfedge() || face(halfedge(f, tm), tm) != f)
      return false;
  return true;
}

/// What the named parameters of `fair_mesh()` say about which vertices and
/// edges are special, read once per call.
template <typename VertexConstraintMap, typename EdgeConstraintMap>
struct Face_graph_constraints
{
  VertexConstraintMap fixed;     // constrained vertices
  EdgeConstraintMap feature;     // feature edges
  bool fair_region_border;       // the region's border is a curve, not held
  std::vector<double> rigidity;  // by vertex index, see read_rigidity()
};

/// The border halfedge that follows the border halfedge `h` around the hole a
/// user sees: the first one met turning around `target(h)` through the faces
/// from `h`'s own. Where boundary loops touch (a pinched vertex), the border
/// cycles of the halfedge structure may pass from one hole into another;
/// elsewhere this is `next(h)`.
template <typename TriangleMesh>
typename boost::graph_traits<TriangleMesh>::halfedge_descriptor
next_around_hole(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h, const TriangleMesh& tm)
{
  auto g = opposite(h, tm);
  if(CGAL::is_border(g, tm))
    return next(h, tm);  // an edge without a face: no fan to turn through
  do
    g = opposite(prev(g, tm), tm);
  while(!CGAL::is_border(g, tm));
  return g;
}

/// The cycle `loop` of border vertices as the simple cycles a user sees: a
/// cycle that passes twice through a vertex (touches itself there) is two
/// holes touching at that vertex.
inline std::vector<std::vector<Ring_complex::Index> > split_into_holes(const std::vector<Ring_complex::Index>& loop)
{
  std::vector<Ring_complex::Index> sorted(loop);
  std::sort(sorted.begin(), sorted.end());
  if(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end())
    return {loop};
  std::vector<std::vector<Ring_complex::Index> > holes;
  std::vector<Ring_complex::Index> open;  // the vertices since the last closed cycle
  for(Ring_complex::Index v : loop)
  {
    const auto again = std::find(open.begin(), open.end(), v);
    if(again != open.end())
    {
      holes.emplace_back(again, open.end());  // from v back to v
      open.erase(again + 1, open.end());
    }
    else
      open.push_back(v);
  }
  holes.push_back(open);
  return holes;
}

/// Reads `tm` into a `Ring_complex`, numbering vertices in the order of
/// `vertices(tm)` (kept in `vertex_of`), for fairing the faces of `region`.
/// A vertex with a closed fan has its ring; the curves are the border cycles
/// of the region's faces, the feature edges of the region and, if asked, the
/// edges between the region and the rest; only vertices of the region's faces
/// move, those of its border only if it is a curve.
template <typename FaceRange, typename TriangleMesh, typename VertexPointMap, typename Constraints,
          typename GeomTraits>
Ring_complex extract_ring_complex(
    const FaceRange& region, const TriangleMesh& tm, VertexPointMap vpm, const Constraints& constraints,
    const GeomTraits& gt, std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& vertex_of)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef Ring_complex::Index Index;

  Ring_complex rc;
  vertex_of.assign(vertices(tm).begin(), vertices(tm).end());
  const std::size_t nv = vertex_of.size();
  if(nv >= std::size_t(UINT32_MAX))
    throw std::length_error("Surface_mesh_fairing: more than 2^32 - 1 vertices");

  // Dynamic maps are scratch space: they do not change the mesh's data.
  TriangleMesh& scratch = const_cast<TriangleMesh&>(tm);
  auto vid = get(CGAL::dynamic_vertex_property_t<Index>(), scratch);
  auto in_region = get(CGAL::dynamic_face_property_t<bool>(), scratch);
  rc.x.resize(nv);
  for(Index i = 0; i < nv; ++i)
  {
    put(vid, vertex_of[i], i);
    rc.x[i] = to_vector_3d(get(vpm, vertex_of[i]), gt);
  }
  rc.units.normalize(rc.x);
  for(auto f : faces(tm))
    put(in_region, f, false);
  for(auto f : region)
    put(in_region, f, true);
  auto inside = [&](halfedge_descriptor h) { return !CGAL::is_border(h, tm) && get(in_region, face(h, tm)); };

  // Rings of closed fans; a region vertex may move unless constrained or, with
  // a held border, next to a face out of the region.
  rc.ring_begin.assign(nv + 1, 0);
  rc.ring.reserve(num_halfedges(tm));  // at most: no reallocation
  rc.has_ring.assign(nv, 0);
  std::vector<std::uint8_t> movable(nv, 0);
  std::vector<Index> fan;
  for(Index i = 0; i < nv; ++i)
  {
    rc.ring_begin[i] = Index(rc.ring.size());
    const halfedge_descriptor h = halfedge(vertex_of[i], tm);
    if(h == GT::null_halfedge())
      continue;
    bool some_in = false, some_out = false;
    fan.clear();
    for(halfedge_descriptor g : halfedges_around_target(h, tm))
    {
      fan.push_back(get(vid, source(g, tm)));
      if(!CGAL::is_border(g, tm))
        (inside(g) ? some_in : some_out) = true;
    }
    movable[i] = some_in && !get(constraints.fixed, vertex_of[i]) && !is_rigid(constraints.rigidity, i) &&
                 (!some_out || constraints.fair_region_border);
    if(CGAL::is_border(vertex_of[i], tm))
      continue;
    canonical_rotation(fan);
    rc.ring.insert(rc.ring.end(), fan.begin(), fan.end());
    rc.has_ring[i] = 1;
  }
  rc.ring_begin[nv] = Index(rc.ring.size());

  // Alg. 1 fairs the region's boundary edges, its feature edges and, if asked,
  // its border with the rest of the mesh.
  std::vector<Curve_edge> curve_edges;
  std::vector<std::uint8_t> off_boundary_curve(nv, 0);  // a feature or faired border edge
  double sum = 0.;
  std::size_t region_edges = 0;
  for(auto e : edges(tm))
  {
    const halfedge_descriptor h = halfedge(e, tm), o = opposite(h, tm);
    const bool in_h = inside(h), in_o = inside(o);
    if(!in_h && !in_o)
      continue;
    const Curve_edge ends(get(vid, source(h, tm)), get(vid, target(h, tm)));
    sum += (rc.x[ends.first] - rc.x[ends.second]).norm();
    ++region_edges;
    if(CGAL::is_border(h, tm) || CGAL::is_border(o, tm))
      continue;  // with its border cycle, below
    if((in_h != in_o && constraints.fair_region_border) || get(constraints.feature, e))
    {
      curve_edges.push_back(ends);
      off_boundary_curve[ends.first] = off_boundary_curve[ends.second] = 1;
    }
  }
  rc.mean_edge_length = region_edges == 0 ? 0. : sum / double(region_edges);

  // A hole of the region that no other curve meets is a closed curve as it
  // is, through the vertices where it touches another hole; the region's
  // edges of the others are cut into curves with the rest.
  std::vector<std::vector<Index> > loops;
  std::vector<Index> loop;
  std::vector<halfedge_descriptor> hole;
  auto walked = get(CGAL::dynamic_halfedge_property_t<bool>(), scratch);
  for(halfedge_descriptor h : halfedges(tm))
    put(walked, h, false);
  for(halfedge_descriptor h : halfedges(tm))
  {
    if(!CGAL::is_border(h, tm) || get(walked, h))
      continue;
    hole.clear();
    for(halfedge_descriptor g = h; hole.empty() || g != h; g = next_around_hole(g, tm))
    {
      put(walked, g, true);
      hole.push_back(g);
    }
    bool whole = true;
    loop.clear();
    for(halfedge_descriptor g : hole)
    {
      loop.push_back(get(vid, target(g, tm)));
      whole = whole && inside(opposite(g, tm)) && !off_boundary_curve[loop.back()];
    }
    std::vector<std::vector<Index> > holes = split_into_holes(loop);
    rc.number_of_boundary_loops += holes.size();
    if(whole)
      loops.insert(loops.end(), std::make_move_iterator(holes.begin()), std::make_move_iterator(holes.end()));
    else
      for(halfedge_descriptor g : hole)
        if(inside(opposite(g, tm)))
          curve_edges.emplace_back(get(vid, source(g, tm)), get(vid, target(g, tm)));
  }

  std::vector<std::array<Index, 3> > triangles;
  triangles.reserve(num_faces(tm));
  for(auto f : faces(tm))
  {
    std::array<Index, 3> t;
    std::size_t k = 0;
    for(auto v : vertices_around_face(halfedge(f, tm), tm))
      t[k++] = get(vid, v);
    triangles.push_back(t);
  }
  assign_roles(rc, loops, std::move(curve_edges), movable, std::move(triangles));
  return rc;
}

/// Checks `tm` and reads the faces `region` of it through the vertex point
/// map, geometric traits, constrained vertices and edges of `np`.
/// \throws CGAL::Precondition_exception for an inconsistent halfedge
/// structure or a face that is not a triangle.
template <typename FaceRange, typename TriangleMesh, typename NamedParameters>
Ring_complex read_face_graph(const FaceRange& region, const TriangleMesh& tm, const NamedParameters& np,
                             std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& vertex_of)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const auto vcm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_is_constrained),
                                    CGAL::Static_boolean_property_map<typename GT::vertex_descriptor, false>());
  const auto ecm = choose_parameter(get_parameter(np, CGAL::internal_np::edge_is_constrained),
                                    CGAL::Static_boolean_property_map<typename GT::edge_descriptor, false>());
  if(!is_consistent_face_graph(tm))
    throw_precondition("consistent halfedge structure", "the halfedge structure of the mesh is invalid");
  if(!CGAL::is_triangle_mesh(tm))
    throw_precondition("is_triangle_mesh(tm)", "the mesh has a face that is not a triangle");
  Face_graph_constraints<decltype(vcm), decltype(ecm)> constraints{
      vcm, ecm, choose_parameter(get_parameter(np, fairing_np::fair_region_border), false),
      read_rigidity(np, vertices(tm))};
  Ring_complex rc = extract_ring_complex(region, tm, vpm, constraints, gt, vertex_of);
  rc.rigidity = std::move(constraints.rigidity);
  return rc;
}

/// Writes the positions of the vertices the engine moved through the vertex
/// point map of `np`.
template <typename TriangleMesh, typename NamedParameters>
void write_back(const Ring_complex& rc,
                const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& vertex_of,
                TriangleMesh& tm, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_property_map(CGAL::vertex_point, tm));
  typedef typename boost::property_traits<std::decay_t<decltype(vpm)> >::value_type Point;
  write_back_moved<Point>(rc, gt, [&](std::size_t i, const Point& p) { put(vpm, vertex_of[i], p); });
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_EXTRACT_FROM_FACE_GRAPH_H
