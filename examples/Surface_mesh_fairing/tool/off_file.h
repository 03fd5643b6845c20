// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An ASCII OFF file kept as it came: the header, comments and every value
// after a vertex's coordinates or a face's vertices (colours, texture
// coordinates) are written back unchanged; stored normals (NOFF) are
// replaced by the faired surface's.

#ifndef SMF_CLI_OFF_FILE_H
#define SMF_CLI_OFF_FILE_H

#include "attribute_file.h"
#include "text_lines.h"

#include <algorithm>
#include <cstddef>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace smf_cli {

class Off_file : public Attribute_file
{
public:
  /// Reads `path`, or returns null for a variant it does not know (binary, other dimensions).
  static std::unique_ptr<Off_file> read(const std::string& path, std::vector<File_point>& points,
                                        Polygon_list& polygons)
  {
    std::unique_ptr<Off_file> f(new Off_file(path));
    return f->parse(points, polygons) ? std::move(f) : nullptr;
  }

  bool has_normals() const override { return normals_; }

  std::vector<File_point> input_points() const override
  {
    std::vector<File_point> points;
    points.reserve(vertices_);
    for(std::size_t v = 0; v < vertices_; ++v)
      point_of(text_.lines()[vertex_lines_[v]], points.emplace_back());
    return points;
  }

  Attribute_notes notes() const override
  {
    Attribute_notes n;
    n.kept.push_back("the OFF header and comments");
    if(vertex_values_)
      n.kept.push_back("the values after each vertex's coordinates (colours, texture coordinates)");
    if(face_values_)
      n.kept.push_back("the values after each face's vertices (colours)");
    if(normals_)
      n.recomputed.push_back("vertex normals");
    return n;
  }

  void write(const std::string& path, const Output_mesh& m) const override
  {
    std::ofstream os(path, std::ios::binary);
    std::string out;
    const auto& lines = text_.lines();
    for(std::size_t l = 0; l < lines.size(); ++l)
    {
      if(l == counts_line_ && !m.same_elements)
        out += std::to_string(m.points.size()) + " " + std::to_string(m.faces.size()) + " 0" + text_.line_end();
      else if(l == vertex_lines_.front())
        write_vertices(os, out, m);
      else if(l == face_lines_.front() && !m.same_elements)
        write_faces(os, out, m);
      else if(!is_record(l) || (m.same_elements && is_face_line(l)))
      {
        text_.append(out, lines[l].begin, lines[l].end);
        if(l + 1 < lines.size() || text_.text().back() == '\n')
          out += text_.line_end();
      }
      write_chunk(os, out);
    }
    write_chunk(os, out, true);
    if(!os.flush())
      throw File_error("cannot write the output " + path);
  }

private:
  explicit Off_file(const std::string& path) : path_(path), text_(path) {}

  File_error bad(const std::string& why) const { return File_error("cannot read " + path_ + ": " + why); }

  bool is_blank(std::size_t l) const
  {
    const Text_lines::Line& line = text_.lines()[l];
    const std::size_t i = text_.skip_blanks(line, line.begin);
    return i == line.end || text_.text()[i] == '#';
  }

  bool is_face_line(std::size_t l) const { return l >= face_lines_.front() && !is_blank(l); }
  bool is_record(std::size_t l) const { return l >= vertex_lines_.front() && !is_blank(l) && l < end_; }

  /// The next line that is not blank nor a comment, from `l` on.
  std::size_t next_line(std::size_t l) const
  {
    while(l < text_.lines().size() && is_blank(l))
      ++l;
    if(l == text_.lines().size())
      throw bad("it ends early");
    return l;
  }

  /// The header keyword and the counts; false for a variant left to CGAL.
  bool parse_header(std::size_t& nv, std::size_t& nf)
  {
    std::size_t l = next_line(0);
    const Text_lines::Line* line = &text_.lines()[l];
    std::size_t i = text_.skip_blanks(*line, line->begin);
    std::string keyword(text_.at(i), text_.token_end(*line, i) - i);
    if(keyword.size() >= 3 && keyword.compare(keyword.size() - 3, 3, "OFF") == 0)
    {
      const std::string prefix = keyword.substr(0, keyword.size() - 3);
      if(prefix.find_first_not_of("STCN") != std::string::npos)
        return false;
      normals_ = prefix.find('N') != std::string::npos;
      i = text_.skip_blanks(*line, text_.token_end(*line, i));
      if(i == line->end)
        line = &text_.lines()[l = next_line(l + 1)], i = line->begin;
      else if(std::string(text_.at(i), text_.token_end(*line, i) - i) == "BINARY")
        return false;
    }
    counts_line_ = l;
    double counts[2];
    if(text_.numbers(*line, i, counts, 2) == std::string::npos || counts[0] < 0 || counts[1] < 0)
      throw bad("it is not a valid .off file");
    nv = std::size_t(counts[0]);
    nf = std::size_t(counts[1]);
    return true;
  }

