// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The ways to pass parameters to fair_mesh(): chained named parameters, the
// presets of the user manual, a preset chosen by name, a pack joined to one
// of CGAL's, and one pack handed to a CGAL function as well. Measures
// H_avg and U_avg before and after with fairing_criteria().
// Usage: fair_parameters_example [INPUT]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/fairing_criteria.h>
#include <CGAL/Surface_mesh_fairing/presets.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace PMP = CGAL::Polygon_mesh_processing;

void print(const char* what, const Mesh& mesh)
{
  /// [criteria]
  const SMF::Fairing_criteria c = SMF::fairing_criteria(mesh);
  std::cout << what << ": H_avg " << c.H_avg << ", U_avg " << c.U_avg << " over "
            << c.number_of_moving_vertices << " vertices\n";
  /// [criteria]
}

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/bunny00.off");

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "Cannot read a triangle mesh from " << input << "\n";
    return EXIT_FAILURE;
  }
  print("input", mesh);

  Mesh chained = mesh;
  /// [chained]
  auto is_fixed = chained.add_property_map<Mesh::Vertex_index, bool>("v:fixed", false).first;
  SMF::fair_mesh(chained, SMF::parameters::number_of_iterations(12)
                              .curvature_diffusion_rate(0.2)
                              .fairing_schedule(SMF::Fairing_schedule{2, 1})
                              .vertex_is_constrained_map(is_fixed));
  /// [chained]
  print("chained parameters", chained);

  Mesh noisy_input = mesh;
  /// [preset]
  SMF::fair_mesh(noisy_input, SMF::presets::noise().number_of_iterations(40));
  /// [preset]
  print("noise preset, 40 iterations", noisy_input);

  Mesh joined = mesh;
  /// [combine]
  const auto cgal_np = CGAL::parameters::number_of_iterations(30).vertex_point_map(get(CGAL::vertex_point, joined));
  SMF::fair_mesh(joined, SMF::parameters::combine(SMF::presets::regularity(), cgal_np));
  /// [combine]
  print("regularity preset joined to a CGAL pack", joined);

  Mesh shared = mesh;
  /// [cgal_function]
  const auto np = SMF::parameters::number_of_iterations(3).curvature_diffusion_rate(0.2);
  SMF::fair_mesh(shared, np);
  // A named pack of the package goes to the range form of a CGAL function;
  // PMP::tangential_relaxation(shared, np) would pick the range form with
  // `shared` as the range and fail to compile. A temporary pack works too.
  PMP::tangential_relaxation(vertices(shared), shared, np);
  PMP::tangential_relaxation(shared, SMF::parameters::number_of_iterations(3));
  /// [cgal_function]
  print("faired, then relaxed by PMP", shared);
  return EXIT_SUCCESS;
}
