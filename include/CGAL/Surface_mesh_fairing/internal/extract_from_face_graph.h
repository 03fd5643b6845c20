// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A Ring_complex from any BGL face graph: read once, through the vertex
// point map, with the fans of the halfedge structure and the holes traced
// through them.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_EXTRACT_FROM_FACE_GRAPH_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_EXTRACT_FROM_FACE_GRAPH_H

#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/assign_roles.h>
#include <CGAL/Surface_mesh_fairing/internal/check_face_graph.h>
#include <CGAL/Surface_mesh_fairing/internal/point_conversion.h>
#include <CGAL/Surface_mesh_fairing/internal/rigidity.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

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

/// Reads the faces `region` of `tm` into a `Ring_complex`, numbering vertices
/// in the order of `vertices(tm)` (kept in `vertex_of`). A vertex with a
/// closed fan has its ring; the curves are the holes of the region's faces
/// (next_around_hole(), split_into_holes()), the feature edges of the region
/// and, if asked, the edges between the region and the rest; only vertices of
/// the region's faces move, those of its border only if it is a curve.
/// `Input` is a `Face_graph_input` (read_named_parameters.h).
template <typename TriangleMesh, typename Input>
class Face_graph_reader
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef Ring_complex::Index Index;

public:
  template <typename FaceRange>
  Face_graph_reader(const FaceRange& region, const TriangleMesh& tm, const Input& input, std::vector<double> rigidity,
                    std::vector<vertex_descriptor>& vertex_of)
    : tm_(tm), input_(input), vertex_of_(vertex_of),
      // Dynamic maps are scratch space: they do not change the mesh's data.
      vid_(get(CGAL::dynamic_vertex_property_t<Index>(), const_cast<TriangleMesh&>(tm))),
      in_region_(get(CGAL::dynamic_face_property_t<bool>(), const_cast<TriangleMesh&>(tm)))
  {
    vertex_of_.assign(vertices(tm).begin(), vertices(tm).end());
    if(vertex_of_.size() >= std::size_t(UINT32_MAX))
      throw std::length_error("Surface_mesh_fairing: more than 2^32 - 1 vertices");
    rc_.x.resize(vertex_of_.size());
    for(Index i = 0; i < vertex_of_.size(); ++i)
    {
      put(vid_, vertex_of_[i], i);
      rc_.x[i] = to_vector_3d(get(input_.vertex_point_map, vertex_of_[i]), input_.geom_traits);
    }
    rc_.rigidity = std::move(rigidity);
    rc_.units.normalize(rc_.x);
    for(auto f : faces(tm))
      put(in_region_, f, false);
    for(auto f : region)
      put(in_region_, f, true);
  }

  Ring_complex read()
  {
    std::vector<std::uint8_t> movable = read_rings();
    std::vector<std::uint8_t> off_boundary_curve(rc_.number_of_vertices(), 0);
    std::vector<Curve_edge> curve_edges = inner_curve_edges(off_boundary_curve);
    std::vector<std::vector<Index> > loops = read_holes(off_boundary_curve, curve_edges);
    assign_roles(rc_, loops, std::move(curve_edges), movable, triangles());
    return std::move(rc_);
  }

