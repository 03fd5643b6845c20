// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The normal field of use_normal_guidance, beyond the paper: the face
// normals filtered by guided normal filtering (Zhang, Deng, Zhang, Bouaziz,
// Liu, "Guided Mesh Normal Filtering", Pacific Graphics 2015), local scheme,
// over the faces that share a vertex with each face (the face included).
// One iteration, their Eq. (3), from the normals n of the current positions:
//   N_i = normalise( sum_{j in P_i} A_j K_s(|c_i - c_j|) K_r(|g_i - g_j|) n_j ),
// K(t) = exp(-t^2 / (2 sigma^2)), sigma_s the mean distance between the
// centroids of edge-adjacent faces, sigma_r given. The guidance g_i (their
// Sec. 4.1) is the area-weighted mean normal of the most consistent patch
// P_j that holds face i: the smallest D(P) R(P), D the largest difference of
// two normals of the patch, R = max phi / (eps + sum phi) over the edges
// inside it, phi the difference of the normals of the edge's two faces.
// Beyond their paper, P_j is a candidate only if its centre face j turns
// from face i by at most a given angle: a small face beside a crease
// otherwise takes the flat patch of the other side, whose mean its own area
// hardly moves, and is folded onto that side (face i's own patch is always
// a candidate).

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_GUIDED_NORMAL_FIELD_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_GUIDED_NORMAL_FIELD_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>
#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/Sweep_executor.h>
#include <CGAL/Surface_mesh_fairing/internal/vertex_incidence.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// The faces of a triangle list around each vertex and across each edge, and
/// an orientation of each face that agrees with its neighbours' (a soup's
/// triangles need not): -1 where the triangle must be reversed. A
/// non-orientable surface keeps one seam of disagreeing neighbours.
class Face_adjacency
{
public:
  typedef Ring_complex::Index Index;
  typedef std::array<Index, 3> Triangle;
  static constexpr Index none = std::numeric_limits<Index>::max();

  Face_adjacency(const std::vector<Triangle>& triangles, std::size_t nv)
    : triangles_(triangles), fans_(triangles, nv), sign_(triangles.size(), 0)
  {
    orient();
  }

  const std::vector<Triangle>& triangles() const { return triangles_; }
  const Vertex_incidence& fans() const { return fans_; }
  /// The face across edge k, (t[k], t[k+1]), of face f, or `none` on the border
  /// (found in the fan of t[k]: a table of them would be the adjacency's largest array).
  Index across(Index f, int k) const { return face_across(f, triangles_[f][k], triangles_[f][(k + 1) % 3]); }

  /// Twice the area vector of face f at x, oriented by the adjacency (computed
  /// where it is read: a copy per face would be the filter's largest array).
  Vector_3d area_normal(const std::vector<Vector_3d>& x, Index f) const
  {
    const Triangle& t = triangles_[f];
    return sign(f) * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]);
  }

  /// Whether faces f and g share an edge.
  bool share_edge(Index f, Index g) const
  {
    const Triangle& t = triangles_[f];
    return int(has(g, t[0])) + int(has(g, t[1])) + int(has(g, t[2])) == 2;
  }

  /// Calls `g(j)` once for each face j sharing a vertex with face f, f included.
  template <typename G>
  void for_each_near(Index f, const G& g) const
  {
    const Triangle& t = triangles_[f];
    for(int k = 0; k < 3; ++k)
      for(Index i = fans_.first[t[k]]; i < fans_.first[t[k] + 1]; ++i)
      {
        const Index j = fans_.incident[i];
        // a face at several corners of f is visited at the first of them
        if((k > 0 && has(j, t[0])) || (k > 1 && has(j, t[1])))
          continue;
        g(j);
      }
  }

  /// The orientation of face f, 1 or -1.
  double sign(Index f) const { return sign_[f]; }

