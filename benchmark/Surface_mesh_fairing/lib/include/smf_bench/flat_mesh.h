// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A triangle mesh as flat arrays (positions, faces, edges, adjacency) and the
// per-element measures the quality metrics are built from. Independent of the
// fairing package: nothing here includes it.
#ifndef SMF_BENCH_FLAT_MESH_H
#define SMF_BENCH_FLAT_MESH_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

namespace smf_bench {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef K::Triangle_3 Triangle_3;

constexpr double pi = 3.14159265358979323846;

/// A triangle mesh as flat arrays, with the adjacency the metrics need.
struct Flat_mesh
{
  std::vector<Point> p;
  std::vector<std::array<std::size_t, 3> > f;

  // derived by build()
  std::vector<std::array<std::size_t, 2> > edges;           // unique undirected edges
  std::vector<std::array<std::size_t, 2> > boundary_edges;  // edges with one face
  std::vector<std::array<std::size_t, 2> > edge_faces;      // faces of each edge (second = npos if boundary)
  std::vector<char> on_boundary;                            // vertex on a boundary (or non-manifold) edge
  std::vector<std::vector<std::size_t> > neighbours;
  bool closed = false;

  static constexpr std::size_t npos = std::size_t(-1);

  void build()
  {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> index;
    std::vector<std::size_t> count;
    edges.clear();
    edge_faces.clear();
    for(std::size_t fi = 0; fi < f.size(); ++fi)
      for(int k = 0; k < 3; ++k)
      {
        std::size_t a = f[fi][k], b = f[fi][(k + 1) % 3];
        if(a > b) std::swap(a, b);
        auto it = index.emplace(std::make_pair(a, b), edges.size());
        if(it.second)
        {
          edges.push_back({a, b});
          edge_faces.push_back({fi, npos});
          count.push_back(1);
        }
        else
        {
          const std::size_t e = it.first->second;
          if(count[e] == 1) edge_faces[e][1] = fi;
          ++count[e];
        }
      }
    on_boundary.assign(p.size(), 0);
    neighbours.assign(p.size(), {});
    boundary_edges.clear();
    closed = true;
    for(std::size_t e = 0; e < edges.size(); ++e)
    {
      neighbours[edges[e][0]].push_back(edges[e][1]);
      neighbours[edges[e][1]].push_back(edges[e][0]);
      if(count[e] != 2)
      {
        closed = false;
        on_boundary[edges[e][0]] = on_boundary[edges[e][1]] = 1;
        if(count[e] == 1) boundary_edges.push_back(edges[e]);
        else edge_faces[e][1] = npos;  // non-manifold: no dihedral angle
      }
    }
  }

  Vector face_normal(std::size_t fi) const  // not normalised: twice the area
  {
    return CGAL::cross_product(p[f[fi][1]] - p[f[fi][0]], p[f[fi][2]] - p[f[fi][0]]);
  }
  double face_area(std::size_t fi) const { return 0.5 * std::sqrt(face_normal(fi).squared_length()); }
  double edge_length(std::size_t e) const
  {
    return std::sqrt(CGAL::squared_distance(p[edges[e][0]], p[edges[e][1]]));
  }
  double mean_edge_length() const
  {
    double s = 0.;
    for(std::size_t e = 0; e < edges.size(); ++e) s += edge_length(e);
    return edges.empty() ? 0. : s / double(edges.size());
  }
  double area() const
  {
    double s = 0.;
    for(std::size_t fi = 0; fi < f.size(); ++fi) s += face_area(fi);
    return s;
  }
  double boundary_length() const
  {
    double s = 0.;
    for(const auto& e : boundary_edges) s += std::sqrt(CGAL::squared_distance(p[e[0]], p[e[1]]));
    return s;
  }
  double volume() const  // signed, meaningful for closed, consistently oriented meshes
  {
    double s = 0.;
    for(const auto& t : f)
      s += CGAL::scalar_product(p[t[0]] - CGAL::ORIGIN,
                                CGAL::cross_product(p[t[1]] - CGAL::ORIGIN, p[t[2]] - CGAL::ORIGIN));
    return s / 6.;
  }
  std::vector<Triangle_3> triangles() const
  {
    std::vector<Triangle_3> t;
    t.reserve(f.size());
    for(const auto& fi : f) t.emplace_back(p[fi[0]], p[fi[1]], p[fi[2]]);
    return t;
  }
};

/// Flattens any FaceListGraph; vertices and faces are numbered in iteration order.
template <typename TriangleMesh>
Flat_mesh flatten(const TriangleMesh& tm)
{
  Flat_mesh m;
  std::map<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, std::size_t> id;
  for(auto v : vertices(tm))
  {
    id.emplace(v, m.p.size());
    const auto& q = get(CGAL::vertex_point, tm, v);
    m.p.emplace_back(q.x(), q.y(), q.z());
  }
  for(auto fd : faces(tm))
  {
    std::array<std::size_t, 3> t;
    int k = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(fd, tm), tm))
    {
      if(k == 3) throw std::runtime_error("flatten(): not a triangle mesh");
      t[k++] = id.at(target(h, tm));
    }
    if(k != 3) throw std::runtime_error("flatten(): not a triangle mesh");
    m.f.push_back(t);
  }
  m.build();
  return m;
}

/// The same connectivity with other positions.
inline Flat_mesh with_positions(const Flat_mesh& m, const std::vector<Point>& p)
{
  if(p.size() != m.p.size()) throw std::runtime_error("with_positions(): vertex count differs");
  Flat_mesh r = m;
  r.p = p;
  return r;
}

/// Minimum angle of each face, in degrees.
inline std::vector<double> minimum_angles(const Flat_mesh& m)
{
  std::vector<double> a(m.f.size());
  for(std::size_t fi = 0; fi < m.f.size(); ++fi)
  {
    double mn = 180.;
    for(int k = 0; k < 3; ++k)
    {
      const Vector u = m.p[m.f[fi][(k + 1) % 3]] - m.p[m.f[fi][k]];
      const Vector v = m.p[m.f[fi][(k + 2) % 3]] - m.p[m.f[fi][k]];
      const double c = std::sqrt(CGAL::cross_product(u, v).squared_length());
      mn = std::min(mn, std::atan2(c, u * v) * 180. / pi);
    }
    a[fi] = mn;
  }
  return a;
}

inline double coefficient_of_variation(const std::vector<double>& x)
{
  if(x.empty()) return 0.;
  double s = 0., s2 = 0.;
  for(double v : x) { s += v; s2 += v * v; }
  const double mean = s / double(x.size());
  const double var = std::max(0., s2 / double(x.size()) - mean * mean);
  return mean > 0. ? std::sqrt(var) / mean : 0.;
}

inline std::vector<double> edge_lengths(const Flat_mesh& m)
{
  std::vector<double> l(m.edges.size());
  for(std::size_t e = 0; e < m.edges.size(); ++e) l[e] = m.edge_length(e);
  return l;
}

inline std::vector<double> face_areas(const Flat_mesh& m)
{
  std::vector<double> a(m.f.size());
  for(std::size_t fi = 0; fi < m.f.size(); ++fi) a[fi] = m.face_area(fi);
  return a;
}

} // namespace smf_bench

#endif // SMF_BENCH_FLAT_MESH_H
