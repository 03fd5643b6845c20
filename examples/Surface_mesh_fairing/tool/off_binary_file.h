// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A binary OFF file (Geomview's `[ST][N][4]OFF BINARY`) kept as it came: after
// the keyword line, big-endian 32-bit integers and floats: the counts
// (vertices, faces, edges), each vertex's coordinates, normal (N) and texture
// coordinates (ST), then each face's vertex count, vertices, colour count
// (0 to 4) and colour. The texture coordinates, the faces' colours and any
// bytes after the last face are written back unchanged; normals are the
// faired surface's, w is 1, positions are clamped to a float's range. Binary COFF is refused: its vertex colours have
// no agreed layout (Geomview's are 4 floats; CGAL 5.5 writes 3 floats,
// and reads either 3 floats or a count and floats). Every count is checked
// against the bytes left before anything is taken from it.

#ifndef SMF_CLI_OFF_BINARY_FILE_H
#define SMF_CLI_OFF_BINARY_FILE_H

#include "errors.h"
#include "mesh_file.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace smf_cli {

namespace off_binary {

/// The keyword line, the first with values: its keyword, and where the line after it starts (npos if none).
struct Keyword_line
{
  std::string keyword, second;
  std::size_t next = std::string::npos;
};

inline Keyword_line keyword_line(const std::string& bytes)
{
  Keyword_line k;
  for(std::size_t at = 0; at < bytes.size();)
  {
    const std::size_t eol = bytes.find('\n', at);
    const std::size_t end = eol == std::string::npos ? bytes.size() : eol;
    std::string* word = &k.keyword;
    for(std::size_t i = at; i < end && bytes[i] != '#' && word != nullptr; ++i)
    {
      if(bytes[i] != ' ' && bytes[i] != '\t' && bytes[i] != '\r')
        *word += bytes[i];
      else if(!word->empty())
        word = word == &k.keyword ? &k.second : nullptr;
    }
    if(!k.keyword.empty())
    {
      k.next = eol == std::string::npos ? eol : eol + 1;
      return k;
    }
    at = end + 1;
  }
  return k;
}

inline std::uint32_t get_word(const std::string& bytes, std::size_t at)
{
  const unsigned char* b = reinterpret_cast<const unsigned char*>(bytes.data() + at);
  return std::uint32_t(b[0]) << 24 | std::uint32_t(b[1]) << 16 | std::uint32_t(b[2]) << 8 | std::uint32_t(b[3]);
}

inline void put_word(std::string& out, std::uint32_t w)
{
  const char b[4] = {char(w >> 24), char(w >> 16), char(w >> 8), char(w)};
  out.append(b, 4);
}

inline void put_integer(std::string& out, std::int64_t i) { put_word(out, std::uint32_t(std::int32_t(i))); }

inline void put_real(std::string& out, float x)
{
  std::uint32_t w;
  std::memcpy(&w, &x, 4);
  put_word(out, w);
}

} // namespace off_binary

/// Whether `bytes` are a binary OFF file: its first line with values is `...OFF BINARY`.
inline bool is_binary_off(const std::string& bytes)
{
  const off_binary::Keyword_line k = off_binary::keyword_line(bytes);
  return k.second == "BINARY" && k.keyword.size() >= 3 && k.keyword.compare(k.keyword.size() - 3, 3, "OFF") == 0;
}

class Off_binary_file : public Mesh_file
{
public:
  /// Reads the binary OFF file `path`, whose content is `bytes`, into `soup`.
  Off_binary_file(const std::string& path, std::string bytes, Soup& soup) : path_(path), bytes_(std::move(bytes))
  {
    parse_header();
    soup.points = input_points();
    read_faces(soup);
  }

  bool has_normals() const override { return normals_; }

  std::vector<File_point> input_points() const override
  {
    std::vector<File_point> points;
    points.reserve(vertices_);
    for(std::size_t v = 0; v < vertices_; ++v)
      points.push_back(point_of(v));
    return points;
  }

  Attribute_notes write(std::ostream& os, const Output_mesh& m) const override
  {
    std::string out(bytes_, 0, counts_at_);
    if(m.same_elements)
      out.append(bytes_, counts_at_, 12);
    else
      write_counts(out, m);
    std::size_t clamped = 0;
    for(std::size_t i = 0; i < m.points.size(); ++i)
    {
      clamped += write_vertex(out, m, i);
      flush(os, out);
    }
    if(m.same_elements)
      out.append(bytes_, faces_at_, end_ - faces_at_);
    for(std::size_t f = 0; f < m.faces.size() && !m.same_elements; ++f)
    {
      write_face(out, m, f);
      flush(os, out);
    }
    out.append(bytes_, end_, std::string::npos);
    os.write(out.data(), std::streamsize(out.size()));
    return notes(clamped);
  }

private:
  File_error bad(const std::string& why) const { return File_error("cannot read " + path_ + ": " + why); }
  File_error bad_face(std::size_t f, std::size_t at, const std::string& why) const
  {
    return bad("face " + std::to_string(f) + " (counted from 0) at byte " + std::to_string(at) + ": " + why);
  }

