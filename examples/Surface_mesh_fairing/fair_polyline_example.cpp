// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fairs curves alone with Alg. 1: a noisy closed curve in the plane, whose
// first point is repeated as its last, and an open curve in space, whose
// ends stay.
// Usage: fair_polyline_example
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh_fairing/fair_polyline.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
namespace SMF = CGAL::Surface_mesh_fairing;

int main()
{
  const double pi = std::acos(-1.);
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0., 0.02);

  /// [polyline]
  // A closed noisy circle: CGAL's convention, the first point is also the last.
  std::vector<K::Point_2> circle;
  for(int i = 0; i < 64; ++i)
    circle.push_back(K::Point_2(std::cos(2 * pi * i / 64) + noise(rng), std::sin(2 * pi * i / 64) + noise(rng)));
  circle.push_back(circle.front());
  SMF::fair_polyline(circle, SMF::parameters::number_of_iterations(40));

  // An open noisy helix: its two ends do not move.
  std::vector<K::Point_3> helix;
  for(int i = 0; i <= 100; ++i)
    helix.push_back(K::Point_3(std::cos(0.2 * i) + noise(rng), std::sin(0.2 * i) + noise(rng), 0.05 * i));
  const SMF::Fairing_statistics stats = SMF::fair_polyline(helix, SMF::parameters::number_of_iterations(40));
  /// [polyline]

  double radius = 0.;
  for(std::size_t i = 0; i + 1 < circle.size(); ++i)
    radius += std::sqrt(CGAL::squared_distance(circle[i], K::Point_2(0, 0)));
  std::cout << "circle: mean radius " << radius / double(circle.size() - 1) << " (closed: "
            << (circle.front() == circle.back()) << ")\n"
            << "helix: " << stats.number_of_moving_curve_vertices << " inner points faired, "
            << stats.number_of_corners << " ends kept\n";
  return EXIT_SUCCESS;
}
