// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fairs a noisy CAD model and keeps its sharp edges: detect_feature_curves()
// finds them on the noisy mesh (a dihedral-angle test on the noisy normals
// would mark thousands of edges) and they are passed as feature curves.
// Usage: fair_features_example [INPUT [OUTPUT]]; without INPUT, CGAL's fandisk
// with noise of 0.3 mean edge lengths.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_fairing/detect_feature_curves.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/presets.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <iostream>
#include <random>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char* argv[])
{
  Mesh mesh;
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/fandisk.off");
  if(!CGAL::IO::read_polygon_mesh(input, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "Cannot read a triangle mesh from " << input << "\n";
    return EXIT_FAILURE;
  }
  if(argc <= 1)  // noise of 0.3 mean edge lengths, with a fixed seed
  {
    double E = 0.;
    for(Mesh::Edge_index e : edges(mesh))
      E += PMP::edge_length(e, mesh);
    E /= double(num_edges(mesh));
    std::mt19937 rng(1);
    std::normal_distribution<double> noise(0., 0.3 * E);
    for(Mesh::Vertex_index v : vertices(mesh))
      mesh.point(v) = mesh.point(v) + K::Vector_3(noise(rng), noise(rng), noise(rng));
  }

  /// [features]
  // Feature curves from noisy input, faired at the noise preset's rates long enough for them to settle.
  Mesh::Property_map<Mesh::Edge_index, bool> is_feature =
      mesh.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
  const SMF::Feature_curves_report found = SMF::detect_feature_curves(mesh, is_feature);

  const SMF::Fairing_statistics stats =
      SMF::fair_mesh(mesh, SMF::presets::noise().number_of_iterations(200).edge_is_constrained_map(is_feature));
  /// [features]

  std::cout << found.feature_edges << " feature edges detected, " << found.corners << " corners; "
            << stats.number_of_iterations << " iterations\n";
  std::cout << stats.number_of_curves << " feature curves between " << stats.number_of_corners << " corners, "
            << stats.number_of_moving_curve_vertices << " vertices on them, "
            << stats.number_of_moving_inner_vertices << " on the faces\n";
  const std::string output = argc > 2 ? argv[2] : "faired_features.off";
  if(!CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "Cannot write " << output << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