  std::int32_t integer(std::size_t at) const
  {
    const std::uint32_t w = off_binary::get_word(bytes_, at);
    std::int32_t i;
    std::memcpy(&i, &w, 4);
    return i;
  }
  float real(std::size_t at) const
  {
    const std::uint32_t w = off_binary::get_word(bytes_, at);
    float x;
    std::memcpy(&x, &w, 4);
    return x;
  }
  std::size_t left(std::size_t at) const { return bytes_.size() - at; }

  /// The keyword, `[ST][N][4]OFF BINARY`, and the counts.
  void parse_header()
  {
    const off_binary::Keyword_line k = off_binary::keyword_line(bytes_);
    const std::string prefix = k.keyword.substr(0, k.keyword.size() - 3);
    std::size_t p = 0;
    const auto take = [&](const char* letters) {
      const std::size_t n = std::strlen(letters);
      const bool found = prefix.compare(p, n, letters) == 0;
      p += found ? n : 0;
      return found;
    };
    textures_ = take("ST");
    if(take("C"))
      throw bad("binary COFF is not read by fair-mesh: its vertex colours have no agreed layout (convert it to "
                "ASCII COFF, or to PLY)");
    normals_ = take("N");
    homogeneous_ = take("4");
    if(take("n"))
      throw bad("binary nOFF is not read by fair-mesh (convert it to ASCII OFF, or to PLY)");
    if(p != prefix.size())
      throw bad("unknown binary OFF keyword '" + k.keyword + "' (known: [ST][N][4]OFF BINARY)");
    counts_at_ = k.next;
    if(counts_at_ == std::string::npos || left(counts_at_) < 12)
      throw bad("the file ends before the counts of its binary OFF header");
    const std::int64_t v = integer(counts_at_), f = integer(counts_at_ + 4);
    if(v < 0 || f < 0)
      throw bad("the binary OFF header declares " + std::to_string(v) + " vertices and " + std::to_string(f) +
                " faces: a count is negative");
    faces_at_ = counts_at_ + 12;
    if(std::uint64_t(v) * vertex_size() > left(faces_at_))
      throw bad("the binary OFF header declares " + std::to_string(v) + " vertices of " +
                std::to_string(vertex_size()) + " bytes, more than the " + std::to_string(left(faces_at_)) +
                " bytes after it");
    vertices_ = std::size_t(v);
    faces_at_ += vertices_ * vertex_size();
    if(std::uint64_t(f) * 8 > left(faces_at_))  // a vertex count and a colour count at least
      throw bad("the binary OFF header declares " + std::to_string(f) + " faces, more than the " +
                std::to_string(left(faces_at_)) + " bytes after the vertices hold");
    faces_ = std::size_t(f);
  }

  /// Coordinates (3, or 4), normal (3) and texture coordinates (2): 4 bytes each.
  std::size_t coordinates() const { return homogeneous_ ? 4 : 3; }
  std::size_t vertex_size() const { return 4 * (coordinates() + (normals_ ? 3 : 0) + (textures_ ? 2 : 0)); }
  std::size_t vertex_at(std::size_t v) const { return counts_at_ + 12 + v * vertex_size(); }
  /// Where the values kept of vertex `v` (its texture coordinates) start.
  std::size_t kept_at(std::size_t v) const { return vertex_at(v) + 4 * (coordinates() + (normals_ ? 3 : 0)); }

  File_point point_of(std::size_t v) const
  {
    double x[4];
    for(std::size_t c = 0; c < coordinates(); ++c)
      if(!std::isfinite(x[c] = real(vertex_at(v) + 4 * c)))
        throw bad("vertex " + std::to_string(v) + " (counted from 0) at byte " + std::to_string(vertex_at(v)) +
                  ": a coordinate is not a finite number");
    if(homogeneous_ && x[3] == 0.)
      throw bad("vertex " + std::to_string(v) + " (counted from 0) at byte " + std::to_string(vertex_at(v)) +
                ": the homogeneous coordinate w is 0");
    const double w = homogeneous_ ? x[3] : 1.;
    return File_point(x[0] / w, x[1] / w, x[2] / w);
  }

