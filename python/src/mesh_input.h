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
#include <CGAL/Surface_mesh_fairing/internal/extract_from_face_array.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>
#include <algorithm>

namespace smf_python {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace I = SMF::internal;

inline std::string face_text(std::size_t f, const std::array<std::size_t, 3>& t)
{
  return "face " + std::to_string(f) + " (" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
         std::to_string(t[2]) + ")";
}

/// The faces of `faces` (checked: indices in [0, n), three distinct a face).
inline I::Face_array face_array(const py::handle& faces, std::size_t n)
{
  I::Face_array f;
  const py::array a = as_array(faces);
  f.resize(a.ndim() == 2 ? std::size_t(a.shape(0)) : 0);
  for_each_index(faces, "faces", 3, "(m, 3)", n, [&](std::size_t i, std::size_t j, std::size_t v) {
    f[i][j] = I::Ring_complex::Index(v);
    if(j == 2 && (f[i][0] == f[i][1] || f[i][1] == f[i][2] || f[i][0] == f[i][2]))
      throw py::value_error(face_text(i, {f[i][0], f[i][1], f[i][2]}) + " repeats a vertex");
  });
  return f;
}

/// The faces `f` added one by one with `add_face()`, as a C++ user does; ValueError for one it refuses.
inline void add_faces_one_by_one(Mesh& mesh, const I::Face_array& f)
{
  for(std::size_t i = 0; i < f.size(); ++i)
    if(mesh.add_face(Mesh::Vertex_index(f[i][0]), Mesh::Vertex_index(f[i][1]), Mesh::Vertex_index(f[i][2])) ==
       Mesh::null_face())
      throw py::value_error(face_text(i, {f[i][0], f[i][1], f[i][2]}) +
                            " makes the mesh non-manifold or inconsistently oriented (an edge on more than two "
                            "faces, a vertex where surface sheets meet, or a neighbour's orientation opposite): "
                            "repair the mesh first (CGAL's Polygon_mesh_processing::repair_polygon_soup and "
                            "orient_polygon_soup, or PyMeshLab), or fair it as a soup with fair_triangle_soup()");
}

/// The faces `f` linked at once into the halfedge structure that adding them one by one with `add_face()` makes
/// (the same edges, halfedges and faces in the same order, so that everything read from it is the same), in time
/// linear in the size of the mesh; `twin` is I::corner_twins(). Returns false, with `mesh` to be rebuilt, where
/// that structure is not unique: a vertex where boundaries or surface sheets meet.
inline bool link_faces(Mesh& mesh, const I::Face_array& f, const std::vector<I::Ring_complex::Index>& twin)
{
  typedef Mesh::size_type Index;
  typedef Mesh::Halfedge_index Halfedge;
  const Index none = I::no_twin;
  const std::size_t nv = mesh.number_of_vertices(), nc = 3 * f.size();
  auto vertex = [&](std::size_t c) { return I::corner_vertex(f, c); };
  std::size_t ne = 0;
  for(std::size_t c = 0; c < nc; ++c)
    ne += twin[c] == none || twin[c] > c;
  mesh.resize(Index(nv), Index(ne), Index(f.size()));
  // add_face() numbers edges as it meets them, its face's halfedge first, from the corner's vertex.
  std::vector<Index> halfedge_of(nc, none);
  Index e = 0;
  for(std::size_t c = 0; c < nc; ++c)
    if(halfedge_of[c] == none)
    {
      const Halfedge h(2 * e++);
      mesh.set_target(h, Mesh::Vertex_index(vertex(I::next_corner(c))));
      mesh.set_target(mesh.opposite(h), Mesh::Vertex_index(vertex(c)));
      halfedge_of[c] = Index(h);
      if(twin[c] != none)
        halfedge_of[twin[c]] = Index(mesh.opposite(h));
      else
        mesh.set_face(mesh.opposite(h), Mesh::null_face());
    }
  std::vector<Halfedge> border_out(nv);  // the border halfedge leaving each vertex
  for(std::size_t c = 0; c < nc; ++c)
  {
    const Halfedge h(halfedge_of[c]);
    const Mesh::Vertex_index v(vertex(I::next_corner(c)));
    mesh.set_face(h, Mesh::Face_index(Index(c / 3)));
    mesh.set_next(h, Halfedge(halfedge_of[I::next_corner(c)]));
    mesh.set_halfedge(v, h);
    if(twin[c] != none)
      continue;
    if(border_out[std::size_t(v)] != Mesh::null_halfedge())
      return false;  // boundaries meet at the vertex
    border_out[std::size_t(v)] = mesh.opposite(h);
  }
  for(std::size_t c = 0; c < nc; c += 3)
    mesh.set_halfedge(Mesh::Face_index(Index(c / 3)), Halfedge(halfedge_of[c + 2]));
  for(std::size_t c = 0; c < nc; ++c)
    if(twin[c] == none)
    {
      const Halfedge b = mesh.opposite(Halfedge(halfedge_of[c]));  // the border halfedge towards vertex(c)
      mesh.set_next(b, border_out[vertex(c)]);
      mesh.set_halfedge(Mesh::Vertex_index(vertex(c)), b);
    }
  // One fan a vertex: turning around it meets all its incoming halfedges, one a corner of the vertex's
  // face before it and one a border edge.
  std::vector<Index> degree(nv, 0);
  for(std::size_t c = 0; c < nc; ++c)
  {
    ++degree[vertex(I::next_corner(c))];
    if(twin[c] == none)
      ++degree[vertex(c)];
  }
  for(std::size_t v = 0; v < nv; ++v)
  {
    const Halfedge h = mesh.halfedge(Mesh::Vertex_index(Index(v)));
    if(h == Mesh::null_halfedge())
      continue;
    Index around = 0;
    Halfedge g = h;
    do
    {
      g = mesh.opposite(mesh.next(g));
      if(++around > degree[v])
        return false;
    } while(g != h);
    if(around != degree[v])
      return false;  // surface sheets meet at the vertex
  }
  return true;
}

/// The positions of `vertices`, as the engine reads them.
inline std::vector<SMF::Vector_3d> positions_of(const Coordinates& vertices)
{
  std::vector<SMF::Vector_3d> x(vertices.size());
  std::array<double, 3> p{};
  for_each_coordinate(vertices, [&](std::size_t i, std::size_t j, double c) {
    p[j] = c;
    if(j == 2)
      x[i] = SMF::Vector_3d(p[0], p[1], p[2]);
  });
  return x;
}

/// The mesh of `vertices` and the faces `f`, the vertices in the order of the array, the faces as `add_face()`
/// adds them in the order of the array.
/// \throws ValueError for a face that makes the mesh non-manifold or inconsistently oriented, with what to do
inline Mesh mesh_of_arrays(const Coordinates& vertices, const I::Face_array& f)
{
  const std::size_t n = vertices.size();
  auto points = [&](Mesh& mesh) {
    mesh.resize(Mesh::size_type(n), 0, 0);
    std::array<double, 3> p{};
    for_each_coordinate(vertices, [&](std::size_t i, std::size_t j, double x) {
      p[j] = x;
      if(j == 2)
        mesh.point(Mesh::Vertex_index(Mesh::size_type(i))) = K::Point_3(p[0], p[1], p[2]);
    });
  };
  Mesh mesh;
  points(mesh);
  const auto twin = I::corner_twins(f, I::Vertex_incidence(f, n));
  if(twin && link_faces(mesh, f, *twin))
    return mesh;
  Mesh one_by_one;  // where the structure is not unique, or to say which face add_face() refuses
  points(one_by_one);
  add_faces_one_by_one(one_by_one, f);
  return one_by_one;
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
