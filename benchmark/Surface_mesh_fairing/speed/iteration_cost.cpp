// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Speed benchmark of fair_mesh() on one mesh, as a Markdown section: in one
// process, one iteration of the floor (a Jacobi uniform-Laplacian pass over
// CSR flat arrays, what no one-ring method beats), of fair_mesh() (curvature
// and irregularity, as a difference of calls) and of Taubin, sequentially and
// (with SMF_SPEED_BENCHMARK_PARALLEL) with CGAL::Parallel_tag, and of CGAL's
// smoothers; and the process's peak RSS. run_speed_benchmark.sh runs it once
// per mesh, so that the peak RSS is that mesh's.
//
// usage: iteration_cost --mesh SPEC [--name NAME] [--reps N] [--threads N]
//                       [--smooth-shape-max-vertices N] [--data DIR]
//   SPEC: patch:N (generated N x N noisy patch), cgal:NAME (CGAL's data set), data:NAME (--data DIR), or a file.
#include <smf_bench/markdown.h>
#include <smf_bench/mesh_io.h>
#include <smf_bench/peers.h>
#include <smf_bench/umbrella.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <ctime>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <stdexcept>

#ifndef SMF_SPEED_BENCHMARK_PARALLEL
#define SMF_SPEED_BENCHMARK_PARALLEL 0
#endif

using namespace smf_bench;
namespace SMF = CGAL::Surface_mesh_fairing;

namespace {

/// Wall clock and CPU time of the process (all its threads), in ms. On a
/// shared machine the CPU time of a sequential section does not grow while the
/// process is preempted; the wall time does.
struct Stamp
{
  double wall = 0., cpu = 0.;
  static Stamp now()
  {
    return {std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count(),
            1e3 * double(std::clock()) / CLOCKS_PER_SEC};
  }
};

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

/// The time of one iteration of a method: medians of the samples, in ms.
struct Row
{
  Row(std::string m, unsigned t) : method(std::move(m)), threads(t) {}
  void add(double w, double c) { wall.push_back(w), cpu.push_back(c); }

