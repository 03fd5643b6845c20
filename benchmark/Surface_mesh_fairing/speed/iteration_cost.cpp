// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Speed benchmark of fair_mesh() on one mesh, as a Markdown section: in one
// process, one iteration of the floor, of fair_mesh() (curvature and
// irregularity, timed by a visitor and as a difference of calls without one)
// and of Taubin, sequentially and (with SMF_SPEED_BENCHMARK_PARALLEL) with
// CGAL::Parallel_tag, and of CGAL's smoothers; the heap fair_mesh() holds
// while it iterates, and the process's peak RSS. run_speed_benchmark.sh runs
// it once per mesh, so that the peak RSS is that mesh's.
//
// usage: iteration_cost --mesh SPEC [--name NAME] [--reps N] [--threads N]
//                       [--smooth-shape-max-vertices N] [--data DIR]
//   SPEC: patch:N (generated N x N noisy patch), cgal:NAME (CGAL's data set), data:NAME (--data DIR), or a file.
#include <smf_bench/args.h>
#include <smf_bench/iteration_timers.h>
#include <smf_bench/markdown.h>
#include <smf_bench/mesh_io.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <malloc.h>
#include <sys/resource.h>

#include <cstdlib>
#include <iostream>

#ifndef SMF_SPEED_BENCHMARK_PARALLEL
#define SMF_SPEED_BENCHMARK_PARALLEL 0
#endif

using namespace smf_bench;
namespace SMF = CGAL::Surface_mesh_fairing;

namespace {

std::size_t heap_in_use()
{
  const struct mallinfo2 mi = mallinfo2();
  return mi.uordblks + mi.hblkhd;
}

/// The most heap fair_mesh() holds, on top of the mesh, at the end of an iteration.
struct Heap_visitor
{
  std::size_t before = heap_in_use(), most = 0;
  void after_iteration(const SMF::Iteration_report&) { most = std::max(most, heap_in_use() - before); }
};

/// The rows that exist in a sequential and a parallel version.
template <typename Tag>
void concurrent_rows(const Mesh& mesh, unsigned reps, unsigned threads, std::vector<Timed_row>& rows)
{
  rows.push_back(time_floor<Tag>(mesh, reps, threads));
  rows.push_back(time_fair_visitor<Tag>(mesh, {1, 0}, reps, threads));
  rows.push_back(time_fair_visitor<Tag>(mesh, {0, 1}, reps, threads));
  rows.push_back(time_fair_difference<Tag>(mesh, {1, 0}, reps, threads));
  rows.push_back(time_fair_difference<Tag>(mesh, {0, 1}, reps, threads));
  rows.push_back(time_taubin<Tag>(mesh, reps, threads));
}

} // namespace

int main(int argc, char* argv[])
{
  Args args(argc, argv,
            "iteration_cost --mesh SPEC [--name NAME] [--reps N] [--threads N] [--smooth-shape-max-vertices N] "
            "[--data DIR]");
  const std::string spec = args.get("--mesh");
  const std::string name = args.get("--name", spec.substr(spec.find(':') + 1));
  const unsigned reps_option = unsigned(args.get_unsigned("--reps", 0));
  const unsigned threads = unsigned(args.get_unsigned("--threads", 2));
  const std::size_t smooth_shape_max = args.get_unsigned("--smooth-shape-max-vertices", 150000);
  const std::string data = args.get("--data", SMF_DEFAULT_MESH_DIR);
  args.done();

  Mesh mesh;
  const std::string description = mesh_from_spec(spec, data, mesh);
  std::cout << "### " << name << "\n\n";
  if(description.empty())
  {
    std::cout << "Skipped: " << spec << " not found.\n\n";
    return EXIT_SUCCESS;
  }
  const std::size_t nv = num_vertices(mesh);
  const unsigned reps = reps_option ? reps_option : nv > 250000 ? 3u : 5u;
  Heap_visitor heap;
  {
    Mesh m = mesh;
    SMF::fair_mesh(m, SMF::parameters::number_of_iterations(2).minimal_average_move(0.).visitor(std::ref(heap)));
  }
  std::vector<Timed_row> rows;
  concurrent_rows<CGAL::Sequential_tag>(mesh, reps, 1, rows);
#if SMF_SPEED_BENCHMARK_PARALLEL
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    concurrent_rows<CGAL::Parallel_tag>(mesh, reps, threads, rows);
  }
#endif
  // CGAL's smoothers, one iteration each; smooth_shape at CGAL's example time step.
  for(const Peer& p : {smooth_shape_peer(1e-4, "1e-4"), tangential_relaxation_peer(), angle_smoothing_peer()})
    if(p.id != "smooth_shape" || nv <= smooth_shape_max) rows.push_back(time_peer(p, mesh, reps));
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  std::cout << description << ": " << nv << " vertices, " << num_faces(mesh) << " faces; median of " << reps
            << " repetitions. After an iteration fair_mesh() holds " << fixed(double(heap.most) / double(nv), 0)
            << " B per vertex of heap on top of the mesh (glibc's count, with a visitor); peak RSS of the process "
            << fixed(ru.ru_maxrss / 1024., 0) << " MiB.\n\n";
  md_header({"method", "threads", "ms", "ns / vertex (CPU)", "× floor"});
  double floor_ms = rows.front().ms;
  for(const Timed_row& r : rows)
  {
    if(r.method.rfind("floor", 0) == 0) floor_ms = r.ms;
    md_row({r.method, std::to_string(r.threads), fixed(r.ms, 3), fixed(1e6 * r.cpu_ms / double(nv), 1),
            fixed(r.ms / floor_ms, 1)});
  }
  std::cout << "\n";
  return EXIT_SUCCESS;
}
