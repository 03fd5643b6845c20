// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// fair_polyline(): Alg. 1 on closed and open polylines of Point_2 and Point_3.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_polyline.h>

#include <limits>
#include <numeric>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace P = SMF::parameters;
typedef K::Point_2 Point_2;

const double pi = std::acos(-1.);

// A closed circle of n points (the first repeated as the last), radius
// 1 + noise, with points shifted along the circle too.
std::vector<Point_2> noisy_circle(std::size_t n, double sigma, unsigned int seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0., sigma);
  std::vector<Point_2> c;
  for(std::size_t i = 0; i < n; ++i)
  {
    const double a = 2. * pi * (double(i) + 2. * noise(rng)) / double(n), r = 1. + noise(rng);
    c.push_back(Point_2(r * std::cos(a), r * std::sin(a)));
  }
  c.push_back(c.front());
  return c;
}

template <typename Range>
void radius_stats(const Range& c, double& mean, double& deviation)
{
  std::vector<double> r;
  for(std::size_t i = 0; i + 1 < c.size(); ++i)
    r.push_back(std::sqrt(CGAL::squared_distance(c[i], typename Range::value_type(CGAL::ORIGIN))));
  mean = std::accumulate(r.begin(), r.end(), 0.) / double(r.size());
  deviation = 0.;
  for(double x : r)
    deviation += (x - mean) * (x - mean);
  deviation = std::sqrt(deviation / double(r.size()));
}

// Coefficient of variation of the segment lengths.
template <typename Range>
double spacing_variation(const Range& c)
{
  std::vector<double> l;
  for(std::size_t i = 0; i + 1 < c.size(); ++i)
    l.push_back(std::sqrt(CGAL::squared_distance(c[i], c[i + 1])));
  const double mean = std::accumulate(l.begin(), l.end(), 0.) / double(l.size());
  double v = 0.;
  for(double x : l)
    v += (x - mean) * (x - mean);
  return std::sqrt(v / double(l.size())) / mean;
}

// A noisy closed circle becomes round and evenly spaced, keeps its radius
// (no shrinking) and stays closed; the visitor sees every iteration.
void closed_circle()
{
  std::vector<Point_2> c = noisy_circle(48, 0.03, 1);
  const std::vector<Point_2> noisy = c;
  struct Count : SMF::Fairing_visitor_base
  {
    std::size_t calls = 0, positions = 0;
    void after_iteration(const SMF::Iteration_report&, const SMF::Vertex_positions& x)
    {
      ++calls;
      positions = x.size();
    }
  } count;
  const auto s = SMF::fair_polyline(c, P::number_of_iterations(60).visitor(std::ref(count)));
  double r0, d0, r1, d1;
  radius_stats(noisy, r0, d0);
  radius_stats(c, r1, d1);
  std::cout << "  radius " << r0 << " +- " << d0 << " -> " << r1 << " +- " << d1 << ", spacing variation "
            << spacing_variation(noisy) << " -> " << spacing_variation(c) << std::endl;
  SMF_CHECK(c.back() == c.front());
  SMF_CHECK(std::abs(r1 / r0 - 1.) < 0.01);
  SMF_CHECK(d1 < 0.7 * d0);  // the zigzag goes; the lowest modes diffuse slowly (0.015 after 400 iterations)
  SMF_CHECK(spacing_variation(c) < 0.5 * spacing_variation(noisy));
  SMF_CHECK(s.number_of_iterations == 60 && count.calls == 60 && count.positions == 48);
  SMF_CHECK(s.number_of_curves == 1 && s.number_of_corners == 0 && s.number_of_moving_curve_vertices == 48);
  SMF_CHECK(s.number_of_moving_inner_vertices == 0);
}

// The same circle as Point_3 in the plane z = 0 gives the same result, in the plane.
void planar_and_spatial_agree()
{
  std::vector<Point_2> c2 = noisy_circle(32, 0.03, 2);
  std::vector<Point> c3;
  for(const Point_2& p : c2)
    c3.push_back(Point(p.x(), p.y(), 0.));
  const auto np = P::number_of_iterations(20);
  SMF::fair_polyline(c2, np);
  SMF::fair_polyline(c3, np);
  for(std::size_t i = 0; i < c2.size(); ++i)
    SMF_CHECK(c3[i].x() == c2[i].x() && c3[i].y() == c2[i].y() && c3[i].z() == 0.);
}

// Signs of the turning of an open planar polyline at its inner points.
std::size_t inflections(const std::vector<Point_2>& c)
{
  std::size_t n = 0;
  int last = 0;
  for(std::size_t i = 1; i + 1 < c.size(); ++i)
  {
    const int s = CGAL::orientation(c[i - 1], c[i], c[i + 1]) == CGAL::LEFT_TURN ? 1 : -1;
    n += last != 0 && s != last;
    last = s;
  }
  return n;
}

