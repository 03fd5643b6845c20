// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The properties of a PLY file that fair-mesh reads and writes (x, y, z,
// normals, the faces' vertex indices, the edges' vertices), and the vertex
// records it reads in place, without their spans: binary ones without lists.

#ifndef SMF_CLI_PLY_LAYOUT_H
#define SMF_CLI_PLY_LAYOUT_H

#include "mesh_file.h"
#include "ply_records.h"

#include <cstddef>
#include <string>
#include <vector>

namespace smf_cli {

struct Ply_layout
{
  static constexpr std::size_t none = Ply_records::none;

  explicit Ply_layout(const Ply_records& r) : records(r)
  {
    vertex = r.find("vertex");
    face = r.find("face");
    if(vertex == none || face == none)
      throw File_error("cannot read " + r.path() + ": its header has no vertex or no face element");
    if(r.element(vertex).count > max_vertices)
      throw File_error("cannot read " + r.path() + ": it has " + std::to_string(r.element(vertex).count) +
                       " vertices, more than the " + std::to_string(max_vertices) + " a mesh of fair-mesh holds");
    find_vertex_properties();
    find_face_properties();
    find_edge_properties();
  }

  /// The spans of the values of vertex `i` at `at`; returns where the next one starts.
  std::size_t vertex_spans(std::size_t i, std::size_t at, std::vector<Span>& spans) const
  {
    if(!fixed_vertex_size)
      return records.skip_record(vertex, i, at, spans.data());
    for(std::size_t p = 0; p < offsets.size(); ++p)
      spans[p] = Span{at + offsets[p], at + offsets[p] + size_of(records.element(vertex).properties[p].type)};
    return at + stride;
  }

  /// The vertex index list of face `i` at `at` in `l`; returns where the next face starts.
  std::size_t face_list(std::size_t i, std::size_t at, std::vector<Span>& spans, Ply_records::List& l) const
  {
    if(records.one_list(face).list == indices)
      return records.skip_one_list(face, i, at, l);
    const std::size_t next = records.skip_record(face, i, at, spans.data());
    l = records.list(face, i, records.element(face).properties[indices], spans[indices]);
    return next;
  }

  const Ply_records& records;
  std::size_t vertex = none, face = none, edge = none;
  std::size_t point[3] = {none, none, none};
  std::size_t normal[3] = {none, none, none};
  std::size_t indices = none;
  std::size_t edge_vertex[2] = {none, none};  // vertex1 and vertex2 of an edge element
  bool fixed_vertex_size = false;
  std::size_t stride = 0;            // of a binary vertex record without lists
  std::vector<std::size_t> offsets;  // of its properties

private:
  /// The scalar property `name` of element `e`, or `none`.
  std::size_t scalar(std::size_t e, const char* name) const
  {
    const Ply_element& el = records.element(e);
    const std::size_t p = el.find(name);
    return p < el.properties.size() && !el.properties[p].is_list ? p : none;
  }

  void find_vertex_properties()
  {
    const char* names[] = {"x", "y", "z", "nx", "ny", "nz"};
    for(int i = 0; i < 6; ++i)
      (i < 3 ? point[i] : normal[i - 3]) = scalar(vertex, names[i]);
    if(point[0] == none || point[1] == none || point[2] == none)
      throw File_error("cannot read " + records.path() + ": its vertices have no scalar x, y and z");
    if(normal[0] == none || normal[1] == none || normal[2] == none)
      normal[0] = normal[1] = normal[2] = none;
    const Ply_element& v = records.element(vertex);
    fixed_vertex_size = !records.ascii() && !v.has_lists();
    for(const Ply_property& p : v.properties)
    {
      offsets.push_back(stride);
      stride += size_of(p.type);
    }
  }

  void find_face_properties()
  {
    const Ply_element& f = records.element(face);
    indices = f.find("vertex_indices");
    if(indices == f.properties.size())
      indices = f.find("vertex_index");
    if(indices == f.properties.size() || !f.properties[indices].is_list || is_float(f.properties[indices].type))
      throw File_error("cannot read " + records.path() + ": its faces have no integer list vertex_indices");
  }

  /// The vertices of an `edge` element, which a repair renumbers.
  void find_edge_properties()
  {
    edge = records.find("edge");
    if(edge == none)
      return;
    edge_vertex[0] = scalar(edge, "vertex1");
    edge_vertex[1] = scalar(edge, "vertex2");
    const Ply_element& e = records.element(edge);
    for(std::size_t& p : edge_vertex)
      if(p != none && is_float(e.properties[p].type))
        p = none;
    if(edge_vertex[0] == none || edge_vertex[1] == none)
      edge = none;
  }
};

} // namespace smf_cli

#endif // SMF_CLI_PLY_LAYOUT_H
