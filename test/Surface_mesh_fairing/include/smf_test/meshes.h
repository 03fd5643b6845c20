// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Meshes that tests and benchmarks generate, so that nothing they run depends
// on files outside the repository, and checks that stay on under NDEBUG.
#ifndef SMF_TEST_MESHES_H
#define SMF_TEST_MESHES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh_fairing/Fairing_visitor_base.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace smf_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef std::array<std::size_t, 3> Triangle;

/// A failed check throws, whatever NDEBUG says; main() turns it into exit 1.
#define SMF_CHECK(cond)                                                                    \
  do {                                                                                     \
    if(!(cond)) {                                                                          \
      std::ostringstream smf_os;                                                           \
      smf_os << __FILE__ << ":" << __LINE__ << ": check failed: " #cond;                  \
      throw std::runtime_error(smf_os.str());                                              \
    }                                                                                      \
  } while(false)

/// Checks |a - b| <= tol and prints both values when it fails.
#define SMF_CHECK_NEAR(a, b, tol)                                                          \
  do {                                                                                     \
    const double smf_a = (a), smf_b = (b), smf_t = (tol);                                  \
    if(!(std::abs(smf_a - smf_b) <= smf_t)) {                                              \
      std::ostringstream smf_os;                                                           \
      smf_os.precision(17);                                                                \
      smf_os << __FILE__ << ":" << __LINE__ << ": " #a " = " << smf_a << " vs " #b " = "  \
             << smf_b << " (tolerance " << smf_t << ")";                                   \
      throw std::runtime_error(smf_os.str());                                              \
    }                                                                                      \
  } while(false)

/// Whether the compiler may contract a * b + c into a fused multiply-add
/// (-march with FMA, aarch64): the same arithmetic compiled twice (in lanes,
/// one vertex at a time) may then round differently.
constexpr bool may_fuse_multiply_add =
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA) || defined(FP_FAST_FMA)
    true;
#else
    false;
#endif

