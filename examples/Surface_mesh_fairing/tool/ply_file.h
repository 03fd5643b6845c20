// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A PLY file kept as it came: its header and the bytes of every element,
// of which only x, y, z and the faces' vertex indices are parsed. The
// output has the input's header, encoding, property types and values;
// only the positions (and stored normals, recomputed) change.

#ifndef SMF_CLI_PLY_FILE_H
#define SMF_CLI_PLY_FILE_H

#include "attribute_file.h"
#include "errors.h"
#include "ply_format.h"

#include <boost/range/iterator_range.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace smf_cli {

class Ply_file : public Attribute_file
{
public:
  /// Reads `path`, putting its vertices and faces in `points` and `polygons`.
  Ply_file(const std::string& path, std::vector<File_point>& points, Polygon_list& polygons) : path_(path)
  {
    std::ifstream is(path, std::ios::binary);
    header_ = read_ply_header(is, path);
    body_start_ = is.tellg();
    is.seekg(0, std::ios::end);
    body_size_ = std::size_t(is.tellg() - body_start_);
    if(!load_body(is))
      throw bad("cannot read its data");
    vertex_ = element_index("vertex");
    face_ = element_index("face");
    if(vertex_ == none || face_ == none)
      throw bad("its header has no vertex or no face element");
    find_properties();
    std::size_t at = 0;
    for(const Ply_element& e : header_.elements)
    {
      sections_.push_back(at);
      at = skip_element(e, at);
    }
    sections_.push_back(at);
    read_points(points);
    read_faces(points.size(), polygons);
  }

  bool has_normals() const override { return normal_[0] != none; }

  /// Frees the records while the mesh is faired; `write()` reads them again.
  void release() const override { std::string().swap(body_); }

  std::vector<File_point> input_points() const override
  {
    reload();
    std::vector<File_point> points;
    read_points(points);
    return points;
  }

  Attribute_notes notes() const override
  {
    Attribute_notes n;
    for(std::size_t e = 0; e < header_.elements.size(); ++e)
      for(const Ply_property& p : header_.elements[e].properties)
      {
        const bool point = e == vertex_ && (p.name == "x" || p.name == "y" || p.name == "z");
        const bool normal = e == vertex_ && (p.name == "nx" || p.name == "ny" || p.name == "nz");
        if(!point && !(e == face_ && header_.elements[e].find(p.name) == indices_))
          (normal ? n.recomputed : n.kept).push_back(header_.elements[e].name + " " + p.name);
      }
    if(header_.comments > 0)
      n.kept.push_back(std::to_string(header_.comments) + " comment line(s)");
    n.kept.push_back(header_.encoding == Ply_encoding::ASCII ? "ASCII encoding" : "binary encoding");
    return n;
  }

  bool vertex_values(const std::string& name, std::vector<double>& values) const override
  {
    const Ply_element& v = vertex_element();
    const std::size_t p = v.find(name);
    if(p == v.properties.size() || v.properties[p].is_list)
      return false;
    values.clear();
    values.reserve(v.count);
    std::vector<Span> spans(v.properties.size());
    std::size_t at = sections_[vertex_];
    for(std::size_t i = 0; i < v.count; ++i)
    {
      std::size_t begin = at + offsets_[p];
      if(!fixed_vertex_size_)
        skip_record(v, at, spans.data()), begin = spans[p].begin;
      at = fixed_vertex_size_ ? at + stride_ : skip_record(v, at);
      values.push_back(value(v.properties[p], begin));
    }
    return true;
  }

  std::string vertex_property_names() const override
  {
    std::string names;
    for(const Ply_property& p : vertex_element().properties)
      names += (names.empty() ? "" : ", ") + p.name;
    return names;
  }

  void write(const std::string& path, const Output_mesh& m) const override
  {
    reload();
    std::ofstream os(path, std::ios::binary);
    std::string out;
    write_header(out, m);
    for(std::size_t e = 0; e < header_.elements.size(); ++e)
    {
      if(e == vertex_)
        write_vertices(os, out, m);
      else if(e == face_ && !m.same_elements)
        write_faces(os, out, m);
      else
        out.append(body_, sections_[e], sections_[e + 1] - sections_[e]);
      flush(os, out);
    }
    if(!flush(os, out) || !os.flush())
      throw File_error("cannot write the output " + path);
  }

private:
  static constexpr std::size_t none = std::size_t(-1);
  struct Span
  {
    std::size_t begin, end;
  };