private:
  bool inside(halfedge_descriptor h) const { return !CGAL::is_border(h, tm_) && get(in_region_, face(h, tm_)); }
  Index id(vertex_descriptor v) const { return get(vid_, v); }

  /// Rings of closed fans; returns the movable vertices: those of the region
  /// unless constrained or, with a held border, next to a face out of it.
  std::vector<std::uint8_t> read_rings()
  {
    const std::size_t nv = rc_.number_of_vertices();
    rc_.ring_begin.assign(nv + 1, 0);
    rc_.ring.reserve(num_halfedges(tm_));  // at most: no reallocation
    rc_.has_ring.assign(nv, 0);
    std::vector<std::uint8_t> movable(nv, 0);
    std::vector<Index> fan;
    for(Index i = 0; i < nv; ++i)
    {
      rc_.ring_begin[i] = Index(rc_.ring.size());
      const halfedge_descriptor h = halfedge(vertex_of_[i], tm_);
      if(h == GT::null_halfedge())
        continue;
      bool some_in = false, some_out = false;
      fan.clear();
      for(halfedge_descriptor g : halfedges_around_target(h, tm_))
      {
        fan.push_back(id(source(g, tm_)));
        if(!CGAL::is_border(g, tm_))
          (inside(g) ? some_in : some_out) = true;
      }
      movable[i] = some_in && !get(input_.vertex_is_constrained, vertex_of_[i]) && !is_rigid(rc_.rigidity, i) &&
                   (!some_out || input_.fair_region_border);
      if(CGAL::is_border(vertex_of_[i], tm_))
        continue;
      canonical_rotation(fan);
      rc_.ring.insert(rc_.ring.end(), fan.begin(), fan.end());
      rc_.has_ring[i] = 1;
    }
    rc_.ring_begin[nv] = Index(rc_.ring.size());
    return movable;
  }

  /// The curve edges off the boundary (Alg. 1 fairs the region's feature
  /// edges and, if asked, its border with the rest of the mesh), marking
  /// their vertices; E_avg of the region's edges on the way.
  std::vector<Curve_edge> inner_curve_edges(std::vector<std::uint8_t>& off_boundary_curve)
  {
    std::vector<Curve_edge> curve_edges;
    Mean_edge_length mean;
    for(auto e : edges(tm_))
    {
      const halfedge_descriptor h = halfedge(e, tm_), o = opposite(h, tm_);
      const bool in_h = inside(h), in_o = inside(o);
      if(!in_h && !in_o)
        continue;
      const Curve_edge ends(id(source(h, tm_)), id(target(h, tm_)));
      mean.add(rc_.x[ends.first], rc_.x[ends.second]);
      if(CGAL::is_border(h, tm_) || CGAL::is_border(o, tm_))
        continue;  // with its hole, read_holes()
      if((in_h != in_o && input_.fair_region_border) || get(input_.edge_is_feature, e))
      {
        curve_edges.push_back(ends);
        off_boundary_curve[ends.first] = off_boundary_curve[ends.second] = 1;
      }
    }
    rc_.mean_edge_length = mean.value();
    return curve_edges;
  }

  /// The holes of the region, as users see them. One that no other curve
  /// meets is a closed curve as it is, through the vertices where it touches
  /// another hole (returned); the region's edges of the others are cut into
  /// curves with the rest (appended to `curve_edges`).
  std::vector<std::vector<Index> > read_holes(const std::vector<std::uint8_t>& off_boundary_curve,
                                              std::vector<Curve_edge>& curve_edges)
  {
    std::vector<std::vector<Index> > loops;
    std::vector<Index> loop;
    std::vector<halfedge_descriptor> hole;
    auto walked = get(CGAL::dynamic_halfedge_property_t<bool>(), const_cast<TriangleMesh&>(tm_));
    for(halfedge_descriptor h : halfedges(tm_))
      put(walked, h, false);
    for(halfedge_descriptor h : halfedges(tm_))
    {
      if(!CGAL::is_border(h, tm_) || get(walked, h))
        continue;
      hole.clear();
      for(halfedge_descriptor g = h; hole.empty() || g != h; g = next_around_hole(g, tm_))
      {
        put(walked, g, true);
        hole.push_back(g);
      }
      bool whole = true;
      loop.clear();
      for(halfedge_descriptor g : hole)
      {
        loop.push_back(id(target(g, tm_)));
        whole = whole && inside(opposite(g, tm_)) && !off_boundary_curve[loop.back()];
      }
      std::vector<std::vector<Index> > holes = split_into_holes(loop);
      rc_.number_of_boundary_loops += holes.size();
      if(whole)
        loops.insert(loops.end(), std::make_move_iterator(holes.begin()), std::make_move_iterator(holes.end()));
      else
        for(halfedge_descriptor g : hole)
          if(inside(opposite(g, tm_)))
            curve_edges.emplace_back(id(source(g, tm_)), id(target(g, tm_)));
    }
    return loops;
  }

  std::vector<std::array<Index, 3> > triangles() const
  {
    std::vector<std::array<Index, 3> > triangles;
    triangles.reserve(num_faces(tm_));
    for(auto f : faces(tm_))
    {
      std::array<Index, 3> t;
      std::size_t k = 0;
      for(auto v : vertices_around_face(halfedge(f, tm_), tm_))
        t[k++] = id(v);
      triangles.push_back(t);
    }
    return triangles;
  }

  const TriangleMesh& tm_;
  const Input& input_;
  std::vector<vertex_descriptor>& vertex_of_;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<Index> >::type vid_;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<bool> >::type in_region_;
  Ring_complex rc_;
};

/// A mesh as the engine sees it, and which vertex of the mesh each of its vertices is.
template <typename TriangleMesh>
struct Face_graph_complex
{
  Ring_complex rc;
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> vertex_of;
};

/// Checks `tm` and reads the faces `region` of it as `input` says.
/// \throws CGAL::Precondition_exception for an inconsistent halfedge
/// structure, a face that is not a triangle or a rigidity out of [0, 1].
template <typename FaceRange, typename TriangleMesh, typename Input>
Face_graph_complex<TriangleMesh> read_face_graph(const FaceRange& region, const TriangleMesh& tm, const Input& input)
{
  check_triangle_mesh(tm);
  Face_graph_complex<TriangleMesh> m;
  m.rc = Face_graph_reader<TriangleMesh, Input>(region, tm, input, rigidity_values(input.vertex_rigidity, vertices(tm)),
                                               m.vertex_of)
             .read();
  return m;
}

/// Writes the positions of the vertices the engine moved through the vertex point map of `input`.
template <typename TriangleMesh, typename Input>
void write_back(const Face_graph_complex<TriangleMesh>& m, const Input& input)
{
  typedef typename boost::property_traits<std::decay_t<decltype(input.vertex_point_map)> >::value_type Point;
  write_back_moved<Point>(m.rc, input.geom_traits,
                          [&](std::size_t i, const Point& p) { put(input.vertex_point_map, m.vertex_of[i], p); });
}

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_EXTRACT_FROM_FACE_GRAPH_H