/// a and b are the same double, bit for bit; within 1e-12 (relative, and
/// absolute near 0) where multiply-adds may be fused.
inline bool same_arithmetic(double a, double b)
{
  if(may_fuse_multiply_add)
    return std::abs(a - b) <= 1e-12 * (1. + std::abs(a));
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

/// Runs the named test cases, reports each, and returns the exit status.
inline int run_tests(const std::vector<std::pair<const char*, std::function<void()>>>& cases)
{
  int failed = 0;
  for(const auto& c : cases)
  {
    try
    {
      c.second();
      std::cout << "[ OK ] " << c.first << std::endl;
    }
    catch(const std::exception& e)
    {
      ++failed;
      std::cout << "[FAIL] " << c.first << ": " << e.what() << std::endl;
    }
  }
  std::cout << cases.size() - failed << " passed, " << failed << " failed" << std::endl;
  return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

/// The mesh of a triangle soup (consistently oriented by the caller).
template <typename TM = Mesh>
TM make_mesh(const std::vector<Point>& points, const std::vector<Triangle>& triangles)
{
  TM tm;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, tm);
  SMF_CHECK(num_faces(tm) == triangles.size());
  return tm;
}

/// Regular octahedron inscribed in the sphere (0, r).
template <typename TM = Mesh>
TM make_octahedron(double r)
{
  std::vector<Point> p = {Point(r, 0, 0),  Point(-r, 0, 0), Point(0, r, 0),
                          Point(0, -r, 0), Point(0, 0, r),  Point(0, 0, -r)};
  std::vector<Triangle> t = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                             {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return make_mesh<TM>(p, t);
}

/// Regular tetrahedron inscribed in the sphere (0, r).
template <typename TM = Mesh>
TM make_tetrahedron(double r)
{
  const double s = r / std::sqrt(3.);
  TM tm;
  CGAL::make_tetrahedron(Point(s, s, s), Point(s, -s, -s), Point(-s, s, -s), Point(-s, -s, s), tm);
  return tm;
}

/// Regular icosahedron inscribed in the sphere (0, r).
template <typename TM = Mesh>
TM make_icosahedron(double r)
{
  TM tm;
  CGAL::make_icosahedron(tm, Point(0, 0, 0), r);
  return tm;
}

/// An icosahedron Loop-subdivided `levels` times, projected onto the sphere (0, r).
template <typename TM = Mesh>
TM make_sphere(unsigned int levels, double r)
{
  TM tm = make_icosahedron<TM>(r);
  CGAL::Subdivision_method_3::Loop_subdivision(tm, CGAL::parameters::number_of_iterations(levels));
  auto vpm = get(CGAL::vertex_point, tm);
  for(auto v : vertices(tm))
  {
    const Vector d = get(vpm, v) - CGAL::ORIGIN;
    put(vpm, v, CGAL::ORIGIN + d * (r / std::sqrt(d.squared_length())));
  }
  return tm;
}

/// An open grid patch over [-1,1]^2 with n x n quads split along alternating
/// diagonals, lifted by z = f(x, y).
template <typename TM = Mesh>
TM make_patch(std::size_t n, const std::function<double(double, double)>& f)
{
  std::vector<Point> p;
  std::vector<Triangle> t;
  for(std::size_t j = 0; j <= n; ++j)
    for(std::size_t i = 0; i <= n; ++i)
    {
      const double x = -1. + 2. * double(i) / double(n), y = -1. + 2. * double(j) / double(n);
      p.push_back(Point(x, y, f(x, y)));
    }
  auto id = [n](std::size_t i, std::size_t j) { return j * (n + 1) + i; };
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i)
    {
      const std::size_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if((i + j) % 2 == 0) { t.push_back({a, b, c}); t.push_back({a, c, d}); }
      else                 { t.push_back({a, b, d}); t.push_back({b, c, d}); }
    }
  return make_mesh<TM>(p, t);
}

/// A planar disk-like patch in z = 0 bounded by the polar curve
/// r(theta) = 1 + a cos(2 theta): `rings` rings of `sectors` vertices around a
/// centre vertex. For a > 0.2 the boundary has four inflection points.
template <typename TM = Mesh>
TM make_peanut(std::size_t rings, std::size_t sectors, double a)
{
  const double pi = std::acos(-1.);
  std::vector<Point> p = {Point(0, 0, 0)};
  for(std::size_t k = 1; k <= rings; ++k)
    for(std::size_t i = 0; i < sectors; ++i)
    {
      const double th = 2. * pi * double(i) / double(sectors);
      const double r = (1. + a * std::cos(2. * th)) * double(k) / double(rings);
      p.push_back(Point(r * std::cos(th), r * std::sin(th), 0.));
    }
  auto id = [sectors](std::size_t k, std::size_t i) { return 1 + (k - 1) * sectors + i % sectors; };
  std::vector<Triangle> t;
  for(std::size_t i = 0; i < sectors; ++i)
    t.push_back({0, id(1, i), id(1, i + 1)});
  for(std::size_t k = 1; k < rings; ++k)
    for(std::size_t i = 0; i < sectors; ++i)
    {
      t.push_back({id(k, i), id(k + 1, i), id(k + 1, i + 1)});
      t.push_back({id(k, i), id(k + 1, i + 1), id(k, i + 1)});
    }
  return make_mesh<TM>(p, t);
}

/// The mesh of triangles whose corners are given by position: equal points
/// are one vertex, and each triangle is turned to face along `outward(centroid)`.
template <typename TM = Mesh>
TM make_mesh_of_triangles(const std::vector<std::array<Point, 3> >& triangles,
                          const std::function<Vector(const Point&)>& outward)
{
  std::map<std::array<double, 3>, std::size_t> index;
  std::vector<Point> points;
  std::vector<Triangle> faces;
  for(const auto& t : triangles)
  {
    Triangle f;
    for(int k = 0; k < 3; ++k)
    {
      const auto key = std::array<double, 3>{{t[k].x(), t[k].y(), t[k].z()}};
      const auto it = index.emplace(key, points.size());
      if(it.second)
        points.push_back(t[k]);
      f[k] = it.first->second;
    }
    if(CGAL::cross_product(t[1] - t[0], t[2] - t[0]) * outward(CGAL::centroid(t[0], t[1], t[2])) < 0.)
      std::swap(f[1], f[2]);
    faces.push_back(f);
  }
  return make_mesh<TM>(points, faces);
}

/// The closed surface of the cube [-1, 1]^3, each face an n x n grid of
/// squares split along a diagonal: its 12 edges are sharp (90 degrees) and
/// meet three by three at its 8 corners.
template <typename TM = Mesh>
TM make_cube(std::size_t n)
{
  std::vector<std::array<Point, 3> > t;
  auto at = [n](int axis, double side, std::size_t i, std::size_t j) {
    double c[3];
    c[axis] = side;
    c[(axis + 1) % 3] = -1. + 2. * double(i) / double(n);
    c[(axis + 2) % 3] = -1. + 2. * double(j) / double(n);
    return Point(c[0], c[1], c[2]);
  };
  for(int axis = 0; axis < 3; ++axis)
    for(double side : {-1., 1.})
      for(std::size_t i = 0; i < n; ++i)
        for(std::size_t j = 0; j < n; ++j)
        {
          const Point a = at(axis, side, i, j), b = at(axis, side, i + 1, j), c = at(axis, side, i + 1, j + 1),
                      d = at(axis, side, i, j + 1);
          t.push_back({{a, b, c}});
          t.push_back({{a, c, d}});
        }
  return make_mesh_of_triangles<TM>(t, [](const Point& p) {
    const double ax = std::abs(p.x()), ay = std::abs(p.y()), az = std::abs(p.z());
    return ax >= ay && ax >= az ? Vector(p.x(), 0, 0) : ay >= az ? Vector(0, p.y(), 0) : Vector(0, 0, p.z());
  });
}

/// A closed cylinder of radius 1 and height 2 about the z axis: `sectors`
/// around, `rows` along the side, each cap made of `rings` rings about its
/// centre. Its two rims are sharp (90 degrees), closed, and meet nothing.
template <typename TM = Mesh>
TM make_cylinder(std::size_t sectors, std::size_t rows, std::size_t rings)
{
  const double pi = std::acos(-1.);
  auto rim = [&](std::size_t i, double r, double z) {
    const double a = 2. * pi * double(i % sectors) / double(sectors);
    return Point(r * std::cos(a), r * std::sin(a), z);
  };
  std::vector<std::array<Point, 3> > t;
  for(std::size_t k = 0; k < rows; ++k)
    for(std::size_t i = 0; i < sectors; ++i)
    {
      const double z0 = -1. + 2. * double(k) / double(rows), z1 = -1. + 2. * double(k + 1) / double(rows);
      t.push_back({{rim(i, 1., z0), rim(i + 1, 1., z0), rim(i + 1, 1., z1)}});
      t.push_back({{rim(i, 1., z0), rim(i + 1, 1., z1), rim(i, 1., z1)}});
    }
  for(double z : {-1., 1.})
    for(std::size_t k = 0; k < rings; ++k)
      for(std::size_t i = 0; i < sectors; ++i)
      {
        const double r0 = double(k) / double(rings), r1 = double(k + 1) / double(rings);
        if(k == 0)
          t.push_back({{Point(0, 0, z), rim(i, r1, z), rim(i + 1, r1, z)}});
        else
        {
          t.push_back({{rim(i, r0, z), rim(i, r1, z), rim(i + 1, r1, z)}});
          t.push_back({{rim(i, r0, z), rim(i + 1, r1, z), rim(i + 1, r0, z)}});
        }
      }
  return make_mesh_of_triangles<TM>(t, [](const Point& p) {
    return std::abs(p.z()) > 1. - 1e-12 && p.x() * p.x() + p.y() * p.y() < 1. - 1e-12 ? Vector(0, 0, p.z())
                                                                                      : Vector(p.x(), p.y(), 0);
  });
}

/// A Moebius strip of `n` segments around and 2 rows across (non-orientable).
inline std::pair<std::vector<Point>, std::vector<Triangle>> moebius_soup(std::size_t n, double R,
                                                                         double w)
{
  std::vector<Point> p;
  const double pi = std::acos(-1.);
  for(std::size_t i = 0; i < n; ++i)
    for(int r = -1; r <= 1; ++r)
    {
      const double u = 2. * pi * double(i) / double(n), s = w * r;
      p.push_back(Point((R + s * std::cos(u / 2)) * std::cos(u), (R + s * std::cos(u / 2)) * std::sin(u),
                        s * std::sin(u / 2)));
    }
  std::vector<Triangle> t;
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t j = (i + 1) % n;
    for(std::size_t r = 0; r < 2; ++r)
    {
      // the seam joins row r of the last segment to row 2 - r of the first
      const std::size_t a = 3 * i + r, b = 3 * i + r + 1;
      const std::size_t c = j == 0 ? 3 * j + (2 - r) : 3 * j + r;
      const std::size_t d = j == 0 ? 3 * j + (1 - r) : 3 * j + r + 1;
      t.push_back({a, c, b});
      t.push_back({b, c, d});
    }
  }
  return {p, t};
}

