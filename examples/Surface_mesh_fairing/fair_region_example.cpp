// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fairs only a region of a mesh: the faces within a ball about a vertex.
// Its border is held by default; with fair_region_border it is faired as a
// curve, like a boundary loop.
// Usage: fair_region_example [INPUT [OUTPUT]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMF = CGAL::Surface_mesh_fairing;

int main(int argc, char* argv[])
{
  Mesh mesh;
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/bunny00.off");
  if(!CGAL::IO::read_polygon_mesh(input, mesh) || !CGAL::is_triangle_mesh(mesh) || is_empty(mesh))
  {
    std::cerr << "Cannot read a triangle mesh from " << input << "\n";
    return EXIT_FAILURE;
  }

  /// [region]
  // The faces whose three vertices lie within 0.02 of the first vertex.
  const K::Point_3 centre = mesh.point(*vertices(mesh).begin());
  std::vector<Mesh::Face_index> region;
  for(Mesh::Face_index f : faces(mesh))
  {
    bool inside = true;
    for(Mesh::Vertex_index v : vertices_around_face(halfedge(f, mesh), mesh))
      inside = inside && CGAL::squared_distance(mesh.point(v), centre) < 0.02 * 0.02;
    if(inside)
      region.push_back(f);
  }
  const SMF::Fairing_statistics stats =
      SMF::fair_mesh(region, mesh, SMF::parameters::number_of_iterations(40).fair_region_border(true));
  /// [region]

  std::cout << region.size() << " faces: " << stats.number_of_moving_inner_vertices << " inner and "
            << stats.number_of_moving_curve_vertices << " border vertices faired\n";
  const std::string output = argc > 2 ? argv[2] : "faired_region.off";
  if(!CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "Cannot write " << output << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
