// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The targets of issue 11 on one mesh, in one process, in ns per vertex
// (CPU time sequentially, wall time with threads; the fastest of the
// repetitions, see iteration_ms): the floor, one
// iteration of fair_mesh() (default visitor) for the schedules {1,1}, {1,0}
// and {0,1} with and without the safety, sequential and with 2 threads, the
// one-time cost of a call and the heap it adds. It uses only the public API,
// so it also builds against an older checkout of the headers: engine_ab.sh
// builds it twice and alternates the two binaries (before / after).
//
// usage: engine_cost --mesh SPEC --out FILE.json [--reps N] [--threads N] [--data DIR] [--label TEXT]
//          [--sequential]: without the 2-thread rows
//        engine_cost --mesh SPEC --profile C,I [--iterations K]: only one call of K iterations (default 5)
//          of schedule {C,I}, sequential, for valgrind --tool=callgrind --toggle-collect='*Fairing_engine*run*'

#include <smf_bench/args.h>
#include <smf_bench/heap.h>
#include <smf_bench/iteration_timers.h>
#include <smf_bench/mesh_io.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <cstdlib>
#include <iostream>
#include <limits>
#include <type_traits>

using namespace smf_bench;
namespace SMF = CGAL::Surface_mesh_fairing;

namespace {

// One whole call of k iterations on a fresh copy, in ms (the copy not
// timed): CPU time if sequential (robust to the preemption of a shared
// machine), wall time if parallel.
template <typename Tag>
double call_ms(const Mesh& original, SMF::Fairing_schedule schedule, bool safety, unsigned k)
{
  Mesh m = original;
  const auto np = SMF::parameters::number_of_iterations(k)
                      .fairing_schedule(schedule)
                      .minimal_average_move(0.)
                      .minimal_move_decrease(0.)
                      .use_safety_constraints(safety);
  const Stamp t0 = Stamp::now();
  const SMF::Fairing_statistics s = SMF::fair_mesh<Tag>(m, np);
  const Stamp t1 = Stamp::now();
  internal::check(s.number_of_iterations == k, "fair_mesh ran every iteration");
  return std::is_same<Tag, CGAL::Sequential_tag>::value ? t1.cpu - t0.cpu : t1.wall - t0.wall;
}

// (min T(1 + K) - min T(1)) / K over reps alternating pairs, and min T(1)
// minus that, the one-time cost: the minima, as the least disturbed runs on
// a shared machine.
template <typename Tag>
std::pair<double, double> iteration_ms(const Mesh& mesh, SMF::Fairing_schedule schedule, bool safety, unsigned reps)
{
  const unsigned K = 8;
  call_ms<Tag>(mesh, schedule, safety, 1 + K);  // warm-up
  double t1 = std::numeric_limits<double>::max(), tk = t1;
  for(unsigned i = 0; i < reps; ++i)
  {
    const bool long_first = i % 2 == 1;
    const double a = call_ms<Tag>(mesh, schedule, safety, long_first ? 1 + K : 1);
    const double b = call_ms<Tag>(mesh, schedule, safety, long_first ? 1 : 1 + K);
    t1 = std::min(t1, long_first ? b : a);
    tk = std::min(tk, long_first ? a : b);
  }
  const double it = (tk - t1) / K;
  return {it, t1 - it};
}

double heap_bytes_per_vertex(const Mesh& mesh)
{
  Mesh m = mesh;
  heap::start_window();
  SMF::fair_mesh(m, SMF::parameters::number_of_iterations(2).minimal_average_move(0.));
  return double(heap::stop_window()) / double(num_vertices(mesh));
}

template <typename Tag>
void rows(const Mesh& mesh, unsigned reps, unsigned threads, Json& j)
{
  const double nv = double(num_vertices(mesh));
  const std::string tag = threads > 1 ? "_par" : "_seq";
  const Timed_row floor = time_floor<Tag>(mesh, reps, threads);
  j.set("floor" + tag, floor.best_ms * 1e6 / nv);
  const struct { const char* name; SMF::Fairing_schedule s; } cases[] = {
      {"default", {1, 1}}, {"curvature", {1, 0}}, {"irregularity", {0, 1}}};
  for(const auto& c : cases)
    for(bool safety : {true, false})
    {
      const auto t = iteration_ms<Tag>(mesh, c.s, safety, reps);
      const std::string key = std::string(c.name) + (safety ? "" : "_nosafety") + tag;
      j.set(key, t.first * 1e6 / nv);
      if(safety && c.s.irregularity_iterations == 0)
        j.set("one_time" + tag, t.second * 1e6 / nv);
    }
}

} // namespace

int main(int argc, char* argv[])
{
  Args args(argc, argv,
            "engine_cost --mesh SPEC (--out FILE.json [--reps N] [--threads N] [--label TEXT] [--sequential] | "
            "--profile C,I [--iterations K]) [--data DIR]",
            {"--sequential"});
  const std::string spec = args.get("--mesh"), profile = args.get("--profile", "");
  const std::string out = profile.empty() ? args.get("--out") : "";
  const unsigned iterations = unsigned(args.get_unsigned("--iterations", 5));
  const unsigned reps = unsigned(args.get_unsigned("--reps", 5));
  const unsigned threads = unsigned(args.get_unsigned("--threads", 2));
  const std::string data = args.get("--data", SMF_DEFAULT_MESH_DIR);
  const std::string label = args.get("--label", "");
  [[maybe_unused]] const bool sequential = args.flag("--sequential");
  args.done();
  Mesh mesh = mesh_from_spec_or_exit(spec, data);
  if(!profile.empty())
  {
    const SMF::Fairing_schedule schedule{std::stoul(profile), std::stoul(profile.substr(profile.find(',') + 1))};
    call_ms<CGAL::Sequential_tag>(mesh, schedule, true, iterations);
    return EXIT_SUCCESS;
  }
  Json j;
  j.set("label", label).set("mesh", spec).set("vertices", num_vertices(mesh));
  j.set("heap_B_per_V", heap_bytes_per_vertex(mesh));
  rows<CGAL::Sequential_tag>(mesh, reps, 1, j);
#ifdef CGAL_LINKED_WITH_TBB
  if(!sequential)
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    rows<CGAL::Parallel_tag>(mesh, reps, threads, j);
  }
#endif
  j.write(out);
  std::cout << label << " " << spec << " done" << std::endl;
  return EXIT_SUCCESS;
}