/// Adds N(0, sigma) to every coordinate of every vertex, with a fixed seed.
template <typename TM>
void add_noise(TM& tm, double sigma, unsigned int seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0., sigma);
  auto vpm = get(CGAL::vertex_point, tm);
  for(auto v : vertices(tm))
  {
    const Point p = get(vpm, v);
    const double dx = n(rng), dy = n(rng), dz = n(rng);
    put(vpm, v, Point(p.x() + dx, p.y() + dy, p.z() + dz));
  }
}

template <typename TM>
double mean_edge_length(const TM& tm)
{
  double sum = 0.;
  auto vpm = get(CGAL::vertex_point, tm);
  for(auto e : edges(tm))
    sum += std::sqrt(CGAL::squared_distance(get(vpm, source(e, tm)), get(vpm, target(e, tm))));
  return sum / double(num_edges(tm));
}

/// The triangles of a Surface_mesh as index triples, for a soup of its points.
/// The map a `Surface_mesh::property_map()` lookup found, or an exception:
/// CGAL 5.5 returns a `std::pair<Map, bool>`, CGAL 6 a `std::optional<Map>`.
template <typename Map>
Map found_property_map(const std::pair<Map, bool>& found, const std::string& name)
{
  if(!found.second) throw std::runtime_error("no property map " + name);
  return found.first;
}