  std::string method;
  unsigned threads;
  std::vector<double> wall, cpu;
};

void check(bool ok, const std::string& what)
{
  if(!ok) throw std::runtime_error("check failed: " + what);
}

void check_finite(const Mesh& m, const std::string& what)
{
  for(auto v : vertices(m))
    check(std::isfinite(m.point(v).x() + m.point(v).y() + m.point(v).z()), what + " output finite");
}

/// `reps` samples of `batch` runs of `pass`, per run; `batch` so that a sample
/// lasts about 2 ms or more (about 4e5 element visits over `work` elements) and
/// timer and scheduler noise stay small.
template <typename F>
Row batched(const std::string& method, unsigned threads, unsigned reps, std::size_t work, const F& pass)
{
  const unsigned batch = unsigned(std::max<std::size_t>(1, (400000 + work - 1) / std::max<std::size_t>(work, 1)));
  Row row{method, threads};
  for(unsigned r = 0; r < reps; ++r)
  {
    const Stamp t0 = Stamp::now();
    for(unsigned b = 0; b < batch; ++b) pass();
    const Stamp t1 = Stamp::now();
    row.add((t1.wall - t0.wall) / batch, (t1.cpu - t0.cpu) / batch);
  }
  return row;
}

/// The floor: one Jacobi pass y = x/2 + mean(neighbours)/2 over CSR arrays, then swap.
template <typename ConcurrencyTag>
Row time_floor(const Mesh& m, unsigned reps, unsigned threads)
{
  std::vector<std::array<double, 3> > x, y;
  std::vector<std::uint32_t> begin{0}, nbr;
  for(auto v : vertices(m))
  {
    x.push_back({m.point(v).x(), m.point(v).y(), m.point(v).z()});
    if(halfedge(v, m) != Mesh::null_halfedge())
      for(auto h : CGAL::halfedges_around_target(v, m)) nbr.push_back(std::uint32_t(source(h, m)));
    begin.push_back(std::uint32_t(nbr.size()));
  }
  y = x;
  auto pass = [&] {
    const std::array<double, 3>* px = x.data();
    std::array<double, 3>* py = y.data();
    const std::uint32_t *b = begin.data(), *nb = nbr.data();
    for_each_index<ConcurrencyTag>(x.size(), [=](std::size_t v) {
      const std::uint32_t e = b[v + 1];
      double s0 = 0., s1 = 0., s2 = 0.;
      for(std::uint32_t k = b[v]; k < e; ++k) s0 += px[nb[k]][0], s1 += px[nb[k]][1], s2 += px[nb[k]][2];
      if(e == b[v]) return void(py[v] = px[v]);
      const double w = 0.5 / double(e - b[v]);
      py[v] = {0.5 * px[v][0] + w * s0, 0.5 * px[v][1] + w * s1, 0.5 * px[v][2] + w * s2};
    });
    x.swap(y);
  };
  pass();  // warm-up: first touch of y
  Row r = batched("floor: one uniform Laplacian pass over flat arrays", threads, reps, x.size(), pass);
  for(const auto& p : x) check(std::isfinite(p[0] + p[1] + p[2]), "floor output finite");
  return r;
}

/// Taubin lambda = 0.5, mu = -0.53 with the umbrella steps of umbrella.h (every vertex moves, as a user's loop).
template <typename ConcurrencyTag>
Row time_taubin(const Mesh& original, unsigned reps, unsigned threads)
{
  Mesh m = original;
  Umbrella_smoother<ConcurrencyTag> taubin(m, false);
  taubin.iterate({0.5, -0.53}, 1);  // warm-up
  // about 8 floor passes per iteration
  Row r = batched("Taubin λ/μ on Surface_mesh", threads, reps, num_vertices(m) * 8, [&] { taubin.iterate({0.5, -0.53}, 1); });
  check_finite(m, "Taubin");
  return r;
}

/// One iteration of fair_mesh() with one criterion and the default visitor:
/// (T(1 + K iterations) - T(1 iteration)) / K of whole calls on fresh copies
/// of the mesh, so that the one-time extraction and write-back cancel.
template <typename ConcurrencyTag>
Row time_fair(const Mesh& original, const SMF::Fairing_schedule& schedule, unsigned reps, unsigned threads,
              bool store = true)
{
  const unsigned K = 2 * std::max(reps, 2u);  // enough iterations to stand out of the extraction's noise
  auto run = [&](unsigned k) {
    Mesh m = original;
    const Stamp t0 = Stamp::now();
    const SMF::Fairing_statistics stats = SMF::fair_mesh<ConcurrencyTag>(
        m, SMF::parameters::number_of_iterations(k).fairing_schedule(schedule).minimal_average_move(0.)
               .store_curvature_estimates(store));
    const Stamp t1 = Stamp::now();
    check(stats.number_of_iterations == k, "fair_mesh ran every iteration");
    check_finite(m, "fair_mesh");
    return Stamp{t1.wall - t0.wall, t1.cpu - t0.cpu};
  };
  run(1 + K);  // warm-up: the first call pays the first touch of fresh pages
  Row row{std::string("fair_mesh, ") + (schedule.curvature_iterations > 0 ? "curvature" : "irregularity") +
              " iteration" + (store ? "" : ", estimates not stored"),
          threads};
  for(unsigned i = 0; i < reps; ++i)
  {
    const bool long_first = i % 2 == 1;  // alternate the order of the pair
    const Stamp a = run(long_first ? 1 + K : 1), b = run(long_first ? 1 : 1 + K);
    const Stamp& t1 = long_first ? b : a;
    const Stamp& tk = long_first ? a : b;
    row.add((tk.wall - t1.wall) / double(K), (tk.cpu - t1.cpu) / double(K));
  }
  return row;
}

/// One iteration of a peer on a fresh copy of the mesh (the copy not timed).
Row time_peer(const Peer& p, const Mesh& original, unsigned reps)
{
  Row row{p.name, 1};
  for(unsigned r = 0; r < reps; ++r)
  {
    Mesh m = original;
    const Stamp t0 = Stamp::now();
    p.apply(m, 1);
    const Stamp t1 = Stamp::now();
    row.add(t1.wall - t0.wall, t1.cpu - t0.cpu);
    check_finite(m, p.name);
  }
  return row;
}

/// The rows that exist in a sequential and a parallel version.
template <typename Tag>
void concurrent_rows(const Mesh& mesh, unsigned reps, unsigned threads, std::vector<Row>& rows)
{
  rows.push_back(time_floor<Tag>(mesh, reps, threads));
  rows.push_back(time_fair<Tag>(mesh, {1, 0}, reps, threads));
  rows.push_back(time_fair<Tag>(mesh, {1, 0}, reps, threads, false));
  rows.push_back(time_fair<Tag>(mesh, {0, 1}, reps, threads));
  rows.push_back(time_taubin<Tag>(mesh, reps, threads));
}

} // namespace

