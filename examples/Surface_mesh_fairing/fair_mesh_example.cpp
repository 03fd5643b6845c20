// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fairs a mesh read from any format CGAL reads (off, obj, ply, stl, ts).
// Usage: fair_mesh_example [INPUT [OUTPUT [ITERATIONS]]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMF = CGAL::Surface_mesh_fairing;

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/bunny00.off");
  const std::string output = argc > 2 ? argv[2] : "faired.off";
  const unsigned int iterations = argc > 3 ? unsigned(std::stoul(argv[3])) : 20u;

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "Cannot read a triangle mesh from " << input << "\n";
    return EXIT_FAILURE;
  }
  std::cout << input << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces\n";

  const SMF::Fairing_statistics stats =
      SMF::fair_mesh(mesh, SMF::parameters::number_of_iterations(iterations));
  std::cout << stats;

  if(!CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "Cannot write " << output << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "written to " << output << "\n";
  return EXIT_SUCCESS;
}
