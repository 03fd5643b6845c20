// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quality metrics of a faired mesh against a reference mesh of the same
// connectivity (same vertex and face order), on the mesh as flat arrays
// (Flat_mesh). Every distance is relative to the mean edge length E of the
// reference.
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
// CGAL 6 names the 3D AABB traits and primitives with a _3 and deprecates the old headers.
#if CGAL_VERSION_NR >= 1060000000
#include <CGAL/AABB_traits_3.h>
#include <CGAL/AABB_triangle_primitive_3.h>
#else
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>
#endif
#include <CGAL/AABB_tree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

namespace smf_bench {

typedef smf_test::K K;
typedef smf_test::Point Point;
typedef smf_test::Vector Vector;
typedef smf_test::Mesh Mesh;
typedef K::Triangle_3 Triangle_3;

struct Flat_mesh
{
  static constexpr std::size_t npos = std::size_t(-1);

  std::vector<Point> p;
  std::vector<std::array<std::size_t, 3> > f;
  // derived by build()
  std::vector<std::array<std::size_t, 2> > edges;       // unique undirected edges
  std::vector<std::array<std::size_t, 2> > edge_faces;  // faces of each edge (second = npos if not two)
  std::vector<char> on_boundary;                        // vertex on a boundary (or non-manifold) edge
  std::vector<std::size_t> boundary_edges;              // edges with one face
  std::vector<std::vector<std::size_t> > neighbours;
  bool closed = true;

  void build()
  {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> index;
    std::vector<std::size_t> count;
    for(std::size_t fi = 0; fi < f.size(); ++fi)
      for(int k = 0; k < 3; ++k)
      {
        const std::size_t a = std::min(f[fi][k], f[fi][(k + 1) % 3]), b = std::max(f[fi][k], f[fi][(k + 1) % 3]);
        const auto it = index.emplace(std::make_pair(a, b), edges.size());
        if(it.second) edges.push_back({a, b}), edge_faces.push_back({fi, npos}), count.push_back(1);
        else if(++count[it.first->second] == 2) edge_faces[it.first->second][1] = fi;
      }
    on_boundary.assign(p.size(), 0);
    neighbours.assign(p.size(), {});
    for(std::size_t e = 0; e < edges.size(); ++e)
    {
      neighbours[edges[e][0]].push_back(edges[e][1]);
      neighbours[edges[e][1]].push_back(edges[e][0]);
      if(count[e] == 2) continue;
      closed = false;
      on_boundary[edges[e][0]] = on_boundary[edges[e][1]] = 1;
      if(count[e] == 1) boundary_edges.push_back(e);
      else edge_faces[e][1] = npos;  // non-manifold: no dihedral angle
    }
  }

  Vector face_normal(std::size_t fi) const  // not normalised: twice the area
  {
    return CGAL::cross_product(p[f[fi][1]] - p[f[fi][0]], p[f[fi][2]] - p[f[fi][0]]);
  }
  double face_area(std::size_t fi) const { return 0.5 * std::sqrt(face_normal(fi).squared_length()); }
  double edge_length(std::size_t e) const { return std::sqrt(CGAL::squared_distance(p[edges[e][0]], p[edges[e][1]])); }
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
    for(std::size_t e : boundary_edges) s += edge_length(e);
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
    for(const auto& fi : f) t.emplace_back(p[fi[0]], p[fi[1]], p[fi[2]]);
    return t;
  }
  /// The minimum angle of each face, in degrees.
  std::vector<double> minimum_angles() const
  {
    std::vector<double> a(f.size(), 180.);
    for(std::size_t fi = 0; fi < f.size(); ++fi)
      for(int k = 0; k < 3; ++k)
      {
        const Vector u = p[f[fi][(k + 1) % 3]] - p[f[fi][k]], v = p[f[fi][(k + 2) % 3]] - p[f[fi][k]];
        a[fi] = std::min(a[fi], std::atan2(std::sqrt(CGAL::cross_product(u, v).squared_length()), u * v) * 180. / CGAL_PI);
      }
    return a;
  }
};

/// Flattens a triangle mesh; vertices and faces are numbered in iteration order.
template <typename TriangleMesh>
Flat_mesh flatten(const TriangleMesh& tm)
{
  Flat_mesh m;
  std::map<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, std::size_t> id;
  for(auto v : vertices(tm)) id.emplace(v, m.p.size()), m.p.push_back(get(CGAL::vertex_point, tm, v));
  for(auto fd : faces(tm))
  {
    if(!CGAL::is_triangle(halfedge(fd, tm), tm)) throw std::runtime_error("flatten(): not a triangle mesh");
    std::array<std::size_t, 3> t;
    int k = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(fd, tm), tm)) t[k++] = id.at(v);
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