template <typename Map>
Map found_property_map(const std::optional<Map>& found, const std::string& name)
{
  if(!found) throw std::runtime_error("no property map " + name);
  return *found;
}

/// The property map of `m` called `name`, which must exist.
template <typename I, typename T>
auto existing_property_map(const Mesh& m, const std::string& name)
{
  return found_property_map(m.template property_map<I, T>(name), name);
}

inline std::vector<Triangle> triangles_of(const Mesh& m)
{
  std::vector<Triangle> triangles;
  for(auto f : faces(m))
  {
    Triangle t;
    std::size_t k = 0;
    for(auto v : vertices_around_face(halfedge(f, m), m))
      t[k++] = std::size_t(v);
    triangles.push_back(t);
  }
  return triangles;
}

template <typename TM>
std::vector<Point> positions(const TM& tm)
{
  std::vector<Point> p;
  for(auto v : vertices(tm))
    p.push_back(get(CGAL::vertex_point, tm, v));
  return p;
}

// RMS distance of the vertices to the sphere of radius r about the origin.
/// The saddle z = 0.3 x y on an n x n grid with noise of 0.2 E_avg (seed `seed`).
inline Mesh noisy_patch(std::size_t n, unsigned int seed)
{
  Mesh m = make_patch(n, [](double x, double y) { return 0.3 * x * y; });
  add_noise(m, 0.2 * mean_edge_length(m), seed);
  return m;
}

inline double rms_sphere_distance(const Mesh& m, double r)
{
  double sum = 0.;
  for(const Point& p : positions(m))
  {
    const double e = std::sqrt((p - CGAL::ORIGIN).squared_length()) - r;
    sum += e * e;
  }
  return std::sqrt(sum / double(num_vertices(m)));
}

/// A visitor that counts, after each iteration, the faces whose normal turned
/// by 90 degrees or more since the previous one (`flips`; faces of zero area
/// before are not counted), and among them the new folds (`folds`): faces
/// that agreed before with the surface around them, the sum of the normals of
/// the faces around their inner vertices.
struct Flip_counter : CGAL::Surface_mesh_fairing::Fairing_visitor_base
{
  typedef CGAL::Surface_mesh_fairing::Vector_3d V3;
  std::vector<std::array<std::size_t, 3> > faces;
  std::vector<std::vector<std::size_t> > faces_around;  // of inner vertices only
  std::vector<V3> previous;
  std::size_t flips = 0, folds = 0;

  template <typename TM>
  explicit Flip_counter(const TM& tm) : faces_around(num_vertices(tm))
  {
    for(auto f : CGAL::faces(tm))
    {
      std::array<std::size_t, 3> t;
      std::size_t k = 0;
      for(auto v : vertices_around_face(halfedge(f, tm), tm))
      {
        t[k++] = std::size_t(v);
        if(!CGAL::is_border(v, tm))
          faces_around[std::size_t(v)].push_back(faces.size());
      }
      faces.push_back(t);
    }
    for(const Point& p : positions(tm))
      previous.push_back(V3(p.x(), p.y(), p.z()));
  }

  V3 normal(std::size_t f, const std::vector<V3>& x) const
  {
    const auto& t = faces[f];
    return (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]);
  }

  void after_iteration(const CGAL::Surface_mesh_fairing::Iteration_report&,
                       const CGAL::Surface_mesh_fairing::Vertex_positions& positions)
  {
    std::vector<V3> x(positions.size());
    for(std::size_t i = 0; i < x.size(); ++i)
      x[i] = positions[i];
    for(std::size_t f = 0; f < faces.size(); ++f)
    {
      const V3 n0 = normal(f, previous), n1 = normal(f, x);
      if(!(n0.squaredNorm() > 0.) || n0.dot(n1) > 0.)
        continue;
      ++flips;
      V3 around = V3::Zero();
      bool any = false;
      for(std::size_t v : faces[f])
        for(std::size_t g : faces_around[v])
        {
          around += normal(g, previous);
          any = true;
        }
      folds += !any || n0.dot(around) > 0.;
    }
    previous.swap(x);
  }
};

} // namespace smf_test

#endif // SMF_TEST_MESHES_H
