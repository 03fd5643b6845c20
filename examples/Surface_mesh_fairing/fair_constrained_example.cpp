// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fairs a mesh but keeps the vertices of its upper half in place: they never
// move, but still count as neighbours of the vertices that do.
// Usage: fair_constrained_example [INPUT]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/bounding_box.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMF = CGAL::Surface_mesh_fairing;

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/bunny00.off");

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "Cannot read a triangle mesh from " << input << "\n";
    return EXIT_FAILURE;
  }

  /// [constrain]
  const K::Iso_cuboid_3 box = CGAL::bounding_box(mesh.points().begin(), mesh.points().end());
  const double middle = (box.ymin() + box.ymax()) / 2;

  Mesh::Property_map<Mesh::Vertex_index, bool> is_fixed =
      mesh.add_property_map<Mesh::Vertex_index, bool>("v:fixed", false).first;
  for(Mesh::Vertex_index v : vertices(mesh))
    put(is_fixed, v, mesh.point(v).y() > middle);

  const SMF::Fairing_statistics stats =
      SMF::fair_mesh(mesh, SMF::parameters::vertex_is_constrained_map(is_fixed));
  /// [constrain]

  std::cout << stats.number_of_moving_inner_vertices << " inner and "
            << stats.number_of_moving_curve_vertices << " boundary vertices of "
            << num_vertices(mesh) << " moved\n";
  return EXIT_SUCCESS;
}
