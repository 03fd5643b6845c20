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
#include <vector>
#include <algorithm>

namespace smf_python {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

inline std::string face_text(std::size_t f, const std::array<std::size_t, 3>& t)
{
  return "face " + std::to_string(f) + " (" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
         std::to_string(t[2]) + ")";
}

/// The faces of `faces` (checked: indices in [0, n), three distinct a face) as a flat array.
inline std::vector<Mesh::size_type> face_array(const py::handle& faces, std::size_t n)
{
  std::vector<Mesh::size_type> f;
  const py::array a = as_array(faces);
  f.reserve(a.ndim() == 2 ? std::size_t(3 * a.shape(0)) : 0);
  for_each_index(faces, "faces", 3, "(m, 3)", n, [&](std::size_t i, std::size_t j, std::size_t v) {
    f.push_back(Mesh::size_type(v));
    if(j == 2 && (f[3 * i] == f[3 * i + 1] || f[3 * i + 1] == f[3 * i + 2] || f[3 * i] == f[3 * i + 2]))
      throw py::value_error(face_text(i, {f[3 * i], f[3 * i + 1], f[3 * i + 2]}) + " repeats a vertex");
  });
  return f;
}

/// The faces `f` added one by one with `add_face()`, as a C++ user does; ValueError for one it refuses.
inline void add_faces_one_by_one(Mesh& mesh, const std::vector<Mesh::size_type>& f)
{
  for(std::size_t i = 0; 3 * i < f.size(); ++i)
    if(mesh.add_face(Mesh::Vertex_index(f[3 * i]), Mesh::Vertex_index(f[3 * i + 1]),
                     Mesh::Vertex_index(f[3 * i + 2])) == Mesh::null_face())
      throw py::value_error(face_text(i, {f[3 * i], f[3 * i + 1], f[3 * i + 2]}) +
                            " makes the mesh non-manifold or inconsistently oriented (an edge on more than two "
                            "faces, a vertex where surface sheets meet, or a neighbour's orientation opposite): "
                            "repair the mesh first (CGAL's Polygon_mesh_processing::repair_polygon_soup and "
                            "orient_polygon_soup, or PyMeshLab), or fair it as a soup with fair_triangle_soup()");
}

/// The faces `f` linked at once into the halfedge structure that adding them one by one with `add_face()` makes
/// (the same edges, halfedges and faces in the same order, so that everything read from it is the same), in time
/// linear in the size of the mesh. Returns false, with `mesh` to be rebuilt, where that structure is not unique
/// or `add_face()` would refuse a face: an edge on more than two faces or twice in one direction, a vertex where
/// boundaries or surface sheets meet.
inline bool link_faces(Mesh& mesh, const std::vector<Mesh::size_type>& f)
{
  typedef Mesh::size_type Index;
  typedef Mesh::Halfedge_index Halfedge;
  const Index none = Index(-1);
  const std::size_t nv = mesh.number_of_vertices(), nc = f.size();  // nc face corners, corner c = 3 face + k
  auto next_corner = [](std::size_t c) { return c % 3 == 2 ? c - 2 : c + 1; };
  // The corners of each edge, by its smaller vertex (a counting sort); the twin of a corner is the other
  // corner of its edge.
  std::vector<Index> first(nv + 1, 0), by_vertex(nc), larger(nc), twin(nc, none);
  for(std::size_t c = 0; c < nc; ++c)
    ++first[std::min(f[c], f[next_corner(c)]) + 1];
  for(std::size_t v = 0; v < nv; ++v)
    first[v + 1] += first[v];
  std::vector<Index> fill(first.begin(), first.end() - 1);
  for(std::size_t c = 0; c < nc; ++c)
  {
    const Index a = f[c], b = f[next_corner(c)], slot = fill[std::min(a, b)]++;
    by_vertex[slot] = Index(c);
    larger[slot] = std::max(a, b);
  }
  std::size_t ne = 0;
  for(std::size_t v = 0; v < nv; ++v)
    for(Index i = first[v]; i < first[v + 1]; ++i)
    {
      ++ne;
      for(Index j = first[v]; j < i; ++j)
        if(larger[i] == larger[j])
        {
          const Index a = by_vertex[i], b = by_vertex[j];
          if(twin[b] != none || f[a] == f[b])
            return false;  // a third face on the edge, or the same direction twice
          twin[a] = b;
          twin[b] = a;
          --ne;
        }
    }
  mesh.resize(Index(nv), Index(ne), Index(nc / 3));
  // add_face() numbers edges as it meets them, its face's halfedge first, from the corner's vertex.
  std::vector<Index> halfedge_of(nc, none);
  Index e = 0;
  for(std::size_t c = 0; c < nc; ++c)
    if(halfedge_of[c] == none)
    {
      const Halfedge h(2 * e++);
      mesh.set_target(h, Mesh::Vertex_index(f[next_corner(c)]));
      mesh.set_target(mesh.opposite(h), Mesh::Vertex_index(f[c]));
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
    const Mesh::Vertex_index v(f[next_corner(c)]);
    mesh.set_face(h, Mesh::Face_index(Index(c / 3)));
    mesh.set_next(h, Halfedge(halfedge_of[next_corner(c)]));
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
      const Halfedge b = mesh.opposite(Halfedge(halfedge_of[c]));  // the border halfedge towards f[c]
      mesh.set_next(b, border_out[f[c]]);
      mesh.set_halfedge(Mesh::Vertex_index(f[c]), b);
    }
  // One fan a vertex: turning around it meets all its incoming halfedges, one a corner of the vertex's
  // face before it and one a border edge.
  std::vector<Index> degree(nv, 0);
  for(std::size_t c = 0; c < nc; ++c)
  {
    ++degree[f[next_corner(c)]];
    if(twin[c] == none)
      ++degree[f[c]];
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

/// The mesh of `vertices` and `faces`, the vertices in the order of the array, the faces as `add_face()` adds
/// them in the order of the array.
/// \throws ValueError for a face that repeats a vertex or makes the mesh non-manifold or inconsistently oriented,
/// with what to do about it
inline Mesh mesh_of_arrays(const Coordinates& vertices, const py::handle& faces)
{
  const std::size_t n = vertices.size();
  const std::vector<Mesh::size_type> f = face_array(faces, n);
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
  if(link_faces(mesh, f))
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