int main(int argc, char* argv[])
{
  CLI::App app("Speed of one iteration of fair_mesh() and its peers on one mesh, as Markdown");
  std::string spec, name, data = SMF_DEFAULT_MESH_DIR;
  unsigned reps = 0, threads = 2;
  std::size_t smooth_shape_max = 150000;
  app.add_option("--mesh", spec, "patch:N, cgal:NAME, data:NAME (--data DIR) or a file")->required();
  app.add_option("--name", name), app.add_option("--reps", reps), app.add_option("--threads", threads);
  app.add_option("--smooth-shape-max-vertices", smooth_shape_max), app.add_option("--data", data);
  CLI11_PARSE(app, argc, argv);
  if(name.empty()) name = spec.substr(spec.find(':') + 1);

  Mesh mesh;
  const std::string description = mesh_from_spec(spec, data, mesh);
  std::cout << "### " << name << "\n\n";
  if(description.empty())
  {
    std::cout << "Skipped: " << spec << " not found.\n\n";
    return EXIT_SUCCESS;
  }
  const std::size_t nv = num_vertices(mesh);
  if(reps == 0) reps = nv > 250000 ? 3u : 5u;
  std::vector<Row> rows;
  concurrent_rows<CGAL::Sequential_tag>(mesh, reps, 1, rows);
#if SMF_SPEED_BENCHMARK_PARALLEL
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    concurrent_rows<CGAL::Parallel_tag>(mesh, reps, threads, rows);
  }
#endif
  // CGAL's smoothers, one iteration each; smooth_shape at CGAL's example time step.
  for(const Peer& p : {smooth_shape_peer(1e-4, "1e-4"), tangential_relaxation_peer(), angle_smoothing_peer()})
    if(!p.restart || nv <= smooth_shape_max) rows.push_back(time_peer(p, mesh, reps));  // restart: smooth_shape
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  std::cout << description << ": " << nv << " vertices, " << num_faces(mesh) << " faces; median of " << reps
            << " repetitions; peak RSS of the process " << fixed(ru.ru_maxrss / 1024., 0) << " MiB.\n\n";
  md_header({"method", "threads", "ms", "ns / vertex (CPU)", "× floor"});
  double floor_ms = median(rows.front().wall);
  for(const Row& r : rows)
  {
    const double ms = median(r.wall), cpu_ms = median(r.cpu);
    if(r.method.rfind("floor", 0) == 0) floor_ms = ms;
    const bool measured = ms > 0. && cpu_ms > 0.;  // a difference of calls can fall below the noise
    md_row({r.method, std::to_string(r.threads), measured ? fixed(ms, 3) : "—",
            measured ? fixed(1e6 * cpu_ms / double(nv), 1) : "—", measured ? fixed(ms / floor_ms, 1) : "—"});
  }
  std::cout << "\n";
  return EXIT_SUCCESS;
}
