// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Speed benchmark of fair_mesh() (issue 3). In one process and on the same
// mesh it times one iteration of:
//   - fair_mesh(): one curvature and one irregularity iteration;
//   - "the floor": a uniform Laplacian pass over CSR flat arrays (read every
//     1-ring neighbour, write one position): what no one-ring method beats;
//   - Taubin lambda/mu on the CGAL Surface_mesh and its property maps;
//   - CGAL PMP smooth_shape, tangential_relaxation, angle_and_area_smoothing.
// It writes a Markdown table, a CSV and a gnuplot PNG, and prints the table.
//
// Usage: fairing_speed_benchmark [--out DIR] [--quick] [options], see --help.
//
// Each mesh runs in a forked child process, so that its peak RSS
// (ru_maxrss from wait4) belongs to that mesh alone.

#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <CGAL/Polygon_mesh_processing/angle_and_area_smoothing.h>
#include <CGAL/Polygon_mesh_processing/smooth_shape.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/tags.h>
#include <CGAL/version.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/version.h>
#endif

#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <new>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

// ---------------------------------------------------------------------------
// Concurrency switch: with -DSMF_SPEED_BENCHMARK_PARALLEL=ON (the default
// when TBB is found) every mesh also gets the CGAL::Parallel_tag rows (floor,
// Taubin, fair_mesh) with --threads threads (default 2).
#ifndef SMF_SPEED_BENCHMARK_PARALLEL
#define SMF_SPEED_BENCHMARK_PARALLEL 0
#endif
#if SMF_SPEED_BENCHMARK_PARALLEL && !defined(CGAL_LINKED_WITH_TBB)
#error "SMF_SPEED_BENCHMARK_PARALLEL needs TBB (CGAL::TBB_support)"
#endif

#ifndef SMF_SHARED_MESH_DIR
#define SMF_SHARED_MESH_DIR "../shared/data/meshes"
#endif

namespace SMF = CGAL::Surface_mesh_fairing;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace fs = std::filesystem;

typedef smf_test::K K;
typedef smf_test::Mesh Mesh;
typedef smf_test::Point Point;
typedef smf_test::Vector Vector;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
typedef std::chrono::steady_clock Clock;

// ---------------------------------------------------------------------------
// Heap accounting. Two independent measures of the memory fair_mesh() adds:
//  (a) mallinfo2() (bytes in use in all malloc arenas + mmapped chunks), read
//      right before the call and inside the visitor after each iteration;
//  (b) the peak of the live bytes allocated through operator new during the
//      whole call (replaced operator new/delete below, counting only while
//      g_heap_tracking is on), which also sees the transients of the one-time
//      extraction that are freed before the first iteration.
// The mesh exists before the call, so neither counts it.

namespace heap {
std::atomic<bool> tracking{false};
std::atomic<long long> live{0};
std::atomic<long long> peak{0};

inline void on_alloc(void* p)
{
  if(p == nullptr || !tracking.load(std::memory_order_relaxed))
    return;
  const long long now = live.fetch_add(static_cast<long long>(malloc_usable_size(p)),
                                       std::memory_order_relaxed)
                      + static_cast<long long>(malloc_usable_size(p));
  long long pk = peak.load(std::memory_order_relaxed);
  while(now > pk && !peak.compare_exchange_weak(pk, now, std::memory_order_relaxed)) {}
}

inline void on_free(void* p)
{
  if(p != nullptr && tracking.load(std::memory_order_relaxed))
    live.fetch_sub(static_cast<long long>(malloc_usable_size(p)), std::memory_order_relaxed);
}

/// Starts a window: the peak is measured relative to the live bytes now.
inline void start_window()
{
  live.store(0);
  peak.store(0);
  tracking.store(true);
}

/// Ends the window and returns the peak of (live bytes - live bytes at start).
inline long long stop_window()
{
  tracking.store(false);
  return peak.load();
}

/// Bytes in use according to glibc (all arenas, plus mmapped chunks).
inline std::size_t mallinfo_in_use()
{
  const struct mallinfo2 mi = mallinfo2();
  return mi.uordblks + mi.hblkhd;
}

inline void* allocate(std::size_t n)
{
  void* p = std::malloc(n == 0 ? 1 : n);
  if(p == nullptr)
    throw std::bad_alloc();
  on_alloc(p);
  return p;
}

inline void* allocate_aligned(std::size_t n, std::size_t a)
{
  void* p = nullptr;
  if(posix_memalign(&p, std::max(a, sizeof(void*)), n == 0 ? 1 : n) != 0)
    throw std::bad_alloc();
  on_alloc(p);
  return p;
}

inline void release(void* p) noexcept
{
  on_free(p);
  std::free(p);
}
} // namespace heap

