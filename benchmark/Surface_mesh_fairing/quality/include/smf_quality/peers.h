// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The peer smoothers the fairing is compared with. Taubin and the uniform
// Laplacian are written here; CGAL and OpenMesh are used as libraries.
// Every peer keeps the boundary vertices fixed (fair_mesh() fairs them as curves).
#ifndef SMF_QUALITY_PEERS_H
#define SMF_QUALITY_PEERS_H

#include <smf_quality/metrics.h>

#include <CGAL/Polygon_mesh_processing/smooth_shape.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#ifdef SMF_QUALITY_WITH_OPENMESH
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Smoother/JacobiLaplaceSmootherT.hh>
#endif

#include <functional>
#include <string>
#include <vector>

namespace smf_quality {

typedef CGAL::Surface_mesh<Point> Mesh;

/// A peer: `apply(mesh, n)` runs n more iterations on `mesh`. If `restart`,
/// the method keeps state within a call (CGAL smooth_shape computes its
/// Laplacian once a call), so each count of the grid is a fresh call on the input.
struct Peer
{
  std::string name;
  std::string setting;
  std::function<void(Mesh&, unsigned int)> apply;
  bool restart = false;
};

namespace internal {

inline std::vector<std::vector<std::uint32_t> > adjacency(const Mesh& m, std::vector<char>& fixed)
{
  std::vector<std::vector<std::uint32_t> > nb(num_vertices(m));
  fixed.assign(num_vertices(m), 0);
  for(auto v : vertices(m))
  {
    fixed[v] = CGAL::is_border(v, m) ? 1 : 0;
    for(auto w : CGAL::vertices_around_target(halfedge(v, m), m)) nb[v].push_back(std::uint32_t(w));
  }
  return nb;
}

// One Jacobi step x <- x + f (mean of neighbours - x), boundary fixed.
inline void umbrella_step(std::vector<Point>& x, const std::vector<std::vector<std::uint32_t> >& nb,
                          const std::vector<char>& fixed, double factor)
{
  std::vector<Point> y = x;
  for(std::size_t v = 0; v < x.size(); ++v)
  {
    if(fixed[v] || nb[v].empty()) continue;
    double s[3] = {0., 0., 0.};
    for(std::uint32_t w : nb[v]) { s[0] += x[w].x(); s[1] += x[w].y(); s[2] += x[w].z(); }
    const double n = double(nb[v].size());
    y[v] = Point(x[v].x() + factor * (s[0] / n - x[v].x()), x[v].y() + factor * (s[1] / n - x[v].y()),
                 x[v].z() + factor * (s[2] / n - x[v].z()));
  }
  x.swap(y);
}

inline void umbrella(Mesh& m, unsigned int n, const std::vector<double>& factors)
{
  std::vector<char> fixed;
  const auto nb = adjacency(m, fixed);
  std::vector<Point> x(num_vertices(m));
  for(auto v : vertices(m)) x[v] = m.point(v);
  for(unsigned int i = 0; i < n; ++i)
    for(double f : factors) umbrella_step(x, nb, fixed, f);
  for(auto v : vertices(m)) m.point(v) = x[v];
}

} // namespace internal

/// Taubin lambda|mu (1995), uniform weights; one iteration = a lambda and a mu step.
inline Peer taubin_peer(double lambda = 0.5, double mu = -0.53)
{
  Peer p;
  p.name = "Taubin";
  p.setting = "lambda=" + std::to_string(lambda).substr(0, 4) + " mu=" + std::to_string(mu).substr(0, 5) +
              ", uniform weights";
  p.apply = [lambda, mu](Mesh& m, unsigned int n) { internal::umbrella(m, n, {lambda, mu}); };
  return p;
}

/// Uniform (umbrella) Laplacian smoothing, x += f (mean - x).
inline Peer laplacian_peer(double factor = 0.5)
{
  Peer p;
  p.name = "Laplacian";
  p.setting = "uniform, step " + std::to_string(factor).substr(0, 4);
  p.apply = [factor](Mesh& m, unsigned int n) { internal::umbrella(m, n, {factor}); };
  return p;
}

/// CGAL::Polygon_mesh_processing::smooth_shape, time = time_factor * E_avg^2 (time is
/// an area: A = M - t L with M the lumped mass matrix). Border vertices constrained.
/// On closed meshes without constraints CGAL rescales the result to the input volume.
inline Peer smooth_shape_peer(double time_factor, double E_avg)
{
  Peer p;
  p.name = "CGAL smooth_shape";
  p.setting = "time=" + std::to_string(time_factor).substr(0, 4) + " E^2, border constrained";
  p.restart = true;
  const double time = time_factor * E_avg * E_avg;
  p.apply = [time](Mesh& m, unsigned int n) {
    auto vcm = m.add_property_map<Mesh::Vertex_index, bool>("v:smf_constrained", false).first;
    for(auto v : vertices(m)) put(vcm, v, bool(CGAL::is_border(v, m)));
    CGAL::Polygon_mesh_processing::smooth_shape(
        m, time, CGAL::parameters::number_of_iterations(n).vertex_is_constrained_map(vcm));
    m.remove_property_map(vcm);
  };
  return p;
}

/// CGAL::Polygon_mesh_processing::tangential_relaxation (border vertices fixed, its default).
inline Peer tangential_relaxation_peer()
{
  Peer p;
  p.name = "CGAL tangential_relaxation";
  p.setting = "defaults (border fixed)";
  p.apply = [](Mesh& m, unsigned int n) {
    CGAL::Polygon_mesh_processing::tangential_relaxation(m, CGAL::parameters::number_of_iterations(n));
  };
  return p;
}

#ifdef SMF_QUALITY_WITH_OPENMESH
typedef OpenMesh::TriMesh_ArrayKernelT<OpenMesh::DefaultTraitsDouble> OM_mesh;

/// OpenMesh::Smoother::JacobiLaplaceSmootherT, Tangential_and_Normal, continuity C0 or C1
/// (C0 with uniform weights is the uniform Laplacian with step 0.5).
inline Peer openmesh_peer(bool c1)
{
  Peer p;
  p.name = c1 ? "OpenMesh Jacobi C1" : "OpenMesh Jacobi C0";
  p.setting = std::string("Tangential_and_Normal, ") + (c1 ? "C1" : "C0");
  p.apply = [c1](Mesh& m, unsigned int n) {
    OM_mesh om;
    std::vector<OM_mesh::VertexHandle> vh;
    vh.reserve(num_vertices(m));
    for(auto v : vertices(m))
    {
      const Point& q = m.point(v);
      vh.push_back(om.add_vertex(OM_mesh::Point(q.x(), q.y(), q.z())));
    }
    for(auto f : faces(m))
    {
      std::vector<OM_mesh::VertexHandle> fv;
      for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) fv.push_back(vh[v]);
      om.add_face(fv);
    }
    {
      OpenMesh::Smoother::JacobiLaplaceSmootherT<OM_mesh> smoother(om);
      typedef OpenMesh::Smoother::JacobiLaplaceSmootherT<OM_mesh> S;
      smoother.initialize(S::Tangential_and_Normal, c1 ? S::C1 : S::C0);
      smoother.smooth(n);
    }
    for(auto v : vertices(m))
    {
      const auto& q = om.point(vh[v]);
      m.point(v) = Point(q[0], q[1], q[2]);
    }
  };
  return p;
}
#endif

} // namespace smf_quality

#endif // SMF_QUALITY_PEERS_H
