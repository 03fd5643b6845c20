// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The peer smoothers fair_mesh() is compared with. Taubin and the uniform
// Laplacian are written here (umbrella.h); CGAL and OpenMesh are used as
// libraries. Every peer keeps the border vertices fixed (fair_mesh() fairs them
// as curves). quality_peers() is the list the quality benchmark runs: a new
// peer is a factory below and a line there.
#ifndef SMF_BENCH_PEERS_H
#define SMF_BENCH_PEERS_H

#include <smf_bench/umbrella.h>

#include <smf_test/meshes.h>

#include <CGAL/Polygon_mesh_processing/angle_and_area_smoothing.h>
#include <CGAL/Polygon_mesh_processing/smooth_shape.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/boost/graph/helpers.h>

#ifdef SMF_BENCH_WITH_OPENMESH
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Smoother/JacobiLaplaceSmootherT.hh>
#endif

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace smf_bench {

/// A peer: `apply(mesh, n)` runs n more iterations on `mesh`. If `restart`,
/// the method keeps state within a call (CGAL smooth_shape computes its
/// Laplacian once a call), so each count of a grid is a fresh call on the input.
struct Peer
{
  std::string name;     // what the tables show
  std::string setting;
  std::function<void(smf_test::Mesh&, unsigned int)> apply;
  bool restart = false;
};

/// Taubin lambda|mu (1995), uniform weights; one iteration = a lambda and a mu step.
inline Peer taubin_peer(double lambda = 0.5, double mu = -0.53)
{
  return {"Taubin",
          "lambda=" + std::to_string(lambda).substr(0, 4) + " mu=" + std::to_string(mu).substr(0, 5) +
              ", uniform weights",
          [lambda, mu](smf_test::Mesh& m, unsigned int n) { Umbrella_smoother<>(m, true).iterate({lambda, mu}, n); }};
}

/// Uniform (umbrella) Laplacian smoothing, x += f (mean - x).
inline Peer laplacian_peer(double factor = 0.5)
{
  return {"Laplacian", "uniform, step " + std::to_string(factor).substr(0, 4),
          [factor](smf_test::Mesh& m, unsigned int n) { Umbrella_smoother<>(m, true).iterate({factor}, n); }};
}

/// CGAL::Polygon_mesh_processing::smooth_shape with the given time (an area:
/// A = M - t L with M the lumped mass matrix), shown as `time_text`. Border
/// vertices constrained. On closed meshes without constraints CGAL rescales
/// the result to the input volume.
inline Peer smooth_shape_peer(double time, const std::string& time_text)
{
  Peer p{"CGAL smooth_shape", "time=" + time_text + ", border constrained",
         [time](smf_test::Mesh& m, unsigned int n) {
           auto vcm = m.add_property_map<smf_test::Mesh::Vertex_index, bool>("v:smf_constrained", false).first;
           for(auto v : vertices(m)) put(vcm, v, bool(CGAL::is_border(v, m)));
           CGAL::Polygon_mesh_processing::smooth_shape(
               m, time, CGAL::parameters::number_of_iterations(n).vertex_is_constrained_map(vcm));
           m.remove_property_map(vcm);
         }};
  p.restart = true;
  return p;
}

/// CGAL::Polygon_mesh_processing::tangential_relaxation (border vertices fixed, its default).
inline Peer tangential_relaxation_peer()
{
  return {"CGAL tangential_relaxation", "defaults (border fixed)",
          [](smf_test::Mesh& m, unsigned int n) {
            CGAL::Polygon_mesh_processing::tangential_relaxation(m, CGAL::parameters::number_of_iterations(n));
          }};
}

/// CGAL::Polygon_mesh_processing::angle_and_area_smoothing, angle term only. Its
/// defaults in 5.5.1: do_project = true (an AABB tree of the input per call),
/// use_safety_constraints = true in the code (the doc says false).
inline Peer angle_smoothing_peer()
{
  return {"CGAL angle_and_area_smoothing, angle only",
          "use_area_smoothing(false), other defaults (border fixed)", [](smf_test::Mesh& m, unsigned int n) {
            CGAL::Polygon_mesh_processing::angle_and_area_smoothing(
                m, CGAL::parameters::number_of_iterations(n).use_area_smoothing(false));
          }};
}

#ifdef SMF_BENCH_WITH_OPENMESH
/// OpenMesh::Smoother::JacobiLaplaceSmootherT, Tangential_and_Normal, continuity C1
/// (its C0 with uniform weights is the uniform Laplacian with step 0.5, laplacian_peer()).
inline Peer openmesh_c1_peer()
{
  typedef OpenMesh::TriMesh_ArrayKernelT<OpenMesh::DefaultTraitsDouble> OM_mesh;
  typedef OpenMesh::Smoother::JacobiLaplaceSmootherT<OM_mesh> Smoother;
  return {"OpenMesh Jacobi C1", "Tangential_and_Normal, C1", [](smf_test::Mesh& m, unsigned int n) {
            OM_mesh om;
            std::vector<OM_mesh::VertexHandle> vh;
            vh.reserve(num_vertices(m));
            for(auto v : vertices(m))
            {
              const smf_test::Point& q = m.point(v);
              vh.push_back(om.add_vertex(OM_mesh::Point(q.x(), q.y(), q.z())));
            }
            for(auto f : faces(m))
            {
              std::vector<OM_mesh::VertexHandle> fv;
              for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) fv.push_back(vh[v]);
              om.add_face(fv);
            }
            {
              Smoother smoother(om);
              smoother.initialize(Smoother::Tangential_and_Normal, Smoother::C1);
              smoother.smooth(n);
            }
            for(auto v : vertices(m))
            {
              const auto& q = om.point(vh[v]);
              m.point(v) = smf_test::Point(q[0], q[1], q[2]);
            }
          }};
}
#endif

/// The quality benchmark's peers, for a mesh of mean edge length E.
/// smooth_shape at time 0.01 E^2: on the noisy bunny 0.003-0.1 E^2 all reach
/// about the same best distance; larger steps are dominated by CGAL's volume rescaling.
inline std::vector<Peer> quality_peers(double E)
{
  std::vector<Peer> p = {taubin_peer(0.5, -0.53), laplacian_peer(0.5), smooth_shape_peer(0.01 * E * E, "0.01 E^2"),
                         tangential_relaxation_peer()};
#ifdef SMF_BENCH_WITH_OPENMESH
  p.push_back(openmesh_c1_peer());
#endif
  return p;
}

/// Runs `p` over the iteration counts of `grid` (increasing) on a copy of
/// `noisy`, continuing from one count to the next unless `p.restart`, and
/// hands `record(n, mesh)` each result.
template <typename Record>
void run_peer_grid(const Peer& p, const smf_test::Mesh& noisy, const std::vector<unsigned int>& grid, Record record)
{
  smf_test::Mesh m = noisy;
  unsigned int done = 0;
  for(unsigned int n : grid)
  {
    if(p.restart) m = noisy, done = 0;
    p.apply(m, n - done);
    done = n;
    record(n, m);
  }
}

} // namespace smf_bench

#endif // SMF_BENCH_PEERS_H