  void read_faces(Soup& soup)
  {
    soup.polygons.reserve(faces_, 3 * faces_);  // counts checked against the bytes in parse_header()
    face_at_.reserve(faces_);
    std::size_t at = faces_at_;
    for(std::size_t f = 0; f < faces_; ++f)
    {
      face_at_.push_back(at);
      if(left(at) < 8)
        throw bad_face(f, at, "the file ends before the face");
      const std::int64_t n = integer(at);
      if(n < 0 || std::uint64_t(n) * 4 + 8 > left(at))
        throw bad_face(f, at, "its vertex count " + std::to_string(n) + " is negative or more than the " +
                                  std::to_string(left(at)) + " bytes left hold");
      std::uint32_t* corners = soup.polygons.add(std::size_t(n));
      for(std::size_t c = 0; c < std::size_t(n); ++c)
      {
        const std::int64_t i = integer(at + 4 + 4 * c);
        if(i < 0 || std::uint64_t(i) >= vertices_)
          throw bad_face(f, at, "its vertex " + std::to_string(i) + " is not a vertex number from 0 to " +
                                    std::to_string(std::int64_t(vertices_) - 1));
        corners[c] = std::uint32_t(i);
      }
      at += 4 + 4 * std::size_t(n);
      const std::int64_t k = integer(at);
      if(k < 0 || k > 4 || std::size_t(4 * k + 4) > left(at))
        throw bad_face(f, at, "its colour count " + std::to_string(k) + " is not from 0 to 4, or more than the " +
                                  std::to_string(left(at) - 4) + " bytes after it hold");
      colours_ = colours_ || k > 0;
      at += 4 + 4 * std::size_t(k);
    }
    end_ = at;
  }

  /// Where the colour count of input face `f` is.
  std::size_t colour_at(std::size_t f) const { return face_at_[f] + 4 + 4 * std::size_t(integer(face_at_[f])); }

  void write_counts(std::string& out, const Output_mesh& m) const
  {
    const std::size_t most = std::size_t(std::numeric_limits<std::int32_t>::max());
    if(m.points.size() > most || m.faces.size() > most)
      throw File_error("cannot write a binary OFF file from " + path_ + ": the repaired mesh has more vertices "
                       "or faces than its 32-bit counts hold");
    off_binary::put_integer(out, std::int64_t(m.points.size()));
    off_binary::put_integer(out, std::int64_t(m.faces.size()));
    off_binary::put_integer(out, 0);
  }

  /// Writes output vertex `i`; returns how many of its coordinates a float's range clamped.
  std::size_t write_vertex(std::string& out, const Output_mesh& m, std::size_t i) const
  {
    const File_point& p = m.points[i];
    std::size_t clamped = 0;
    for(int c = 0; c < 3; ++c)
    {
      const double x = std::clamp(p[c], -double(FLT_MAX), double(FLT_MAX));
      clamped += x != p[c];
      off_binary::put_real(out, float(x));
    }
    if(homogeneous_)
      off_binary::put_real(out, 1.f);
    for(int c = 0; c < 3 && normals_; ++c)
      off_binary::put_real(out, m.normals.empty() ? 0.f : float(m.normals[i][c]));
    const std::size_t kept = kept_at(m.same_elements ? i : m.vertex_source[i]);
    out.append(bytes_, kept, textures_ ? 8 : 0);
    return clamped;
  }

  void write_face(std::string& out, const Output_mesh& m, std::size_t f) const
  {
    off_binary::put_integer(out, std::int64_t(m.faces[f].size()));
    for(std::size_t v : m.faces[f])
      off_binary::put_integer(out, std::int64_t(v));
    const std::size_t source = m.face_source[f];
    if(source == no_source)
      off_binary::put_integer(out, 0);
    else
    {
      const std::size_t at = colour_at(source);
      out.append(bytes_, at, 4 + 4 * std::size_t(integer(at)));
    }
  }

  static void flush(std::ostream& os, std::string& out)
  {
    if(out.size() < (std::size_t(1) << 20))
      return;
    os.write(out.data(), std::streamsize(out.size()));
    out.clear();
  }

  Attribute_notes notes(std::size_t clamped) const
  {
    Attribute_notes n;
    n.kept.push_back("the binary OFF header");
    if(textures_)
      n.kept.push_back("the texture coordinates of each vertex");
    if(colours_)
      n.kept.push_back("the colour of each face");
    if(end_ < bytes_.size())
      n.kept.push_back("the " + std::to_string(bytes_.size() - end_) + " bytes after the last face");
    if(normals_)
      n.recomputed.push_back("vertex normals");
    if(homogeneous_)
      n.changed.push_back("the homogeneous coordinate w of each vertex, to 1");
    if(clamped > 0)
      n.changed.push_back(std::to_string(clamped) + " coordinate(s) clamped to the range of a float");
    return n;
  }

  std::string path_;
  std::string bytes_;
  bool textures_ = false, normals_ = false, homogeneous_ = false, colours_ = false;
  std::size_t counts_at_ = 0;  // where the binary data start
  std::size_t faces_at_ = 0;   // the first face's first byte
  std::size_t end_ = 0;        // the byte after the last face
  std::size_t vertices_ = 0, faces_ = 0;
  std::vector<std::size_t> face_at_;
};

} // namespace smf_cli

#endif // SMF_CLI_OFF_BINARY_FILE_H
