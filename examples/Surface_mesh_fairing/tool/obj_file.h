// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An OBJ file kept as it came: texture coordinates, groups, objects,
// materials, smoothing groups and comments are written back unchanged, and
// so are the faces' texture references (made absolute). Vertex normals (vn)
// would be stale on the faired surface and are dropped with the faces'
// references to them. After a repair, `l` and `p` lines are renumbered.

#ifndef SMF_CLI_OBJ_FILE_H
#define SMF_CLI_OBJ_FILE_H

#include "mesh_file.h"
#include "text_file.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace smf_cli {

class Obj_file : public Mesh_file
{
public:
  /// Reads the file `path`, whose content is `bytes`, into `soup`.
  Obj_file(const std::string& path, std::string bytes, Soup& soup)
    : path_(path), text_(read_text_file(path, std::move(bytes)))
  {
    std::vector<std::int64_t> corners, line_corners;  // from 0, checked once every vertex is known
    std::vector<std::size_t> sizes;
    for(std::size_t l = 0; l < text_.size(); ++l)
    {
      const std::string_view k = text_.keyword(l);
      if(k == "v")
      {
        vertex_lines_.push_back(l);
        soup.points.push_back(point_of(l));
      }
      else if(k == "f")
      {
        face_lines_.push_back(l);
        sizes.push_back(parse_references(l, soup.points.size(), corners));
      }
      else if(k == "l" || k == "p")
      {
        polyline_lines_.push_back(l);
        parse_references(l, soup.points.size(), line_corners);
      }
      else if(k == "vn")
        ++normals_;
      else if(k == "vt")
        ++textures_;
      else if(k == "g" || k == "o" || k == "usemtl" || k == "mtllib")
        kept_.emplace_back(k);
    }
    if(max_texture_ > textures_)
      throw bad(max_texture_line_, "the texture reference " + std::to_string(max_texture_) + " is past the " +
                                       std::to_string(textures_) + " vt lines of the file");
    add_polygons(corners, sizes, soup);
    if(std::any_of(line_corners.begin(), line_corners.end(),
                   [&](std::int64_t v) { return v >= std::int64_t(soup.points.size()); }))
      throw File_error("cannot read " + path_ + ": an l or p line refers to a vertex the file does not have");
    std::sort(kept_.begin(), kept_.end());
    kept_.erase(std::unique(kept_.begin(), kept_.end()), kept_.end());
  }

  bool has_normals() const override { return false; }

  std::vector<File_point> input_points() const override
  {
    std::vector<File_point> points;
    points.reserve(vertex_lines_.size());
    for(std::size_t l : vertex_lines_)
      points.push_back(point_of(l));
    return points;
  }