double roughness(const std::vector<Point_2>& c)
{
  double sum = 0.;
  for(std::size_t i = 1; i + 1 < c.size(); ++i)
    sum += (c[i - 1] - c[i] + (c[i + 1] - c[i])).squared_length();
  return sum;
}

// An open noisy sine wave keeps its ends and its inflection points (Sec. 2.1,
// property (6)) and becomes smoother.
void open_wave()
{
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0., 0.01);
  std::vector<Point_2> clean, c;
  for(std::size_t i = 0; i <= 80; ++i)
  {
    const double x = 4. * pi * double(i) / 80.;
    clean.push_back(Point_2(x, 0.5 * std::sin(x)));
    c.push_back(Point_2(x + noise(rng), 0.5 * std::sin(x) + noise(rng)));
  }
  const std::vector<Point_2> noisy = c;
  const auto s = SMF::fair_polyline(c, P::number_of_iterations(100).minimal_move_decrease(0.));
  std::cout << "  inflections " << inflections(clean) << " (clean), " << inflections(noisy) << " (noisy), "
            << inflections(c) << " (faired); roughness " << roughness(noisy) << " -> " << roughness(c) << std::endl;
  SMF_CHECK(c.front() == noisy.front() && c.back() == noisy.back());
  SMF_CHECK(inflections(c) == inflections(clean));
  SMF_CHECK(roughness(c) < 0.2 * roughness(noisy));
  SMF_CHECK(s.number_of_corners == 2 && s.number_of_moving_curve_vertices == 79);
}

// Regular polygons keep their shape; without preserve_curve_area, Alg. 1 as
// printed sends the vertices of a triangle to its centre (every vertex is
// beyond the curvature peak, and step 4 takes the root on the ascending branch).
void regular_polygons_keep_their_size()
{
  for(std::size_t n = 3; n <= 8; ++n)
  {
    std::vector<Point_2> c;
    for(std::size_t i = 0; i <= n; ++i)
      c.push_back(Point_2(std::cos(2. * pi * double(i % n) / double(n)), std::sin(2. * pi * double(i % n) / double(n))));
    std::vector<Point_2> printed = c;
    SMF::fair_polyline(c, P::number_of_iterations(20));
    SMF::fair_polyline(printed, P::number_of_iterations(20).preserve_curve_area(false));
    double r, d, rp, dp;
    radius_stats(c, r, d);
    radius_stats(printed, rp, dp);
    SMF_CHECK_NEAR(r, 1., 1e-9);
    if(n == 3)
      SMF_CHECK(rp < 1e-6);
    if(n >= 5)
      SMF_CHECK_NEAR(rp, 1., 1e-9);
  }
}

// Constrained points stay; degenerate polylines are left alone; a NaN is
// refused before anything is written.
void constraints_and_degenerate_input()
{
  std::vector<Point_2> c = noisy_circle(24, 0.05, 4);
  const std::vector<Point_2> noisy = c;
  std::vector<std::uint8_t> fixed(c.size(), 0);
  fixed[5] = fixed[6] = 1;
  SMF::fair_polyline(c, P::number_of_iterations(10).vertex_is_constrained_map(
                            CGAL::make_property_map(fixed)));
  SMF_CHECK(c[5] == noisy[5] && c[6] == noisy[6] && c[7] != noisy[7]);

  for(std::size_t n : {0, 1, 2})
  {
    std::vector<Point_2> d;
    for(std::size_t i = 0; i < n; ++i)
      d.push_back(Point_2(double(i), 0.));
    const std::vector<Point_2> before = d;
    const auto s = SMF::fair_polyline(d);
    SMF_CHECK(d == before && s.number_of_moving_curve_vertices == 0);
  }
  std::vector<Point_2> two = {Point_2(0, 0), Point_2(1, 0), Point_2(0, 0)};  // closed, 2 vertices
  const auto s2 = SMF::fair_polyline(two);
  SMF_CHECK(two[1] == Point_2(1, 0) && s2.number_of_moving_curve_vertices == 0);

  std::vector<Point_2> bad = noisy;
  bad[3] = Point_2(std::numeric_limits<double>::quiet_NaN(), 0.);
  const std::vector<Point_2> bad_before = bad;
  bool threw = false;
  try
  {
    SMF::fair_polyline(bad);
  }
  catch(const CGAL::Precondition_exception&)
  {
    threw = true;
  }
  SMF_CHECK(threw);
  for(std::size_t i = 0; i < bad.size(); ++i)
    SMF_CHECK(i == 3 || bad[i] == bad_before[i]);
}

int main()
{
  return run_tests({{"closed noisy circle", closed_circle},
                    {"Point_2 = Point_3 in the plane", planar_and_spatial_agree},
                    {"open wave: ends and inflections kept", open_wave},
                    {"regular polygons keep their size", regular_polygons_keep_their_size},
                    {"constraints and degenerate input", constraints_and_degenerate_input}});
}
