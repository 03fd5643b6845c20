// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Speed benchmark of fair_mesh() on one mesh: in one process it times one
// iteration of the floor, of fair_mesh() (curvature and irregularity, by a
// visitor and without one), of Taubin, sequentially and (with
// SMF_SPEED_BENCHMARK_PARALLEL) with CGAL::Parallel_tag, and of CGAL's
// smoothers; and measures the memory fair_mesh() adds to the mesh. Writes
// JSON; run_speed_benchmark.sh runs it once per mesh (so that the process's
// peak RSS is that mesh's) and speed_tables.py builds the tables.
//
// usage: iteration_cost --mesh SPEC --out FILE.json [--name NAME] [--series] [--reps N] [--large N]
//                       [--threads N] [--smooth-shape-max-vertices N] [--data DIR]
//   SPEC: patch:N (generated N x N noisy patch), cgal:NAME (CGAL's data set), data:NAME (--data DIR), or a file.
#include <smf_bench/args.h>
#include <smf_bench/heap.h>
#include <smf_bench/iteration_timers.h>
#include <smf_bench/mesh_io.h>

#include <CGAL/version.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#include <tbb/version.h>
#endif

#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>

#ifndef SMF_SPEED_BENCHMARK_PARALLEL
#define SMF_SPEED_BENCHMARK_PARALLEL 0
#endif

using namespace smf_bench;
namespace SMF = CGAL::Surface_mesh_fairing;

namespace {

/// The memory fair_mesh() adds to a mesh that exists already (see heap.h):
/// the peak over the call, and what stays allocated while it iterates.
struct Heap_visitor
{
  std::size_t before = heap::mallinfo_in_use();
  long long max_extra = 0;
  void after_iteration(const SMF::Iteration_report&)
  {
    max_extra = std::max(max_extra, (long long)heap::mallinfo_in_use() - (long long)before);
  }
};

void measure_memory(const Mesh& mesh, Json& j)
{
  {
    const std::size_t before = heap::mallinfo_in_use();
    const Mesh copy = mesh;
    j.set("mesh_bytes", double(heap::mallinfo_in_use()) - double(before));
  }
  Mesh m = mesh;
  Heap_visitor vis;
  heap::start_window();
  const SMF::Fairing_statistics stats = SMF::fair_mesh(m, SMF::parameters::number_of_iterations(2)
                                                              .fairing_schedule(SMF::Fairing_schedule{1, 1})
                                                              .minimal_average_move(0.)
                                                              .visitor(std::ref(vis)));
  j.set("heap_peak_bytes", double(heap::stop_window())).set("heap_visitor_bytes", double(vis.max_extra));
  j.set("boundary_loops", stats.number_of_boundary_loops);
}

/// The rows that exist in a sequential and a parallel version.
template <typename Tag>
void concurrent_rows(const Mesh& mesh, unsigned reps, unsigned threads, std::vector<Json>& rows, double* one_time_ms)
{
  rows.push_back(time_floor<Tag>(mesh, reps, threads).json());
  rows.push_back(time_fair_visitor<Tag>(mesh, {1, 0}, reps, threads, one_time_ms).json());
  rows.push_back(time_fair_visitor<Tag>(mesh, {0, 1}, reps, threads).json());
  rows.push_back(time_fair_difference<Tag>(mesh, {1, 0}, reps, threads).json());
  rows.push_back(time_fair_difference<Tag>(mesh, {0, 1}, reps, threads).json());
  rows.push_back(time_taubin<Tag>(mesh, reps, threads).json());
}

Json environment(unsigned threads, std::size_t large, std::size_t smooth_shape_max)
{
  Json e;
  e.set("cgal", CGAL_VERSION_STR).set("compiler", std::string("GCC ") + __VERSION__);
#ifdef NDEBUG
  e.set("ndebug", true);
#else
  e.set("ndebug", false);
#endif
#ifdef CGAL_LINKED_WITH_TBB
  e.set("tbb", std::to_string(TBB_VERSION_MAJOR) + "." + std::to_string(TBB_VERSION_MINOR));
#endif
  e.set("parallel_threads", SMF_SPEED_BENCHMARK_PARALLEL ? threads : 0u);
  e.set("large_mesh_vertices", large).set("smooth_shape_max_vertices", smooth_shape_max);
  return e.set("logical_cpus", long(sysconf(_SC_NPROCESSORS_ONLN)));
}

} // namespace

