// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes a PLY file read by Ply_file back with new positions: the header
// and every record as they came but for x, y, z and stored normals, in
// their types; after a repair, each record copied from its source, the
// faces with their new vertices, the edges renumbered.

#ifndef SMF_CLI_PLY_WRITER_H
#define SMF_CLI_PLY_WRITER_H

#include "mesh_file.h"
#include "ply_layout.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace smf_cli {

class Ply_writer
{
public:
  Ply_writer(const Ply_records& r, const Ply_layout& layout, const Output_mesh& m)
    : r_(r), layout_(layout), m_(m), index_type_(r.element(layout.face).properties[layout.indices].type)
  {
    // A repair may add vertices past what the index type holds: widened, and said.
    const double last = double(m.points.size()) - 1.;
    if(!m.same_elements && last > highest_of(index_type_))
      index_type_ = last > highest_of(Ply_type::INT32) ? Ply_type::UINT32 : Ply_type::INT32;
    if(!m.same_elements && layout.edge != Ply_layout::none)
      edges_ = kept_edges();
  }

  Attribute_notes write(std::ostream& os)
  {
    Line_output out(os, r_.ascii() ? r_.header().line_end : "");  // binary records have no line ends
    write_header(out);
    for(std::size_t e = 0; e < r_.header().elements.size(); ++e)
    {
      if(e == layout_.vertex)
        write_vertices(out);
      else if(e == layout_.face && !m_.same_elements)
        write_faces(out);
      else if(e == layout_.edge && !m_.same_elements)
        write_edges(out);
      else
        out.raw(section(e));
    }
    out.raw(std::string_view(r_.bytes()).substr(r_.section(r_.header().elements.size())));
    out.flush();
    return notes();
  }

private:
  std::string_view section(std::size_t e) const
  {
    return std::string_view(r_.bytes()).substr(r_.section(e), r_.section(e + 1) - r_.section(e));
  }

  void write_header(Line_output& out) const
  {
    std::vector<std::string> lines = r_.header().lines;
    const auto count_line = [&](std::size_t e, std::size_t n) {
      if(n != r_.element(e).count)
        lines[r_.element(e).header_line] = "element " + r_.element(e).name + " " + std::to_string(n);
    };
    count_line(layout_.vertex, m_.points.size());
    if(!m_.same_elements)
      count_line(layout_.face, m_.faces.size());
    if(!m_.same_elements && layout_.edge != Ply_layout::none)
      count_line(layout_.edge, edges_.size());
    const Ply_property& list = r_.element(layout_.face).properties[layout_.indices];
    if(index_type_ != list.type)
      lines[list.header_line] = std::string("property list ") + name_of(list.count_type) + " " +
                                name_of(index_type_) + " " + list.name;
    for(std::size_t l = 0; l < lines.size(); ++l)
      out.line(lines[l], r_.header().ends[l]);
  }

  /// Appends `x` encoded as a `t`, rounded and clamped to what `t` holds.
  void append_value(std::string& out, Ply_type t, double x)
  {
    bool clamped = false;
    x = to_type(t, x, clamped);
    clamped_ += clamped;
    if(r_.ascii() && is_float(t))
      append_number(out, x, t == Ply_type::FLOAT32 ? 9 : 17);
    else if(r_.ascii())
      out += std::to_string((long long)(x));
    else
    {
      out.append(size_of(t), '\0');
      r_.binary().put(&out[out.size() - size_of(t)], t, x);
    }
  }

  /// The record of element `e` at `at` (its spans `spans`, its end `next`), with
  /// `values` for its scalar properties `which` (in file order).
  void write_record(Line_output& out, std::size_t e, std::size_t at, std::size_t next, const std::vector<Span>& spans,
                    const std::size_t* which, const double* values, std::size_t n)
  {
    const Ply_element& el = r_.element(e);
    std::string& o = out.begin();
    if(!r_.ascii())  // the record copied whole, its values written over it
    {
      const std::size_t start = o.size();
      o.append(r_.bytes(), at, next - at);
      for(std::size_t k = 0; k < n; ++k)
        put(&o[start + spans[which[k]].begin - at], el.properties[which[k]].type, values[k]);
      out.end("");
      return;
    }
    std::size_t copied = at;
    const std::size_t end = r_.content_end(at, next);
    for(std::size_t k = 0; k < n; ++k)
    {
      const Ply_property& p = el.properties[which[k]];
      const Span& s = spans[which[k]];
      o.append(r_.bytes(), copied, s.begin - copied);
      bool clamped = false, unused = false;
      if(to_type(p.type, r_.value(e, 0, p, s), unused) == to_type(p.type, values[k], clamped) && !clamped)
        o.append(r_.bytes(), s.begin, s.end - s.begin);  // an unmoved value keeps its text
      else
        append_value(o, p.type, values[k]);
      copied = s.end;
    }
    o.append(r_.bytes(), copied, end - copied);
    out.end(std::string_view(r_.bytes()).substr(end, next - end));
  }

