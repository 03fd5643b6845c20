// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An ASCII OFF file kept as it came: the header, comments and every value
// after a vertex's coordinates or a face's vertices (colours, texture
// coordinates) are written back unchanged; stored normals (NOFF) are
// replaced by the faired surface's. Homogeneous coordinates (4OFF) are
// written with w = 1. Binary OFF is read by off_binary_file.h.

#ifndef SMF_CLI_OFF_FILE_H
#define SMF_CLI_OFF_FILE_H

#include "mesh_file.h"
#include "text_file.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace smf_cli {

class Off_file : public Mesh_file
{
public:
  /// Reads the file `path`, whose content is `bytes`, into `soup`.
  Off_file(const std::string& path, std::string bytes, Soup& soup)
    : path_(path), text_(read_text_file(path, std::move(bytes)))
  {
    const std::size_t counts = parse_header();
    std::size_t l = counts_line_;
    soup.points.reserve(vertices_);
    for(std::size_t v = 0; v < vertices_; ++v)
    {
      vertex_lines_.push_back(l = next_record(l + 1, "vertex"));
      std::size_t rest = 0;
      soup.points.push_back(point_of(l, &rest));
      vertex_values_ = vertex_values_ || !text_.tokens(l, rest).done();
    }
    soup.polygons.reserve(counts, 3 * counts);
    std::vector<std::size_t> polygon;
    for(std::size_t f = 0; f < counts; ++f)
    {
      face_lines_.push_back(l = next_record(l + 1, "face"));
      parse_face(l, polygon);
      std::copy(polygon.begin(), polygon.end(), soup.polygons.add(polygon.size()));
    }
    end_ = l + 1;
  }

  bool has_normals() const override { return normals_; }

  std::vector<File_point> input_points() const override
  {
    std::vector<File_point> points;
    points.reserve(vertices_);
    for(std::size_t l : vertex_lines_)
      points.push_back(point_of(l));
    return points;
  }

  Attribute_notes write(std::ostream& os, const Output_mesh& m) const override
  {
    Line_output out(os, text_.line_end());
    out.raw(text_.bom());
    for(std::size_t l = 0; l < text_.size(); ++l)
    {
      if(l == counts_line_ && !m.same_elements)
        write_counts(out, m);
      else if(!vertex_lines_.empty() && l == vertex_lines_.front())
        write_vertices(out, m);
      else if(!face_lines_.empty() && l == face_lines_.front() && !m.same_elements)
        write_faces(out, m);
      else if(!is_record(l) || (m.same_elements && is_face_line(l)))
        out.line(text_.content(l), text_.terminator(l));
    }
    out.flush();
    return notes();
  }

private:
  File_error bad(std::size_t l, const std::string& why) const { return line_error(path_, l, why); }

  /// A line without values: blank, or a comment.
  bool is_blank(std::size_t l) const
  {
    const std::string_view k = text_.keyword(l);
    return k.empty() || k[0] == '#';
  }
  bool is_face_line(std::size_t l) const { return !face_lines_.empty() && l >= face_lines_.front() && !is_blank(l); }
  bool is_record(std::size_t l) const
  {
    return !vertex_lines_.empty() && l >= vertex_lines_.front() && l < end_ && !is_blank(l);
  }

  /// The next line with values from `l` on, which must be there for the `what` it holds.
  std::size_t next_record(std::size_t l, const char* what) const
  {
    while(l < text_.size() && is_blank(l))
      ++l;
    if(l == text_.size())
      throw File_error("cannot read " + path_ + ": the file ends before its last " + what);
    return l;
  }

  /// The keyword, `[ST][C][N][4][n]OFF`, if any, and the counts; returns the number of faces.
  std::size_t parse_header()
  {
    std::size_t l = next_record(0, "header");
    Tokens t = text_.tokens(l);
    Token first = t.next();
    const std::string keyword = first.text();
    if(keyword.size() >= 3 && keyword.compare(keyword.size() - 3, 3, "OFF") == 0)
    {
      parse_keyword(l, keyword.substr(0, keyword.size() - 3));
      const Token next = t.next();
      if(next.empty())
        t = text_.tokens(l = next_record(l + 1, "header"));
      else
        t = text_.tokens(l, text_.offset(next.begin));
      if(dimension_)
        read_dimension(l, t);
    }
    else
      t = text_.tokens(l);
    counts_line_ = l;
    std::uint64_t n[2];
    for(std::uint64_t& c : n)
    {
      const Token token = t.next();
      if(&c == n)
        counts_at_ = text_.offset(token.begin);
      if(!parse_count(token, c, max_vertices))
        throw bad(l, "the count '" + token.text() + "' of the OFF header is not a whole number of vertices or faces");
    }
    if(n[0] + n[1] > text_.size() - l)
      throw bad(l, "the header declares " + std::to_string(n[0]) + " vertices and " + std::to_string(n[1]) +
                       " faces, more than the " + std::to_string(text_.size() - l - 1) + " lines after it");
    vertices_ = std::size_t(n[0]);
    return std::size_t(n[1]);
  }

  void parse_keyword(std::size_t l, const std::string& prefix)
  {
    for(char c : prefix)
    {
      if(std::string("STCN4n").find(c) == std::string::npos)
        throw bad(l, "unknown OFF keyword '" + prefix + "OFF' (known: [ST][C][N][4][n]OFF)");
      normals_ = normals_ || c == 'N';
      homogeneous_ = homogeneous_ || c == '4';
      dimension_ = dimension_ || c == 'n';
    }
  }

