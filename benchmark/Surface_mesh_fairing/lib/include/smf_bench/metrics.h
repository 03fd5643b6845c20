// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quality metrics of a faired mesh against a reference mesh of the same
// connectivity (a copy of it, moved: the same vertex and face indices). Every
// distance is relative to the mean edge length E of the reference.
//  normal_error_deg   mean over faces of the angle between the face normals of
//                     the faired and the reference mesh (degenerate faces skipped)
//  flipped_faces      faces whose faired normal has a negative dot product with
//                     the reference normal
//  mean/max_distance  faired vertices -> reference surface (CGAL AABB tree)
//  hausdorff          symmetric Hausdorff distance sampled at the vertices (both
//                     ways by AABB tree; a lower bound of the exact value)
//  volume_ratio       faired / reference enclosed volume (closed meshes only)
//  area_ratio, boundary_length_ratio
//  edge_cv            coefficient of variation (std / mean) of the edge lengths
//  thin_share         share of triangles with a minimum angle < 20 degrees
//  K/H_agreement      sign of Gaussian curvature (angle defect) and of mean
//                     curvature (Steiner edge formula: 1/4 sum |e| beta_e, beta_e the
//                     signed dihedral angle), both integrated over the 2-ring disc
//                     of each vertex and divided by the disc area, kept at the
//                     reference's salient vertices (top 20 % of |value| and at
//                     least 0.1 of its 99th percentile)
#ifndef SMF_BENCH_METRICS_H
#define SMF_BENCH_METRICS_H

#include <smf_test/meshes.h>

#include <CGAL/version.h>
// CGAL 6 names the 3D AABB traits with a _3 and deprecates the old header.
#if CGAL_VERSION_NR >= 1060000000
#include <CGAL/AABB_traits_3.h>
#else
#include <CGAL/AABB_traits.h>
#endif
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace smf_bench {

typedef smf_test::K K;
typedef smf_test::Point Point;
typedef smf_test::Vector Vector;
typedef smf_test::Mesh Mesh;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Face_index Face;

/// The angle between `a` and `b`, in radians.
inline double angle(const Vector& a, const Vector& b)
{
  return std::atan2(std::sqrt(CGAL::cross_product(a, b).squared_length()), a * b);
}

/// `v` over its length (the null vector stays).
inline Vector unit(const Vector& v)
{
  const double l = std::sqrt(v.squared_length());
  return l > 0. ? v / l : v;
}

/// The normal of `f`, not normalised: twice its area.
inline Vector face_normal(const Mesh& m, Face f)
{
  const auto h = halfedge(f, m);
  const Point &a = m.point(target(h, m)), &b = m.point(target(next(h, m), m)), &c = m.point(source(h, m));
  return CGAL::cross_product(b - a, c - a);
}

inline double face_area(const Mesh& m, Face f) { return 0.5 * std::sqrt(face_normal(m, f).squared_length()); }

/// The smallest angle of `f`, in degrees.
inline double minimum_angle(const Mesh& m, Face f)
{
  double a = 180.;
  for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m))
  {
    const Point& p = m.point(target(h, m));
    a = std::min(a, angle(m.point(target(next(h, m), m)) - p, m.point(source(h, m)) - p) * 180. / CGAL_PI);
  }
  return a;
}

inline double boundary_length(const Mesh& m)
{
  double s = 0.;
  for(auto h : halfedges(m))
    if(is_border(h, m)) s += CGAL::Polygon_mesh_processing::edge_length(h, m);
  return s;
}

/// 2 pi minus the angles of the faces at each vertex (the angle defect).
inline std::vector<double> angle_defects(const Mesh& m)
{
  std::vector<double> defect(num_vertices(m), 2. * CGAL_PI);
  for(auto h : halfedges(m))
    if(!is_border(h, m))
    {
      const Point& p = m.point(target(h, m));
      defect[target(h, m)] -= angle(m.point(target(next(h, m), m)) - p, m.point(source(h, m)) - p);
    }
  return defect;
}

/// Integrated Gaussian curvature (sum of angle defects) over a set of inner vertices.
inline double total_angle_defect(const Mesh& m, const std::vector<Vertex>& vs)
{
  const std::vector<double> defect = angle_defects(m);
  double s = 0.;
  for(Vertex v : vs) s += defect[v];
  return s;
}

