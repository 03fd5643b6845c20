// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Clocks and repeated samples of the benchmarks.
#ifndef SMF_BENCH_TIMING_H
#define SMF_BENCH_TIMING_H

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <limits>
#include <vector>

namespace smf_bench {

typedef std::chrono::steady_clock Clock;

inline double seconds_since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Wall clock and CPU time of the process (all its threads), in ms. On a
/// shared machine the CPU time of a sequential section does not grow while the
/// process is preempted; the wall time does.
struct Stamp
{
  double wall = 0., cpu = 0.;
  static Stamp now()
  {
    Stamp s;
    s.wall = std::chrono::duration<double, std::milli>(Clock::now().time_since_epoch()).count();
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    s.cpu = double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
    return s;
  }
};

inline double median(std::vector<double> v)
{
  if(v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

/// Durations (ms) of repeated runs.
struct Samples
{
  std::vector<double> wall, cpu;
  void add(double w, double c) { wall.push_back(w); cpu.push_back(c); }
  void add(const Stamp& a, const Stamp& b) { add(b.wall - a.wall, b.cpu - a.cpu); }
};

/// How many runs of a cheap pass over `work` elements one sample averages, so
/// that a sample lasts about 2 ms or more (about 4e5 element visits) and timer
/// and scheduler noise stay small.
inline unsigned batch_size(std::size_t work)
{
  return unsigned(std::max<std::size_t>(1, (400000 + work - 1) / std::max<std::size_t>(work, 1)));
}

} // namespace smf_bench

#endif // SMF_BENCH_TIMING_H
