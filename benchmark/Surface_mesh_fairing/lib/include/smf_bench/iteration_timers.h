// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The speed benchmark's measures of one iteration, as rows: the floor, the
// umbrella Taubin iteration, fair_mesh() timed by a visitor or by the
// difference of two calls, and any peer of peers.h.
#ifndef SMF_BENCH_ITERATION_TIMERS_H
#define SMF_BENCH_ITERATION_TIMERS_H

#include <smf_bench/floor.h>
#include <smf_bench/parallel.h>
#include <smf_bench/peers.h>
#include <smf_bench/timing.h>
#include <smf_bench/umbrella.h>

#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace smf_bench {

/// The time of one iteration of a method on one mesh.
struct Timed_row
{
  std::string method;
  unsigned threads = 1;
  double ms = std::numeric_limits<double>::quiet_NaN();      // median wall time
  double cpu_ms = std::numeric_limits<double>::quiet_NaN();  // median CPU time (all threads)

  void set(const Samples& s)
  {
    ms = median(s.wall);
    cpu_ms = median(s.cpu);
  }
};

namespace internal {

inline void check(bool ok, const std::string& what)
{
  if(!ok) throw std::runtime_error("check failed: " + what);
}

inline bool all_finite(const smf_test::Mesh& m)
{
  for(auto v : vertices(m))
  {
    const smf_test::Point& p = m.point(v);
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) return false;
  }
  return true;
}

inline Timed_row row(const std::string& method, unsigned threads)
{
  Timed_row r;
  r.method = method;
  r.threads = threads;
  return r;
}

/// Medians of `reps` samples of `batch` runs of `pass`, per run.
template <typename F>
Samples batched(unsigned reps, unsigned batch, const F& pass)
{
  Samples t;
  for(unsigned r = 0; r < reps; ++r)
  {
    const Stamp t0 = Stamp::now();
    for(unsigned b = 0; b < batch; ++b) pass();
    const Stamp t1 = Stamp::now();
    t.add((t1.wall - t0.wall) / batch, (t1.cpu - t0.cpu) / batch);
  }
  return t;
}

inline const char* criterion_id(const CGAL::Surface_mesh_fairing::Fairing_schedule& s)
{
  return s.curvature_iterations > 0 ? "curvature" : "irregularity";
}

/// Stamps the clock after each iteration.
struct Stamping_visitor
{
  std::vector<Stamp> stamps;
  void after_iteration(const CGAL::Surface_mesh_fairing::Iteration_report&) { stamps.push_back(Stamp::now()); }
};

} // namespace internal

template <typename ConcurrencyTag>
Timed_row time_floor(const smf_test::Mesh& m, unsigned reps, unsigned threads)
{
  Csr_mesh f = make_csr(m);
  floor_pass<ConcurrencyTag>(f);  // warm-up: first touch of y
  const unsigned batch = batch_size(f.x.size());
  Timed_row r = internal::row("floor: one uniform Laplacian pass over flat arrays", threads);
  r.set(internal::batched(reps, batch, [&] { floor_pass<ConcurrencyTag>(f); }));
  for(const auto& p : f.x) internal::check(std::isfinite(p[0] + p[1] + p[2]), "floor output finite");
  return r;
}

/// Taubin lambda = 0.5, mu = -0.53 with the umbrella steps of umbrella.h (every vertex moves, as a user's loop).
template <typename ConcurrencyTag>
Timed_row time_taubin(const smf_test::Mesh& original, unsigned reps, unsigned threads)
{
  smf_test::Mesh m = original;
  Umbrella_smoother<ConcurrencyTag> taubin(m, false);
  taubin.iterate({0.5, -0.53}, 1);                            // warm-up
  const unsigned batch = batch_size(num_vertices(m) * 8);  // ~8 floor passes per iteration
  Timed_row r = internal::row("Taubin λ/μ on Surface_mesh", threads);
  r.set(internal::batched(reps, batch, [&] { taubin.iterate({0.5, -0.53}, 1); }));
  internal::check(internal::all_finite(m), "Taubin output finite");
  return r;
}