private:
  bool has(Index f, Index v) const
  {
    const Triangle& t = triangles_[f];
    return t[0] == v || t[1] == v || t[2] == v;
  }

  // The other face with the edge (a, b), if there is one.
  Index face_across(Index f, Index a, Index b) const
  {
    for(Index i = fans_.first[a]; i < fans_.first[a + 1]; ++i)
    {
      const Index g = fans_.incident[i];
      if(g != f && has(g, b))
        return g;
    }
    return none;
  }

  // Whether face g runs through the edge (a, b) of another face as (b, a).
  bool agrees(Index g, Index a, Index b) const
  {
    const Triangle& t = triangles_[g];
    for(int k = 0; k < 3; ++k)
      if(t[k] == b && t[(k + 1) % 3] == a)
        return true;
    return false;
  }

  // Orients each edge-connected component from its first face outwards.
  void orient()
  {
    std::vector<Index> queue;
    for(Index start = 0; start < triangles_.size(); ++start)
    {
      if(sign_[start] != 0)
        continue;
      sign_[start] = 1;
      queue.assign(1, start);
      for(std::size_t q = 0; q < queue.size(); ++q)
      {
        const Index f = queue[q];
        for(int k = 0; k < 3; ++k)
        {
          const Index g = across(f, k);
          if(g == none || sign_[g] != 0)
            continue;
          const bool same = agrees(g, triangles_[f][k], triangles_[f][(k + 1) % 3]);
          sign_[g] = std::int8_t(same ? sign_[f] : -sign_[f]);
          queue.push_back(g);
        }
      }
    }
  }

  const std::vector<Triangle>& triangles_;
  Vertex_incidence fans_;
  std::vector<std::int8_t> sign_;
};

/// A unit normal of the field, in single precision: its arrays are the
/// largest the option adds, and a normal needs no more.
typedef Eigen::Vector3f Field_normal;

/// The field's normal of each face, turned to the order of the face's corners
/// in the triangle list (zero for a face without one).
class Field_orientation
{
public:
  Field_orientation(const Face_adjacency& adjacency, const std::vector<Field_normal>& N) : adj_(adjacency), N_(N) {}

  Vector_3d operator()(Ring_complex::Index f) const { return adj_.sign(f) * N_[f].cast<double>(); }

private:
  const Face_adjacency& adj_;
  const std::vector<Field_normal>& N_;
};

/// The filtered face normals, by face of the adjacency's triangle list.
template <typename ConcurrencyTag>
class Guided_normal_field
{
  typedef Ring_complex::Index Index;

public:
  /// `cos_guidance_angle`: the cosine of the largest angle between a face and
  /// the centre face of a patch that guides it.
  Guided_normal_field(const Face_adjacency& adjacency, double sigma_r, double cos_guidance_angle)
    : adj_(adjacency), sigma_r_(sigma_r), cos_guidance_angle_(cos_guidance_angle),
      N_(adjacency.triangles().size(), Field_normal::Zero())
  {
  }

  /// One iteration of Eq. (3) from the normals of the faces at `x`; what
  /// only the iteration reads is freed before the next.
  void filter(const std::vector<Vector_3d>& x, const Sweep_executor<ConcurrencyTag>& executor)
  {
    const std::size_t nf = N_.size();
    std::vector<float> consistency(nf);
    executor.for_each(nf, [&](std::size_t f) { consistency[f] = float(patch_consistency(x, Index(f))); });
    guidance_.resize(nf);
    executor.for_each(nf, [&](std::size_t f) { guidance_[f] = guidance(x, Index(f), consistency); });
    std::vector<float>().swap(consistency);
    const double sigma_s = mean_centroid_distance(x);
    const double ks = sigma_s > 0. ? 1. / (2. * sigma_s * sigma_s) : 0., kr = 1. / (2. * sigma_r_ * sigma_r_);
    executor.for_each(nf, [&](std::size_t f) { N_[f] = filtered(x, Index(f), ks, kr); });
    std::vector<Field_normal>().swap(guidance_);
  }

