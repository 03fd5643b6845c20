// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The curvature estimate of Kostliva_curvature_traits alone, over the rings
// of a mesh's moving surface vertices: one vertex at a time
// (surface_curvature()) against batches in lanes (surface_curvatures() on a
// Ring_batch, gathers included, as the engine calls it), in the mesh's vertex
// order. CPU ns per vertex, the fastest of the repetitions, and whether the
// two agree bit for bit (the exit status fails if they do not).
// Uses the internal API, so it only builds against the headers it measures.
//
// usage: estimate_lanes --mesh SPEC [--reps N] [--out FILE.json] [--data DIR]

#include <smf_bench/args.h>
#include <smf_bench/json.h>
#include <smf_bench/mesh_io.h>
#include <smf_bench/timing.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>

using namespace smf_bench;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace SI = CGAL::Surface_mesh_fairing::internal;
typedef SMF::Kostliva_curvature_traits Traits;

namespace {

constexpr std::size_t L = Traits::surface_batch_size;

void scalar(const Traits& ct, const SI::Ring_complex& rc, std::vector<Traits::Curvature>& out)
{
  for(std::size_t i = 0; i < rc.surface_moving.size(); ++i)
  {
    const auto v = rc.surface_moving[i];
    out[i] = ct.surface_curvature(rc.x[v], rc.ring_of(v, rc.x));
  }
}

void lanes(const Traits& ct, const SI::Ring_complex& rc, std::vector<Traits::Curvature>& out)
{
  const std::size_t n = rc.surface_moving.size();
  for(std::size_t first = 0; first < n; first += L)
  {
    SMF::Ring_batch<L> batch;
    for(std::size_t i = first; i < std::min(n, first + L); ++i)
      batch.add(rc.x[rc.surface_moving[i]], rc.ring_of(rc.surface_moving[i], rc.x));
    batch.close();
    Traits::Curvature k[L];
    ct.surface_curvatures(batch, k);
    std::copy(k, k + batch.number_of_rings(), out.begin() + std::ptrdiff_t(first));
  }
}

template <typename F>
double best_cpu_ns_per_vertex(const F& f, unsigned reps, std::size_t n)
{
  f();  // warm-up
  double best = std::numeric_limits<double>::max();
  for(unsigned r = 0; r < reps; ++r)
  {
    const Stamp t0 = Stamp::now();
    f();
    best = std::min(best, Stamp::now().cpu - t0.cpu);
  }
  return best * 1e6 / double(n);  // ms to ns per vertex
}

bool same_bits(const Traits::Curvature& a, const Traits::Curvature& b)
{
  return std::memcmp(a.H.data(), b.H.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(a.w.data(), b.w.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(&a.rho, &b.rho, sizeof(double)) == 0 &&
         std::memcmp(&a.one_minus_rho, &b.one_minus_rho, sizeof(double)) == 0 && a.degenerate == b.degenerate;
}

} // namespace

int main(int argc, char* argv[])
{
  Args args(argc, argv, "estimate_lanes --mesh SPEC [--reps N] [--out FILE.json] [--data DIR]", {});
  const std::string spec = args.get("--mesh"), out = args.get("--out", "");
  const std::string data = args.get("--data", SMF_DEFAULT_MESH_DIR);
  const unsigned reps = unsigned(std::stoul(args.get("--reps", "20")));
  args.done();
  Mesh mesh = mesh_from_spec_or_exit(spec, data);
  std::vector<Mesh::Vertex_index> vertex_of;
  const SI::Ring_complex rc = SI::read_face_graph(faces(mesh), mesh, SMF::parameters::default_values(), vertex_of);
  const std::size_t n = rc.surface_moving.size();
  const Traits ct;
  std::vector<Traits::Curvature> a(n), b(n);
  const double t_scalar = best_cpu_ns_per_vertex([&] { scalar(ct, rc, a); }, reps, n);
  const double t_lanes = best_cpu_ns_per_vertex([&] { lanes(ct, rc, b); }, reps, n);
  std::size_t differing = 0;
  for(std::size_t i = 0; i < n; ++i)
    differing += !same_bits(a[i], b[i]);
  std::cout << spec << ", " << n << " moving surface vertices: one at a time " << t_scalar << " ns/V, "
            << L << " lanes " << t_lanes << " ns/V (" << t_lanes / t_scalar << "x), " << differing
            << " estimates differ\n";
  Json j;
  j.set("mesh", spec).set("vertices", n).set("lanes", L).set("scalar_ns_per_vertex", t_scalar);
  j.set("lanes_ns_per_vertex", t_lanes).set("differing", differing);
  if(!out.empty())
    j.write(out);
  return differing == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