  File_error bad(const std::string& why) const { return File_error("cannot read " + path_ + ": " + why); }

  /// Reads the records again after `release()`.
  void reload() const
  {
    if(!body_.empty())
      return;
    std::ifstream input(path_, std::ios::binary);
    input.seekg(0, std::ios::end);
    if(!input || std::size_t(input.tellg() - body_start_) != body_size_ || !load_body(input))
      throw File_error("the input " + path_ + " changed while it was faired");
  }

  bool load_body(std::ifstream& is) const
  {
    body_.resize(body_size_);
    is.seekg(body_start_);
    return body_size_ == 0 || bool(is.read(&body_[0], std::streamsize(body_size_)));
  }

  bool ascii() const { return header_.encoding == Ply_encoding::ASCII; }
  const Ply_element& vertex_element() const { return header_.elements[vertex_]; }
  const Ply_element& face_element() const { return header_.elements[face_]; }

  std::size_t element_index(const std::string& name) const
  {
    for(std::size_t e = 0; e < header_.elements.size(); ++e)
      if(header_.elements[e].name == name)
        return e;
    return none;
  }

  void find_properties()
  {
    const Ply_element& v = vertex_element();
    const char* names[] = {"x", "y", "z", "nx", "ny", "nz"};
    for(int i = 0; i < 6; ++i)
    {
      const std::size_t p = v.find(names[i]);
      (i < 3 ? point_[i] : normal_[i - 3]) = p < v.properties.size() && !v.properties[p].is_list ? p : none;
    }
    if(point_[0] == none || point_[1] == none || point_[2] == none)
      throw bad("its vertices have no scalar x, y and z");
    if(normal_[1] == none || normal_[2] == none)
      normal_[0] = none;
    const Ply_element& f = face_element();
    indices_ = f.find("vertex_indices");
    if(indices_ == f.properties.size())
      indices_ = f.find("vertex_index");
    if(indices_ == f.properties.size() || !f.properties[indices_].is_list || is_float(f.properties[indices_].type))
      throw bad("its faces have no integer list vertex_indices");
    fixed_vertex_size_ = !ascii() && !v.has_lists();
    // Binary faces whose only list is the indices: each record is read in place, without its spans.
    simple_faces_ = !ascii();
    for(std::size_t p = 0; p < f.properties.size(); ++p)
      if(p != indices_)
      {
        simple_faces_ = simple_faces_ && !f.properties[p].is_list;
        (p < indices_ ? before_indices_ : after_indices_) += size_of(f.properties[p].type);
      }
    for(std::size_t p = 0; p < v.properties.size(); ++p)
    {
      offsets_.push_back(stride_);
      stride_ += size_of(v.properties[p].type);
    }
  }

  /// The end of the record of `e` at `at`; `spans`, if given, gets where each property begins and ends.
  std::size_t skip_record(const Ply_element& e, std::size_t at, Span* spans = nullptr) const
  {
    if(at >= body_.size())
      throw bad("it ends before its last " + e.name);
    if(ascii())
    {
      std::size_t end = body_.find('\n', at);
      end = end == std::string::npos ? body_.size() : end;
      if(spans != nullptr)
        token_spans(e, at, end, spans);
      return end == body_.size() ? end : end + 1;
    }
    const Ply_binary b(header_.encoding);
    for(std::size_t p = 0; p < e.properties.size(); ++p)
    {
      const Ply_property& q = e.properties[p];
      const std::size_t begin = at;
      std::size_t n = 1;
      if(q.is_list)
      {
        check_room(e, at, size_of(q.count_type));
        n = std::size_t(b.get(&body_[at], q.count_type));
        at += size_of(q.count_type);
      }
      check_room(e, at, n * size_of(q.type));
      at += n * size_of(q.type);
      if(spans != nullptr)
        spans[p] = Span{begin, at};
    }
    return at;
  }

