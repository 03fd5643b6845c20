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

/// The corner of the other face on the edge of each corner of `f` (faces of
/// `nv` vertices), `no_twin` on a border edge; none where the faces have no
/// halfedge structure (an edge on three faces, or twice in one direction).
inline std::optional<std::vector<Ring_complex::Index> > corner_twins(const Face_array& f, std::size_t nv)
{
  typedef Ring_complex::Index Index;
  const std::size_t nc = 3 * f.size();
  if(nc >= std::size_t(no_twin))
    throw std::length_error("Surface_mesh_fairing: more than 2^32 - 1 halfedges");
  auto ends = [&](std::size_t c) {
    const Index a = corner_vertex(f, c), b = corner_vertex(f, next_corner(c));
    return std::make_pair(std::min(a, b), std::max(a, b));
  };
  // The corners of each edge by its smaller vertex (a counting sort).
  std::vector<Index> first(nv + 1, 0), by_vertex(nc), larger(nc), twin(nc, no_twin);
  for(std::size_t c = 0; c < nc; ++c)
    ++first[ends(c).first + 1];
  for(std::size_t v = 0; v < nv; ++v)
    first[v + 1] += first[v];
  std::vector<Index> fill(first.begin(), first.end() - 1);
  for(std::size_t c = 0; c < nc; ++c)
  {
    const Index slot = fill[ends(c).first]++;
    by_vertex[slot] = Index(c);
    larger[slot] = ends(c).second;
  }
  for(std::size_t v = 0; v < nv; ++v)
    for(Index i = first[v]; i < first[v + 1]; ++i)
      for(Index j = first[v]; j < i; ++j)
        if(larger[i] == larger[j])
        {
          const Index a = by_vertex[i], b = by_vertex[j];
          if(twin[b] != no_twin || corner_vertex(f, a) == corner_vertex(f, b))
            return std::nullopt;
          twin[a] = b;
          twin[b] = a;
        }
  return twin;
}

/// Reads the faces `f` of the points `x` (in mesh units) as read_face_graph()
/// reads all faces of their Surface_mesh, with the vertices `constrained`
/// (flags, or empty) held and the rigidity `rigidity` (or empty); `twin` is
/// corner_twins(). None where the halfedge structure add_face() would build
/// is not unique: a vertex where boundaries or surface sheets meet.
/// \throws CGAL::Precondition_exception for a rigidity out of [0, 1]
class Face_array_reader
{
  typedef Ring_complex::Index Index;

public:
  Face_array_reader(std::vector<Vector_3d> x, const Face_array& f, const std::vector<Index>& twin)
    : f_(f), twin_(twin), at_(f, x.size())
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

  /// The corners of vertex `v` in the order of its fan (halfedges_around_target()),
  /// starting after a border edge if it has one; false unless that fan holds them all.
  bool fan(Index v, std::vector<std::size_t>& corners, bool& border) const
  {
    corners.clear();
    for(Index i = at_.first[v]; i < at_.first[v + 1]; ++i)
    {
      const std::size_t t = at_.incident[i];
      const std::size_t k = f_[t][0] == v ? 0 : f_[t][1] == v ? 1 : 2;
      corners.push_back(3 * t + k);
    }
    // The fan turns from a corner to the one across the edge to its next vertex.
    auto after = [&](std::size_t c) { return twin_[c] == no_twin ? no_twin : Index(next_corner(twin_[c])); };
    auto before = [&](std::size_t c) { return twin_[prev_corner(c)]; };
    std::size_t start = corners.front();
    border = false;
    for(std::size_t c : corners)
      if(before(c) == no_twin)
      {
        if(border)
          return false;  // boundaries meet at v
        border = true;
        start = c;
      }
    std::size_t c = start, turned = 0;
    do
    {
      if(++turned > corners.size())
        return false;
      c = after(c);
    } while(c != no_twin && c != start);
    return turned == corners.size();  // else surface sheets meet at v
  }

  /// Rings of closed fans (sources of the halfedges into v, turning as
  /// halfedges_around_target() does, from the smallest); false where a fan is
  /// not unique. Marks the movable vertices: those of a face, not held.
  bool read_rings(const std::vector<std::uint8_t>& constrained, std::vector<std::uint8_t>& movable)
  {
    const std::size_t nv = rc_.number_of_vertices();
    rc_.ring_begin.assign(nv + 1, 0);
    rc_.ring.reserve(3 * f_.size());
    rc_.has_ring.assign(nv, 0);
    std::vector<std::size_t> corners;
    std::vector<Index> ring;
    for(Index v = 0; v < nv; ++v)
    {
      rc_.ring_begin[v] = Index(rc_.ring.size());
      if(at_.count(v) == 0)
        continue;
      bool border = false;
      if(!fan(v, corners, border))
        return false;
      movable[v] = (constrained.empty() || !constrained[v]) && !is_rigid(rc_.rigidity, v);
      if(border)
        continue;
      // The halfedge into v in the corner's face comes from its previous corner.
      ring.clear();
      std::size_t c = corners.front();
      do
      {
        ring.push_back(vertex(prev_corner(c)));
        c = next_corner(twin_[c]);
      } while(c != corners.front());
      canonical_rotation(ring);
      rc_.ring.insert(rc_.ring.end(), ring.begin(), ring.end());
      rc_.has_ring[v] = 1;
    }
    rc_.ring_begin[nv] = Index(rc_.ring.size());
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
  Vertex_incidence at_;
  Ring_complex rc_;
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_EXTRACT_FROM_FACE_ARRAY_H
