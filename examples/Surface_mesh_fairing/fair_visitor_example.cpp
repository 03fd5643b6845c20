// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Follows the iterations of fair_mesh() with a visitor: prints, per
// iteration, the criterion diffused, H_avg and U_avg at its start and the
// average move (the curves of the paper's Fig. 5).
// Usage: fair_visitor_example [INPUT]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMF = CGAL::Surface_mesh_fairing;

/// [visitor]
struct Logger : SMF::Fairing_visitor_base
{
  std::vector<SMF::Iteration_report> reports;

  void after_iteration(const SMF::Iteration_report& r, const SMF::Vertex_positions&) { reports.push_back(r); }
};
/// [visitor]

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/bunny00.off");
  const unsigned int iterations = 20;

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "Cannot read a triangle mesh from " << input << "\n";
    return EXIT_FAILURE;
  }

  /// [use_visitor]
  Logger logger;
  SMF::fair_mesh(mesh, SMF::parameters::number_of_iterations(iterations).visitor(std::ref(logger)));

  std::cout << "# iteration criterion H_avg U_avg average_move\n";
  for(const SMF::Iteration_report& r : logger.reports)
    std::cout << r.iteration << " "
              << (r.criterion == SMF::Fairing_criterion::CURVATURE ? "curvature" : "irregularity") << " "
              << r.H_avg << " " << r.U_avg << " " << r.average_move << "\n";
  /// [use_visitor]
  return EXIT_SUCCESS;
}
