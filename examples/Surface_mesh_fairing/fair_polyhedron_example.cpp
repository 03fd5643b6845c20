// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fairs a Polyhedron_3 with a schedule of its own, read from any format CGAL reads.
// Usage: fair_polyhedron_example [INPUT [OUTPUT [ITERATIONS]]]
// Exit codes: 0 done, 1 input or output error, 2 bad command line.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/exceptions.h>

#include <cctype>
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
  // ITERATIONS: a whole number, at most 100000.
  char* end = nullptr;
  const unsigned long iterations = argc > 3 ? std::strtoul(argv[3], &end, 10) : SMF::default_number_of_iterations;
  const bool help = argc > 1 && std::string(argv[1]) == "--help";
  if(help || argc > 4 ||
     (argc > 3 && (!std::isdigit(static_cast<unsigned char>(argv[3][0])) || *end != '\0' || iterations > 100000)))
  {
    (help ? std::cout : std::cerr) << "Usage: " << argv[0] << " [INPUT [OUTPUT [ITERATIONS]]], ITERATIONS from 0 to 100000\n";
    return help ? 0 : 2;
  }

  Polyhedron mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh, CGAL::parameters::verbose(false)) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "Error: cannot read " << input << " as a triangle mesh\n";
    return 1;
  }
  std::cout << input << ": " << mesh.size_of_vertices() << " vertices, " << mesh.size_of_facets() << " faces\n";

  try
  {
    // Four curvature iterations for each irregularity iteration.
    const SMF::Fairing_statistics stats = SMF::fair_mesh(
        mesh, SMF::parameters::number_of_iterations(iterations).fairing_schedule(SMF::Fairing_schedule{4, 1}));
    std::cout << stats;
  }
  catch(const CGAL::Precondition_exception& e)  // e.g. a NaN or infinite coordinate
  {
    std::cerr << "Error: cannot fair " << input << ": " << e.message() << "\n";
    return 1;
  }

  if(!CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "Error: cannot write " << output << "\n";
    return 1;
  }
  std::cout << "written to " << output << "\n";
  return 0;
}