/// 2 pi minus the angles of the faces at each vertex (the angle defect).
inline std::vector<double> angle_defects(const Flat_mesh& m)
{
  std::vector<double> defect(m.p.size(), 2. * CGAL_PI);
  for(const auto& t : m.f)
    for(int k = 0; k < 3; ++k)
    {
      const Vector u = m.p[t[(k + 1) % 3]] - m.p[t[k]], w = m.p[t[(k + 2) % 3]] - m.p[t[k]];
      defect[t[k]] -= std::atan2(std::sqrt(CGAL::cross_product(u, w).squared_length()), u * w);
    }
  return defect;
}

/// Integrated Gaussian curvature (sum of angle defects) over a set of inner vertices.
inline double total_angle_defect(const Flat_mesh& m, const std::vector<std::size_t>& vs)
{
  const std::vector<double> defect = angle_defects(m);
  double s = 0.;
  for(std::size_t v : vs) s += defect[v];
  return s;
}

/// Gaussian and mean curvature per vertex, integrated over its r-ring disc and
/// divided by the disc area; `valid` is false where the disc touches the boundary.
struct Curvature_field
{
  std::vector<double> K, H;
  std::vector<char> valid;

  Curvature_field(const Flat_mesh& m, unsigned int rings) : K(m.p.size(), 0.), H(m.p.size(), 0.), valid(m.p.size(), 0)
  {
    const std::size_t nv = m.p.size();
    const std::vector<double> defect = angle_defects(m);
    std::vector<double> area(nv, 0.), mean(nv, 0.);
    for(std::size_t fi = 0; fi < m.f.size(); ++fi)
      for(int k = 0; k < 3; ++k) area[m.f[fi][k]] += m.face_area(fi) / 3.;
    // Steiner: integrated mean curvature = 1/2 sum_e |e| beta_e, split half to each end.
    for(std::size_t e = 0; e < m.edges.size(); ++e)
    {
      const std::size_t f1 = m.edge_faces[e][0], f2 = m.edge_faces[e][1];
      if(f2 == Flat_mesh::npos) continue;
      const Vector n1 = m.face_normal(f1), n2 = m.face_normal(f2);
      double beta = std::atan2(std::sqrt(CGAL::cross_product(n1, n2).squared_length()), n1 * n2);
      // the vertex of f2 opposite e: below the plane of f1 (against its normal) is convex
      std::size_t opp = m.f[f2][0];
      for(int k = 0; k < 3; ++k)
        if(m.f[f2][k] != m.edges[e][0] && m.f[f2][k] != m.edges[e][1]) opp = m.f[f2][k];
      if((m.p[opp] - m.p[m.edges[e][0]]) * n1 > 0.) beta = -beta;
      const double c = 0.25 * m.edge_length(e) * beta;
      mean[m.edges[e][0]] += c;
      mean[m.edges[e][1]] += c;
    }
    std::vector<std::size_t> stamp(nv, std::size_t(-1)), disc;
    for(std::size_t v = 0; v < nv; ++v)
    {
      disc.assign(1, v);
      stamp[v] = v;
      bool ok = !m.on_boundary[v];
      for(std::size_t r = 0, begin = 0; r < rings && ok; ++r)
      {
        const std::size_t end = disc.size();
        for(std::size_t i = begin; i < end; ++i)
          for(std::size_t w : m.neighbours[disc[i]])
            if(stamp[w] != v) stamp[w] = v, disc.push_back(w), ok = ok && !m.on_boundary[w];
        begin = end;
      }
      if(!ok) continue;
      double k = 0., h = 0., a = 0.;
      for(std::size_t w : disc) k += defect[w], h += mean[w], a += area[w];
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
  typedef std::vector<Triangle_3>::const_iterator Iterator;
#if CGAL_VERSION_NR >= 1060000000
  typedef CGAL::AABB_tree<CGAL::AABB_traits_3<K, CGAL::AABB_triangle_primitive_3<K, Iterator> > > Tree;
#else
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, Iterator> > > Tree;
#endif
  static constexpr unsigned int rings = 2;

public:
  explicit Reference(const Flat_mesh& ref)
    : m_(ref), tris_(ref.triangles()), tree_(tris_.begin(), tris_.end()), E_(m_.mean_edge_length()),
      curv_(m_, rings), K_salient_(salient(curv_.K)), H_salient_(salient(curv_.H))
  {
    tree_.accelerate_distance_queries();
  }
  explicit Reference(const Mesh& ref) : Reference(flatten(ref)) {}

  const Flat_mesh& mesh() const { return m_; }
  /// `m`, a mesh of the reference's connectivity, as a Flat_mesh.
  Flat_mesh flat(const Mesh& m) const { return with_positions(m_, smf_test::positions(m)); }
  Metrics operator()(const Mesh& m) const { return evaluate(flat(m)); }

  Metrics evaluate(const Flat_mesh& g) const
  {
    if(g.p.size() != m_.p.size() || g.f.size() != m_.f.size())
      throw std::runtime_error("evaluate(): the meshes do not have the same connectivity");
    Metrics r;
    r.closed = m_.closed;
    double err = 0.;
    std::size_t counted = 0;
    for(std::size_t fi = 0; fi < g.f.size(); ++fi)
    {
      const Vector a = m_.face_normal(fi), b = g.face_normal(fi);
      if(!(a.squared_length() > 0.) || !(b.squared_length() > 0.)) continue;
      r.flipped_faces += a * b < 0.;
      err += std::atan2(std::sqrt(CGAL::cross_product(a, b).squared_length()), a * b);
      ++counted;
    }
    r.normal_error_deg = counted ? err / double(counted) * 180. / CGAL_PI : 0.;
    double s = 0.;
    for(const Point& x : g.p)
    {
      const double d = std::sqrt(tree_.squared_distance(x));
      s += d, r.max_distance = std::max(r.max_distance, d);
    }
    r.mean_distance = g.p.empty() ? 0. : s / double(g.p.size()) / E_;
    r.max_distance /= E_;
    const std::vector<Triangle_3> gt = g.triangles();
    Tree gtree(gt.begin(), gt.end());
    gtree.accelerate_distance_queries();
    double back = 0.;
    for(const Point& x : m_.p) back = std::max(back, gtree.squared_distance(x));
    r.hausdorff = std::max(r.max_distance, std::sqrt(back) / E_);
    if(m_.closed) r.volume_ratio = g.volume() / m_.volume();
    r.area_ratio = g.area() / m_.area();
    if(m_.boundary_length() > 0.) r.boundary_length_ratio = g.boundary_length() / m_.boundary_length();
    r.edge_cv = edge_cv(g);
    const std::vector<double> ma = g.minimum_angles();
    r.thin_share = double(std::count_if(ma.begin(), ma.end(), [](double a) { return a < 20.; })) /
                   double(std::max<std::size_t>(1, ma.size()));
    const Curvature_field cg(g, rings);
    auto agreement = [&](const std::vector<std::size_t>& vs, const std::vector<double>& ref,
                         const std::vector<double>& got) {
      std::size_t ok = 0;
      for(std::size_t v : vs) ok += cg.valid[v] && (ref[v] > 0.) == (got[v] > 0.) && got[v] != 0.;
      return vs.empty() ? 1. : double(ok) / double(vs.size());
    };
    r.K_agreement = agreement(K_salient_, curv_.K, cg.K);
    r.H_agreement = agreement(H_salient_, curv_.H, cg.H);
    return r;
  }

private:
  static double edge_cv(const Flat_mesh& m)
  {
    double s = 0., s2 = 0.;
    for(std::size_t e = 0; e < m.edges.size(); ++e) s += m.edge_length(e), s2 += m.edge_length(e) * m.edge_length(e);
    if(m.edges.empty()) return 0.;
    const double mean = s / double(m.edges.size()), var = std::max(0., s2 / double(m.edges.size()) - mean * mean);
    return mean > 0. ? std::sqrt(var) / mean : 0.;
  }

  std::vector<std::size_t> salient(const std::vector<double>& value) const
  {
    std::vector<double> a;
    for(std::size_t v = 0; v < value.size(); ++v)
      if(curv_.valid[v]) a.push_back(std::abs(value[v]));
    std::vector<std::size_t> out;
    if(a.empty()) return out;
    std::sort(a.begin(), a.end());
    auto quantile = [&](double q) { return a[std::min(a.size() - 1, std::size_t(q * double(a.size())))]; };
    const double threshold = std::max(quantile(1. - 0.2), 0.1 * quantile(0.99));
    for(std::size_t v = 0; v < value.size(); ++v)
      if(curv_.valid[v] && std::abs(value[v]) >= threshold && value[v] != 0.) out.push_back(v);
    return out;
  }

  Flat_mesh m_;
  std::vector<Triangle_3> tris_;
  Tree tree_;
  double E_;
  Curvature_field curv_;
  std::vector<std::size_t> K_salient_, H_salient_;
};

} // namespace smf_bench

#endif // SMF_BENCH_METRICS_H