int main(int argc, char* argv[])
{
  Args args(argc, argv,
            "iteration_cost --mesh SPEC --out FILE.json [--name NAME] [--series] [--reps N] [--large N] "
            "[--threads N] [--smooth-shape-max-vertices N] [--data DIR]",
            {"--series"});
  const std::string spec = args.get("--mesh"), out = args.get("--out");
  const std::string name = args.get("--name", spec.substr(spec.find(':') + 1));
  const bool series = args.flag("--series");
  const unsigned reps_option = unsigned(args.get_unsigned("--reps", 0));
  const unsigned threads = unsigned(args.get_unsigned("--threads", 2));
  const std::size_t large = args.get_unsigned("--large", 250000);
  const std::size_t smooth_shape_max = args.get_unsigned("--smooth-shape-max-vertices", 150000);
  const std::string data = args.get("--data", SMF_DEFAULT_MESH_DIR);
  args.done();

  Json j;
  j.set("driver", "iteration_cost").set("environment", environment(threads, large, smooth_shape_max));
  Json info;
  info.set("name", name).set("series", series);
  double load = 0.;
  if(getloadavg(&load, 1) > 0) info.set("load_average", load);
  Mesh mesh;
  const Clock::time_point t0 = Clock::now();
  const std::string description = mesh_from_spec(spec, data, mesh);
  if(description.empty())
  {
    std::cout << "[" << name << "] skipped: " << spec << " not found" << std::endl;
    j.set("mesh", info.set("skipped", spec + " not found")).write(out);
    return EXIT_SUCCESS;
  }
  info.set("load_ms", 1e3 * seconds_since(t0)).set("description", description);
  const unsigned reps = reps_option ? reps_option : num_vertices(mesh) > large ? 3u : 5u;
  info.set("vertices", num_vertices(mesh)).set("faces", num_faces(mesh)).set("reps", reps);
  std::cout << "[" << name << "] " << num_vertices(mesh) << " vertices, " << reps << " repetitions" << std::endl;

  measure_memory(mesh, info);
  std::vector<Json> rows;
  double one_time_ms = 0.;
  concurrent_rows<CGAL::Sequential_tag>(mesh, reps, 1, rows, &one_time_ms);
  info.set("fair_one_time_ms", one_time_ms);
#if SMF_SPEED_BENCHMARK_PARALLEL
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    concurrent_rows<CGAL::Parallel_tag>(mesh, reps, threads, rows, nullptr);
  }
#endif
  // CGAL's smoothers, one iteration each; smooth_shape at CGAL's example time step.
  for(const Peer& p : {smooth_shape_peer(1e-4, "1e-4"), tangential_relaxation_peer(), angle_smoothing_peer()})
  {
    if(p.id == "smooth_shape" && num_vertices(mesh) > smooth_shape_max)
    {
      Timed_row r;
      r.id = p.id;
      r.method = p.name;
      r.note = "not run: V > " + std::to_string(smooth_shape_max) + " (--smooth-shape-max-vertices)";
      rows.push_back(r.json());
      continue;
    }
    std::cout << "  [" << name << "] " << p.name << std::endl;
    rows.push_back(time_peer(p, mesh, reps).json());
  }
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  info.set("peak_rss_mib", double(ru.ru_maxrss) / 1024.);
  j.set("mesh", info).set("rows", rows).write(out);
  return EXIT_SUCCESS;
}