  /// The properties x, y, z (and nx, ny, nz) in the order of the record, and
  /// the rank of each in that order.
  std::size_t moved_properties(std::size_t* which, std::size_t* rank) const
  {
    const std::size_t n = layout_.normal[0] != Ply_layout::none && !m_.normals.empty() ? 6 : 3;
    const std::size_t all[6] = {layout_.point[0],  layout_.point[1],  layout_.point[2],
                                layout_.normal[0], layout_.normal[1], layout_.normal[2]};
    for(std::size_t k = 0; k < 6; ++k)
      rank[k] = k;
    // By insertion: GCC 12 sees std::sort on so short an array run out of its bounds (-Warray-bounds).
    for(std::size_t k = 1; k < n; ++k)
      for(std::size_t j = k; j > 0 && all[rank[j]] < all[rank[j - 1]]; --j)
        std::swap(rank[j], rank[j - 1]);
    for(std::size_t k = 0; k < n; ++k)
      which[k] = all[rank[k]];
    return n;
  }

  /// A unit normal coordinate in type `t`: as it is in a float type, over
  /// the type's range in an integer one (-1..1 to -max..max, or to 0..max unsigned).
  static double normal_value(Ply_type t, double x)
  {
    if(is_float(t))
      return x;
    return lowest_of(t) < 0. ? x * highest_of(t) : (x + 1.) / 2. * highest_of(t);
  }

  void write_vertices(Line_output& out)
  {
    const std::size_t e = layout_.vertex;
    const Ply_element& v = r_.element(e);
    std::size_t which[6], rank[6];
    const std::size_t n = moved_properties(which, rank);
    // Binary records without lists are where their index says, and are written in place.
    const bool fixed = layout_.fixed_vertex_size;
    const std::vector<std::size_t> record = m_.same_elements || fixed ? std::vector<std::size_t>() : starts(e);
    std::vector<Span> spans(v.properties.size());
    std::size_t at = r_.section(e);
    double values[6], ordered[6];
    for(std::size_t i = 0; i < m_.points.size(); ++i)
    {
      const File_point& p = m_.points[i];
      values[0] = p.x(), values[1] = p.y(), values[2] = p.z();
      for(std::size_t c = 0; n == 6 && c < 3; ++c)
        values[3 + c] = normal_value(v.properties[layout_.normal[c]].type, m_.normals[i][int(c)]);
      for(std::size_t k = 0; k < n; ++k)
        ordered[k] = values[rank[k]];
      const std::size_t source = m_.same_elements ? i : m_.vertex_source[i];
      if(fixed)
      {
        std::string& o = out.begin();
        const std::size_t start = o.size();
        o.append(r_.bytes(), r_.section(e) + source * layout_.stride, layout_.stride);
        for(std::size_t k = 0; k < n; ++k)
          put(&o[start + layout_.offsets[which[k]]], v.properties[which[k]].type, ordered[k]);
        out.end("");
        continue;
      }
      const std::size_t from = m_.same_elements ? at : record[source];
      const std::size_t next = layout_.vertex_spans(source, from, spans);
      write_record(out, e, from, next, spans, which, ordered, n);
      at = next;
    }
  }

  /// Writes `x` as a `t` at `p`, rounded and clamped to what `t` holds.
  void put(char* p, Ply_type t, double x)
  {
    bool clamped = false;
    r_.binary().put(p, t, to_type(t, x, clamped));
    clamped_ += clamped;
  }

  /// Where each record of element `e` starts.
  std::vector<std::size_t> starts(std::size_t e) const
  {
    std::vector<std::size_t> record(std::size_t(r_.element(e).count));
    std::vector<Span> spans(r_.element(e).properties.size());
    std::size_t at = r_.section(e);
    for(std::size_t i = 0; i < record.size(); ++i)
    {
      record[i] = at;
      at = e == layout_.vertex ? layout_.vertex_spans(i, at, spans) : r_.skip_record(e, i, at);
    }
    return record;
  }

  void append_list(std::string& o, const std::vector<std::size_t>& vertices)
  {
    const Ply_property& list = r_.element(layout_.face).properties[layout_.indices];
    append_value(o, list.count_type, double(vertices.size()));
    for(std::size_t v : vertices)
    {
      if(r_.ascii())
        o += ' ';
      append_value(o, index_type_, double(v));
    }
  }

  void write_faces(Line_output& out)
  {
    const std::size_t e = layout_.face;
    const std::vector<std::size_t> record = starts(e);
    std::vector<Span> spans(r_.element(e).properties.size());
    for(std::size_t i = 0; i < m_.faces.size(); ++i)
    {
      if(m_.face_source[i] == no_source)
      {
        write_made_up_face(out, m_.faces[i]);
        continue;
      }
      const std::size_t at = record[m_.face_source[i]];
      const std::size_t next = r_.skip_record(e, m_.face_source[i], at, spans.data());
      const std::size_t end = r_.ascii() ? r_.content_end(at, next) : next;
      const Span& list = spans[layout_.indices];
      std::string& o = out.begin();
      o.append(r_.bytes(), at, list.begin - at);
      append_list(o, m_.faces[i]);
      o.append(r_.bytes(), list.end, end - list.end);
      out.end(std::string_view(r_.bytes()).substr(end, next - end));
    }
  }

