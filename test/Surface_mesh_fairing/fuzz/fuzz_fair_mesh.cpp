// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target for fair_mesh() and fair_triangle_soup().
//
// Input: an ASCII OFF file followed by 4 parameter bytes (the last 4 bytes of
// the input; see decode_parameters()). The OFF part is parsed strictly by the
// harness (OFF or 4OFF, counts <= 10000, no colours/normals/textures), then
// re-emitted as canonical OFF and read with CGAL::IO::read_OFF into a
// CGAL::Surface_mesh and into a polygon soup. The re-emission keeps CGAL's own
// OFF scanner on input it handles safely: in CGAL 5.5.1 it casts unchecked
// doubles to std::size_t for facet sizes and indices (UB for -1 or 1e300),
// indexes a 149-entry colour map with a byte, and resizes to any declared
// count. Those are not this package's bugs, so the harness never feeds them.
//
// Aborts (so that libFuzzer reports) when:
// - a call throws anything but CGAL::Precondition_exception from the package
//   or std::length_error (the documented exceptions);
// - a call throws and the mesh (points bit for bit, connectivity, property
//   list) or the soup's points are not exactly as before;
// - a call returns and a coordinate is NaN/Inf, the connectivity or property
//   list changed, a constrained or isolated vertex moved, or a visitor report
//   holds a non-finite position;
// - a call returns although the input is certainly invalid (non-triangle
//   mesh, bad triangle, non-manifold soup edge, non-finite coordinate, lambda
//   or lambda_u outside (0, 1), empty schedule, bad minimal_average_move).
// With SMF_FUZZ_STRICT=1 in the environment it also aborts when a call on a
// finite triangle mesh with valid parameters throws, or returns non-finite
// statistics (not part of the hard contract, useful to explore).
// SMF_FUZZ_VERBOSE=1 prints the canonical OFF and the outcome of each call.
//
// Reproduce a finding: fuzz_fair_mesh FILE (runs it once). Seeds: corpus/
// (make_corpus.py); known findings: crashes/ (see crashes/README.md).

#include "fuzz_check.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/OFF.h>
#include <CGAL/boost/graph/helpers.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_triangle_soup.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace SMF = CGAL::Surface_mesh_fairing;
namespace P = SMF::parameters;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef std::vector<std::vector<std::size_t> > Polygons;

constexpr std::size_t max_input_size = 1 << 16;
constexpr std::size_t max_vertices = 10000;
constexpr std::size_t max_faces = 10000;
constexpr std::size_t max_face_size = 16;

std::string g_context;  // what the failing call was, printed on abort

[[noreturn]] void fail(const std::string& what)
{
  std::fprintf(stderr, "\n==fuzz_fair_mesh== CONTRACT VIOLATION: %s\n  during: %s\n", what.c_str(),
               g_context.c_str());
  std::fflush(stderr);
  std::abort();
}

// SMF_FUZZ_VERBOSE=1: one line per call (to see what an input exercises).
bool verbose_mode()
{
  static const bool verbose = [] {
    const char* s = std::getenv("SMF_FUZZ_VERBOSE");
    return s != nullptr && s[0] == '1';
  }();
  return verbose;
}

bool strict_mode()
{
  static const bool strict = [] {
    const char* s = std::getenv("SMF_FUZZ_STRICT");
    return s != nullptr && s[0] == '1';
  }();
  return strict;
}

std::uint64_t bits(double d)
{
  std::uint64_t b;
  std::memcpy(&b, &d, sizeof b);
  return b;
}

bool finite(const Point& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }

// ---------------------------------------------------------------------------
// Strict OFF parser and canonical re-emission.

struct Off_data
{
  bool homogeneous = false;
  std::vector<std::array<double, 4> > vertices;
  std::vector<std::vector<std::size_t> > faces;
};

// Whitespace-separated tokens; '#' comments run to the end of the line.
std::vector<std::string> tokenize(const char* data, std::size_t size)
{
  std::vector<std::string> tokens;
  std::string cur;
  for(std::size_t i = 0; i < size; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(data[i]);
    if(c == '#')
    {
      while(i < size && data[i] != '\n')
        ++i;
    }
    if(c == '#' || c <= ' ' || c >= 127)
    {
      if(!cur.empty())
        tokens.push_back(cur);
      cur.clear();
      continue;
    }
    cur += char(c);
  }
  if(!cur.empty())
    tokens.push_back(cur);
  return tokens;
}

