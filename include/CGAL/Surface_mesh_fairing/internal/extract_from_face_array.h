// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A Ring_complex straight from an indexed face array, the same bit for bit as
// read_face_graph() gives for the Surface_mesh that add_face() builds from
// the array face by face: rings in halfedge order, edges in the order
// add_face() creates them, holes from the first border halfedge. Front ends
// that hold arrays (the Python module) read the mesh once, without the
// halfedge structure in between.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_EXTRACT_FROM_FACE_ARRAY_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_EXTRACT_FROM_FACE_ARRAY_H

#include <CGAL/Surface_mesh_fairing/internal/Ring_complex.h>
#include <CGAL/Surface_mesh_fairing/internal/assign_roles.h>
#include <CGAL/Surface_mesh_fairing/internal/rigidity.h>
#include <CGAL/Surface_mesh_fairing/internal/vertex_incidence.h>

#include <boost/range/irange.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

typedef std::vector<std::array<Ring_complex::Index, 3> > Face_array;

/// Corner `c` of a face array is vertex `k = c % 3` of face `c / 3`; its
/// halfedge runs from it to the next corner of the face.
inline std::size_t next_corner(std::size_t c) { return c % 3 == 2 ? c - 2 : c + 1; }
inline std::size_t prev_corner(std::size_t c) { return c % 3 == 0 ? c + 2 : c - 1; }
inline Ring_complex::Index corner_vertex(const Face_array& f, std::size_t c) { return f[c / 3][c % 3]; }

constexpr Ring_complex::Index no_twin = Ring_complex::Index(-1);

/// The corner of vertex `v` in face `t`.
inline std::size_t corner_of(const Face_array& f, std::size_t t, Ring_complex::Index v)
{
  return 3 * t + (f[t][0] == v ? 0 : f[t][1] == v ? 1 : 2);
}

/// The corner of the other face on the edge of each corner of `f` (faces of
/// three distinct vertices, `at` their incidence), `no_twin` on a border
/// edge; none where the faces have no halfedge structure (an edge twice in
/// one direction, as it is on three faces).
inline std::optional<std::vector<Ring_complex::Index> > corner_twins(const Face_array& f, const Vertex_incidence& at)
{
  typedef Ring_complex::Index Index;
  if(3 * f.size() >= std::size_t(no_twin))
    throw std::length_error("Surface_mesh_fairing: more than 2^32 - 1 halfedges");
  std::vector<Index> twin(3 * f.size(), no_twin);
  Index largest = 0;
  for(Index a = 0; a + 1 < at.first.size(); ++a)
    largest = std::max(largest, at.count(a));
  std::vector<std::size_t> corner(largest);
  std::vector<Index> next(largest), prev(largest);  // around a vertex a: the corners of a, the vertices after and before a
  for(Index a = 0; a + 1 < at.first.size(); ++a)
  {
    const Index d = at.count(a);
    for(Index i = 0; i < d; ++i)
    {
      const std::array<Index, 3>& t = f[at.incident[at.first[a] + i]];
      const int k = t[0] == a ? 0 : t[1] == a ? 1 : 2;
      corner[i] = 3 * std::size_t(at.incident[at.first[a] + i]) + std::size_t(k);
      next[i] = t[k == 2 ? 0 : k + 1];
      prev[i] = t[k == 0 ? 2 : k - 1];
    }
    for(Index i = 0; i < d; ++i)
    {
      for(Index j = 0; j < i; ++j)
        if(next[j] == next[i])
          return std::nullopt;
      // The edge from a to next[i] comes back to a in the face where it is before a.
      for(Index j = 0; j < d; ++j)
        if(prev[j] == next[i])
        {
          twin[corner[i]] = Index(prev_corner(corner[j]));
          break;
        }
    }
  }
  return twin;
}

/// Reads the faces `f` of the points `x` (in mesh units) as read_face_graph()
/// reads all faces of their Surface_mesh, with the vertices `constrained`
/// (flags, or empty) held and the rigidity `rigidity` (or empty); `twin` is
/// corner_twins() and `at` the incidence of `f`. None where the halfedge
/// structure add_face() would build is not unique: a vertex where boundaries
/// or surface sheets meet.
/// \throws CGAL::Precondition_exception for a rigidity out of [0, 1]
class Face_array_reader
{
  typedef Ring_complex::Index Index;

public:
  Face_array_reader(std::vector<Vector_3d> x, const Face_array& f, const Vertex_incidence& at,
                    const std::vector<Index>& twin)
    : f_(f), twin_(twin), at_(at)
  {
    if(x.size() >= std::size_t(UINT32_MAX))
      throw std::length_error("Surface_mesh_fairing: more than 2^32 - 1 vertices");
    rc_.x = std::move(x);
    rc_.units.normalize(rc_.x);
  }

