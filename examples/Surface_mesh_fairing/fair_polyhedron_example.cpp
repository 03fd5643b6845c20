// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fairs a Polyhedron_3 with a schedule of its own, read from any format CGAL reads.
// Usage: fair_polyhedron_example [INPUT [OUTPUT [ITERATIONS]]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polyhedron_3<K> Polyhedron;
namespace SMF = CGAL::Surface_mesh_fairing;

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/bunny00.off");
  const std::string output = argc > 2 ? argv[2] : "faired_polyhedron.off";
  const unsigned int iterations = argc > 3 ? unsigned(std::stoul(argv[3])) : 20u;

  Polyhedron poly;
  if(!CGAL::IO::read_polygon_mesh(input, poly) || !CGAL::is_triangle_mesh(poly))
  {
    std::cerr << "Cannot read a triangle mesh from " << input << "\n";
    return EXIT_FAILURE;
  }
  std::cout << input << ": " << poly.size_of_vertices() << " vertices, " << poly.size_of_facets()
            << " faces\n";

  // Four curvature iterations for each irregularity iteration.
  const SMF::Fairing_statistics stats = SMF::fair_mesh(
      poly, SMF::parameters::number_of_iterations(iterations).fairing_schedule(SMF::Fairing_schedule{4, 1}));
  std::cout << stats;

  if(!CGAL::IO::write_polygon_mesh(output, poly, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "Cannot write " << output << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "written to " << output << "\n";
  return EXIT_SUCCESS;
}
