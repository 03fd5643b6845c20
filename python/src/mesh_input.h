// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The arrays of smf.fair_mesh() as the Surface_mesh fair_mesh() reads: the
// vertices in the order of the array, the faces added in the order of the
// array, so that the engine reads the same rings, edges and triangles as it
// does from a Surface_mesh a C++ user builds or reads, and gives the same
// result bit for bit.

#ifndef SMF_PYTHON_MESH_INPUT_H
#define SMF_PYTHON_MESH_INPUT_H

#include "arrays.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cstddef>
#include <string>

namespace smf_python {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

inline std::string face_text(std::size_t f, const std::array<std::size_t, 3>& t)
{
  return "face " + std::to_string(f) + " (" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
         std::to_string(t[2]) + ")";
}

/// The mesh of `vertices` and `faces`.
/// \throws ValueError for a face that repeats a vertex or makes the mesh non-manifold or
/// inconsistently oriented, with what to do about it
inline Mesh mesh_of_arrays(const Coordinates& vertices, const py::handle& faces)
{
  Mesh mesh;
  const std::size_t n = vertices.size();
  const py::array f = as_array(faces);
  mesh.reserve(Mesh::size_type(n), Mesh::size_type(f.ndim() == 2 ? 3 * f.shape(0) / 2 + 3 : 0),
               Mesh::size_type(f.ndim() == 2 ? f.shape(0) : 0));
  std::array<double, 3> p{};
  for_each_coordinate(vertices, [&](std::size_t, std::size_t j, double x) {
    p[j] = x;
    if(j == 2)
      mesh.add_vertex(K::Point_3(p[0], p[1], p[2]));
  });
  std::array<std::size_t, 3> t{};
  for_each_index(faces, "faces", 3, "(m, 3)", n, [&](std::size_t i, std::size_t j, std::size_t v) {
    t[j] = v;
    if(j < 2)
      return;
    if(t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      throw py::value_error(face_text(i, t) + " repeats a vertex");
    const Mesh::Face_index added = mesh.add_face(Mesh::Vertex_index(Mesh::size_type(t[0])),
                                                 Mesh::Vertex_index(Mesh::size_type(t[1])),
                                                 Mesh::Vertex_index(Mesh::size_type(t[2])));
    if(added == Mesh::null_face())
      throw py::value_error(face_text(i, t) +
                            " makes the mesh non-manifold or inconsistently oriented (an edge on more than two "
                            "faces, a vertex where surface sheets meet, or a neighbour's orientation opposite): "
                            "repair the mesh first (CGAL's Polygon_mesh_processing::repair_polygon_soup and "
                            "orient_polygon_soup, or PyMeshLab), or fair it as a soup with fair_triangle_soup()");
  });
  return mesh;
}

/// The edge of `mesh` between the vertices `u` and `v`.
/// \throws ValueError if they share none
inline Mesh::Edge_index mesh_edge(const Mesh& mesh, std::size_t u, std::size_t v, std::size_t row)
{
  const Mesh::Halfedge_index h =
      mesh.halfedge(Mesh::Vertex_index(Mesh::size_type(u)), Mesh::Vertex_index(Mesh::size_type(v)));
  if(h == Mesh::null_halfedge())
    throw py::value_error("features[" + std::to_string(row) + "] = (" + std::to_string(u) + ", " +
                          std::to_string(v) + ") is not an edge of the mesh");
  return mesh.edge(h);
}

} // namespace smf_python

#endif // SMF_PYTHON_MESH_INPUT_H
