// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quality metrics of a faired mesh against a reference mesh of the same
// connectivity (same vertex and face order). Independent of the fairing
// package: nothing here includes it.
//
// Every distance is relative to the mean edge length of the reference.
//
//  normal_error_deg   mean over faces of the angle between the face normals of
//                     the faired and the reference mesh (degenerate faces skipped)
//  flipped_faces      faces whose faired normal has a negative dot product with
//                     the reference normal; among them, those at a crease of the
//                     reference (a normal against the normal of a face across an
//                     edge: pleats of a scan, which smoothing unfolds)
//  new_folds          faces whose normal points against the mean normal of the faces
//                     around them, and did not in the reference (the reference's own
//                     folds, e.g. scan artefacts, straightened by smoothing count as
//                     flipped but not as new folds)
//  mean/max_distance  faired vertices -> reference surface (CGAL AABB tree)
//  hausdorff          symmetric Hausdorff distance, sampled at the vertices:
//                     max(faired vertices -> reference surface,
//                         reference vertices -> faired surface), both by AABB tree
//                     (a lower bound of the exact value; PMP's
//                     approximate_symmetric_Hausdorff_distance is not used)
//  volume_ratio       faired / reference enclosed volume (closed meshes only)
//  area_ratio, boundary_length_ratio
//  edge_cv            coefficient of variation (std / mean) of the edge lengths
//  min-angle histogram (5 degree bins) and share of triangles with a minimum angle < 20 degrees
//  shape class        sign of Gaussian curvature (angle defect) and of mean
//                     curvature (Steiner edge formula: 1/4 sum |e| beta_e, beta_e the
//                     signed dihedral angle), both integrated over the r-ring disc of
//                     each vertex and divided by the disc area; compared at the
//                     reference's salient vertices (see Shape_options).
#ifndef SMF_BENCH_METRICS_H
#define SMF_BENCH_METRICS_H

