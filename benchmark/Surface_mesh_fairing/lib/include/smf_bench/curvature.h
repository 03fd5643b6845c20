// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Discrete curvature of a Flat_mesh: angle defects (Gaussian curvature) and
// the Steiner edge formula (mean curvature), integrated over r-ring discs.
#ifndef SMF_BENCH_CURVATURE_H
#define SMF_BENCH_CURVATURE_H

#include <smf_bench/flat_mesh.h>

#include <cmath>
#include <vector>

namespace smf_bench {

/// Integrated-over-disc Gaussian and mean curvature per vertex, divided by the disc
/// area. `valid` is false where the disc touches the boundary.
struct Curvature_field
{
  std::vector<double> K, H;
  std::vector<char> valid;
};

/// 2 pi minus the angles of the faces at each vertex (the angle defect).
inline std::vector<double> angle_defects(const Flat_mesh& m)
{
  std::vector<double> defect(m.p.size(), 2. * pi);
  for(const auto& t : m.f)
    for(int k = 0; k < 3; ++k)
    {
      const Vector u = m.p[t[(k + 1) % 3]] - m.p[t[k]];
      const Vector w = m.p[t[(k + 2) % 3]] - m.p[t[k]];
      defect[t[k]] -= std::atan2(std::sqrt(CGAL::cross_product(u, w).squared_length()), u * w);
    }
  return defect;
}

inline Curvature_field curvature_field(const Flat_mesh& m, unsigned int rings)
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
    const double s = std::sqrt(CGAL::cross_product(n1, n2).squared_length());
    double beta = std::atan2(s, n1 * n2);
    // the vertex of f2 opposite e: below the plane of f1 (against its normal) is convex
    std::size_t opp = m.f[f2][0];
    for(int k = 0; k < 3; ++k)
      if(m.f[f2][k] != m.edges[e][0] && m.f[f2][k] != m.edges[e][1]) opp = m.f[f2][k];
    if((m.p[opp] - m.p[m.edges[e][0]]) * n1 > 0.) beta = -beta;
    const double c = 0.25 * m.edge_length(e) * beta;
    mean[m.edges[e][0]] += c;
    mean[m.edges[e][1]] += c;
  }
  Curvature_field cf;
  cf.K.assign(nv, 0.);
  cf.H.assign(nv, 0.);
  cf.valid.assign(nv, 0);
  std::vector<std::size_t> stamp(nv, std::size_t(-1)), disc;
  for(std::size_t v = 0; v < nv; ++v)
  {
    disc.assign(1, v);
    stamp[v] = v;
    std::size_t begin = 0;
    bool ok = !m.on_boundary[v];
    for(unsigned int r = 0; r < rings && ok; ++r)
    {
      const std::size_t end = disc.size();
      for(std::size_t i = begin; i < end; ++i)
        for(std::size_t w : m.neighbours[disc[i]])
          if(stamp[w] != v)
          {
            stamp[w] = v;
            disc.push_back(w);
            if(m.on_boundary[w]) ok = false;
          }
      begin = end;
    }
    if(!ok) continue;
    double k = 0., h = 0., a = 0.;
    for(std::size_t w : disc) { k += defect[w]; h += mean[w]; a += area[w]; }
    if(!(a > 0.)) continue;
    cf.K[v] = k / a;
    cf.H[v] = h / a;
    cf.valid[v] = 1;
  }
  return cf;
}

/// Integrated Gaussian curvature (sum of angle defects) over a set of inner vertices.
inline double total_angle_defect(const Flat_mesh& m, const std::vector<std::size_t>& vs)
{
  const std::vector<double> defect = angle_defects(m);
  double s = 0.;
  for(std::size_t v : vs) s += defect[v];
  return s;
}

} // namespace smf_bench

#endif // SMF_BENCH_CURVATURE_H