  void check_room(const Ply_element& e, std::size_t at, std::size_t n) const
  {
    if(at + n > body_.size())
      throw bad("it ends before its last " + e.name);
  }

  /// The tokens of each property in the ASCII record [at, end).
  void token_spans(const Ply_element& e, std::size_t at, std::size_t end, Span* spans) const
  {
    for(std::size_t p = 0; p < e.properties.size(); ++p)
    {
      at = next_token(at, end);
      spans[p].begin = at;
      std::size_t n = 1;
      if(e.properties[p].is_list && at < end)
        n = std::size_t(std::strtoull(&body_[at], nullptr, 10)) + 1;
      for(std::size_t t = 0; t < n; ++t)
      {
        at = next_token(at, end);
        if(at == end)
          throw bad("a " + e.name + " record has too few values");
        while(at < end && !is_space(body_[at]))
          ++at;
      }
      spans[p].end = at;
    }
  }

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

  std::size_t next_token(std::size_t at, std::size_t end) const
  {
    while(at < end && is_space(body_[at]))
      ++at;
    return at;
  }

  /// The end of the face record at `at` when `simple_faces_`; `indices` gets where its `n` indices are.
  std::size_t skip_simple_face(std::size_t at, std::size_t& indices, std::size_t& n) const
  {
    const Ply_element& f = face_element();
    const Ply_property& list = f.properties[indices_];
    at += before_indices_;
    check_room(f, at, size_of(list.count_type));
    n = std::size_t(Ply_binary(header_.encoding).get(&body_[at], list.count_type));
    indices = at + size_of(list.count_type);
    check_room(f, indices, n * size_of(list.type) + after_indices_);
    return indices + n * size_of(list.type) + after_indices_;
  }

  std::size_t skip_element(const Ply_element& e, std::size_t at) const
  {
    if(&e == &vertex_element() && fixed_vertex_size_)
    {
      check_room(e, at, e.count * stride_);
      return at + e.count * stride_;
    }
    if(&e == &face_element() && simple_faces_)
    {
      std::size_t indices = 0, n = 0;
      for(std::size_t i = 0; i < e.count; ++i)
        at = skip_simple_face(at, indices, n);
      return at;
    }
    for(std::size_t i = 0; i < e.count; ++i)
      at = skip_record(e, at);
    return at;
  }

  double value(const Ply_property& p, std::size_t at) const
  {
    if(ascii())
      return std::strtod(&body_[at], nullptr);
    return Ply_binary(header_.encoding).get(&body_[at], p.type);
  }

  void read_points(std::vector<File_point>& points) const
  {
    const Ply_element& v = vertex_element();
    points.reserve(v.count);
    std::vector<Span> spans(v.properties.size());
    std::size_t at = sections_[vertex_];
    for(std::size_t i = 0; i < v.count; ++i)
    {
      if(fixed_vertex_size_)
      {
        for(int c = 0; c < 3; ++c)
          spans[point_[c]].begin = at + offsets_[point_[c]];
        at += stride_;
      }
      else
        at = skip_record(v, at, spans.data());
      points.emplace_back(value(v.properties[point_[0]], spans[point_[0]].begin),
                          value(v.properties[point_[1]], spans[point_[1]].begin),
                          value(v.properties[point_[2]], spans[point_[2]].begin));
    }
  }

  void read_faces(std::size_t vertices, Polygon_list& polygons) const
  {
    const Ply_element& f = face_element();
    const Ply_property& list = f.properties[indices_];
    const Ply_binary b(header_.encoding);
    const std::size_t index_size = size_of(list.type);
    polygons.reserve(f.count, 3 * f.count);
    std::vector<Span> spans(f.properties.size());
    std::size_t at = sections_[face_];
    for(std::size_t face = 0; face < f.count; ++face)
    {
      const char* p = nullptr;
      char* next = nullptr;
      std::size_t n = 0;
      if(simple_faces_)
      {
        std::size_t indices = 0;
        at = skip_simple_face(at, indices, n);
        p = &body_[indices];
      }
      else
      {
        at = skip_record(f, at, spans.data());
        p = &body_[spans[indices_].begin];
        n = ascii() ? std::strtoull(p, &next, 10) : std::size_t(b.get(p, list.count_type));
        p = ascii() ? next : p + size_of(list.count_type);
      }
      std::uint32_t* polygon = polygons.add(n);
      for(std::uint32_t& i : boost::make_iterator_range(polygon, polygon + n))
      {
        const double x = ascii() ? std::strtod(p, &next) : b.get(p, list.type);
        p = ascii() ? next : p + index_size;
        if(!(x >= 0. && x < double(vertices)))
          throw bad("a face refers to vertex " + std::to_string((long long)x) + " of " + std::to_string(vertices));
        i = std::uint32_t(x);
      }
    }
  }

