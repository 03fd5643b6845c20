// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fairs a noisy Moebius strip, a non-orientable surface that no halfedge
// data structure holds, given as a triangle soup, and writes the result.
// Usage: fair_triangle_soup_example [OUTPUT]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh_fairing/fair_triangle_soup.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef std::array<std::size_t, 3> Triangle;
namespace SMF = CGAL::Surface_mesh_fairing;

// A strip of `around` x `across` quads, each split in two, whose end is glued
// to its start after half a twist; noise of standard deviation `sigma`.
void noisy_moebius_strip(std::size_t around, std::size_t across, double sigma,
                         std::vector<Point>& points, std::vector<Triangle>& triangles)
{
  const double pi = std::acos(-1.);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0., sigma);
  for(std::size_t i = 0; i < around; ++i)
    for(std::size_t j = 0; j <= across; ++j)
    {
      const double u = 2 * pi * double(i) / double(around);
      const double s = 0.4 * (2 * double(j) / double(across) - 1);  // across, in [-0.4, 0.4]
      const double r = 1 + s * std::cos(u / 2);
      points.push_back(Point(r * std::cos(u) + noise(rng), r * std::sin(u) + noise(rng),
                             s * std::sin(u / 2) + noise(rng)));
    }
  const std::size_t row = across + 1;
  for(std::size_t i = 0; i < around; ++i)
    for(std::size_t j = 0; j < across; ++j)
    {
      // The half twist glues row j of the last segment to row across - j of the first.
      const bool seam = i + 1 == around;
      const std::size_t a = i * row + j, b = a + 1;
      const std::size_t c = seam ? across - j : a + row, d = seam ? c - 1 : c + 1;
      triangles.push_back({a, c, b});
      triangles.push_back({b, c, d});
    }
}

int main(int argc, char* argv[])
{
  const std::string output = argc > 1 ? argv[1] : "faired_moebius.off";
  const unsigned int iterations = 40;

  std::vector<Point> points;
  std::vector<Triangle> triangles;
  noisy_moebius_strip(120, 8, 0.01, points, triangles);

  /// [soup]
  const SMF::Fairing_statistics stats =
      SMF::fair_triangle_soup(points, triangles, SMF::parameters::number_of_iterations(iterations));
  /// [soup]
  std::cout << stats;  // one boundary loop: the Moebius strip's only edge

  if(!CGAL::IO::write_polygon_soup(output, points, triangles, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "Cannot write " << output << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "written to " << output << "\n";
  return EXIT_SUCCESS;
}
