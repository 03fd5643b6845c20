// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An OBJ file kept as it came: texture coordinates, groups, objects,
// materials, smoothing groups and comments are written back unchanged, and
// so are the faces' texture references. Vertex normals (vn) would be stale
// on the faired surface and are dropped with the faces' references to them.

#ifndef SMF_CLI_OBJ_FILE_H
#define SMF_CLI_OBJ_FILE_H

#include "attribute_file.h"
#include "text_lines.h"

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace smf_cli {

class Obj_file : public Attribute_file
{
public:
  Obj_file(const std::string& path, std::vector<File_point>& points, Polygon_list& polygons)
    : path_(path), text_(path)
  {
    const auto& lines = text_.lines();
    for(std::size_t l = 0; l < lines.size(); ++l)
    {
      const std::string k = keyword(l);
      if(k == "v")
        parse_vertex(l, points);
      else if(k == "f")
        faces_.push_back(l);
      else if(k == "vn")
        ++normals_;
      else if(k == "vt")
        ++textures_;
      else if(k == "g" || k == "o" || k == "usemtl" || k == "mtllib")
        kept_.push_back(k);
    }
    std::vector<std::size_t> polygon;
    for(std::size_t l : faces_)
    {
      polygon.clear();
      parse_face(l, points.size(), polygon);
      std::copy(polygon.begin(), polygon.end(), polygons.add(polygon.size()));
    }
    std::sort(kept_.begin(), kept_.end());
    kept_.erase(std::unique(kept_.begin(), kept_.end()), kept_.end());
  }

  bool has_normals() const override { return false; }

  std::vector<File_point> input_points() const override
  {
    std::vector<File_point> points;
    points.reserve(points_.size());
    for(std::size_t l : vertex_lines())
      point_of(l, points.emplace_back());
    return points;
  }

  Attribute_notes notes() const override
  {
    Attribute_notes n;
    if(textures_ > 0)
      n.kept.push_back(std::to_string(textures_) + " texture coordinates (vt) and the faces' references to them");
    for(const std::string& k : kept_)
      n.kept.push_back(k + " lines");
    n.kept.push_back("comments and every other line");
    if(normals_ > 0)
      n.dropped.push_back(std::to_string(normals_) + " vertex normals (vn), stale on the faired surface");
    return n;
  }

  void write(const std::string& path, const Output_mesh& m) const override
  {
    std::ofstream os(path, std::ios::binary);
    std::string out;
    const Order order(m, points_.size(), faces_.size());
    std::size_t vertex = 0, face = 0;
    for(std::size_t l = 0; l < text_.lines().size(); ++l)
    {
      const std::string k = keyword(l);
      if(k == "v")
        for(std::size_t i : order.vertices[vertex++])
          write_vertex(out, l, m.points[i]);
      else if(k == "f")
        for(std::size_t f : order.faces[face++])
          write_face(out, l, m, f, order.number);
      else if(k != "vn")
      {
        text_.append(out, text_.lines()[l].begin, text_.lines()[l].end);
        out += text_.line_end();
      }
      write_chunk(os, out);
    }
    for(std::size_t f : order.faces.back())  // faces no input face gave
      write_face(out, no_source, m, f, order.number);
    write_chunk(os, out, true);
    if(!os.flush())
      throw File_error("cannot write the output " + path);
  }

private:
  /// The output vertices and faces at each input one, and the OBJ number of each output vertex.
  struct Order
  {
    Order(const Output_mesh& m, std::size_t vertex_count, std::size_t face_count)
      : vertices(vertex_count), faces(face_count + 1), number(m.points.size())
    {
      for(std::size_t i = 0; i < m.points.size(); ++i)
        vertices[m.same_elements ? i : m.vertex_source[i]].push_back(i);
      for(std::size_t f = 0; f < (m.same_elements ? face_count : m.faces.size()); ++f)
        faces[m.same_elements ? f : std::min(m.face_source[f], face_count)].push_back(f);
      std::size_t next = 1;
      for(const std::vector<std::size_t>& at : vertices)
        for(std::size_t i : at)
          number[i] = next++;
    }
    std::vector<std::vector<std::size_t> > vertices;
    std::vector<std::vector<std::size_t> > faces;
    std::vector<std::size_t> number;
  };

  File_error bad(const std::string& why) const { return File_error("cannot read " + path_ + ": " + why); }

  std::string keyword(std::size_t l) const
  {
    const Text_lines::Line& line = text_.lines()[l];
    const std::size_t i = text_.skip_blanks(line, line.begin);
    return std::string(text_.at(i), text_.token_end(line, i) - i);
  }

  std::size_t after_keyword(const Text_lines::Line& line) const
  {
    return text_.token_end(line, text_.skip_blanks(line, line.begin));
  }

  /// Reads the point of the vertex line `l` into `p`; returns where its
  /// coordinates end, or npos if they are not three numbers.
  std::size_t point_of(std::size_t l, File_point& p) const
  {
    const Text_lines::Line& line = text_.lines()[l];
    double xyz[3] = {0., 0., 0.};
    const std::size_t rest = text_.numbers(line, after_keyword(line), xyz, 3);
    p = File_point(xyz[0], xyz[1], xyz[2]);
    return rest;
  }

  void parse_vertex(std::size_t l, std::vector<File_point>& points)
  {
    const std::size_t rest = point_of(l, points.emplace_back());
    if(rest == std::string::npos)
      throw bad("it is not a valid .obj file");
    points_.push_back(rest);
  }

  /// The corners of the face on line `l`: their tokens, `v`, `v/t`, `v/t/n` or `v//n`.
  std::vector<std::pair<std::size_t, std::size_t> > corners(std::size_t l) const
  {
    const Text_lines::Line& line = text_.lines()[l];
    std::vector<std::pair<std::size_t, std::size_t> > c;
    for(std::size_t i = text_.skip_blanks(line, after_keyword(line)); i < line.end;
        i = text_.skip_blanks(line, text_.token_end(line, i)))
      c.emplace_back(i, text_.token_end(line, i));
    return c;
  }

  void parse_face(std::size_t l, std::size_t nv, std::vector<std::size_t>& polygon) const
  {
    const std::size_t before = std::size_t(std::lower_bound(vertex_lines().begin(), vertex_lines().end(), l) -
                                           vertex_lines().begin());  // OBJ numbers relative to the vertices so far
    for(const auto& c : corners(l))
    {
      const long long k = std::strtoll(text_.at(c.first), nullptr, 10);
      const long long v = k < 0 ? (long long)before + k : k - 1;
      if(k == 0 || v < 0 || v >= (long long)nv)
        throw bad("a face refers to vertex " + std::to_string(k) + " of " + std::to_string(nv));
      polygon.push_back(std::size_t(v));
    }
  }

  const std::vector<std::size_t>& vertex_lines() const
  {
    if(vertex_lines_.empty())
      for(std::size_t l = 0; l < text_.lines().size(); ++l)
        if(keyword(l) == "v")
          vertex_lines_.push_back(l);
    return vertex_lines_;
  }

  void write_vertex(std::string& out, std::size_t l, const File_point& p) const
  {
    out += "v ";
    append_number(out, p.x()), out += ' ', append_number(out, p.y()), out += ' ', append_number(out, p.z());
    text_.append(out, points_[std::size_t(std::lower_bound(vertex_lines().begin(), vertex_lines().end(), l) -
                                          vertex_lines().begin())],
                 text_.lines()[l].end);
    out += text_.line_end();
  }

  /// Face `f` of the output where the input had the face on line `l`: each corner
  /// keeps its texture reference if the input face had that vertex.
  void write_face(std::string& out, std::size_t l, const Output_mesh& m, std::size_t f,
                  const std::vector<std::size_t>& number) const
  {
    const std::vector<std::pair<std::size_t, std::size_t> > c =
        l == no_source ? std::vector<std::pair<std::size_t, std::size_t> >() : corners(l);
    std::vector<std::size_t> input;
    if(l != no_source)
      parse_face(l, points_.size(), input);
    const std::size_t n = m.same_elements ? input.size() : m.faces[f].size();
    std::vector<std::string> refs(n);
    bool all = true;
    for(std::size_t k = 0; k < n; ++k)
    {
      const std::size_t v = m.same_elements ? input[k] : m.faces[f][k];
      const std::size_t source = m.same_elements ? v : m.vertex_source[v];
      const auto at = std::find(input.begin(), input.end(), source);
      all = all && at != input.end();
      if(at != input.end())
        refs[k] = texture_ref(c[std::size_t(at - input.begin())]);
    }
    out += 'f';
    for(std::size_t k = 0; k < n; ++k)
      out += ' ' + std::to_string(number[m.same_elements ? input[k] : m.faces[f][k]]) + (all ? refs[k] : "");
    out += text_.line_end();
  }

  /// The `/t` of a corner `v/t/n`, `v/t` (empty for `v` and `v//n`), made absolute.
  std::string texture_ref(const std::pair<std::size_t, std::size_t>& corner) const
  {
    const std::string token(text_.at(corner.first), corner.second - corner.first);
    const std::size_t slash = token.find('/');
    if(slash == std::string::npos || slash + 1 == token.size() || token[slash + 1] == '/')
      return "";
    const std::size_t end = token.find('/', slash + 1);
    return "/" + token.substr(slash + 1, end == std::string::npos ? std::string::npos : end - slash - 1);
  }

  std::string path_;
  Text_lines text_;
  std::vector<std::size_t> points_;  // where the values after each vertex's coordinates start
  std::vector<std::size_t> faces_;   // the line of each face
  mutable std::vector<std::size_t> vertex_lines_;
  std::size_t normals_ = 0;
  std::size_t textures_ = 0;
  std::vector<std::string> kept_;
};

} // namespace smf_cli

#endif // SMF_CLI_OBJ_FILE_H
