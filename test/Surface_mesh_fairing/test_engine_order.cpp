// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The engine's seams: the result does not depend on the input's vertex
// numbering (the engine renumbers vertices in a cache order of its own, and
// writes back through it), within 1e-12 of the mesh size, for a mesh and a
// soup; which visitors skip the report's extra work.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_triangle_soup.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace P = SMF::parameters;

double diagonal(const std::vector<Point>& p)
{
  const CGAL::Bbox_3 b = CGAL::bbox_3(p.begin(), p.end());
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

// The points and triangles of `m` with vertex i renamed order[i].
std::pair<std::vector<Point>, std::vector<Triangle> > shuffled(const Mesh& m, std::vector<std::size_t>& order)
{
  const std::vector<Point> p = positions(m);
  order.resize(p.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::shuffle(order.begin(), order.end(), std::mt19937(3));
  std::vector<Point> q(p.size());
  for(std::size_t i = 0; i < p.size(); ++i)
    q[order[i]] = p[i];
  std::vector<Triangle> t = triangles_of(m);
  for(Triangle& f : t)
    for(std::size_t& v : f)
      v = order[v];
  return {q, t};
}

// The largest distance between vertex i of `a` and vertex order[i] of `b`, over the diagonal.
double relative_difference(const std::vector<Point>& a, const std::vector<Point>& b,
                           const std::vector<std::size_t>& order)
{
  double d = 0.;
  for(std::size_t i = 0; i < a.size(); ++i)
    d = std::max(d, std::sqrt(CGAL::squared_distance(a[i], b[order[i]])));
  return d / diagonal(a);
}

void check_numbering_free(const Mesh& input)
{
  const auto np = P::number_of_iterations(10).minimal_average_move(0.);
  Mesh m = input;
  const SMF::Fairing_statistics s = SMF::fair_mesh(m, np);
  std::vector<std::size_t> order;
  auto soup = shuffled(input, order);
  Mesh renumbered = make_mesh(soup.first, soup.second);
  const SMF::Fairing_statistics sr = SMF::fair_mesh(renumbered, np);
  std::vector<Point> points = positions(input);
  SMF::fair_triangle_soup(points, triangles_of(input), np);
  SMF::fair_triangle_soup(soup.first, soup.second, np);
  const double mesh_difference = relative_difference(positions(m), positions(renumbered), order);
  const double soup_difference = relative_difference(points, soup.first, order);
  std::cout << "  renumbered mesh " << mesh_difference << ", soup " << soup_difference << " of the diagonal\n";
  SMF_CHECK(mesh_difference <= 1e-12 && soup_difference <= 1e-12);
  SMF_CHECK(s.number_of_iterations == sr.number_of_iterations);
  SMF_CHECK(positions(m) != positions(input));  // it did move
}

void closed_mesh()
{
  Mesh m = make_sphere(4, 1.);
  add_noise(m, 0.3 * mean_edge_length(m), 11);
  check_numbering_free(m);
}

void open_mesh()
{
  Mesh m = make_patch(40, [](double x, double y) { return 0.3 * x * y; });
  add_noise(m, 0.2 * mean_edge_length(m), 12);
  check_numbering_free(m);
}

struct Silent : SMF::Fairing_visitor_base {};
struct Listening : SMF::Fairing_visitor_base
{
  void after_iteration(const SMF::Iteration_report&) {}
};
struct Templated : SMF::Fairing_visitor_base
{
  template <typename R>
  void after_iteration(const R&) {}
};

void visitor_skip()
{
  SMF_CHECK(SMF::internal::skips_report<SMF::Fairing_visitor_base>::value);
  SMF_CHECK(SMF::internal::skips_report<Silent>::value);
  SMF_CHECK(!SMF::internal::skips_report<Listening>::value);
  SMF_CHECK(!SMF::internal::skips_report<Templated>::value);
}

int main()
{
  return run_tests({{"closed mesh: renumbered input, same result", closed_mesh},
                    {"open mesh: renumbered input, same result", open_mesh},
                    {"visitors without after_iteration skip the report", visitor_skip}});
}