/// The sharp edges of `clean` at `degrees` (PMP::detect_sharp_edges) as
/// the property `name` of `m`, a copy of it; their number.
inline std::size_t mark_sharp_edges(const Mesh& clean, Mesh& m, double degrees, const std::string& name)
{
  Mesh copy = clean;
  auto found = copy.add_property_map<Mesh::Edge_index, bool>("e:found", false).first;
  CGAL::Polygon_mesh_processing::detect_sharp_edges(copy, degrees, found);
  auto flags = m.add_property_map<Mesh::Edge_index, bool>(name, false).first;
  std::size_t n = 0;
  for(Mesh::Edge_index e : edges(m)) n += flags[e] = found[e];
  return n;
}

/// Gaussian and mean curvature per vertex, integrated over its r-ring disc and
/// divided by the disc area; `valid` is false where the disc touches the boundary.
struct Curvature_field
{
  std::vector<double> K, H;
  std::vector<char> valid;

  Curvature_field(const Mesh& m, unsigned int rings)
    : K(num_vertices(m), 0.), H(num_vertices(m), 0.), valid(num_vertices(m), 0)
  {
    const std::size_t nv = num_vertices(m);
    const std::vector<double> defect = angle_defects(m);
    std::vector<double> area(nv, 0.), mean(nv, 0.);
    for(Face f : faces(m))
      for(Vertex v : vertices_around_face(halfedge(f, m), m)) area[v] += face_area(m, f) / 3.;
    // Steiner: integrated mean curvature = 1/2 sum_e |e| beta_e, split half to each end.
    for(auto e : edges(m))
    {
      const auto h = halfedge(e, m), o = opposite(h, m);
      if(is_border_edge(h, m)) continue;
      const Vector n1 = face_normal(m, face(h, m));
      double beta = angle(n1, face_normal(m, face(o, m)));
      // the vertex of the other face opposite e: below the plane of face(h) (against its normal) is convex
      if((m.point(target(next(o, m), m)) - m.point(source(h, m))) * n1 > 0.) beta = -beta;
      const double c = 0.25 * CGAL::Polygon_mesh_processing::edge_length(h, m) * beta;
      mean[source(h, m)] += c;
      mean[target(h, m)] += c;
    }
    std::vector<std::size_t> stamp(nv, std::size_t(-1));
    std::vector<Vertex> disc;
    for(Vertex v : vertices(m))
    {
      disc.assign(1, v);
      stamp[v] = v;
      bool ok = !is_border(v, m);
      for(std::size_t r = 0, begin = 0; r < rings && ok; ++r)
      {
        const std::size_t end = disc.size();
        for(std::size_t i = begin; i < end; ++i)
          for(Vertex w : vertices_around_target(halfedge(disc[i], m), m))
            if(stamp[w] != v) stamp[w] = v, disc.push_back(w), ok = ok && !is_border(w, m);
        begin = end;
      }
      if(!ok) continue;
      double k = 0., h = 0., a = 0.;
      for(Vertex w : disc) k += defect[w], h += mean[w], a += area[w];
      if(a > 0.) K[v] = k / a, H[v] = h / a, valid[v] = 1;
    }
  }
};

struct Metrics
{
  bool closed = false;
  double normal_error_deg = 0.;
  std::size_t flipped_faces = 0;
  double mean_distance = 0., max_distance = 0., hausdorff = 0.;
  double volume_ratio = std::numeric_limits<double>::quiet_NaN();
  double area_ratio = 1., boundary_length_ratio = std::numeric_limits<double>::quiet_NaN();
  double edge_cv = 0., thin_share = 0.;
  double K_agreement = 1., H_agreement = 1.;
};

/// The reference side, computed once and compared against many faired meshes.
class Reference
{
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
#if CGAL_VERSION_NR >= 1060000000
  typedef CGAL::AABB_tree<CGAL::AABB_traits_3<K, Primitive> > Tree;
#else
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;
#endif
  static constexpr unsigned int rings = 2;

public:
  explicit Reference(const Mesh& ref)
    : m_(ref), tree_(faces(m_).first, faces(m_).second, m_), E_(smf_test::mean_edge_length(m_)), curv_(m_, rings),
      K_salient_(salient(curv_.K)), H_salient_(salient(curv_.H))
  {
    tree_.accelerate_distance_queries();
  }

