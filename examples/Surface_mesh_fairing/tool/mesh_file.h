// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A mesh file read so that it can be written back with new vertex positions
// and nothing else changed: the formats' readers (ply_file.h, obj_file.h,
// off_file.h) keep every record as it came and parse only what the fairing
// needs, the coordinates and the faces' vertex indices.

#ifndef SMF_CLI_MESH_FILE_H
#define SMF_CLI_MESH_FILE_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace smf_cli {

typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 File_point;
typedef CGAL::Exact_predicates_inexact_constructions_kernel::Vector_3 File_vector;

/// No input record: a face a repair made up, a vertex gone.
constexpr std::size_t no_source = std::numeric_limits<std::size_t>::max();

/// The most vertices a mesh of fair-mesh holds (its indices are 32 bits).
constexpr std::size_t max_vertices = std::numeric_limits<std::uint32_t>::max() - 1;

/// Polygons as the indices of their points, one vector each: CGAL's soup functions take them.
typedef std::vector<std::vector<std::size_t> > File_polygons;

/// The polygons of a file, each the indices of its points in the file, in
/// two arrays: a vector per polygon would cost several times the memory.
class Polygon_list
{
public:
  std::size_t size() const { return starts_.size() - 1; }
  /// Room for `polygons` of `corners` in all: counts a reader checked against the bytes that hold them.
  void reserve(std::size_t polygons, std::size_t corners)
  {
    starts_.reserve(polygons + 1);
    corners_.reserve(corners);
  }
  /// Appends a polygon of `n` corners and returns them, to be set before the next call.
  std::uint32_t* add(std::size_t n)
  {
    corners_.resize(corners_.size() + n);
    starts_.push_back(corners_.size());
    return corners_.data() + corners_.size() - n;
  }
  const std::uint32_t* begin(std::size_t f) const { return corners_.data() + starts_[f]; }
  const std::uint32_t* end(std::size_t f) const { return corners_.data() + starts_[f + 1]; }

  File_polygons to_vectors() const
  {
    File_polygons p(size());
    for(std::size_t f = 0; f < size(); ++f)
      p[f].assign(begin(f), end(f));
    return p;
  }
  static Polygon_list of(const File_polygons& p)
  {
    Polygon_list list;
    for(const std::vector<std::size_t>& polygon : p)
      std::copy(polygon.begin(), polygon.end(), list.add(polygon.size()));
    return list;
  }

private:
  std::vector<std::uint32_t> corners_;
  std::vector<std::size_t> starts_ = std::vector<std::size_t>(1, 0);
};

/// What a reader gives the mesh builder.
struct Soup
{
  std::vector<File_point> points;
  Polygon_list polygons;
};

/// The mesh to write, in the indices of the output. Without repairs
/// (`same_elements`), its vertices and faces are the input's, in their order;
/// after a repair, vertex `i` takes the record of the input vertex
/// `vertex_source[i]`, face `f` the record of the input face
/// `face_source[f]` (or none, `no_source`) with the vertices `faces[f]`.
struct Output_mesh
{
  bool same_elements = true;
  std::vector<File_point> points;
  std::vector<File_vector> normals;  // the faired surface's, when the file stores normals
  std::vector<std::size_t> vertex_source;
  std::vector<std::size_t> face_source;
  File_polygons faces;
  /// The input vertex each input vertex was merged into (itself if it was
  /// not), by input vertex; empty when no vertex was merged.
  std::vector<std::size_t> merged_into;

  /// The input vertex whose record input vertex `v` took.
  std::size_t representative(std::size_t v) const { return merged_into.empty() ? v : merged_into[v]; }

  /// The output vertex of each of the `input_vertices` input vertices, or `no_source`
  /// for those the repair removed; a vertex it copied maps to its first copy.
  std::vector<std::size_t> output_vertices(std::size_t input_vertices) const
  {
    std::vector<std::size_t> first(input_vertices, no_source);
    for(std::size_t i = vertex_source.size(); i-- > 0;)
      first[vertex_source[i]] = i;
    std::vector<std::size_t> out(input_vertices);
    for(std::size_t v = 0; v < input_vertices; ++v)
      out[v] = first[representative(v)];
    return out;
  }
};

/// What the output keeps of the input's attributes, for the summary.
struct Attribute_notes
{
  std::vector<std::string> kept;
  std::vector<std::string> recomputed;
  std::vector<std::string> changed;
  std::vector<std::string> dropped;
};

/// Appends `x` with the digits that give back the same double (17), or float (9).
inline void append_number(std::string& out, double x, int digits = 17)
{
  char text[32];
  const int n = std::snprintf(text, sizeof(text), "%.*g", digits, x);
  out.append(text, std::size_t(n));
}

/// A file read by one of the attribute-keeping readers. Each reader's
/// constructor reads the file's bytes into a `Soup`, or throws `File_error`
/// with the line (or byte) and what is wrong there.
class Mesh_file
{
public:
  virtual ~Mesh_file() = default;
  /// Whether the file stores vertex normals, which the output recomputes.
  virtual bool has_normals() const = 0;
  /// The values of the scalar vertex property `name`, by input vertex; false if there is none.
  virtual bool vertex_values(const std::string& name, std::vector<double>& values) const
  {
    (void)name;
    (void)values;
    return false;
  }
  /// The names of the vertex properties, for messages.
  virtual std::string vertex_property_names() const { return ""; }
  /// Frees what can be read again from the file when `write()` needs it.
  virtual void release() const {}
  /// The positions of the input vertices as read, by input vertex: read again,
  /// after `release()`, so that nobody keeps a copy while the mesh is faired.
  virtual std::vector<File_point> input_points() const = 0;
  /// Writes the mesh with every record of the input to `os`; says what the
  /// output kept, recomputed, changed and dropped. Throws `File_error`.
  virtual Attribute_notes write(std::ostream& os, const Output_mesh& mesh) const = 0;
};

} // namespace smf_cli

#endif // SMF_CLI_MESH_FILE_H