  void write_header(std::string& out, const Output_mesh& m) const
  {
    std::vector<std::string> lines = header_.lines;
    if(m.points.size() != vertex_element().count)
      lines[vertex_element().header_line] = "element vertex " + std::to_string(m.points.size());
    if(!m.same_elements && m.faces.size() != face_element().count)
      lines[face_element().header_line] = "element face " + std::to_string(m.faces.size());
    for(const std::string& line : lines)
      out += line + header_.line_end;
  }

  /// Whether `a` and `b` are the same value of type `t`.
  static bool same_value(Ply_type t, double a, double b)
  {
    return t == Ply_type::FLOAT32 ? float(a) == float(b) : a == b;
  }

  /// Appends `x` encoded as a `t`.
  void append_value(std::string& out, Ply_type t, double x) const
  {
    if(ascii() && is_float(t))
      append_number(out, t == Ply_type::FLOAT32 ? double(float(x)) : x, t == Ply_type::FLOAT32 ? 9 : 17);
    else if(ascii())
      out += std::to_string((long long)(x));
    else
    {
      out.append(size_of(t), '\0');
      Ply_binary(header_.encoding).put(&out[out.size() - size_of(t)], t, x);
    }
  }

  void append_list(std::string& out, const std::vector<std::size_t>& vertices) const
  {
    const Ply_property& list = face_element().properties[indices_];
    append_value(out, list.count_type, double(vertices.size()));
    for(std::size_t v : vertices)
    {
      if(ascii())
        out += ' ';
      append_value(out, list.type, double(v));
    }
  }

  /// The vertex record at `at` with `values` for the properties `which`, in file order.
  void write_vertex(std::string& out, std::size_t at, const std::size_t* which, const double* values,
                    std::size_t n, std::vector<Span>& spans) const
  {
    const Ply_element& v = vertex_element();
    if(fixed_vertex_size_)
    {
      out.append(body_, at, stride_);
      char* record = &out[out.size() - stride_];
      const Ply_binary b(header_.encoding);
      for(std::size_t k = 0; k < n; ++k)
        b.put(record + offsets_[which[k]], v.properties[which[k]].type, values[k]);
      return;
    }
    const std::size_t end = skip_record(v, at, spans.data());
    std::size_t copied = at;
    for(std::size_t k = 0; k < n; ++k)
    {
      const Ply_property& p = v.properties[which[k]];
      out.append(body_, copied, spans[which[k]].begin - copied);
      if(same_value(p.type, value(p, spans[which[k]].begin), values[k]))  // an unmoved vertex keeps its text
        out.append(body_, spans[which[k]].begin, spans[which[k]].end - spans[which[k]].begin);
      else
        append_value(out, p.type, values[k]);
      copied = spans[which[k]].end;
    }
    out.append(body_, copied, end - copied);
  }