  /// A face no input face gave: zero for each of its other properties, empty lists.
  void write_made_up_face(Line_output& out, const std::vector<std::size_t>& vertices)
  {
    const Ply_element& f = r_.element(layout_.face);
    std::string& o = out.begin();
    for(std::size_t p = 0; p < f.properties.size(); ++p)
    {
      const Ply_property& q = f.properties[p];
      if(r_.ascii() && p > 0)
        o += ' ';
      if(p == layout_.indices)
        append_list(o, vertices);
      else
        append_value(o, q.is_list ? q.count_type : q.type, 0.);
    }
    out.end(r_.ascii() ? r_.header().line_end : "");
  }

  /// The input edges whose two vertices are in the output, with them.
  std::vector<std::pair<std::size_t, std::array<std::size_t, 2> > > kept_edges() const
  {
    const std::size_t e = layout_.edge;
    const std::vector<std::size_t> output = m_.output_vertices(std::size_t(r_.element(layout_.vertex).count));
    std::vector<std::pair<std::size_t, std::array<std::size_t, 2> > > kept;
    std::vector<Span> spans(r_.element(e).properties.size());
    std::size_t at = r_.section(e);
    for(std::size_t i = 0; i < r_.element(e).count; ++i)
    {
      const std::size_t next = r_.skip_record(e, i, at, spans.data());
      std::array<std::size_t, 2> ends;
      for(int k = 0; k < 2; ++k)
      {
        const std::size_t p = layout_.edge_vertex[k];
        const double v = r_.value(e, i, r_.element(e).properties[p], spans[p]);
        ends[k] = v >= 0. && v < double(output.size()) ? output[std::size_t(v)] : no_source;
      }
      if(ends[0] != no_source && ends[1] != no_source)
        kept.emplace_back(at, ends);
      at = next;
    }
    return kept;
  }

  void write_edges(Line_output& out)
  {
    const std::size_t e = layout_.edge;
    std::vector<Span> spans(r_.element(e).properties.size());
    const bool first = layout_.edge_vertex[0] < layout_.edge_vertex[1];
    const std::size_t which[2] = {layout_.edge_vertex[first ? 0 : 1], layout_.edge_vertex[first ? 1 : 0]};
    for(const auto& [at, ends] : edges_)
    {
      const std::size_t next = r_.skip_record(e, 0, at, spans.data());
      const double values[2] = {double(ends[first ? 0 : 1]), double(ends[first ? 1 : 0])};
      write_record(out, e, at, next, spans, which, values, 2);
    }
  }

  Attribute_notes notes() const
  {
    Attribute_notes n;
    const Ply_header& h = r_.header();
    for(std::size_t e = 0; e < h.elements.size(); ++e)
      for(std::size_t p = 0; p < h.elements[e].properties.size(); ++p)
      {
        const std::string name = h.elements[e].name + " " + h.elements[e].properties[p].name;
        const bool point = e == layout_.vertex && std::count(layout_.point, layout_.point + 3, p) > 0;
        const bool normal = e == layout_.vertex && std::count(layout_.normal, layout_.normal + 3, p) > 0;
        if(!point && !(e == layout_.face && p == layout_.indices))
          (normal ? n.recomputed : n.kept).push_back(name);
      }
    if(h.comments > 0)
      n.kept.push_back(std::to_string(h.comments) + " comment line(s)");
    n.kept.push_back(r_.ascii() ? "ASCII encoding" : "binary encoding");
    if(r_.trailing_bytes() > 0)
      n.kept.push_back(std::to_string(r_.trailing_bytes()) + " bytes after the last element");
    const Ply_property& list = r_.element(layout_.face).properties[layout_.indices];
    if(index_type_ != list.type)
      n.changed.push_back(std::string("the type of the face vertex_indices from ") + name_of(list.type) + " to " +
                          name_of(index_type_) + ", which holds the " + std::to_string(m_.points.size()) +
                          " vertices of the repaired mesh");
    if(clamped_ > 0)
      n.changed.push_back(std::to_string(clamped_) + " value(s) clamped to the range of their type");
    if(layout_.edge != Ply_layout::none && !m_.same_elements && edges_.size() < r_.element(layout_.edge).count)
      n.dropped.push_back(std::to_string(r_.element(layout_.edge).count - edges_.size()) +
                          " edge(s) whose vertices the repair removed");
    return n;
  }

  const Ply_records& r_;
  const Ply_layout& layout_;
  const Output_mesh& m_;
  Ply_type index_type_;
  std::vector<std::pair<std::size_t, std::array<std::size_t, 2> > > edges_;  // the start and new vertices of each
  std::size_t clamped_ = 0;
};

} // namespace smf_cli

#endif // SMF_CLI_PLY_WRITER_H