  std::optional<Ring_complex> read(const std::vector<std::uint8_t>& constrained, const std::vector<double>& rigidity)
  {
    const std::size_t nv = rc_.number_of_vertices();
    rc_.rigidity = rigidity_values(Vector_map{&rigidity}, boost::irange(std::size_t(0), rigidity.empty() ? 0 : nv));
    std::vector<std::uint8_t> movable(nv, 0);
    if(!read_rings(constrained, movable))
      return std::nullopt;
    std::vector<std::vector<Index> > loops = read_holes();
    rc_.mean_edge_length = mean_edge_length();
    assign_roles(rc_, loops, {}, movable, f_);
    return std::move(rc_);
  }

private:
  struct Vector_map
  {
    const std::vector<double>* values;
    friend double get(const Vector_map& m, std::size_t i) { return (*m.values)[i]; }
  };

  Index vertex(std::size_t c) const { return corner_vertex(f_, c); }

  /// Rings of closed fans: the sources of the halfedges into v as
  /// halfedges_around_target() turns, from the smallest; false where the
  /// fan does not hold all faces of v (boundaries or surface sheets meet).
  /// Marks the movable vertices: those of a face, not held.
  bool read_rings(const std::vector<std::uint8_t>& constrained, std::vector<std::uint8_t>& movable)
  {
    const std::size_t nv = rc_.number_of_vertices();
    rc_.ring_begin.assign(nv + 1, 0);
    rc_.ring.resize(3 * f_.size());  // at most: one entry a corner
    rc_.has_ring.assign(nv, 0);
    std::size_t end = 0;
    for(Index v = 0; v < nv; ++v)
    {
      const Index begin = rc_.ring_begin[v] = Index(end);
      if(at_.count(v) == 0)
        continue;
      movable[v] = (constrained.empty() || !constrained[v]) && !is_rigid(rc_.rigidity, v);
      // The halfedge into v in a corner's face comes from the previous corner; the next face around v is
      // across the edge to the next corner.
      const std::size_t first = corner_of(f_, at_.incident[at_.first[v]], v);
      std::size_t c = first, turned = 0;
      do
      {
        rc_.ring[end++] = vertex(prev_corner(c));
        ++turned;
        c = twin_[c] == no_twin ? std::size_t(no_twin) : next_corner(twin_[c]);
      } while(c != first && c != no_twin);
      const auto ring = rc_.ring.begin();
      if(c == first)
      {
        std::rotate(ring + begin, std::min_element(ring + begin, ring + end), ring + end);  // canonical_rotation()
        rc_.has_ring[v] = 1;
      }
      else
      {
        end = begin;  // a border vertex: turn back to the fan's first face
        for(c = first; twin_[prev_corner(c)] != no_twin; c = twin_[prev_corner(c)])
          ++turned;
      }
      if(turned != at_.count(v))
        return false;
    }
    rc_.ring.resize(end);
    rc_.ring_begin[nv] = Index(end);
    return true;
  }

  /// The holes, each from its first border edge in add_face()'s order: the
  /// targets of the border halfedges, which run against the faces.
  std::vector<std::vector<Index> > read_holes()
  {
    const std::size_t nc = 3 * f_.size();
    std::vector<std::size_t> border_into(rc_.number_of_vertices(), nc);  // the border corner ending at a vertex
    for(std::size_t c = 0; c < nc; ++c)
      if(twin_[c] == no_twin)
        border_into[vertex(next_corner(c))] = c;
    std::vector<std::vector<Index> > loops;
    std::vector<std::uint8_t> walked(nc, 0);
    for(std::size_t c = 0; c < nc; ++c)
    {
      if(twin_[c] != no_twin || walked[c])
        continue;
      std::vector<Index> loop;
      for(std::size_t g = c; !walked[g]; g = border_into[vertex(g)])
      {
        walked[g] = 1;
        loop.push_back(vertex(g));
      }
      loops.push_back(std::move(loop));
    }
    rc_.number_of_boundary_loops = loops.size();
    return loops;
  }

  /// E_avg over the edges in the order add_face() creates them, each from its first corner.
  double mean_edge_length() const
  {
    Mean_edge_length mean;
    for(std::size_t c = 0; c < 3 * f_.size(); ++c)
      if(twin_[c] == no_twin || twin_[c] > c)
        mean.add(rc_.x[vertex(c)], rc_.x[vertex(next_corner(c))]);
    return mean.value();
  }

  const Face_array& f_;
  const std::vector<Index>& twin_;
  const Vertex_incidence& at_;
  Ring_complex rc_;
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_EXTRACT_FROM_FACE_ARRAY_H