/// fair_mesh with 1 + reps iterations of one criterion, timed by a visitor:
/// iteration k costs stamp[k] - stamp[k-1] (k >= 2), so the one-time
/// extraction (in the first stamp) and the write-back (after the last) are
/// left out. `one_time_ms`, if given, receives the rest of the call.
template <typename ConcurrencyTag>
Timed_row time_fair_visitor(const smf_test::Mesh& original,
                            const CGAL::Surface_mesh_fairing::Fairing_schedule& schedule, unsigned reps,
                            unsigned threads, double* one_time_ms = nullptr)
{
  namespace SMF = CGAL::Surface_mesh_fairing;
  smf_test::Mesh m = original;
  internal::Stamping_visitor vis;
  const unsigned k = reps + 1;
  const auto np = SMF::parameters::number_of_iterations(k)
                      .fairing_schedule(schedule)
                      .minimal_average_move(0.)
                      .visitor(std::ref(vis));
  const Stamp t0 = Stamp::now();
  const SMF::Fairing_statistics stats = SMF::fair_mesh<ConcurrencyTag>(m, np);
  const Stamp t_end = Stamp::now();
  internal::check(stats.number_of_iterations == k && vis.stamps.size() == k, "fair_mesh ran every iteration");
  internal::check(internal::all_finite(m), "fair_mesh output finite");
  Samples dt;
  for(std::size_t i = 1; i < vis.stamps.size(); ++i) dt.add(vis.stamps[i - 1], vis.stamps[i]);
  const std::string crit = internal::criterion_id(schedule);
  Timed_row r = internal::row("fair_mesh, " + crit + " iteration (timed by a visitor)", threads);
  r.set(dt);
  if(one_time_ms)
    *one_time_ms = (vis.stamps.front().wall - t0.wall) + (t_end.wall - vis.stamps.back().wall) - r.ms;
  return r;
}

/// The same cost without a visitor (Fairing_visitor_base skips the report's
/// other average): (T(1 + K iterations) - T(1 iteration)) / K of whole calls
/// on fresh copies of the mesh, median over reps pairs.
template <typename ConcurrencyTag>
Timed_row time_fair_difference(const smf_test::Mesh& original,
                               const CGAL::Surface_mesh_fairing::Fairing_schedule& schedule, unsigned reps,
                               unsigned threads)
{
  namespace SMF = CGAL::Surface_mesh_fairing;
  const unsigned K = 2 * std::max(reps, 2u);  // enough iterations to stand out of the extraction's noise
  auto run = [&](unsigned k) {
    smf_test::Mesh m = original;
    const auto np = SMF::parameters::number_of_iterations(k).fairing_schedule(schedule).minimal_average_move(0.);
    const Stamp t0 = Stamp::now();
    const SMF::Fairing_statistics stats = SMF::fair_mesh<ConcurrencyTag>(m, np);
    const Stamp t1 = Stamp::now();
    internal::check(stats.number_of_iterations == k, "fair_mesh ran every iteration");
    return std::make_pair(t1.wall - t0.wall, t1.cpu - t0.cpu);
  };
  run(1 + K);  // warm-up: the first call pays the first touch of fresh pages
  Samples d;
  for(unsigned i = 0; i < reps; ++i)
  {
    const bool long_first = i % 2 == 1;  // alternate the order of the pair
    const auto ta = run(long_first ? 1 + K : 1);
    const auto tb = run(long_first ? 1 : 1 + K);
    const auto t1 = long_first ? tb : ta;
    const auto tk = long_first ? ta : tb;
    d.add((tk.first - t1.first) / double(K), (tk.second - t1.second) / double(K));
  }
  const std::string crit = internal::criterion_id(schedule);
  Timed_row r = internal::row("fair_mesh, " + crit + " iteration (default visitor, difference of calls)", threads);
  r.set(d);
  if(!(r.ms > 0.) || !(r.cpu_ms > 0.)) r.ms = r.cpu_ms = std::numeric_limits<double>::quiet_NaN();  // below the noise
  return r;
}

/// One iteration of a peer on a fresh copy of the mesh (the copy not timed).
inline Timed_row time_peer(const Peer& p, const smf_test::Mesh& original, unsigned reps)
{
  Samples t;
  for(unsigned r = 0; r < reps; ++r)
  {
    smf_test::Mesh m = original;
    const Stamp t0 = Stamp::now();
    p.apply(m, 1);
    t.add(t0, Stamp::now());
    internal::check(internal::all_finite(m), p.name + " output finite");
  }
  Timed_row r = internal::row(p.name, 1);
  r.set(t);
  return r;
}

} // namespace smf_bench

#endif // SMF_BENCH_ITERATION_TIMERS_H