  bool parse(std::vector<File_point>& points, Polygon_list& polygons)
  {
    std::size_t nv = 0, nf = 0;
    if(!parse_header(nv, nf))
      return false;
    std::size_t l = counts_line_;
    vertices_ = nv;
    points.reserve(nv);
    for(std::size_t v = 0; v < nv; ++v)
    {
      const Text_lines::Line& line = text_.lines()[l = next_line(l + 1)];
      vertex_lines_.push_back(l);
      std::size_t end = point_of(line, points.emplace_back());
      if(end == std::string::npos)
        throw bad("it is not a valid .off file");
      double n[3];
      if(normals_ && (end = text_.numbers(line, end, n, 3)) == std::string::npos)
        throw bad("it is not a valid .off file");
      vertex_values_ = vertex_values_ || text_.skip_blanks(line, end) != line.end;
    }
    std::vector<std::size_t> polygon;
    for(std::size_t f = 0; f < nf; ++f)
    {
      parse_face(l = next_line(l + 1), nv, polygon);
      std::copy(polygon.begin(), polygon.end(), polygons.add(polygon.size()));
    }
    if(vertex_lines_.empty())
      vertex_lines_.push_back(counts_line_ + 1);
    if(face_lines_.empty())
      face_lines_.push_back(text_.lines().size());
    end_ = l + 1;
    return true;
  }

  /// Reads the point that starts the vertex line `line` into `p`; returns
  /// where its coordinates end, or npos if they are not three numbers.
  std::size_t point_of(const Text_lines::Line& line, File_point& p) const
  {
    double xyz[3] = {0., 0., 0.};
    const std::size_t end = text_.numbers(line, line.begin, xyz, 3);
    p = File_point(xyz[0], xyz[1], xyz[2]);
    return end;
  }

  void parse_face(std::size_t l, std::size_t nv, std::vector<std::size_t>& polygon)
  {
    const Text_lines::Line& line = text_.lines()[l];
    face_lines_.push_back(l);
    double n;
    std::size_t at = text_.numbers(line, line.begin, &n, 1);
    if(at == std::string::npos || n < 0)
      throw bad("it is not a valid .off file");
    polygon.resize(std::size_t(n));
    for(std::size_t& v : polygon)
    {
      double x;
      if((at = text_.numbers(line, at, &x, 1)) == std::string::npos)
        throw bad("it is not a valid .off file");
      if(!(x >= 0. && x < double(nv)))
        throw bad("a face refers to vertex " + std::to_string((long long)x) + " of " + std::to_string(nv));
      v = std::size_t(x);
    }
    face_values_ = face_values_ || text_.skip_blanks(line, at) != line.end;
    face_rest_.push_back(at);
  }

  void write_vertices(std::ofstream& os, std::string& out, const Output_mesh& m) const
  {
    for(std::size_t i = 0; i < m.points.size(); ++i)
    {
      const Text_lines::Line& line = text_.lines()[vertex_lines_[m.same_elements ? i : m.vertex_source[i]]];
      const File_point& p = m.points[i];
      double skipped[6];
      const std::size_t rest = text_.numbers(line, line.begin, skipped, normals_ ? 6 : 3);
      append_number(out, p.x()), out += ' ', append_number(out, p.y()), out += ' ', append_number(out, p.z());
      if(normals_)
        for(int c = 0; c < 3; ++c)
          out += ' ', append_number(out, m.normals.empty() ? 0. : m.normals[i][c]);
      text_.append(out, rest, line.end);
      out += text_.line_end();
      write_chunk(os, out);
    }
  }

  void write_faces(std::ofstream& os, std::string& out, const Output_mesh& m) const
  {
    for(std::size_t f = 0; f < m.faces.size(); ++f)
    {
      out += std::to_string(m.faces[f].size());
      for(std::size_t v : m.faces[f])
        out += ' ' + std::to_string(v);
      if(m.face_source[f] != no_source)
        text_.append(out, face_rest_[m.face_source[f]], text_.lines()[face_lines_[m.face_source[f]]].end);
      out += text_.line_end();
      write_chunk(os, out);
    }
  }

  std::string path_;
  Text_lines text_;
  bool normals_ = false;
  bool vertex_values_ = false;
  bool face_values_ = false;
  std::size_t counts_line_ = 0;
  std::size_t vertices_ = 0;
  std::size_t end_ = 0;  // the line after the last face
  std::vector<std::size_t> vertex_lines_;
  std::vector<std::size_t> face_lines_;
  std::vector<std::size_t> face_rest_;  // where the values after a face's vertices start
};

} // namespace smf_cli

#endif // SMF_CLI_OFF_FILE_H
