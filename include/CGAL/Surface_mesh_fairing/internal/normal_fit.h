// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How the vertices of use_normal_guidance follow the normal field, beyond
// the paper: the vertex update of Sun, Rosin, Martin and Langbein (2007),
// which moves a vertex towards the planes of its faces that have the field's
// normals, and the tangent frame that keeps the irregularity moves (step 8)
// within those planes: on a plane a move keeps to it, on a crease (the faces
// around the vertex turn one way) to the crease, at a corner it is dropped.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_NORMAL_FIT_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_NORMAL_FIT_H

#include <CGAL/Surface_mesh_fairing/Fairing_types.h>
#include <CGAL/Surface_mesh_fairing/internal/Guided_normal_field.h>

#include <Eigen/Eigenvalues>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// Sun et al.'s update at vertex v: x_v + 1/|F_v| sum_f N_f (N_f . (c_f - x_v)),
/// the centroids c_f at x; x_v for a vertex without faces.
inline Vector_3d fitted_position(Ring_complex::Index v, const std::vector<Vector_3d>& x,
                                 const std::vector<Field_normal>& N, const Face_adjacency& adj)
{
  const Vertex_incidence& fans = adj.fans();
  const std::size_t m = fans.count(v);
  if(m == 0)
    return x[v];
  Vector_3d d = Vector_3d::Zero();
  for(Ring_complex::Index i = fans.first[v]; i < fans.first[v + 1]; ++i)
  {
    const Ring_complex::Index f = fans.incident[i];
    const auto& t = adj.triangles()[f];
    const Vector_3d c = (x[t[0]] + x[t[1]] + x[t[2]]) / 3., n = N[f].cast<double>();
    d += n * n.dot(c - x[v]);
  }
  return x[v] + d / double(m);
}

/// The directions a vertex may move in along the field: the eigen-decomposition of
/// the area-weighted mean of N_f N_f^T over its faces at x tells a plane (one large
/// eigenvalue), a crease (two) and a corner (three), by `crease_threshold` on the
/// smaller ones. By area, because a face the noise collapsed has a normal of no
/// meaning: counted as the others, it made a corner of a plane vertex, whose
/// moves are dropped, and the collapsed face stayed.
class Tangent_frame
{
public:
  enum Kind : std::uint8_t { PLANE, CREASE, CORNER };

  Tangent_frame() = default;

  Tangent_frame(Ring_complex::Index v, const std::vector<Vector_3d>& x, const std::vector<Field_normal>& N,
                const Face_adjacency& adj, double crease_threshold)
  {
    const Vertex_incidence& fans = adj.fans();
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    double area = 0.;
    for(Ring_complex::Index i = fans.first[v]; i < fans.first[v + 1]; ++i)
    {
      const Ring_complex::Index f = fans.incident[i];
      const double a = adj.area_normal(x, f).norm();
      const Vector_3d n = N[f].cast<double>();
      M += a * n * n.transpose();
      area += a;
    }
    if(!(area > 0.))
      return;  // no face with an area: a plane without a normal, every move allowed
    M /= area;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(M);  // ascending eigenvalues
    if(eigen.eigenvalues()(1) < crease_threshold)
      kind_ = PLANE, direction_ = eigen.eigenvectors().col(2).cast<float>();  // the normal
    else if(eigen.eigenvalues()(0) < crease_threshold)
      kind_ = CREASE, direction_ = eigen.eigenvectors().col(0).cast<float>();  // along the crease
    else
      kind_ = CORNER;
  }

  Kind kind() const { return kind_; }

  /// The part of the move `d` the frame allows.
  Vector_3d project(const Vector_3d& d) const
  {
    const Vector_3d direction = direction_.cast<double>();
    switch(kind_)
    {
      case PLANE: return d - direction * direction.dot(d);
      case CREASE: return direction * direction.dot(d);
      case CORNER: break;
    }
    return Vector_3d::Zero();
  }

private:
  Kind kind_ = PLANE;
  Eigen::Vector3f direction_ = Eigen::Vector3f::Zero();  // a unit vector, as the field's
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_NORMAL_FIT_H