  /// The filtered unit normals by face (zero for a face without area).
  const std::vector<Field_normal>& normals() const { return N_; }

private:
  Vector_3d unit_normal(const std::vector<Vector_3d>& x, Index f) const
  {
    const Vector_3d a = adj_.area_normal(x, f);
    const double l = a.norm();
    return l > 0. ? Vector_3d(a / l) : Vector_3d::Zero();
  }

  Vector_3d centroid(const std::vector<Vector_3d>& x, Index f) const
  {
    const auto& t = adj_.triangles()[f];
    return (x[t[0]] + x[t[1]] + x[t[2]]) / 3.;
  }

  // D(P_j) R(P_j) of the patch of face j.
  double patch_consistency(const std::vector<Vector_3d>& x, Index j) const
  {
    thread_local std::vector<Index> patch;
    thread_local std::vector<Vector_3d> normal;  // of the patch's faces, each normalised once
    patch.clear();
    normal.clear();
    adj_.for_each_near(j, [&](Index k) {
      patch.push_back(k);
      normal.push_back(unit_normal(x, k));
    });
    double D = 0., phi_max = 0., phi_sum = 0.;
    for(std::size_t a = 0; a < patch.size(); ++a)
    {
      const Vector_3d& n = normal[a];
      for(std::size_t b = a + 1; b < patch.size(); ++b)
      {
        D = std::max(D, (n - normal[b]).squaredNorm());
        if(adj_.share_edge(patch[a], patch[b]))  // an edge inside the patch
        {
          const double phi = (n - normal[b]).norm();
          phi_max = std::max(phi_max, phi);
          phi_sum += phi;
        }
      }
    }
    return std::sqrt(D) * phi_max / (1e-9 + phi_sum);
  }

  // g_i: the mean normal of the most consistent candidate patch holding face
  // i (the first of equal ones in the order of for_each_near).
  Field_normal guidance(const std::vector<Vector_3d>& x, Index i, const std::vector<float>& consistency) const
  {
    const Vector_3d n = unit_normal(x, i);
    Index best = i;
    adj_.for_each_near(i, [&](Index j) {
      if(consistency[j] < consistency[best] && unit_normal(x, j).dot(n) >= cos_guidance_angle_)
        best = j;
    });
    Vector_3d s = Vector_3d::Zero();
    adj_.for_each_near(best, [&](Index k) { s += adj_.area_normal(x, k); });  // A_k n_k, up to a factor 2
    const double l = s.norm();
    return (l > 0. ? Vector_3d(s / l) : unit_normal(x, i)).template cast<float>();
  }

  Field_normal filtered(const std::vector<Vector_3d>& x, Index i, double ks, double kr) const
  {
    const Vector_3d c = centroid(x, i);
    const Vector_3d g = guidance_[i].template cast<double>();
    Vector_3d s = Vector_3d::Zero();
    adj_.for_each_near(i, [&](Index j) {
      const double w = std::exp(-(c - centroid(x, j)).squaredNorm() * ks -
                                (g - guidance_[j].template cast<double>()).squaredNorm() * kr);
      s += w * adj_.area_normal(x, j);  // A_j n_j, up to a factor 2
    });
    const double l = s.norm();
    return (l > 0. ? Vector_3d(s / l) : unit_normal(x, i)).template cast<float>();
  }

  // sigma_s: the mean distance between the centroids of edge-adjacent faces.
  double mean_centroid_distance(const std::vector<Vector_3d>& x) const
  {
    double sum = 0.;
    std::size_t pairs = 0;
    for(Index f = 0; f < N_.size(); ++f)
      for(int e = 0; e < 3; ++e)
      {
        const Index g = adj_.across(f, e);
        if(g != Face_adjacency::none && g > f)
        {
          sum += (centroid(x, f) - centroid(x, g)).norm();
          ++pairs;
        }
      }
    return pairs == 0 ? 0. : sum / double(pairs);
  }

  const Face_adjacency& adj_;
  double sigma_r_;
  double cos_guidance_angle_;
  std::vector<Field_normal> N_;            // filtered unit normals
  std::vector<Field_normal> guidance_;     // g, during filter()
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_GUIDED_NORMAL_FIELD_H