void* operator new(std::size_t n) { return heap::allocate(n); }
void* operator new[](std::size_t n) { return heap::allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept
{
  try { return heap::allocate(n); } catch(...) { return nullptr; }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept
{
  try { return heap::allocate(n); } catch(...) { return nullptr; }
}
void* operator new(std::size_t n, std::align_val_t a) { return heap::allocate_aligned(n, std::size_t(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return heap::allocate_aligned(n, std::size_t(a)); }
void operator delete(void* p) noexcept { heap::release(p); }
void operator delete[](void* p) noexcept { heap::release(p); }
void operator delete(void* p, std::size_t) noexcept { heap::release(p); }
void operator delete[](void* p, std::size_t) noexcept { heap::release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { heap::release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { heap::release(p); }
void operator delete(void* p, std::align_val_t) noexcept { heap::release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { heap::release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { heap::release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { heap::release(p); }

// ---------------------------------------------------------------------------
// Small helpers

namespace {

double ms_since(Clock::time_point t0)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// Wall clock and CPU time of the process (all its threads), in ms. On a
/// shared machine the CPU time of a sequential section does not grow when the
/// process is preempted, the wall time does.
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

/// Durations (ms) of repeated runs.
struct Samples
{
  std::vector<double> wall, cpu;
  void add(const Stamp& a, const Stamp& b) { wall.push_back(b.wall - a.wall); cpu.push_back(b.cpu - a.cpu); }
  void add(double w, double c) { wall.push_back(w); cpu.push_back(c); }
};

double median(std::vector<double> v)
{
  if(v.empty())
    return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

/// Few significant digits, no exponent.
std::string fmt(double x, int significant = 3)
{
  if(!std::isfinite(x))
    return "—";
  std::ostringstream os;
  const double a = std::abs(x);
  int decimals = 0;
  if(a > 0.)
    decimals = std::max(0, significant - 1 - int(std::floor(std::log10(a))));
  os << std::fixed << std::setprecision(std::min(decimals, 6)) << x;
  return os.str();
}

std::string with_thousands(std::size_t n)
{
  std::string s = std::to_string(n);
  for(int i = int(s.size()) - 3; i > 0; i -= 3)
    s.insert(std::size_t(i), ",");
  return s;
}

void check(bool ok, const std::string& what)
{
  if(!ok)
    throw std::runtime_error("check failed: " + what);
}

bool all_finite(const Mesh& m)
{
  for(vertex_descriptor v : vertices(m))
  {
    const Point& p = m.point(v);
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      return false;
  }
  return true;
}

template <typename Tag>
const char* tag_name()
{
  return std::is_same<Tag, CGAL::Parallel_tag>::value ? "par" : "seq";
}

/// Calls f(i) for i in [0, n), in parallel with CGAL::Parallel_tag.
template <typename ConcurrencyTag, typename F>
void for_each_index(std::size_t n, const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 2048),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for(std::size_t i = r.begin(); i != r.end(); ++i)
                          f(i);
                      });
    return;
  }
#endif
  for(std::size_t i = 0; i < n; ++i)
    f(i);
}

} // namespace

// ---------------------------------------------------------------------------
// Options

struct Options
{
  fs::path out_dir = "speed_results";
  bool quick = false;
  unsigned reps = 0;  // 0: 5, or 3 above large_mesh_vertices; 1 in --quick
  std::size_t large_mesh_vertices = 250000;
  std::size_t smooth_shape_max_vertices = 150000;
  std::size_t max_vertices = std::numeric_limits<std::size_t>::max();
  std::string data_dir = SMF_SHARED_MESH_DIR;
  unsigned threads = 2;
  bool fork_per_mesh = true;
};

void print_usage(std::ostream& os)
{
  os << "Usage: fairing_speed_benchmark [OUT_DIR] [options]\n"
        "  --out DIR                    output directory (default ./speed_results)\n"
        "  --quick                      small meshes only, 1 repetition (smoke test)\n"
        "  --reps N                     repetitions per timing (default 5; 3 above --large)\n"
        "  --large N                    vertex count from which fewer repetitions are used (250000)\n"
        "  --smooth-shape-max-vertices N  run PMP::smooth_shape only up to N vertices (150000)\n"
        "  --max-vertices N             skip meshes with more than N vertices\n"
        "  --data-dir DIR               folder of horse/igea (default " SMF_SHARED_MESH_DIR ")\n"
        "  --threads N                  threads of the parallel rows (when enabled; 2)\n"
        "  --no-fork                    run every mesh in this process (peak RSS is then cumulative)\n";
}

Options parse_options(int argc, char* argv[])
{
  Options o;
  auto value = [&](int& i) -> std::string {
    if(i + 1 >= argc)
      throw std::runtime_error(std::string("missing value after ") + argv[i]);
    return argv[++i];
  };
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--help" || a == "-h") { print_usage(std::cout); std::exit(EXIT_SUCCESS); }
    else if(a == "--out") o.out_dir = value(i);
    else if(a == "--quick") o.quick = true;
    else if(a == "--reps") o.reps = unsigned(std::stoul(value(i)));
    else if(a == "--large") o.large_mesh_vertices = std::stoul(value(i));
    else if(a == "--smooth-shape-max-vertices") o.smooth_shape_max_vertices = std::stoul(value(i));
    else if(a == "--max-vertices") o.max_vertices = std::stoul(value(i));
    else if(a == "--data-dir") o.data_dir = value(i);
    else if(a == "--threads") o.threads = unsigned(std::stoul(value(i)));
    else if(a == "--no-fork") o.fork_per_mesh = false;
    else if(!a.empty() && a[0] != '-') o.out_dir = a;
    else throw std::runtime_error("unknown option " + a);
  }
  return o;
}

// ---------------------------------------------------------------------------
// Meshes

/// The ~860k-vertex / 1.7M-triangle mesh of the 70 ms target.
const std::string target_mesh_name = "patch_927_1.7M";

struct Mesh_case
{
  std::string name;
  std::string description;
  bool in_series = false;        // a point of the size series (plotted as a line)
  std::size_t expected_vertices = 0;
  std::function<Mesh()> make;
};

/// The open grid patch of smf_test::make_patch (n x n quads over [-1,1]^2,
/// (n+1)^2 vertices, 2n^2 triangles) lifted by a smooth bump, with Gaussian
/// noise of 0.1 mean edge length on every coordinate (fixed seed).
Mesh make_noisy_patch(std::size_t n)
{
  const double pi = std::acos(-1.);
  Mesh m = smf_test::make_patch(n, [pi](double x, double y) { return 0.25 * std::sin(pi * x) * std::sin(pi * y); });
  smf_test::add_noise(m, 0.1 * smf_test::mean_edge_length(m), 12345u);
  return m;
}

Mesh read_mesh(const std::string& file)
{
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(file, m) || !CGAL::is_triangle_mesh(m) || num_vertices(m) == 0)
    throw std::runtime_error("cannot read a triangle mesh from " + file);
  return m;
}

bool file_exists(const std::string& f)
{
  std::ifstream in(f);
  return bool(in);
}

std::vector<Mesh_case> mesh_cases(const Options& o, std::vector<std::string>& skipped)
{
  std::vector<Mesh_case> cases;
  auto patch_case = [](std::size_t n, bool series, const std::string& name) {
    Mesh_case c;
    c.name = name;
    c.description = "generated open grid patch " + std::to_string(n) + "x" + std::to_string(n)
                  + " (bump + noise 0.1 mean edge)";
    c.in_series = series;
    c.expected_vertices = (n + 1) * (n + 1);
    c.make = [n] { return make_noisy_patch(n); };
    return c;
  };
  // Size series, 10k -> 1M vertices (quick: 2.5k and 10k).
  const std::vector<std::size_t> series_n = o.quick ? std::vector<std::size_t>{49, 99}
                                                    : std::vector<std::size_t>{99, 172, 315, 547, 707, 999};
  for(std::size_t n : series_n)
    cases.push_back(patch_case(n, true, "patch_" + std::to_string(n)));

  const std::string bunny = CGAL::data_file_path("meshes/bunny00.off");
  if(file_exists(bunny))
  {
    Mesh_case c;
    c.name = "bunny00";
    c.description = "CGAL data meshes/bunny00.off (closed)";
    c.expected_vertices = 37706;
    c.make = [bunny] { return read_mesh(bunny); };
    cases.push_back(c);
  }
  else
    skipped.push_back("bunny00 (" + bunny + " not found)");

  if(!o.quick)
  {
    for(const auto& f : {std::make_pair("horse_cyberware", std::size_t(48485)),
                         std::make_pair("igea_cyberware", std::size_t(134345))})
    {
      const std::string file = o.data_dir + "/" + f.first + ".off";
      if(!file_exists(file))
      {
        skipped.push_back(std::string(f.first) + " (" + file + " not found)");
        continue;
      }
      Mesh_case c;
      c.name = f.first;
      c.description = std::string("real scan ") + f.first + ".off (closed; shared/data/README.md)";
      c.expected_vertices = f.second;
      c.make = [file] { return read_mesh(file); };
      cases.push_back(c);
    }
    cases.push_back(patch_case(927, false, target_mesh_name));
    cases.back().description += ", the 1.7M-triangle mesh";
  }

  std::vector<Mesh_case> kept;
  for(const Mesh_case& c : cases)
    if(c.expected_vertices <= o.max_vertices)
      kept.push_back(c);
    else
      skipped.push_back(c.name + " (more than --max-vertices)");
  return kept;
}

// ---------------------------------------------------------------------------
// Results

struct Method_row
{
  std::string id;       // short key (CSV, plot)
  std::string method;   // what the table shows
  std::string tag = "seq";
  unsigned threads = 1;
  unsigned reps = 0;
  double ms = std::numeric_limits<double>::quiet_NaN();      // median wall time
  double cpu_ms = std::numeric_limits<double>::quiet_NaN();  // median CPU time (all threads)
  double best_ms = std::numeric_limits<double>::quiet_NaN(); // fastest wall time
  std::string note;

  void set(const Samples& s)
  {
    ms = median(s.wall);
    cpu_ms = median(s.cpu);
    if(!s.wall.empty())
      best_ms = *std::min_element(s.wall.begin(), s.wall.end());
  }
};

struct Case_result
{
  std::string name, description;
  bool in_series = false;
  std::size_t V = 0, F = 0, boundary_loops = 0;
  unsigned reps = 0;
  double fair_setup_ms = std::numeric_limits<double>::quiet_NaN();
  double heap_peak_bytes = std::numeric_limits<double>::quiet_NaN();     // operator new peak over the call
  double heap_visitor_bytes = std::numeric_limits<double>::quiet_NaN();  // mallinfo2 in the visitor
  double mesh_bytes = std::numeric_limits<double>::quiet_NaN();
  double peak_rss_mib = std::numeric_limits<double>::quiet_NaN();
  double load_ms = std::numeric_limits<double>::quiet_NaN();
  double load_average = std::numeric_limits<double>::quiet_NaN();  // 1 min, when the mesh started
  std::vector<Method_row> rows;

  const Method_row* find(const std::string& id, const std::string& tag = "seq") const
  {
    for(const Method_row& r : rows)
      if(r.id == id && r.tag == tag && std::isfinite(r.ms))
        return &r;
    return nullptr;
  }

  /// The row a ratio refers to: same concurrency if there is one (a parallel
  /// row is compared with the parallel floor), else sequential.
  const Method_row* reference(const std::string& id, const std::string& tag) const
  {
    const Method_row* r = find(id, tag);
    return r != nullptr ? r : find(id, "seq");
  }
};

// One line per field, tab-separated, for the pipe from the child.
std::string serialize(const Case_result& c)
{
  std::ostringstream os;
  os.precision(17);
  os << "name\t" << c.name << "\n"
     << "description\t" << c.description << "\n"
     << "in_series\t" << c.in_series << "\n"
     << "V\t" << c.V << "\nF\t" << c.F << "\nboundary_loops\t" << c.boundary_loops << "\n"
     << "reps\t" << c.reps << "\n"
     << "fair_setup_ms\t" << c.fair_setup_ms << "\n"
     << "heap_peak_bytes\t" << c.heap_peak_bytes << "\n"
     << "heap_visitor_bytes\t" << c.heap_visitor_bytes << "\n"
     << "mesh_bytes\t" << c.mesh_bytes << "\n"
     << "load_ms\t" << c.load_ms << "\n"
     << "load_average\t" << c.load_average << "\n";
  for(const Method_row& r : c.rows)
    os << "row\t" << r.id << "\t" << r.method << "\t" << r.tag << "\t" << r.threads << "\t" << r.reps
       << "\t" << r.ms << "\t" << r.cpu_ms << "\t" << r.best_ms << "\t" << r.note << "\n";
  return os.str();
}

double to_double(const std::string& s)
{
  if(s == "nan" || s == "-nan")
    return std::numeric_limits<double>::quiet_NaN();
  return std::stod(s);
}

Case_result deserialize(const std::string& text)
{
  Case_result c;
  std::istringstream in(text);
  std::string line;
  while(std::getline(in, line))
  {
    std::vector<std::string> f;
    std::istringstream ls(line);
    std::string field;
    while(std::getline(ls, field, '\t'))
      f.push_back(field);
    if(f.empty())
      continue;
    const std::string& k = f[0];
    const std::string v = f.size() > 1 ? f[1] : "";
    if(k == "name") c.name = v;
    else if(k == "description") c.description = v;
    else if(k == "in_series") c.in_series = v == "1";
    else if(k == "V") c.V = std::stoul(v);
    else if(k == "F") c.F = std::stoul(v);
    else if(k == "boundary_loops") c.boundary_loops = std::stoul(v);
    else if(k == "reps") c.reps = unsigned(std::stoul(v));
    else if(k == "fair_setup_ms") c.fair_setup_ms = to_double(v);
    else if(k == "heap_peak_bytes") c.heap_peak_bytes = to_double(v);
    else if(k == "heap_visitor_bytes") c.heap_visitor_bytes = to_double(v);
    else if(k == "mesh_bytes") c.mesh_bytes = to_double(v);
    else if(k == "load_ms") c.load_ms = to_double(v);
    else if(k == "load_average") c.load_average = to_double(v);
    else if(k == "row" && f.size() >= 9)
    {
      Method_row r;
      r.id = f[1];
      r.method = f[2];
      r.tag = f[3];
      r.threads = unsigned(std::stoul(f[4]));
      r.reps = unsigned(std::stoul(f[5]));
      r.ms = to_double(f[6]);
      r.cpu_ms = to_double(f[7]);
      r.best_ms = to_double(f[8]);
      r.note = f.size() > 9 ? f[9] : "";
      c.rows.push_back(r);
    }
  }
  return c;
}

// ---------------------------------------------------------------------------
// The floor: uniform Laplacian over CSR flat arrays.

/// Cheap passes are repeated within one sample so that a sample lasts about
/// 2 ms or more (about 4e5 vertex visits): timer and scheduler noise stay small.
unsigned passes_per_sample(std::size_t work)
{
  return unsigned(std::max<std::size_t>(1, (400000 + work - 1) / std::max<std::size_t>(work, 1)));
}

struct Flat_mesh
{
  std::vector<std::array<double, 3>> x, y;
  std::vector<std::uint32_t> begin;  // size nv+1
  std::vector<std::uint32_t> nbr;    // 1-ring neighbours (any order)
};

Flat_mesh make_flat(const Mesh& m)
{
  Flat_mesh f;
  const auto vim = get(CGAL::vertex_index, m);
  f.x.reserve(num_vertices(m));
  f.begin.reserve(num_vertices(m) + 1);
  f.begin.push_back(0);
  for(vertex_descriptor v : vertices(m))
  {
    const Point& p = m.point(v);
    f.x.push_back({p.x(), p.y(), p.z()});
    if(halfedge(v, m) != boost::graph_traits<Mesh>::null_halfedge())
      for(auto h : CGAL::halfedges_around_target(v, m))
        f.nbr.push_back(std::uint32_t(get(vim, source(h, m))));
    f.begin.push_back(std::uint32_t(f.nbr.size()));
  }
  f.y = f.x;
  return f;
}

/// One Jacobi pass y = x + 0.5 (mean of neighbours - x), then swap.
template <typename ConcurrencyTag>
void floor_pass(Flat_mesh& f)
{
  const std::array<double, 3>* x = f.x.data();
  std::array<double, 3>* y = f.y.data();
  const std::uint32_t* b = f.begin.data();
  const std::uint32_t* nb = f.nbr.data();
  for_each_index<ConcurrencyTag>(f.x.size(), [=](std::size_t v) {
    const std::uint32_t e = b[v + 1];
    double s0 = 0., s1 = 0., s2 = 0.;
    for(std::uint32_t k = b[v]; k < e; ++k)
    {
      const std::array<double, 3>& q = x[nb[k]];
      s0 += q[0];
      s1 += q[1];
      s2 += q[2];
    }
    const std::uint32_t n = e - b[v];
    if(n == 0) { y[v] = x[v]; return; }
    const double w = 0.5 / double(n);
    y[v] = {0.5 * x[v][0] + w * s0, 0.5 * x[v][1] + w * s1, 0.5 * x[v][2] + w * s2};
  });
  f.x.swap(f.y);
}

template <typename ConcurrencyTag>
Method_row time_floor(const Mesh& m, unsigned reps, unsigned threads)
{
  Flat_mesh f = make_flat(m);
  floor_pass<ConcurrencyTag>(f);  // warm-up: first touch of y
  const unsigned batch = passes_per_sample(f.x.size());
  Samples t;
  for(unsigned r = 0; r < reps; ++r)
  {
    const Stamp t0 = Stamp::now();
    for(unsigned b = 0; b < batch; ++b)
      floor_pass<ConcurrencyTag>(f);
    const Stamp t1 = Stamp::now();
    t.add((t1.wall - t0.wall) / batch, (t1.cpu - t0.cpu) / batch);
  }
  for(const auto& p : f.x)
    check(std::isfinite(p[0] + p[1] + p[2]), "floor output finite");
  Method_row row;
  row.id = "floor";
  row.method = "floor: uniform Laplacian, CSR flat arrays";
  row.tag = tag_name<ConcurrencyTag>();
  row.threads = threads;
  row.reps = reps;
  row.set(t);
  row.note = "1 Jacobi pass, all vertices; CSR build not timed; warm-up pass first"
           + std::string(batch > 1 ? "; each sample averages " + std::to_string(batch) + " passes" : "");
  return row;
}

// ---------------------------------------------------------------------------
// Taubin lambda/mu written directly on the Surface_mesh with property maps.

template <typename ConcurrencyTag>
void taubin_step(Mesh& m, Mesh::Property_map<vertex_descriptor, Vector>& delta, double factor)
{
  const std::size_t n = num_vertices(m);  // no garbage: indices 0..n-1
  for_each_index<ConcurrencyTag>(n, [&](std::size_t i) {
    const vertex_descriptor v(static_cast<Mesh::size_type>(i));
    Vector s = CGAL::NULL_VECTOR;
    std::size_t k = 0;
    if(halfedge(v, m) != boost::graph_traits<Mesh>::null_halfedge())
      for(auto h : CGAL::halfedges_around_target(v, m))
      {
        s = s + (m.point(source(h, m)) - CGAL::ORIGIN);
        ++k;
      }
    delta[v] = k == 0 ? CGAL::NULL_VECTOR : s / double(k) - (m.point(v) - CGAL::ORIGIN);
  });
  for_each_index<ConcurrencyTag>(n, [&](std::size_t i) {
    const vertex_descriptor v(static_cast<Mesh::size_type>(i));
    m.point(v) = m.point(v) + factor * delta[v];
  });
}

template <typename ConcurrencyTag>
Method_row time_taubin(const Mesh& original, unsigned reps, unsigned threads)
{
  const double lambda = 0.5, mu = -0.53;
  Mesh m = original;
  check(!m.has_garbage(), "no garbage in the mesh");
  auto delta = m.add_property_map<vertex_descriptor, Vector>("v:taubin_delta", CGAL::NULL_VECTOR).first;
  taubin_step<ConcurrencyTag>(m, delta, lambda);  // warm-up
  taubin_step<ConcurrencyTag>(m, delta, mu);
  const unsigned batch = passes_per_sample(num_vertices(m) * 8);  // ~8 floor passes per iteration
  Samples t;
  for(unsigned r = 0; r < reps; ++r)
  {
    const Stamp t0 = Stamp::now();
    for(unsigned b = 0; b < batch; ++b)
    {
      taubin_step<ConcurrencyTag>(m, delta, lambda);
      taubin_step<ConcurrencyTag>(m, delta, mu);
    }
    const Stamp t1 = Stamp::now();
    t.add((t1.wall - t0.wall) / batch, (t1.cpu - t0.cpu) / batch);
  }
  check(all_finite(m), "Taubin output finite");
  Method_row row;
  row.id = "taubin";
  row.method = "Taubin lambda/mu on Surface_mesh";
  row.tag = tag_name<ConcurrencyTag>();
  row.threads = threads;
  row.reps = reps;
  row.set(t);
  row.note = "lambda=0.5 then mu=-0.53 (uniform weights, halfedges_around_target, delta property map)"
           + std::string(batch > 1 ? "; each sample averages " + std::to_string(batch) + " iterations" : "");
  return row;
}

// ---------------------------------------------------------------------------
// fair_mesh()

struct Timing_visitor
{
  std::vector<Stamp> stamps;
  bool measure_heap = false;     // mallinfo2 walks the free lists: not while timing
  std::size_t heap_before = 0;  // mallinfo2 before the call
  long long heap_max_extra = 0; // max over iterations of (in use - heap_before)

  void after_iteration(const SMF::Iteration_report&)
  {
    stamps.push_back(Stamp::now());
    if(measure_heap)
      heap_max_extra = std::max(heap_max_extra, (long long)heap::mallinfo_in_use() - (long long)heap_before);
  }
};

/// fair_mesh() with the concurrency tag of the row.
template <typename ConcurrencyTag, typename NamedParameters>
SMF::Fairing_statistics call_fair_mesh(Mesh& m, const NamedParameters& np)
{
  return SMF::fair_mesh<ConcurrencyTag>(m, np);
}

const char* criterion_id(const SMF::Fairing_schedule& s)
{
  return s.curvature_iterations > 0 ? "curvature" : "irregularity";
}

/// fair_mesh with 1 + reps iterations of one criterion, timed by the
/// visitor: iteration k costs stamp[k] - stamp[k-1] (k >= 2), so the one-time
/// extraction (in the first stamp) and the write-back (after the last) are
/// left out. Also returns the one-time cost of the call.
template <typename ConcurrencyTag>
Method_row time_fair_visitor(const Mesh& original, const SMF::Fairing_schedule& schedule, unsigned reps,
                             unsigned threads, double* one_time_ms)
{
  Mesh m = original;
  Timing_visitor vis;
  const unsigned k = reps + 1;
  const auto np = SMF::parameters::number_of_iterations(k)
                      .fairing_schedule(schedule)
                      .minimal_average_move(0.)
                      .visitor(std::ref(vis));
  const Stamp t0 = Stamp::now();
  const SMF::Fairing_statistics stats = call_fair_mesh<ConcurrencyTag>(m, np);
  const Stamp t_end = Stamp::now();
  check(stats.number_of_iterations == k && vis.stamps.size() == k, "fair_mesh ran every iteration");
  check(all_finite(m), "fair_mesh output finite");
  Samples dt;
  for(std::size_t i = 1; i < vis.stamps.size(); ++i)
    dt.add(vis.stamps[i - 1], vis.stamps[i]);
  Method_row row;
  row.id = std::string("fair_") + criterion_id(schedule);
  row.method = std::string("fair_mesh ") + criterion_id(schedule) + " iteration (visitor-timed)";
  row.tag = tag_name<ConcurrencyTag>();
  row.threads = threads;
  row.reps = reps;
  row.set(dt);
  std::ostringstream note;
  note << "schedule {" << schedule.curvature_iterations << "," << schedule.irregularity_iterations
       << "}, " << k << " iterations in one call, median of iterations 2.." << k
       << "; a non-default visitor also fills the report's other average";
  row.note = note.str();
  // The first stamp holds extraction + iteration 1, the end holds the write-back.
  if(one_time_ms != nullptr)
    *one_time_ms = (vis.stamps.front().wall - t0.wall) + (t_end.wall - vis.stamps.back().wall) - row.ms;
  return row;
}

/// The same cost without a visitor (Fairing_visitor_base skips the report's
/// other average): (T(1 + K iterations) - T(1 iteration)) / K, whole calls on
/// fresh copies of the mesh, median over reps pairs.
template <typename ConcurrencyTag>
Method_row time_fair_difference(const Mesh& original, const SMF::Fairing_schedule& schedule,
                                unsigned reps, unsigned threads)
{
  const unsigned K = 2 * std::max(reps, 2u);  // enough iterations to stand out of the extraction's noise
  auto run = [&](unsigned k) {
    Mesh m = original;
    const auto np = SMF::parameters::number_of_iterations(k).fairing_schedule(schedule).minimal_average_move(0.);
    const Stamp t0 = Stamp::now();
    const SMF::Fairing_statistics stats = call_fair_mesh<ConcurrencyTag>(m, np);
    const Stamp t1 = Stamp::now();
    check(stats.number_of_iterations == k, "fair_mesh ran every iteration");
    return std::make_pair(t1.wall - t0.wall, t1.cpu - t0.cpu);
  };
  run(1 + K);  // warm-up: the first call pays the first touch of fresh pages
  Samples d;
  for(unsigned r = 0; r < reps; ++r)
  {
    const bool long_first = r % 2 == 1;  // alternate the order of the pair
    const auto ta = run(long_first ? 1 + K : 1);
    const auto tb = run(long_first ? 1 : 1 + K);
    const auto t1 = long_first ? tb : ta;
    const auto tk = long_first ? ta : tb;
    d.add((tk.first - t1.first) / double(K), (tk.second - t1.second) / double(K));
  }
  Method_row row;
  row.id = std::string("fair_") + criterion_id(schedule) + "_nv";
  row.method = std::string("fair_mesh ") + criterion_id(schedule) + " iteration (default visitor)";
  row.tag = tag_name<ConcurrencyTag>();
  row.threads = threads;
  row.reps = reps;
  row.set(d);
  row.best_ms = std::numeric_limits<double>::quiet_NaN();  // the smallest difference means nothing
  const bool below_noise = !(row.ms > 0.) || !(row.cpu_ms > 0.);
  std::ostringstream note;
  note << "(T(" << 1 + K << " it.) - T(1 it.)) / " << K << ", whole calls after a warm-up call, median of " << reps << " pairs";
  if(below_noise)
  {
    note << "; difference below the noise (" << fmt(row.ms) << " ms wall, " << fmt(row.cpu_ms) << " ms CPU), not reported";
    row.ms = row.cpu_ms = row.best_ms = std::numeric_limits<double>::quiet_NaN();
  }
  row.note = note.str();
  return row;
}

/// The memory fair_mesh() adds to a mesh that exists already (see heap::).
void measure_fair_memory(const Mesh& original, Case_result& c)
{
  Mesh m = original;
  Timing_visitor vis;
  const auto np = SMF::parameters::number_of_iterations(2)
                      .fairing_schedule(SMF::Fairing_schedule{1, 1})
                      .minimal_average_move(0.)
                      .visitor(std::ref(vis));
  vis.measure_heap = true;
  vis.heap_before = heap::mallinfo_in_use();
  heap::start_window();
  const SMF::Fairing_statistics stats = SMF::fair_mesh(m, np);
  c.heap_peak_bytes = double(heap::stop_window());
  c.heap_visitor_bytes = double(vis.heap_max_extra);
  c.boundary_loops = stats.number_of_boundary_loops;
}

// ---------------------------------------------------------------------------
// CGAL Polygon_mesh_processing

template <typename F>
Method_row time_cgal(const Mesh& original, unsigned reps, const std::string& id, const std::string& method,
                     const std::string& note, const F& call)
{
  Samples t;
  for(unsigned r = 0; r < reps; ++r)
  {
    Mesh m = original;  // each run starts from the input (copy not timed)
    const Stamp t0 = Stamp::now();
    call(m);
    t.add(t0, Stamp::now());
    check(all_finite(m), method + " output finite");
  }
  Method_row row;
  row.id = id;
  row.method = method;
  row.reps = reps;
  row.set(t);
  row.note = note;
  return row;
}

// ---------------------------------------------------------------------------
// One mesh

template <typename ConcurrencyTag>
void time_concurrent_rows(const Mesh& mesh, unsigned reps, unsigned threads, Case_result& c,
                          double* one_time_ms)
{
  const auto say = [&](const char* what) {
    std::cout << "  [" << c.name << "] " << what << " (" << tag_name<ConcurrencyTag>() << ")" << std::endl;
  };
  say("floor");
  c.rows.push_back(time_floor<ConcurrencyTag>(mesh, reps, threads));
  say("fair_mesh curvature");
  c.rows.push_back(time_fair_visitor<ConcurrencyTag>(mesh, SMF::Fairing_schedule{1, 0}, reps, threads, one_time_ms));
  say("fair_mesh irregularity");
  c.rows.push_back(time_fair_visitor<ConcurrencyTag>(mesh, SMF::Fairing_schedule{0, 1}, reps, threads, nullptr));
  say("fair_mesh without visitor");
  c.rows.push_back(time_fair_difference<ConcurrencyTag>(mesh, SMF::Fairing_schedule{1, 0}, reps, threads));
  c.rows.push_back(time_fair_difference<ConcurrencyTag>(mesh, SMF::Fairing_schedule{0, 1}, reps, threads));
  say("Taubin");
  c.rows.push_back(time_taubin<ConcurrencyTag>(mesh, reps, threads));
}

Case_result run_case(const Mesh_case& mc, const Options& o)
{
  Case_result c;
  c.name = mc.name;
  c.description = mc.description;
  c.in_series = mc.in_series;
  double load[3];
  if(getloadavg(load, 3) > 0)
    c.load_average = load[0];

  const auto t0 = Clock::now();
  const Mesh mesh = mc.make();
  c.load_ms = ms_since(t0);
  check(CGAL::is_triangle_mesh(mesh) && !mesh.has_garbage(), c.name + " is a triangle mesh without garbage");
  c.V = num_vertices(mesh);
  c.F = num_faces(mesh);
  c.reps = o.reps != 0 ? o.reps : o.quick ? 1u : c.V > o.large_mesh_vertices ? 3u : 5u;
  std::cout << "[" << c.name << "] " << with_thousands(c.V) << " vertices, " << with_thousands(c.F)
            << " faces, " << c.reps << " repetitions" << std::endl;

  {
    const std::size_t before = heap::mallinfo_in_use();
    const Mesh copy = mesh;
    c.mesh_bytes = double(heap::mallinfo_in_use()) - double(before);
  }
  measure_fair_memory(mesh, c);

  time_concurrent_rows<CGAL::Sequential_tag>(mesh, c.reps, 1, c, &c.fair_setup_ms);
#if SMF_SPEED_BENCHMARK_PARALLEL
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, o.threads);
    time_concurrent_rows<CGAL::Parallel_tag>(mesh, c.reps, o.threads, c, nullptr);
  }
#endif

  const double time_step = 1e-4;  // CGAL's shape_smoothing_example.cpp
  if(c.V <= o.smooth_shape_max_vertices)
  {
    std::cout << "  [" << c.name << "] PMP::smooth_shape" << std::endl;
    c.rows.push_back(time_cgal(mesh, c.reps, "smooth_shape", "PMP::smooth_shape",
                               "time step 1e-4, border vertices constrained (as CGAL's example)",
                               [time_step](Mesh& m) {
                                 auto vcm = m.add_property_map<vertex_descriptor, bool>("v:c", false).first;
                                 for(vertex_descriptor v : vertices(m))
                                   vcm[v] = bool(CGAL::is_border(v, m));
                                 PMP::smooth_shape(m, time_step, CGAL::parameters::number_of_iterations(1)
                                                                     .vertex_is_constrained_map(vcm));
                               }));
  }
  else
  {
    Method_row r;
    r.id = "smooth_shape";
    r.method = "PMP::smooth_shape";
    r.note = "not run: V > " + with_thousands(o.smooth_shape_max_vertices) + " (--smooth-shape-max-vertices)";
    c.rows.push_back(r);
  }
  std::cout << "  [" << c.name << "] PMP::tangential_relaxation" << std::endl;
  c.rows.push_back(time_cgal(mesh, c.reps, "tangential_relaxation", "PMP::tangential_relaxation",
                             "defaults (border edges constrained by default)", [](Mesh& m) {
                               PMP::tangential_relaxation(m, CGAL::parameters::number_of_iterations(1));
                             }));
  std::cout << "  [" << c.name << "] PMP::angle_and_area_smoothing" << std::endl;
  c.rows.push_back(time_cgal(mesh, c.reps, "angle_smoothing", "PMP::angle_and_area_smoothing, angle only",
                             "use_area_smoothing(false); defaults: do_project=true, safety constraints on",
                             [](Mesh& m) {
                               PMP::angle_and_area_smoothing(m, CGAL::parameters::number_of_iterations(1)
                                                                    .use_area_smoothing(false));
                             }));
  return c;
}

/// Runs the case in a child process; its peak RSS comes back from wait4.
bool run_case_isolated(const Mesh_case& mc, const Options& o, Case_result& result, std::string& error)
{
  if(!o.fork_per_mesh)
  {
    try
    {
      result = run_case(mc, o);
      struct rusage ru;
      getrusage(RUSAGE_SELF, &ru);
      result.peak_rss_mib = double(ru.ru_maxrss) / 1024.;
      return true;
    }
    catch(const std::exception& e)
    {
      error = e.what();
      return false;
    }
  }
  int fd[2];
  if(pipe(fd) != 0)
    throw std::runtime_error("pipe() failed");
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t pid = fork();
  if(pid < 0)
    throw std::runtime_error("fork() failed");
  if(pid == 0)
  {
    close(fd[0]);
    int status = 0;
    std::string text;
    try
    {
      text = serialize(run_case(mc, o));
    }
    catch(const std::exception& e)
    {
      text = std::string("error\t") + e.what() + "\n";
      status = 1;
    }
    std::size_t off = 0;
    while(off < text.size())
    {
      const ssize_t w = write(fd[1], text.data() + off, text.size() - off);
      if(w <= 0)
        break;
      off += std::size_t(w);
    }
    close(fd[1]);
    std::cout.flush();
    std::fflush(nullptr);
    _exit(status);
  }
  close(fd[1]);
  std::string text;
  char buf[4096];
  ssize_t r;
  while((r = read(fd[0], buf, sizeof buf)) > 0)
    text.append(buf, std::size_t(r));
  close(fd[0]);
  int status = 0;
  struct rusage ru;
  wait4(pid, &status, 0, &ru);
  if(!WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    error = text.rfind("error\t", 0) == 0 ? text.substr(6) : "child process failed (status " + std::to_string(status) + ")";
    while(!error.empty() && error.back() == '\n')
      error.pop_back();
    return false;
  }
  result = deserialize(text);
  result.peak_rss_mib = double(ru.ru_maxrss) / 1024.;
  return true;
}

// ---------------------------------------------------------------------------
// Output

std::string cpu_model()
{
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while(std::getline(in, line))
    if(line.rfind("model name", 0) == 0)
      return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string now_utc()
{
  const std::time_t t = std::time(nullptr);
  char b[64];
  std::strftime(b, sizeof b, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return b;
}

double per_vertex_ns(const Case_result& c, const Method_row& r) { return r.ms * 1e6 / double(c.V); }

struct Targets
{
  std::vector<std::string> lines;
};

void write_outputs(const std::vector<Case_result>& results, const std::vector<std::string>& skipped,
                   const std::vector<std::string>& failed, const Options& o, double parent_rss_mib)
{
  fs::create_directories(o.out_dir);
  const fs::path md_path = o.out_dir / "speed.md";
  const fs::path csv_path = o.out_dir / "speed.csv";
  const fs::path series_path = o.out_dir / "speed_series.dat";
  const fs::path meshes_path = o.out_dir / "speed_meshes.dat";
  const fs::path gp_path = o.out_dir / "speed.gp";
  const fs::path png_path = o.out_dir / "speed_ns_per_vertex.png";

  double load[3];
  getloadavg(load, 3);

  // --- CSV
  {
    std::ofstream csv(csv_path);
    csv.precision(6);
    csv << "mesh,description,series,vertices,faces,boundary_loops,method_id,method,concurrency,threads,reps,"
           "ms_per_iteration,cpu_ms_per_iteration,best_ms_per_iteration,ns_per_vertex,ratio_to_floor,ratio_to_fair_curvature,note,"
           "fair_one_time_ms,fair_extra_heap_peak_bytes_per_vertex,fair_extra_heap_visitor_bytes_per_vertex,"
           "mesh_heap_bytes_per_vertex,peak_rss_mib,load_average_at_start\n";
    for(const Case_result& c : results)
    {
      for(const Method_row& r : c.rows)
      {
        const Method_row* fl = c.reference("floor", r.tag);
        const Method_row* fc = c.reference("fair_curvature", r.tag);
        auto num = [&](double x) { return std::isfinite(x) ? std::to_string(x) : std::string(); };
        csv << c.name << ",\"" << c.description << "\"," << c.in_series << "," << c.V << "," << c.F << ","
            << c.boundary_loops << "," << r.id << ",\"" << r.method << "\"," << r.tag << "," << r.threads
            << "," << r.reps << "," << num(r.ms) << "," << num(r.cpu_ms) << "," << num(r.best_ms) << "," << num(per_vertex_ns(c, r)) << ","
            << num(fl ? r.ms / fl->ms : NAN) << "," << num(fc ? r.ms / fc->ms : NAN) << ",\"" << r.note
            << "\"," << num(c.fair_setup_ms) << "," << num(c.heap_peak_bytes / double(c.V)) << ","
            << num(c.heap_visitor_bytes / double(c.V)) << "," << num(c.mesh_bytes / double(c.V)) << ","
            << num(c.peak_rss_mib) << "," << num(c.load_average) << "\n";
      }
    }
  }

  // --- Markdown
  std::ostringstream md;
  md << "# fair_mesh speed benchmark\n\n";
  md << "Run " << now_utc() << " on " << cpu_model() << " (" << sysconf(_SC_NPROCESSORS_ONLN)
     << " logical CPUs, shared; load average at the end " << fmt(load[0]) << "), CGAL " << CGAL_VERSION_STR
     << ", " << "GCC " << __VERSION__
#ifdef NDEBUG
     << ", NDEBUG"
#else
     << ", **assertions on (not a Release build)**"
#endif
#ifdef CGAL_LINKED_WITH_TBB
     << ", TBB " << TBB_VERSION_MAJOR << "." << TBB_VERSION_MINOR << " linked"
#endif
     << (o.quick ? ", **--quick mode**" : "") << ".\n";
  md << "Parallel rows: "
     << (SMF_SPEED_BENCHMARK_PARALLEL ? "on (" + std::to_string(o.threads) + " threads)"
                                      : std::string("off (sequential path only; configure with "
                                                    "-DSMF_SPEED_BENCHMARK_PARALLEL=ON once the engine takes a "
                                                    "concurrency tag)"))
     << ".\n\n";
  md << "Every time is the median of the repetitions given in the table (5, 3 above "
     << with_thousands(o.large_mesh_vertices) << " vertices, 1 in --quick) of one iteration (on small "
     << "meshes the floor and Taubin average a batch of iterations per sample, see the notes), "
     << "on the same mesh in the same process (one forked process per mesh). "
     << "ns/V = ms per iteration / number of vertices. "
     << "× floor and × fair curv. are the ratios to the floor and to the visitor-timed fair_mesh curvature "
     << "iteration of the same mesh and concurrency, all from wall times. CPU ms is the median CPU time of the process "
     << "(all threads) over the same runs: for a sequential row, CPU ms well below ms/iter means the "
     << "process was preempted (the machine is shared); best ms is the fastest run (not given for the default-visitor rows, which are differences).\n\n";

  md << "## Meshes and memory\n\n";
  md << "| mesh | description | V | F | boundary loops | reps | fair_mesh one-time ms | extra heap B/V (peak, operator new) | extra heap B/V (in visitor, mallinfo2) | mesh heap B/V | peak RSS MiB | load avg at start |\n";
  md << "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
  for(const Case_result& c : results)
    md << "| " << c.name << " | " << c.description << " | " << with_thousands(c.V) << " | " << with_thousands(c.F)
       << " | " << c.boundary_loops << " | " << c.reps << " | " << fmt(c.fair_setup_ms) << " | "
       << fmt(c.heap_peak_bytes / double(c.V)) << " | " << fmt(c.heap_visitor_bytes / double(c.V)) << " | "
       << fmt(c.mesh_bytes / double(c.V)) << " | " << fmt(c.peak_rss_mib) << " | " << fmt(c.load_average, 2)
       << " |\n";
  md << "\n";

  md << "## Time per iteration\n\n";
  md << "| mesh | V | method | conc. | ms/iter | CPU ms | best ms | ns/V | × floor | × fair curv. | note |\n";
  md << "|---|--:|---|---|--:|--:|--:|--:|--:|--:|---|\n";
  for(const Case_result& c : results)
    for(const Method_row& r : c.rows)
    {
      const Method_row* fl = c.reference("floor", r.tag);
      const Method_row* fc = c.reference("fair_curvature", r.tag);
      md << "| " << c.name << " | " << with_thousands(c.V) << " | " << r.method << " | " << r.tag
         << (r.tag == "par" ? " ×" + std::to_string(r.threads) : std::string()) << " | " << fmt(r.ms) << " | "
         << fmt(r.cpu_ms) << " | " << fmt(r.best_ms) << " | " << fmt(per_vertex_ns(c, r)) << " | " << fmt(fl ? r.ms / fl->ms : NAN) << " | "
         << fmt(fc ? r.ms / fc->ms : NAN) << " | " << r.note << " |\n";
    }
  md << "\n";

  // --- Targets of issue 3. Wall time first, CPU time (immune to preemption on
  // a shared machine, sequential rows only) in brackets.
  md << "## Targets (issue 3)\n\n"
     << "Wall-time figures first, CPU-time figures in brackets (sequential rows: the CPU time does not count "
        "the time the process waited for a core).\n\n";
  {
    auto value = [](const Method_row& r, bool cpu) { return cpu ? r.cpu_ms : r.ms; };
    auto ratio_range = [&](const std::string& id, bool cpu) {
      double lo = INFINITY, hi = 0.;
      std::string lo_n, hi_n;
      for(const Case_result& c : results)
      {
        const Method_row* fl = c.find("floor");
        const Method_row* f = c.find(id);
        if(!fl || !f)
          continue;
        const double q = value(*f, cpu) / value(*fl, cpu);
        if(!std::isfinite(q))
          continue;
        if(q < lo) { lo = q; lo_n = c.name; }
        if(q > hi) { hi = q; hi_n = c.name; }
      }
      std::ostringstream os;
      if(hi > 0.)
        os << fmt(lo) << "× (" << lo_n << ") to " << fmt(hi) << "× (" << hi_n << ")";
      else
        os << "—";
      return std::make_pair(hi, os.str());
    };
    for(const char* crit : {"curvature", "irregularity"})
    {
      const std::string id = std::string("fair_") + crit;
      const auto a = ratio_range(id, false), ac = ratio_range(id, true);
      const auto b = ratio_range(id + "_nv", false), bc = ratio_range(id + "_nv", true);
      md << "- one " << crit << " iteration ≤ 6× floor, single thread: default visitor " << b.second << " ["
         << bc.second << "]; visitor-timed " << a.second << " [" << ac.second << "] → **"
         << (bc.first > 0. && bc.first <= 6. ? "met" : "not met") << "**\n";
    }
    for(const Case_result& c : results)
      if(c.name == "bunny00")
      {
        const Method_row* ss = c.find("smooth_shape");
        const Method_row* fc = c.find("fair_curvature");
        const Method_row* fn = c.find("fair_curvature_nv");
        if(ss && fc && fn)
          md << "- ≥ 100× faster than smooth_shape on bunny00 (one iteration each): smooth_shape " << fmt(ss->ms)
             << " ms [" << fmt(ss->cpu_ms) << "], fair_mesh curvature " << fmt(fn->ms) << " ms [" << fmt(fn->cpu_ms)
             << "] default visitor, " << fmt(fc->ms) << " ms [" << fmt(fc->cpu_ms) << "] visitor-timed: "
             << fmt(ss->ms / fn->ms) << "× [" << fmt(ss->cpu_ms / fn->cpu_ms) << "×] / " << fmt(ss->ms / fc->ms)
             << "× [" << fmt(ss->cpu_ms / fc->cpu_ms) << "×] → **"
             << (ss->cpu_ms / fn->cpu_ms >= 100. ? "met" : "not met") << "**\n";
      }
    for(const Case_result& c : results)
      if(c.name == target_mesh_name)
      {
        const Method_row* fc = c.find("fair_curvature");
        const Method_row* fn = c.find("fair_curvature_nv");
        const Method_row* fp = c.find("fair_curvature", "par");
        auto both = [](const Method_row* r) {
          return r ? fmt(r->ms) + " ms [" + fmt(r->cpu_ms) + "]" : std::string("—");
        };
        md << "- ≤ 70 ms per curvature iteration on the " << with_thousands(c.F) << "-triangle mesh with 2 threads: "
           << "sequential " << both(fn) << " default visitor, " << both(fc) << " visitor-timed; parallel "
           << (fp ? fmt(fp->ms) + " ms" : std::string("not measured yet (the engine is sequential)"))
           << (fp ? (fp->ms <= 70. ? " → **met**" : " → **not met**") : std::string()) << "\n";
      }
    for(const char* id : {"fair_curvature_nv", "fair_irregularity_nv", "fair_curvature", "fair_irregularity"})
    {
      std::string line;
      bool met_cpu = false;
      for(bool cpu : {false, true})
      {
        std::vector<double> ns;
        std::size_t vmin = 0, vmax = 0;
        for(const Case_result& c : results)
          if(c.in_series)
            if(const Method_row* r = c.find(id))
              if(std::isfinite(value(*r, cpu)))
              {
                ns.push_back(value(*r, cpu) * 1e6 / double(c.V));
                vmin = vmin == 0 ? c.V : std::min(vmin, c.V);
                vmax = std::max(vmax, c.V);
              }
        if(ns.size() < 2)
          break;
        const double med = median(ns);
        double dev = 0.;
        for(double x : ns)
          dev = std::max(dev, std::abs(x / med - 1.));
        std::ostringstream os;
        if(!cpu)
          os << with_thousands(vmin) << " → " << with_thousands(vmax) << " V (" << ns.size() << " sizes): ";
        os << (cpu ? " [" : "") << fmt(*std::min_element(ns.begin(), ns.end())) << " to "
           << fmt(*std::max_element(ns.begin(), ns.end())) << " ns/V, at most " << fmt(100. * dev, 2)
           << "% from the median" << (cpu ? "]" : "");
        line += os.str();
        met_cpu = dev <= 0.2;
      }
      if(!line.empty())
        md << "- ns/V of " << id << " within ±20% over the series " << line << " → **"
           << (met_cpu ? "met" : "not met") << "**\n";
    }
    double worst = 0., worst_v = 0.;
    std::string worst_n, worst_vn;
    for(const Case_result& c : results)
    {
      if(c.heap_peak_bytes / double(c.V) > worst) { worst = c.heap_peak_bytes / double(c.V); worst_n = c.name; }
      if(c.heap_visitor_bytes / double(c.V) > worst_v) { worst_v = c.heap_visitor_bytes / double(c.V); worst_vn = c.name; }
    }
    md << "- ≤ 200 extra bytes per vertex: at most " << fmt(worst) << " B/V at the peak of the call (" << worst_n
       << "), " << fmt(worst_v) << " B/V while iterating (" << worst_vn << ") → **"
       << (worst <= 200. ? "met" : "not met") << "**\n\n"
     << "\"met\" is judged on the default-visitor rows (what a user pays) and on CPU time where it applies.\n\n";
  }

  md << "## Method\n\n"
     << "- **fair_mesh (visitor-timed)**: one call with schedule {1,0} (curvature) or {0,1} (irregularity), "
        "minimal_average_move(0) and 1 + reps iterations; a visitor stamps the clock after each iteration, "
        "iteration k costs stamp k − stamp k−1 for k ≥ 2 (the one-time extraction into flat arrays and the "
        "write-back are outside). Caveat: with any visitor other than Fairing_visitor_base the engine also "
        "computes the other criterion's average for the report (U_avg in a curvature iteration, the curvature "
        "estimate for H_avg in an irregularity iteration), so these rows overstate what a user without visitor pays.\n"
     << "- **fair_mesh (default visitor)**: (T(1+K iterations) − T(1 iteration)) / K of whole calls on fresh "
        "copies, K = 2 max(reps, 2), after one warm-up call, median over reps pairs (alternating which call "
        "runs first): the per-iteration cost of the plain call, noisier than the visitor rows because the "
        "one-time extraction is in both calls.\n"
     << "- **fair_mesh one-time ms**: in the visitor-timed curvature call, (first stamp − call start) + "
        "(call end − last stamp) − the median iteration: extraction, checks, copies, write-back.\n"
     << "- **floor**: one Jacobi uniform-Laplacian pass (y = x/2 + mean(neighbours)/2) over CSR arrays "
        "(uint32 neighbour lists, double[3] positions), every vertex, no branches besides the ring loop.\n"
     << "- **Taubin**: λ = 0.5 then μ = −0.53, uniform weights, written on Surface_mesh with "
        "halfedges_around_target, the point property map and a Vector_3 delta property map (two sweeps per step).\n"
     << "- **CGAL PMP** (CGAL " << CGAL_VERSION_STR << " headers): `smooth_shape(mesh, 1e-4, number_of_iterations(1))` "
        "with border vertices constrained (time step and constraint of CGAL's shape_smoothing_example.cpp), run only "
        "up to " << with_thousands(o.smooth_shape_max_vertices) << " vertices; `tangential_relaxation(mesh, "
        "number_of_iterations(1))`; `angle_and_area_smoothing(mesh, number_of_iterations(1).use_area_smoothing(false))` "
        "(5.5.1 has angle_and_area_smoothing.h; smooth_mesh.h is its deprecated alias). Its defaults are "
        "do_project = true (an AABB tree of the input is built per call) and use_safety_constraints = true in the "
        "5.5.1 code (the doc says false). Each run starts from a fresh copy of the mesh, the copy is not timed.\n"
     << "- **Memory**: *extra heap B/V (peak, operator new)*: the benchmark replaces the global operator new/delete "
        "and, during one fair_mesh call (schedule {1,1}, 2 iterations), follows the live bytes "
        "(malloc_usable_size) relative to the start of the call; the peak, divided by V, includes the "
        "transients of the extraction. *in visitor, mallinfo2*: glibc's bytes in use (uordblks + hblkhd, all "
        "arenas) read in the visitor after each iteration minus the value before the call: what stays allocated "
        "while iterating. The mesh exists before the call, so neither counts it; *mesh heap B/V* is the heap a "
        "copy of the Surface_mesh takes, for scale. *peak RSS*: ru_maxrss of the forked process of that mesh "
        "(generation or reading, all methods; the parent's " << fmt(parent_rss_mib) << " MiB at fork included).\n\n";
  if(!skipped.empty())
  {
    md << "Skipped meshes:";
    for(const std::string& s : skipped)
      md << " " << s << ";";
    md << "\n\n";
  }
  if(!failed.empty())
  {
    md << "**Failed meshes:**";
    for(const std::string& s : failed)
      md << " " << s << ";";
    md << "\n\n";
  }
  md << "Files: speed.md (this), speed.csv, speed_ns_per_vertex.png (speed.gp, speed_series.dat, speed_meshes.dat).\n";

  std::ofstream(md_path) << md.str();
  std::cout << "\n" << md.str() << std::flush;

  // --- Plot data: one column per (method, concurrency)
  std::vector<std::pair<std::string, std::string>> columns;  // key, title
  for(const Case_result& c : results)
    for(const Method_row& r : c.rows)
    {
      const std::string key = r.id + "_" + r.tag;
      if(std::none_of(columns.begin(), columns.end(), [&](const auto& k) { return k.first == key; }))
        columns.emplace_back(key, r.method + (r.tag == "par" ? " (" + std::to_string(r.threads) + " threads)" : ""));
    }
  auto write_dat = [&](const fs::path& p, bool series) {
    std::ofstream out(p);
    out << "# vertices";
    for(const auto& k : columns)
      out << " " << k.first;
    out << " mesh\n";
    std::vector<const Case_result*> sorted;
    for(const Case_result& c : results)
      if(c.in_series == series)
        sorted.push_back(&c);
    std::sort(sorted.begin(), sorted.end(), [](const auto* a, const auto* b) { return a->V < b->V; });
    for(const Case_result* c : sorted)
    {
      out << c->V;
      for(const auto& k : columns)
      {
        double v = NAN;
        for(const Method_row& r : c->rows)
          if(r.id + "_" + r.tag == k.first && std::isfinite(r.ms))
            v = per_vertex_ns(*c, r);
        out << " " << (std::isfinite(v) ? std::to_string(v) : std::string("NaN"));
      }
      out << " " << c->name << "\n";
    }
  };
  write_dat(series_path, true);
  write_dat(meshes_path, false);

  double x_lo = 1e3, x_hi = 1e6;
  if(!results.empty())
  {
    std::size_t vmin = results.front().V, vmax = results.front().V;
    for(const Case_result& c : results)
    {
      vmin = std::min(vmin, c.V);
      vmax = std::max(vmax, c.V);
    }
    x_lo = double(vmin) / 1.4;
    x_hi = double(vmax) * 1.8;
  }
  auto write_gp = [&](const char* terminal) {
    std::ofstream gp(gp_path);
    gp << "set terminal " << terminal << " size 1100,900\n"
       << "set output '" << png_path.filename().string() << "'\n"
       << "set xrange [" << x_lo << ":" << x_hi << "]\n"
       << "set title 'One iteration per vertex (lines: generated patch series; filled dots: other meshes)'\n"
       << "set xlabel 'number of vertices'\nset ylabel 'ns per vertex per iteration'\n"
       << "set logscale xy\nset grid\nset key outside below left Left reverse maxrows 5\nset datafile missing 'NaN'\n"
       << "set termoption noenhanced\n"
       << "set xtics ('1k' 1e3, '3k' 3e3, '10k' 1e4, '30k' 3e4, '100k' 1e5, '300k' 3e5, '1M' 1e6, '3M' 3e6)\n"
       << "plot \\\n";
    static const char* colours[] = {"#000000", "#d62728", "#ff7f0e", "#9467bd", "#e377c2", "#1f77b4",
                                    "#2ca02c", "#8c564b", "#17becf", "#bcbd22", "#7f7f7f", "#393b79"};
    for(std::size_t i = 0; i < columns.size(); ++i)
    {
      std::string title = columns[i].second;
      std::replace(title.begin(), title.end(), '\'', ' ');
      const std::string style = std::string("lc rgb '") + colours[i % 12] + "' lw 2 dt "
                              + std::to_string(1 + i / 12);
      gp << "  '" << series_path.filename().string() << "' using 1:" << i + 2 << " with linespoints " << style
         << " pt 6 title '" << title << "', \\\n"
         << "  '" << meshes_path.filename().string() << "' using 1:" << i + 2 << " with points " << style
         << " pt 7 ps 1.3 notitle, \\\n";
    }
    // Name the other meshes next to their fair_mesh curvature point (column of "fair_curvature_seq").
    std::size_t label_column = 2;
    for(std::size_t i = 0; i < columns.size(); ++i)
      if(columns[i].first == "fair_curvature_seq")
        label_column = i + 2;
    gp << "  '" << meshes_path.filename().string() << "' using 1:" << label_column << ":" << columns.size() + 2
       << " with labels left offset 1,0 font ',9' notitle\n";
  };
  write_gp("pngcairo");
  // Paths in the script are relative to the output directory (the files can be moved together).
  const std::string cmd = "cd '" + fs::absolute(o.out_dir).string() + "' && gnuplot '" + gp_path.filename().string()
                        + "' 2>/dev/null";
  if(std::system(cmd.c_str()) != 0)
  {
    write_gp("png");
    if(std::system(cmd.c_str()) != 0)
      std::cout << "gnuplot failed or is missing (apt-get install gnuplot-nox): no PNG, " << gp_path
                << " is written\n";
  }
  std::cout << "\nWritten: " << md_path << ", " << csv_path << ", " << png_path << std::endl;
}

// ---------------------------------------------------------------------------

int main(int argc, char* argv[])
{
  try
  {
    const Options o = parse_options(argc, argv);
    std::vector<std::string> skipped, failed;
    const std::vector<Mesh_case> cases = mesh_cases(o, skipped);
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    const double parent_rss_mib = double(ru.ru_maxrss) / 1024.;

    std::vector<Case_result> results;
    for(const Mesh_case& mc : cases)
    {
      Case_result r;
      std::string error;
      if(run_case_isolated(mc, o, r, error))
        results.push_back(r);
      else
      {
        std::cout << "[" << mc.name << "] FAILED: " << error << std::endl;
        failed.push_back(mc.name + ": " + error);
      }
    }
    for(const std::string& s : skipped)
      std::cout << "skipped: " << s << "\n";
    write_outputs(results, skipped, failed, o, parent_rss_mib);
    return failed.empty() && !results.empty() ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  catch(const std::exception& e)
  {
    std::cerr << "fairing_speed_benchmark: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
}