bool parse_count(const std::string& t, std::size_t& n)
{
  if(t.empty() || t.size() > 9 || !std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  n = std::stoul(t);
  return true;
}

bool parse_number(const std::string& t, double& d)
{
  char* end = nullptr;
  d = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size() && !std::isnan(d);  // inf (e.g. 1e999) is kept
}

bool parse_off(const char* data, std::size_t size, Off_data& off)
{
  const std::vector<std::string> tok = tokenize(data, size);
  std::size_t k = 0;
  auto next = [&](std::string& t) {
    if(k == tok.size())
      return false;
    t = tok[k++];
    return true;
  };
  std::string t;
  if(!next(t) || (t != "OFF" && t != "4OFF"))
    return false;
  off.homogeneous = t == "4OFF";
  std::size_t nv, nf, ne;
  if(!next(t) || !parse_count(t, nv) || !next(t) || !parse_count(t, nf) || !next(t) || !parse_count(t, ne))
    return false;
  if(nv > max_vertices || nf > max_faces)
    return false;
  const int coords = off.homogeneous ? 4 : 3;
  off.vertices.resize(nv);
  for(auto& v : off.vertices)
  {
    v[3] = 1.;
    for(int c = 0; c < coords; ++c)
      if(!next(t) || !parse_number(t, v[c]))
        return false;
  }
  off.faces.resize(nf);
  for(auto& f : off.faces)
  {
    std::size_t n;
    if(!next(t) || !parse_count(t, n) || n > max_face_size)
      return false;
    f.resize(n);
    for(auto& i : f)
      if(!next(t) || !parse_count(t, i))  // may be out of range: CGAL's reader rejects those
        return false;
  }
  return true;  // trailing tokens are ignored
}

void emit_number(std::ostringstream& os, double d)
{
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", d);
  os << buf;
}

// CGAL's reader cannot read "inf" nor "1e999" (it fails): a vertex with an
// infinite coordinate is written homogeneously as (+-1e300 or 0, ..., 1e-300),
// which it reads as (+-inf or 0, ...).
std::string canonical_off(const Off_data& off)
{
  auto infinite = [](const std::array<double, 4>& v) {
    return std::any_of(v.begin(), v.end(), [](double d) { return std::isinf(d); });
  };
  const bool homogeneous = off.homogeneous || std::any_of(off.vertices.begin(), off.vertices.end(), infinite);
  std::ostringstream os;
  os << (homogeneous ? "4OFF\n" : "OFF\n") << off.vertices.size() << ' ' << off.faces.size() << " 0\n";
  for(std::array<double, 4> v : off.vertices)
  {
    if(infinite(v))
    {
      for(int c = 0; c < 3; ++c)
        v[c] = std::isinf(v[c]) ? std::copysign(1e300, v[c]) : 0.;
      v[3] = 1e-300;
    }
    for(int c = 0; c < (homogeneous ? 4 : 3); ++c)
    {
      if(c)
        os << ' ';
      emit_number(os, v[c]);
    }
    os << '\n';
  }
  for(const auto& f : off.faces)
  {
    os << f.size();
    for(std::size_t i : f)
      os << ' ' << i;
    os << '\n';
  }
  return os.str();
}

// ---------------------------------------------------------------------------
// Parameters from the last 4 bytes b0..b3:
//   b0: bits 0-2 k_max - 1; bits 3-4 curvature, bits 5-6 irregularity iterations of the schedule
//   b1: bits 0-3 lambda, bits 4-7 lambda_u (tables below; the last 2 entries are out of range)
//   b2: bits 0-1 theta_mov: 0 default, 1 minimal_average_move, 2 relative_minimal_average_move
//       (value: bits 2-4, table below), 3 minimal_average_move(0); bit 5 use_safety_constraints(false)
//   b3: vertex i is constrained iff bit (i % 8) is set

struct Parameters
{
  unsigned int k_max = 1;
  SMF::Fairing_schedule schedule;
  double lambda = 0.1, lambda_u = 0.01;
  int theta_mode = 0;  // 0 default, 1 minimal_average_move, 2 relative_minimal_average_move
  double theta = 0.;   // the value passed in modes 1 and 2
  bool safety = true;                 // use_safety_constraints (ignored by versions without it)
  unsigned int constrained_mask = 0;  // vertex i is constrained iff bit (i % 8) is set
  std::string describe() const
  {
    std::ostringstream os;
    os.precision(17);
    os << "k_max=" << k_max << " schedule={" << schedule.curvature_iterations << ","
       << schedule.irregularity_iterations << "} lambda=" << lambda << " lambda_u=" << lambda_u
       << (theta_mode == 0 ? " theta_mov=default" : theta_mode == 1 ? " minimal_average_move=" : " relative_minimal_average_move=");
    if(theta_mode != 0)
      os << theta;
    os << " use_safety_constraints=" << safety << " constrained_mask=" << constrained_mask;
    return os.str();
  }
};

Parameters decode_parameters(const std::uint8_t b[4])
{
  static const double nan = std::numeric_limits<double>::quiet_NaN();
  static const double inf = std::numeric_limits<double>::infinity();
  // The last two entries of each table are out of range.
  static const double lambdas[16] = {0.1, 0.5, 0.9, 0.01, 0.3, 0.7, 1e-6, 0.999999,
                                     0.2, 0.05, 0.6, 0.95, 0.25, 0.4, 0., 1.};
  static const double lambda_us[16] = {0.01, 0.5, 0.9, 0.1, 0.3, 0.7, 1e-6, 0.999999,
                                       0.02, 0.05, 0.6, 0.95, 0.25, 0.001, -0.1, nan};
  static const double thetas[8] = {0., 1e-5, 1e-3, 0.1, 1e300, -1., nan, inf};
  Parameters p;
  p.k_max = 1 + (b[0] & 7u);
  p.schedule.curvature_iterations = (b[0] >> 3) & 3u;
  p.schedule.irregularity_iterations = (b[0] >> 5) & 3u;
  p.lambda = lambdas[b[1] & 15u];
  p.lambda_u = lambda_us[b[1] >> 4];
  p.theta_mode = (b[2] & 3u) == 3 ? 1 : int(b[2] & 3u);
  p.theta = (b[2] & 3u) == 3 ? 0. : p.theta_mode == 0 ? 0. : thetas[(b[2] >> 2) & 7u];
  p.safety = ((b[2] >> 5) & 1u) == 0;
  p.constrained_mask = b[3];
  return p;
}

bool in_open_unit(double x) { return x > 0. && x < 1.; }

// Whether the parameters are certainly out of range (the call must throw)
// and whether they are certainly valid (only relative_minimal_average_move
// depends on the mean edge length and is left undecided unless harmless).
bool parameters_invalid(const Parameters& p)
{
  if(!in_open_unit(p.lambda) || !in_open_unit(p.lambda_u))
    return true;
  if(p.schedule.curvature_iterations + p.schedule.irregularity_iterations == 0)
    return true;
  if(p.theta_mode == 1 && !(p.theta >= 0. && std::isfinite(p.theta)))
    return true;
  // theta = relative * E_avg with E_avg >= 0 (or inf): NaN or inf either way
  if(p.theta_mode == 2 && (std::isnan(p.theta) || std::isinf(p.theta)))
    return true;
  return false;
}

bool parameters_valid(const Parameters& p)
{
  if(parameters_invalid(p))
    return false;
  return p.theta_mode != 2 || (p.theta >= 0. && p.theta <= 0.1);
}

template <typename Key>
struct Mask_map
{
  typedef Key key_type;
  typedef bool value_type;
  typedef bool reference;
  typedef boost::readable_property_map_tag category;
  unsigned int mask = 0;
  friend bool get(const Mask_map& m, const Key& k) { return ((m.mask >> (std::size_t(k) % 8)) & 1u) != 0; }
};

// Checks each iteration's report: positions finite (and, in strict mode,
// fixed vertices reported exactly in place, and finite averages).
struct Checking_visitor
{
  std::vector<SMF::Vector_3d> input;
  std::vector<std::uint8_t> fixed;
  std::size_t k_max = 0;
  std::size_t calls = 0;
  std::string non_finite_report;  // the first non-finite position reported, if any

  void after_iteration(const SMF::Iteration_report& r, const SMF::Vertex_positions& positions)
  {
    ++calls;
    FUZZ_CHECK(r.iteration == calls);
    FUZZ_CHECK(calls <= k_max);
    std::vector<SMF::Vector_3d> x(positions.size());
    for(std::size_t i = 0; i < x.size(); ++i)
      x[i] = positions[i];
    FUZZ_CHECK(x.size() == input.size());
    for(std::size_t i = 0; i < input.size(); ++i)
    {
      if(!x[i].allFinite() && non_finite_report.empty())
      {
        // Reported after the call, so that a non-finite mesh is reported first.
        std::ostringstream os;
        os.precision(17);
        os << "iteration " << r.iteration << " reports a non-finite position of vertex " << i << ": (" << x[i][0]
           << ", " << x[i][1] << ", " << x[i][2] << "), input (" << input[i][0] << ", " << input[i][1] << ", "
           << input[i][2] << ")" << (fixed[i] ? ", a fixed vertex" : "");
        non_finite_report = os.str();
      }
      // A report may rescale positions by a power of two: exact except for
      // subnormal coordinates, which are not checked.
      if(strict_mode() && fixed[i])
        for(int c = 0; c < 3; ++c)
          FUZZ_CHECK(bits(x[i][c]) == bits(input[i][c]) || std::fpclassify(input[i][c]) == FP_SUBNORMAL);
    }
    if(strict_mode())
      FUZZ_CHECK(std::isfinite(r.H_avg) && std::isfinite(r.U_avg) && std::isfinite(r.average_move));
  }
};

// Calls f(np) with the named parameters of p (the pack's type depends on theta_mode).
template <typename Base, typename F>
void with_parameters(const Parameters& p, const Base& base, const F& f)
{
  const auto np = base.use_safety_constraints(p.safety)
                      .curvature_diffusion_rate(p.lambda)
                      .irregularity_diffusion_rate(p.lambda_u)
                      .fairing_schedule(p.schedule);
  if(p.theta_mode == 1)
    f(np.minimal_average_move(p.theta));
  else if(p.theta_mode == 2)
    f(np.relative_minimal_average_move(p.theta));
  else
    f(np);
}

enum class Outcome { RETURNED, THREW };

// Runs `call`, classifying what it throws.
template <typename F>
Outcome run_guarded(const F& call, SMF::Fairing_statistics& stats)
{
  try
  {
    stats = call();
    if(verbose_mode())
      std::fprintf(stderr, "%s\n  -> returned: %zu iterations, %zu inner + %zu boundary moving, %zu loops\n",
                   g_context.c_str(), stats.number_of_iterations, stats.number_of_moving_inner_vertices,
                   stats.number_of_moving_curve_vertices, stats.number_of_boundary_loops);
    return Outcome::RETURNED;
  }
  catch(const CGAL::Precondition_exception& e)
  {
    if(e.library() != "Surface_mesh_fairing")
      fail("CGAL::Precondition_exception from " + e.library() + ": " + e.what());
    if(verbose_mode())
      std::fprintf(stderr, "%s\n  -> threw: %s\n", g_context.c_str(), e.message().c_str());
    return Outcome::THREW;
  }
  catch(const std::length_error&)
  {
    return Outcome::THREW;
  }
  catch(const std::exception& e)
  {
    fail(std::string("undocumented exception: ") + e.what());
  }
  catch(...)
  {
    fail("undocumented non-std exception");
  }
}

void check_statistics(const SMF::Fairing_statistics& s, const Parameters& p, const Checking_visitor& v)
{
  if(!v.non_finite_report.empty())
    fail(v.non_finite_report);
  FUZZ_CHECK(s.number_of_iterations <= p.k_max);
  FUZZ_CHECK(v.calls == s.number_of_iterations);
  if(strict_mode())
    FUZZ_CHECK(std::isfinite(s.last_average_move) && std::isfinite(s.minimal_average_move)
               && std::isfinite(s.mean_edge_length));
}

// ---------------------------------------------------------------------------
// Surface_mesh.

struct Mesh_snapshot
{
  std::vector<std::uint64_t> coords;
  std::vector<std::size_t> connectivity;
  std::vector<std::string> properties;
  bool operator==(const Mesh_snapshot& o) const
  {
    return coords == o.coords && connectivity == o.connectivity && properties == o.properties;
  }
};

Mesh_snapshot snapshot(const Mesh& m)
{
  Mesh_snapshot s;
  s.connectivity = {m.number_of_vertices(), m.number_of_halfedges(), m.number_of_faces(),
                    m.number_of_removed_vertices(), m.number_of_removed_halfedges(),
                    m.number_of_removed_faces(), std::size_t(m.has_garbage())};
  for(Mesh::Vertex_index v : m.vertices())
  {
    const Point& p = m.point(v);
    s.coords.insert(s.coords.end(), {bits(p.x()), bits(p.y()), bits(p.z())});
    s.connectivity.push_back(std::size_t(m.halfedge(v)));
  }
  for(Mesh::Halfedge_index h : m.halfedges())
    s.connectivity.insert(s.connectivity.end(),
                          {std::size_t(m.next(h)), std::size_t(m.target(h)), std::size_t(m.face(h))});
  for(Mesh::Face_index f : m.faces())
    s.connectivity.push_back(std::size_t(m.halfedge(f)));
  for(const std::vector<std::string>& names :
      {m.properties<Mesh::Vertex_index>(), m.properties<Mesh::Halfedge_index>(), m.properties<Mesh::Edge_index>(),
       m.properties<Mesh::Face_index>()})
  {
    s.properties.insert(s.properties.end(), names.begin(), names.end());
    s.properties.push_back("|");
  }
  return s;
}

void fuzz_mesh(const std::string& off, const Parameters& p)
{
  Mesh m;
  std::istringstream is(off);
  if(!CGAL::IO::read_OFF(is, m) || m.has_garbage())
    return;
  if(num_vertices(m) > max_vertices)
    return;

  const Mesh_snapshot before = snapshot(m);
  bool all_finite = true;
  Checking_visitor visitor;
  visitor.k_max = p.k_max;
  Mask_map<Mesh::Vertex_index> constrained;
  constrained.mask = p.constrained_mask;
  for(Mesh::Vertex_index v : m.vertices())
  {
    const Point& x = m.point(v);
    all_finite = all_finite && finite(x);
    visitor.input.push_back(SMF::Vector_3d(x.x(), x.y(), x.z()));
    visitor.fixed.push_back(get(constrained, v) || m.is_isolated(v));
  }
  const bool triangle_mesh = CGAL::is_triangle_mesh(m);
  const bool must_throw = !triangle_mesh || !all_finite || parameters_invalid(p);
  const bool must_return = triangle_mesh && all_finite && parameters_valid(p);

  g_context = "fair_mesh(Surface_mesh " + std::to_string(num_vertices(m)) + " vertices, " +
              std::to_string(num_faces(m)) + " faces) " + p.describe();
  with_parameters(p, P::number_of_iterations(p.k_max).vertex_is_constrained_map(constrained).visitor(std::ref(visitor)),
                  [&](const auto& np) {
                    SMF::Fairing_statistics stats;
                    const Outcome o = run_guarded([&] { return SMF::fair_mesh(m, np); }, stats);
                    const Mesh_snapshot after = snapshot(m);
                    if(o == Outcome::THREW)
                    {
                      if(!(after == before))
                        fail("fair_mesh threw and the mesh changed");
                      if(!visitor.non_finite_report.empty())
                        fail(visitor.non_finite_report);
                      if(strict_mode() && must_return)
                        fail("fair_mesh threw on a finite triangle mesh with valid parameters");
                      return;
                    }
                    if(must_throw)
                      fail("fair_mesh returned on input it must reject");
                    FUZZ_CHECK(after.connectivity == before.connectivity);
                    FUZZ_CHECK(after.properties == before.properties);
                    std::size_t i = 0;
                    for(Mesh::Vertex_index v : m.vertices())
                    {
                      const Point& x = m.point(v);
                      if(!finite(x))
                      {
                        std::ostringstream os;
                        os.precision(17);
                        os << "fair_mesh wrote a non-finite coordinate: vertex " << i << " (" << x << "), input ("
                           << visitor.input[i].transpose() << ")";
                        fail(os.str());
                      }
                      if(visitor.fixed[i])
                        FUZZ_CHECK(bits(x.x()) == bits(visitor.input[i][0]) && bits(x.y()) == bits(visitor.input[i][1])
                                   && bits(x.z()) == bits(visitor.input[i][2]));
                      ++i;
                    }
                    check_statistics(stats, p, visitor);
                  });
}

// ---------------------------------------------------------------------------
// Triangle soup.

void fuzz_soup(const std::string& off, const Parameters& p)
{
  std::vector<Point> points;
  Polygons polygons;
  std::istringstream is(off);
  if(!CGAL::IO::read_OFF(is, points, polygons))
    return;
  if(points.size() > max_vertices)
    return;

  // What the call must reject.
  bool bad = parameters_invalid(p);
  bool all_finite = true;
  for(const Point& x : points)
    all_finite = all_finite && finite(x);
  bad = bad || !all_finite;
  std::map<std::pair<std::size_t, std::size_t>, int> edge_count;
  std::vector<std::uint8_t> used(points.size(), 0);
  bool bad_triangles = false;
  for(const auto& t : polygons)
  {
    if(t.size() != 3 || t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    {
      bad_triangles = true;
      continue;
    }
    for(int i = 0; i < 3; ++i)
    {
      FUZZ_CHECK(t[i] < points.size());  // CGAL's reader checked it
      used[t[i]] = 1;
      if(++edge_count[std::minmax(t[i], t[(i + 1) % 3])] > 2)
        bad_triangles = true;
    }
  }
  bad = bad || bad_triangles;
  const bool must_return = all_finite && !bad_triangles && parameters_valid(p);

  Checking_visitor visitor;
  visitor.k_max = p.k_max;
  Mask_map<std::size_t> constrained;
  constrained.mask = p.constrained_mask;
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    visitor.input.push_back(SMF::Vector_3d(points[i].x(), points[i].y(), points[i].z()));
    visitor.fixed.push_back(get(constrained, i) || !used[i]);
  }
  const std::vector<Point> before = points;
  auto same_bits = [&](const std::vector<Point>& a, const std::vector<Point>& b) {
    if(a.size() != b.size())
      return false;
    for(std::size_t i = 0; i < a.size(); ++i)
      if(bits(a[i].x()) != bits(b[i].x()) || bits(a[i].y()) != bits(b[i].y()) || bits(a[i].z()) != bits(b[i].z()))
        return false;
    return true;
  };

  g_context = "fair_triangle_soup(" + std::to_string(points.size()) + " points, " +
              std::to_string(polygons.size()) + " polygons) " + p.describe();
  with_parameters(p, P::number_of_iterations(p.k_max).vertex_is_constrained_map(constrained).visitor(std::ref(visitor)),
                  [&](const auto& np) {
                    SMF::Fairing_statistics stats;
                    const Outcome o = run_guarded([&] { return SMF::fair_triangle_soup(points, polygons, np); }, stats);
                    if(o == Outcome::THREW)
                    {
                      if(!same_bits(points, before))
                        fail("fair_triangle_soup threw and the points changed");
                      if(!visitor.non_finite_report.empty())
                        fail(visitor.non_finite_report);
                      if(strict_mode() && must_return)
                        fail("fair_triangle_soup threw on a finite manifold soup with valid parameters");
                      return;
                    }
                    if(bad)
                      fail("fair_triangle_soup returned on input it must reject");
                    for(std::size_t i = 0; i < points.size(); ++i)
                    {
                      if(!finite(points[i]))
                      {
                        std::ostringstream os;
                        os.precision(17);
                        os << "fair_triangle_soup wrote a non-finite coordinate: point " << i << " (" << points[i]
                           << "), input (" << before[i] << ")";
                        fail(os.str());
                      }
                      if(visitor.fixed[i])
                        FUZZ_CHECK(bits(points[i].x()) == bits(before[i].x()) && bits(points[i].y()) == bits(before[i].y())
                                   && bits(points[i].z()) == bits(before[i].z()));
                    }
                    check_statistics(stats, p, visitor);
                  });
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size < 4 || size > max_input_size)
    return 0;
  const Parameters p = decode_parameters(data + size - 4);
  Off_data off;
  if(!parse_off(reinterpret_cast<const char*>(data), size - 4, off))
    return 0;
  const std::string text = canonical_off(off);
  if(verbose_mode())
    std::fprintf(stderr, "--- canonical OFF ---\n%s---\n", text.c_str());
  fuzz_mesh(text, p);
  fuzz_soup(text, p);
  return 0;
}