  /// `g`, a copy of the reference with other positions, against the reference.
  Metrics operator()(const Mesh& g) const
  {
    namespace PMP = CGAL::Polygon_mesh_processing;
    if(num_vertices(g) != num_vertices(m_) || num_faces(g) != num_faces(m_))
      throw std::runtime_error("Reference: the meshes do not have the same connectivity");
    Metrics r;
    r.closed = CGAL::is_closed(m_);
    normals(g, r);
    double s = 0.;
    for(Vertex v : vertices(g))
    {
      const double d = std::sqrt(tree_.squared_distance(g.point(v)));
      s += d, r.max_distance = std::max(r.max_distance, d);
    }
    r.mean_distance = num_vertices(g) == 0 ? 0. : s / double(num_vertices(g)) / E_;
    r.max_distance /= E_;
    Tree gtree(faces(g).first, faces(g).second, g);
    gtree.accelerate_distance_queries();
    double back = 0.;
    for(Vertex v : vertices(m_)) back = std::max(back, gtree.squared_distance(m_.point(v)));
    r.hausdorff = std::max(r.max_distance, std::sqrt(back) / E_);
    if(r.closed) r.volume_ratio = PMP::volume(g) / PMP::volume(m_);
    r.area_ratio = PMP::area(g) / PMP::area(m_);
    if(boundary_length(m_) > 0.) r.boundary_length_ratio = boundary_length(g) / boundary_length(m_);
    r.edge_cv = edge_cv(g);
    std::size_t thin = 0;
    for(Face f : faces(g)) thin += minimum_angle(g, f) < 20.;
    r.thin_share = double(thin) / double(std::max<std::size_t>(1, num_faces(g)));
    const Curvature_field cg(g, rings);
    auto agreement = [&](const std::vector<Vertex>& vs, const std::vector<double>& ref, const std::vector<double>& got) {
      std::size_t ok = 0;
      for(Vertex v : vs) ok += cg.valid[v] && (ref[v] > 0.) == (got[v] > 0.) && got[v] != 0.;
      return vs.empty() ? 1. : double(ok) / double(vs.size());
    };
    r.K_agreement = agreement(K_salient_, curv_.K, cg.K);
    r.H_agreement = agreement(H_salient_, curv_.H, cg.H);
    return r;
  }

private:
  void normals(const Mesh& g, Metrics& r) const
  {
    double err = 0.;
    std::size_t counted = 0;
    for(Face f : faces(g))
    {
      const Vector a = face_normal(m_, f), b = face_normal(g, f);
      if(!(a.squared_length() > 0.) || !(b.squared_length() > 0.)) continue;
      r.flipped_faces += a * b < 0.;
      err += angle(a, b);
      ++counted;
    }
    r.normal_error_deg = counted ? err / double(counted) * 180. / CGAL_PI : 0.;
  }

  static double edge_cv(const Mesh& m)
  {
    double s = 0., s2 = 0.;
    for(auto e : edges(m))
    {
      const double l = CGAL::Polygon_mesh_processing::edge_length(halfedge(e, m), m);
      s += l, s2 += l * l;
    }
    if(num_edges(m) == 0) return 0.;
    const double mean = s / double(num_edges(m)), var = std::max(0., s2 / double(num_edges(m)) - mean * mean);
    return mean > 0. ? std::sqrt(var) / mean : 0.;
  }

  std::vector<Vertex> salient(const std::vector<double>& value) const
  {
    std::vector<double> a;
    for(std::size_t v = 0; v < value.size(); ++v)
      if(curv_.valid[v]) a.push_back(std::abs(value[v]));
    std::vector<Vertex> out;
    if(a.empty()) return out;
    std::sort(a.begin(), a.end());
    auto quantile = [&](double q) { return a[std::min(a.size() - 1, std::size_t(q * double(a.size())))]; };
    const double threshold = std::max(quantile(1. - 0.2), 0.1 * quantile(0.99));
    for(Vertex v : vertices(m_))
      if(curv_.valid[v] && std::abs(value[v]) >= threshold && value[v] != 0.) out.push_back(v);
    return out;
  }

  Mesh m_;
  Tree tree_;
  double E_;
  Curvature_field curv_;
  std::vector<Vertex> K_salient_, H_salient_;
};

} // namespace smf_bench

#endif // SMF_BENCH_METRICS_H