  void write_vertices(std::ofstream& os, std::string& out, const Output_mesh& m) const
  {
    const Ply_element& v = vertex_element();
    const std::size_t n = has_normals() && !m.normals.empty() ? 6 : 3;
    const std::size_t all[6] = {point_[0], point_[1], point_[2], normal_[0], normal_[1], normal_[2]};
    std::size_t rank[6] = {0, 1, 2, 3, 4, 5};
    // The n <= 6 coordinates in the order of the record, by insertion: GCC 12
    // sees std::sort on so short an array run out of its bounds (-Warray-bounds).
    for(std::size_t k = 1; k < n; ++k)
      for(std::size_t j = k; j > 0 && all[rank[j]] < all[rank[j - 1]]; --j)
        std::swap(rank[j], rank[j - 1]);
    std::size_t which[6];
    for(std::size_t k = 0; k < n; ++k)
      which[k] = all[rank[k]];
    const std::vector<std::size_t> record = m.same_elements ? std::vector<std::size_t>() : records(vertex_);
    std::vector<Span> spans(v.properties.size());
    std::size_t at = sections_[vertex_];
    for(std::size_t i = 0; i < m.points.size(); ++i)
    {
      const File_point& p = m.points[i];
      double values[6] = {p.x(), p.y(), p.z(), 0., 0., 0.}, ordered[6];
      if(n == 6)
        values[3] = m.normals[i].x(), values[4] = m.normals[i].y(), values[5] = m.normals[i].z();
      for(std::size_t k = 0; k < n; ++k)
        ordered[k] = values[rank[k]];
      const std::size_t from = m.same_elements ? at : record[m.vertex_source[i]];
      write_vertex(out, from, which, ordered, n, spans);
      if(m.same_elements)
        at = fixed_vertex_size_ ? at + stride_ : skip_record(v, at);
      if(out.size() > (std::size_t(1) << 22))
        flush(os, out);
    }
  }

  /// Where each record of element `e` starts.
  std::vector<std::size_t> records(std::size_t e) const
  {
    std::vector<std::size_t> record(header_.elements[e].count);
    std::size_t at = sections_[e];
    for(std::size_t& r : record)
    {
      r = at;
      at = e == vertex_ && fixed_vertex_size_ ? at + stride_ : skip_record(header_.elements[e], at);
    }
    return record;
  }

  void write_faces(std::ofstream& os, std::string& out, const Output_mesh& m) const
  {
    const Ply_element& f = face_element();
    const std::vector<std::size_t> record = records(face_);
    std::vector<Span> spans(f.properties.size());
    for(std::size_t i = 0; i < m.faces.size(); ++i)
    {
      if(m.face_source[i] == no_source)
        write_made_up_face(out, m.faces[i]);
      else
      {
        const std::size_t at = record[m.face_source[i]];
        const std::size_t end = skip_record(f, at, spans.data());
        out.append(body_, at, spans[indices_].begin - at);
        append_list(out, m.faces[i]);
        out.append(body_, spans[indices_].end, end - spans[indices_].end);
        if(ascii() && (end == body_.size() || body_[end - 1] != '\n'))
          out += header_.line_end;
      }
      if(out.size() > (std::size_t(1) << 22))
        flush(os, out);
    }
  }

  /// A face no input face gave: zero for each of its other properties, empty lists.
  void write_made_up_face(std::string& out, const std::vector<std::size_t>& vertices) const
  {
    const Ply_element& f = face_element();
    for(std::size_t p = 0; p < f.properties.size(); ++p)
    {
      const Ply_property& q = f.properties[p];
      if(p == indices_)
        append_list(out, vertices);
      else
        append_value(out, q.is_list ? q.count_type : q.type, 0.);
      if(ascii())
        out += p + 1 < f.properties.size() ? " " : header_.line_end;
    }
  }

  static bool flush(std::ofstream& os, std::string& out)
  {
    os.write(out.data(), std::streamsize(out.size()));
    out.clear();
    return bool(os);
  }

  std::string path_;
  Ply_header header_;
  mutable std::string body_;  // the records, after the header
  std::streampos body_start_;
  std::size_t body_size_ = 0;
  std::vector<std::size_t> sections_;  // where each element starts in body_, and the end
  std::size_t vertex_ = none, face_ = none;
  std::size_t point_[3] = {none, none, none};
  std::size_t normal_[3] = {none, none, none};
  std::size_t indices_ = 0;
  bool fixed_vertex_size_ = false;
  bool simple_faces_ = false;
  std::size_t before_indices_ = 0, after_indices_ = 0;  // bytes of a simple face record around its indices
  std::size_t stride_ = 0;
  std::vector<std::size_t> offsets_;  // of the vertex properties in a binary record without lists
};

} // namespace smf_cli

#endif // SMF_CLI_PLY_FILE_H
