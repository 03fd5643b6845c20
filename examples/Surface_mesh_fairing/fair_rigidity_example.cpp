// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fairs a noisy range scan whose per-vertex confidence is high in a band
// across its middle, with the confidence as rigidity: the confident band
// stays in place, the moves fade in towards it, the rest is faired.
// Usage: fair_rigidity_example [OUTPUT]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/generators.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;
namespace SMF = CGAL::Surface_mesh_fairing;

int main(int argc, char* argv[])
{
  // A scan of a wavy surface over [-1, 1]^2, with depth noise.
  Mesh mesh;
  const int n = 60;
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0., 0.004);
  CGAL::make_grid(n, n, mesh, [&](int i, int j) {
    const double x = -1. + 2. * i / n, y = -1. + 2. * j / n;
    return Point(x, y, 0.1 * std::sin(3. * x) * std::cos(2. * y) + noise(rng));
  }, true);

  /// [rigidity]
  // The scanner's confidence: 1 in the band |x| < 0.25, falling to 0 at |x| = 0.6.
  Mesh::Property_map<Vertex, float> confidence = mesh.add_property_map<Vertex, float>("v:confidence", 0.f).first;
  for(Vertex v : vertices(mesh))
    confidence[v] = float(std::clamp((0.6 - std::abs(mesh.point(v).x())) / 0.35, 0., 1.));

  const Mesh input = mesh;
  SMF::fair_mesh(mesh, SMF::parameters::vertex_rigidity_map(confidence));
  /// [rigidity]

  double largest_in_band = 0., sum_fading = 0., sum_free = 0.;
  std::size_t fading = 0, free = 0;
  for(Vertex v : vertices(mesh))
  {
    const double move = std::sqrt(CGAL::squared_distance(input.point(v), mesh.point(v)));
    if(confidence[v] == 1.f)
      largest_in_band = std::max(largest_in_band, move);
    else if(confidence[v] > 0.f)
    {
      sum_fading += move;
      ++fading;
    }
    else
    {
      sum_free += move;
      ++free;
    }
  }
  std::cout << "largest move in the confident band: " << largest_in_band << "\n"
            << "mean move where the confidence fades: " << sum_fading / double(fading) << "\n"
            << "mean move elsewhere: " << sum_free / double(free) << "\n";
  if(argc > 1 && !CGAL::IO::write_polygon_mesh(argv[1], mesh, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "Cannot write " << argv[1] << "\n";
    return EXIT_FAILURE;
  }
  return largest_in_band == 0. ? EXIT_SUCCESS : EXIT_FAILURE;
}