  Attribute_notes write(std::ostream& os, const Output_mesh& m) const override
  {
    Line_output out(os, text_.line_end());
    out.raw(text_.bom());
    const Order order(m, vertex_lines_.size(), face_lines_.size());
    const std::vector<std::size_t> output = m.same_elements ? std::vector<std::size_t>()
                                                            : m.output_vertices(vertex_lines_.size());
    std::size_t vertex = 0, face = 0, textures = 0, dropped_lines = 0;
    for(std::size_t l = 0; l < text_.size(); ++l)
    {
      const std::string_view k = text_.keyword(l);
      if(k == "v")
        for(std::size_t i : order.vertices[vertex++])
          write_vertex(out, l, m.points[i]);
      else if(k == "f")
        for(std::size_t f : order.faces[face++])
          write_face(out, l, m, f, order.number, textures);
      else if((k == "l" || k == "p") && !m.same_elements)
        dropped_lines += !write_polyline(out, l, output, order.number, textures);
      else if(k != "vn")
        out.line(text_.content(l), text_.terminator(l));
      textures += k == "vt";
    }
    for(std::size_t f : order.faces.back())  // faces no input face gave
      write_face(out, no_source, m, f, order.number, textures);
    out.flush();
    return notes(dropped_lines);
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

  /// A corner `v`, `v/t`, `v/t/n` or `v//n`: the vertex, texture and normal references as written.
  struct Corner
  {
    Token vertex, texture, normal;
  };

  File_error bad(std::size_t l, const std::string& why) const { return line_error(path_, l, why); }

  Tokens values(std::size_t l) const
  {
    Tokens t = text_.tokens(l);
    t.next();  // the keyword
    return t;
  }

  /// The point of vertex line `l`, whose values after `v` start with three
  /// numbers; `rest` gets where they end.
  File_point point_of(std::size_t l, std::size_t* rest = nullptr) const
  {
    Tokens t = values(l);
    double xyz[3];
    for(double& x : xyz)
    {
      const Token token = t.next();
      if(!parse_real(token, x))
        throw bad(l, "the vertex coordinate '" + token.text() + "' is not a finite number");
    }
    if(rest != nullptr)
      *rest = text_.offset(t.position());
    return File_point(xyz[0], xyz[1], xyz[2]);
  }

  Corner corner(std::size_t l, const Token& token) const
  {
    Corner c;
    const char* slash = std::find(token.begin, token.end, '/');
    c.vertex = Token{token.begin, slash};
    if(slash != token.end)
    {
      const char* second = std::find(slash + 1, token.end, '/');
      c.texture = Token{slash + 1, second};
      if(second != token.end)
        c.normal = Token{second + 1, token.end};
    }
    std::int64_t n = 0;
    for(const Token* part : {&c.texture, &c.normal})
      if(!part->empty() && (!parse_integer(*part, n) || n == 0))
        throw bad(l, "the reference '" + token.text() + "' is not v, v/t, v/t/n or v//n with nonzero whole numbers");
    return c;
  }

  /// The vertex of corner `c`: OBJ numbers from 1, or back from the `before` vertices so far when negative.
  std::int64_t vertex_of(std::size_t l, const Corner& c, std::size_t before) const
  {
    std::int64_t k = 0;
    if(!parse_integer(c.vertex, k) || k == 0 || (k < 0 && -k > std::int64_t(before)))
      throw bad(l, "the vertex reference '" + c.vertex.text() + "' is not a vertex number (1 to " +
                       std::to_string(before) + ", or -1 back to -" + std::to_string(before) + ")");
    return k < 0 ? std::int64_t(before) + k : k - 1;
  }

  /// Appends the vertices of the face (or polyline) on line `l` to `corners`; returns their number.
  std::size_t parse_references(std::size_t l, std::size_t before, std::vector<std::int64_t>& corners)
  {
    Tokens t = values(l);
    std::size_t n = 0;
    for(Token token = t.next(); !token.empty(); token = t.next(), ++n)
    {
      const Corner c = corner(l, token);
      corners.push_back(vertex_of(l, c, before));
      check_texture(l, c);
    }
    return n;
  }

  /// A texture reference back from the `textures_` vt lines so far stays
  /// after the first; one forward is checked once every vt line is known.
  void check_texture(std::size_t l, const Corner& c)
  {
    std::int64_t k = 0;
    if(c.texture.empty() || !parse_integer(c.texture, k))
      return;
    if(k < 0 && -k > std::int64_t(textures_))
      throw bad(l, "the texture reference '" + c.texture.text() + "' goes back past the first of the " +
                       std::to_string(textures_) + " vt lines before it");
    if(k > 0 && std::size_t(k) > max_texture_)
      max_texture_ = std::size_t(k), max_texture_line_ = l;
  }

  /// The polygons, once every vertex is known: a face may refer to vertices after it.
  void add_polygons(const std::vector<std::int64_t>& corners, const std::vector<std::size_t>& sizes, Soup& soup) const
  {
    if(soup.points.size() > max_vertices)
      throw File_error("cannot read " + path_ + ": it has " + std::to_string(soup.points.size()) +
                       " vertices, more than the " + std::to_string(max_vertices) + " a mesh of fair-mesh holds");
    soup.polygons.reserve(sizes.size(), corners.size());
    std::size_t at = 0;
    for(std::size_t f = 0; f < sizes.size(); ++f)
    {
      std::uint32_t* polygon = soup.polygons.add(sizes[f]);
      for(std::size_t k = 0; k < sizes[f]; ++k, ++at)
      {
        if(corners[at] >= std::int64_t(soup.points.size()))
          throw bad(face_lines_[f], "the face refers to vertex " + std::to_string(corners[at] + 1) +
                                        ", but the file has " + std::to_string(soup.points.size()) + " vertices");
        polygon[k] = std::uint32_t(corners[at]);
      }
    }
  }

  /// The input vertex of each corner of the face on line `l`, and the corners.
  std::vector<std::size_t> input_face(std::size_t l, std::vector<Corner>& corners) const
  {
    const std::size_t before = std::size_t(std::lower_bound(vertex_lines_.begin(), vertex_lines_.end(), l) -
                                           vertex_lines_.begin());
    std::vector<std::size_t> vertices;
    Tokens t = values(l);
    for(Token token = t.next(); !token.empty(); token = t.next())
    {
      corners.push_back(corner(l, token));
      vertices.push_back(std::size_t(vertex_of(l, corners.back(), before)));
    }
    return vertices;
  }

  void write_vertex(Line_output& out, std::size_t l, const File_point& p) const
  {
    std::size_t rest = 0;
    point_of(l, &rest);
    std::string& o = out.begin();
    o += "v ";
    append_number(o, p.x()), o += ' ', append_number(o, p.y()), o += ' ', append_number(o, p.z());
    o.append(text_.text(), rest, text_[l].end - rest);
    out.end(text_.terminator(l));
  }

  /// The `/t` of a corner with the texture reference `t`, made absolute with the `textures` vt lines before it.
  static std::string texture_ref(const Token& t, std::size_t textures)
  {
    if(t.empty())
      return "";
    std::int64_t k = 0;
    parse_integer(t, k);
    return "/" + (k < 0 ? std::to_string(std::int64_t(textures) + k + 1) : t.text());
  }

  /// Face `f` of the output where the input had the face on line `l`: each corner
  /// keeps its texture reference if the input face had that vertex.
  void write_face(Line_output& out, std::size_t l, const Output_mesh& m, std::size_t f,
                  const std::vector<std::size_t>& number, std::size_t textures) const
  {
    std::vector<Corner> corners;
    const std::vector<std::size_t> input = l == no_source ? std::vector<std::size_t>() : input_face(l, corners);
    const std::vector<std::size_t>& face = m.same_elements ? input : m.faces[f];
    std::vector<std::string> refs(face.size());
    bool all = true;
    for(std::size_t k = 0; k < face.size(); ++k)
    {
      const std::size_t source = m.same_elements ? face[k] : m.vertex_source[face[k]];
      const auto at = std::find_if(input.begin(), input.end(),
                                   [&](std::size_t v) { return m.representative(v) == source; });
      all = all && at != input.end();
      if(at != input.end())
        refs[k] = texture_ref(corners[std::size_t(at - input.begin())].texture, textures);
    }
    std::string& o = out.begin();
    o += 'f';
    for(std::size_t k = 0; k < face.size(); ++k)
      o += ' ' + std::to_string(number[face[k]]) + (all ? refs[k] : "");
    out.end(l == no_source ? text_.line_end() : text_.terminator(l));
  }

  /// The `l` or `p` line `l` with the output numbers of its vertices; false, and nothing written, if one is gone.
  bool write_polyline(Line_output& out, std::size_t l, const std::vector<std::size_t>& output,
                      const std::vector<std::size_t>& number, std::size_t textures) const
  {
    std::vector<Corner> corners;
    const std::vector<std::size_t> input = input_face(l, corners);
    std::string line(text_.keyword(l));
    for(std::size_t k = 0; k < input.size(); ++k)
    {
      if(output[input[k]] == no_source)
        return false;
      line += ' ' + std::to_string(number[output[input[k]]]) + texture_ref(corners[k].texture, textures);
    }
    out.line(line, text_.terminator(l));
    return true;
  }

  Attribute_notes notes(std::size_t dropped_lines) const
  {
    Attribute_notes n;
    if(textures_ > 0)
      n.kept.push_back(std::to_string(textures_) + " texture coordinates (vt) and the faces' references to them");
    for(const std::string& k : kept_)
      n.kept.push_back(k + " lines");
    n.kept.push_back("comments and every other line");
    if(!polyline_lines_.empty())
      n.kept.push_back(std::to_string(polyline_lines_.size() - dropped_lines) + " l and p lines");
    if(normals_ > 0)
      n.dropped.push_back(std::to_string(normals_) + " vertex normals (vn), stale on the faired surface");
    if(dropped_lines > 0)
      n.dropped.push_back(std::to_string(dropped_lines) + " l and p lines whose vertices the repair removed");
    return n;
  }

  std::string path_;
  Text_file text_;
  std::vector<std::size_t> vertex_lines_;    // the line of each vertex
  std::vector<std::size_t> face_lines_;      // the line of each face
  std::vector<std::size_t> polyline_lines_;  // of each l and p line
  std::size_t normals_ = 0;
  std::size_t textures_ = 0;
  std::size_t max_texture_ = 0, max_texture_line_ = 0;  // the largest texture reference, and its line
  std::vector<std::string> kept_;
};

} // namespace smf_cli

#endif // SMF_CLI_OBJ_FILE_H