#include <smf_bench/curvature.h>
#include <smf_bench/flat_mesh.h>
#include <smf_bench/folds.h>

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
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace smf_bench {

/// How salient vertices are chosen and how curvature is smoothed.
struct Shape_options
{
  /// Curvatures are integrated over the disc of this many rings around a vertex.
  unsigned int rings = 2;
  /// A vertex is salient for a curvature if its reference |value| is in this top fraction ...
  double top_fraction = 0.2;
  /// ... and at least this fraction of the 99th percentile of the reference |value|
  /// ("clearly away from zero").
  double relative_floor = 0.1;
};

struct Metrics
{
  std::size_t vertices = 0, faces = 0;
  bool closed = false;
  double normal_error_deg = 0.;
  std::size_t flipped_faces = 0;
  std::size_t flipped_boundary_faces = 0;  // flipped faces with a boundary vertex
  std::size_t flipped_creased_faces = 0;   // flipped faces at a crease of the reference
  std::size_t new_folds = 0;  // faces folded against their neighbours that are not so in the reference
  double mean_distance = 0., max_distance = 0., hausdorff = 0.;  // / E_ref
  double volume_ratio = std::numeric_limits<double>::quiet_NaN();
  double area_ratio = 1., boundary_length_ratio = std::numeric_limits<double>::quiet_NaN();
  double edge_cv = 0., edge_cv_reference = 0.;
  double thin_share = 0., thin_share_reference = 0.;  // share of faces with min angle < 20 deg
  std::array<std::size_t, 12> min_angle_histogram{};  // 5 degree bins, [0,5) ... [55,60]
  double K_agreement = 1., H_agreement = 1., shape_agreement = 1.;
  std::size_t K_salient = 0, H_salient = 0;
};

/// The reference side, computed once and compared against many faired meshes.
class Reference
{
public:
  typedef std::vector<Triangle_3>::const_iterator Iterator;
#if CGAL_VERSION_NR >= 1060000000
  typedef CGAL::AABB_triangle_primitive_3<K, Iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits_3<K, Primitive> > Tree;
#else
  typedef CGAL::AABB_triangle_primitive<K, Iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;
#endif

  explicit Reference(const Flat_mesh& ref, const Shape_options& so = Shape_options())
    : m_(ref), so_(so), tris_(ref.triangles()), tree_(tris_.begin(), tris_.end())
  {
    tree_.accelerate_distance_queries();
    E_ = m_.mean_edge_length();
    area_ = m_.area();
    blen_ = m_.boundary_length();
    volume_ = m_.closed ? m_.volume() : std::numeric_limits<double>::quiet_NaN();
    edge_cv_ = coefficient_of_variation(edge_lengths(m_));
    const std::vector<double> ma = minimum_angles(m_);
    ref_folded_ = folded_faces(m_);
    ref_creased_ = creased_faces(m_);
    thin_ = double(std::count_if(ma.begin(), ma.end(), [](double a) { return a < 20.; })) /
            double(std::max<std::size_t>(1, ma.size()));
    curv_ = curvature_field(m_, so_.rings);
    K_salient_ = salient(curv_.K);
    H_salient_ = salient(curv_.H);
  }

  const Flat_mesh& mesh() const { return m_; }
  double mean_edge_length() const { return E_; }
  const std::vector<std::size_t>& K_salient() const { return K_salient_; }
  const Curvature_field& curvature() const { return curv_; }

  /// Mean distance of the given positions to the reference surface (/ E_ref).
  double mean_distance(const std::vector<Point>& q, double* max_d = nullptr) const
  {
    double s = 0., mx = 0.;
    for(const Point& x : q)
    {
      const double d = std::sqrt(tree_.squared_distance(x));
      s += d;
      mx = std::max(mx, d);
    }
    if(max_d) *max_d = mx / E_;
    return q.empty() ? 0. : s / double(q.size()) / E_;
  }

  Metrics evaluate(const Flat_mesh& g) const
  {
    if(g.p.size() != m_.p.size() || g.f.size() != m_.f.size())
      throw std::runtime_error("evaluate(): the meshes do not have the same connectivity");
    Metrics r;
    r.vertices = g.p.size();
    r.faces = g.f.size();
    r.closed = m_.closed;
    // normals
    double err = 0.;
    std::size_t counted = 0;
    for(std::size_t fi = 0; fi < g.f.size(); ++fi)
    {
      const Vector a = m_.face_normal(fi), b = g.face_normal(fi);
      const double na = std::sqrt(a.squared_length()), nb = std::sqrt(b.squared_length());
      if(!(na > 0.) || !(nb > 0.)) continue;
      const double dot = a * b;
      if(dot < 0.)
      {
        ++r.flipped_faces;
        if(m_.on_boundary[m_.f[fi][0]] || m_.on_boundary[m_.f[fi][1]] || m_.on_boundary[m_.f[fi][2]])
          ++r.flipped_boundary_faces;
        if(ref_creased_[fi])
          ++r.flipped_creased_faces;
      }
      err += std::atan2(std::sqrt(CGAL::cross_product(a, b).squared_length()), dot);
      ++counted;
    }
    r.normal_error_deg = counted ? err / double(counted) * 180. / pi : 0.;
    {
      const std::vector<char> fg = folded_faces(g);
      for(std::size_t fi = 0; fi < fg.size(); ++fi)
        if(fg[fi] && !ref_folded_[fi]) ++r.new_folds;
    }
    // distances
    r.mean_distance = mean_distance(g.p, &r.max_distance);
    {
      const std::vector<Triangle_3> gt = g.triangles();
      Tree gtree(gt.begin(), gt.end());
      gtree.accelerate_distance_queries();
      double back = 0.;
      for(const Point& x : m_.p) back = std::max(back, gtree.squared_distance(x));
      r.hausdorff = std::max(r.max_distance, std::sqrt(back) / E_);
    }
    // size
    if(m_.closed) r.volume_ratio = g.volume() / volume_;
    r.area_ratio = g.area() / area_;
    if(blen_ > 0.) r.boundary_length_ratio = g.boundary_length() / blen_;
    // regularity
    r.edge_cv = coefficient_of_variation(edge_lengths(g));
    r.edge_cv_reference = edge_cv_;
    const std::vector<double> ma = minimum_angles(g);
    std::size_t thin = 0;
    for(double a : ma)
    {
      if(a < 20.) ++thin;
      r.min_angle_histogram[std::min<std::size_t>(11, std::size_t(std::max(0., a) / 5.))]++;
    }
    r.thin_share = double(thin) / double(std::max<std::size_t>(1, ma.size()));
    r.thin_share_reference = thin_;
    // shape class
    const Curvature_field cg = curvature_field(g, so_.rings);
    auto agree = [&](const std::vector<std::size_t>& vs, const std::vector<double>& ref,
                     const std::vector<double>& got, std::size_t& ok) {
      ok = 0;
      for(std::size_t v : vs)
        if(cg.valid[v] && (ref[v] > 0.) == (got[v] > 0.) && got[v] != 0.) ++ok;
    };
    std::size_t okK = 0, okH = 0;
    agree(K_salient_, curv_.K, cg.K, okK);
    agree(H_salient_, curv_.H, cg.H, okH);
    r.K_salient = K_salient_.size();
    r.H_salient = H_salient_.size();
    r.K_agreement = r.K_salient ? double(okK) / double(r.K_salient) : 1.;
    r.H_agreement = r.H_salient ? double(okH) / double(r.H_salient) : 1.;
    const std::size_t total = r.K_salient + r.H_salient;
    r.shape_agreement = total ? double(okK + okH) / double(total) : 1.;
    return r;
  }

private:
  std::vector<std::size_t> salient(const std::vector<double>& value) const
  {
    std::vector<double> a;
    for(std::size_t v = 0; v < value.size(); ++v)
      if(curv_.valid[v]) a.push_back(std::abs(value[v]));
    std::vector<std::size_t> out;
    if(a.empty()) return out;
    std::sort(a.begin(), a.end());
    auto quantile = [&](double q) { return a[std::min(a.size() - 1, std::size_t(q * double(a.size())))]; };
    const double threshold = std::max(quantile(1. - so_.top_fraction), so_.relative_floor * quantile(0.99));
    for(std::size_t v = 0; v < value.size(); ++v)
      if(curv_.valid[v] && std::abs(value[v]) >= threshold && value[v] != 0.) out.push_back(v);
    return out;
  }

  Flat_mesh m_;
  Shape_options so_;
  std::vector<Triangle_3> tris_;
  Tree tree_;
  double E_ = 1., area_ = 0., blen_ = 0., volume_ = 0., edge_cv_ = 0., thin_ = 0.;
  Curvature_field curv_;
  std::vector<std::size_t> K_salient_, H_salient_;
  std::vector<char> ref_folded_;
  std::vector<char> ref_creased_;
};

/// `name: value` lines.
inline void print(std::ostream& os, const Metrics& m)
{
  os << "vertices: " << m.vertices << "\n"
     << "faces: " << m.faces << "\n"
     << "closed: " << (m.closed ? "yes" : "no") << "\n"
     << "mean normal angle error (deg): " << m.normal_error_deg << "\n"
     << "flipped faces: " << m.flipped_faces << " (" << m.flipped_boundary_faces << " with a boundary vertex, "
     << m.flipped_creased_faces << " at creases of the reference)\n"
     << "new folds (face against its neighbours' mean normal, not so in the reference): " << m.new_folds << "\n"
     << "mean vertex-to-reference distance / E_ref: " << m.mean_distance << "\n"
     << "max vertex-to-reference distance / E_ref: " << m.max_distance << "\n"
     << "symmetric Hausdorff (vertex-sampled, AABB both ways) / E_ref: " << m.hausdorff << "\n";
  if(m.closed) os << "volume ratio: " << m.volume_ratio << "\n";
  os << "area ratio: " << m.area_ratio << "\n";
  if(!m.closed && std::isfinite(m.boundary_length_ratio))
    os << "boundary length ratio: " << m.boundary_length_ratio << "\n";
  os << "edge length CV: " << m.edge_cv << " (reference " << m.edge_cv_reference << ")\n"
     << "share of triangles with min angle < 20 deg: " << m.thin_share << " (reference "
     << m.thin_share_reference << ")\n"
     << "min angle histogram (5 deg bins):";
  for(std::size_t c : m.min_angle_histogram) os << " " << c;
  os << "\n"
     << "Gaussian curvature sign agreement: " << m.K_agreement << " at " << m.K_salient
     << " salient vertices\n"
     << "mean curvature sign agreement: " << m.H_agreement << " at " << m.H_salient
     << " salient vertices\n"
     << "shape class agreement: " << m.shape_agreement << "\n";
}

} // namespace smf_bench

#endif // SMF_BENCH_METRICS_H