  /// The dimension of `nOFF`, which must be 3.
  void read_dimension(std::size_t& l, Tokens& t)
  {
    Token d = t.next();
    if(d.empty())
    {
      t = text_.tokens(l = next_record(l + 1, "header"));
      d = t.next();
    }
    if(d.text() != "3")
      throw bad(l, "the dimension '" + d.text() + "' of nOFF is not 3: fair-mesh reads surfaces in 3D");
    if(t.done())
      t = text_.tokens(l = next_record(l + 1, "header"));
  }

  /// The values of a vertex line before those kept (colours, texture coordinates).
  std::size_t coordinates() const { return (homogeneous_ ? 4 : 3) + (normals_ ? 3 : 0); }

  /// The point of vertex line `l`; `rest` gets where its coordinates (and normal) end.
  File_point point_of(std::size_t l, std::size_t* rest = nullptr) const
  {
    Tokens t = text_.tokens(l);
    double x[7];
    for(std::size_t c = 0; c < coordinates(); ++c)
    {
      const Token token = t.next();
      if(!parse_real(token, x[c]))
        throw bad(l, "the vertex value '" + token.text() + "' is not a finite number");
    }
    if(homogeneous_ && x[3] == 0.)
      throw bad(l, "the homogeneous coordinate w of the vertex is 0");
    if(rest != nullptr)
      *rest = text_.offset(t.position());
    const double w = homogeneous_ ? x[3] : 1.;
    return File_point(x[0] / w, x[1] / w, x[2] / w);
  }

  void parse_face(std::size_t l, std::vector<std::size_t>& polygon)
  {
    Tokens t = text_.tokens(l);
    const Token count = t.next();
    std::uint64_t n = 0;
    if(!parse_count(count, n) || n > t.left())
      throw bad(l, "the vertex count '" + count.text() + "' of the face is not a whole number of the values it lists");
    polygon.resize(std::size_t(n));
    for(std::size_t& v : polygon)
    {
      const Token token = t.next();
      std::uint64_t i = 0;
      if(!parse_count(token, i) || i >= vertices_)
        throw bad(l, "the face's vertex '" + token.text() + "' is not a vertex number from 0 to " +
                         std::to_string(std::int64_t(vertices_) - 1));
      v = std::size_t(i);
    }
    face_rest_.push_back(text_.offset(t.position()));  // before done(), which moves past the blanks
    face_values_ = face_values_ || !t.done();
  }

  void write_counts(Line_output& out, const Output_mesh& m) const
  {
    const Text_file::Line& line = text_[counts_line_];
    std::string& o = out.begin();
    o.append(text_.text(), line.begin, counts_at_ - line.begin);  // the keyword, when the counts follow it
    o += std::to_string(m.points.size()) + " " + std::to_string(m.faces.size()) + " 0";
    out.end(text_.terminator(counts_line_));
  }

  void write_vertices(Line_output& out, const Output_mesh& m) const
  {
    for(std::size_t i = 0; i < m.points.size(); ++i)
    {
      const std::size_t l = vertex_lines_[m.same_elements ? i : m.vertex_source[i]];
      std::size_t rest = 0;
      point_of(l, &rest);
      const File_point& p = m.points[i];
      std::string& o = out.begin();
      append_number(o, p.x()), o += ' ', append_number(o, p.y()), o += ' ', append_number(o, p.z());
      if(homogeneous_)
        o += " 1";
      for(int c = 0; c < 3 && normals_; ++c)
        o += ' ', append_number(o, m.normals.empty() ? 0. : m.normals[i][c]);
      o.append(text_.text(), rest, text_[l].end - rest);
      out.end(text_.terminator(l).empty() ? text_.line_end() : text_.terminator(l));
    }
  }

  void write_faces(Line_output& out, const Output_mesh& m) const
  {
    for(std::size_t f = 0; f < m.faces.size(); ++f)
    {
      std::string& o = out.begin();
      o += std::to_string(m.faces[f].size());
      for(std::size_t v : m.faces[f])
        o += ' ' + std::to_string(v);
      const std::size_t source = m.face_source[f];
      if(source != no_source)
        o.append(text_.text(), face_rest_[source], text_[face_lines_[source]].end - face_rest_[source]);
      out.end(text_.line_end());
    }
  }

  Attribute_notes notes() const
  {
    Attribute_notes n;
    n.kept.push_back("the OFF header and comments");
    if(vertex_values_)
      n.kept.push_back("the values after each vertex's coordinates (colours, texture coordinates)");
    if(face_values_)
      n.kept.push_back("the values after each face's vertices (colours)");
    if(normals_)
      n.recomputed.push_back("vertex normals");
    if(homogeneous_)
      n.changed.push_back("the homogeneous coordinate w of each vertex, to 1");
    return n;
  }

  std::string path_;
  Text_file text_;
  bool normals_ = false, homogeneous_ = false, dimension_ = false;
  bool vertex_values_ = false, face_values_ = false;
  std::size_t counts_line_ = 0;
  std::size_t counts_at_ = 0;  // where the counts start on their line
  std::size_t vertices_ = 0;
  std::size_t end_ = 0;  // the line after the last face
  std::vector<std::size_t> vertex_lines_;
  std::vector<std::size_t> face_lines_;
  std::vector<std::size_t> face_rest_;  // where the values after a face's vertices start
};

} // namespace smf_cli

#endif // SMF_CLI_OFF_FILE_H
