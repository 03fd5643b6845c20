// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes into a directory the files whose output fair-mesh once could not
// read back or got wrong (fair_mesh_round_trip.cmake says what each must
// give): records without a final line end, index types a repair outgrows,
// integer positions and normals, soups with texture references, edges and
// polylines, bytes after the last element, every PLY type. Small grids.
// Usage: make_round_trip_files DIR
#include "test_files.h"

#include <cfloat>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

using test_files::bytes_of;
using test_files::Grid;
using test_files::height;
using test_files::put;

std::string dir;

void write(const std::string& name, const std::string& bytes) { std::ofstream(dir + name, std::ios::binary) << bytes; }

std::string number(double x)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", x);
  return text;
}

std::string face_text(const std::vector<int>& f, int first = 0)
{
  std::string s = std::to_string(f.size());
  for(int v : f)
    s += " " + std::to_string(v + first);
  return s;
}

/// An ASCII PLY of the quads of a 4 x 4 grid with a face label, lines ending
/// with `eol`, the last one too if `final_eol`.
std::string quads_ply(const std::string& eol, bool final_eol)
{
  const Grid g{4};
  std::string s = "ply" + eol + "format ascii 1.0" + eol + "element vertex 25" + eol + "property float x" + eol +
                  "property float y" + eol + "property float z" + eol + "element face 16" + eol +
                  "property list uchar int vertex_indices" + eol + "property uchar label" + eol + "end_header" + eol;
  for(int j = 0; j < g.rows(); ++j)
    for(int i = 0; i < g.rows(); ++i)
      s += std::to_string(i) + " " + std::to_string(j) + " " + number(height(i, j)) + eol;
  const std::vector<std::vector<int> > q = g.quads();
  for(std::size_t f = 0; f < q.size(); ++f)
    s += face_text(q[f]) + " " + std::to_string(f) + (f + 1 < q.size() || final_eol ? eol : "");
  return s;
}

/// The vertices of `fins` separate fins, three triangles on one edge each (five vertices).
std::string fin_vertices(int fins, bool binary)
{
  std::string s;
  for(int k = 0; k < fins; ++k)
  {
    const float xyz[5][3] = {{0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0}, {0.5f, -1, 0}, {0.5f, 0, 1}};
    for(const auto& p : xyz)
    {
      if(binary)
        put(s, p[0] + float(3 * k), false), put(s, p[1], false), put(s, p[2], false);
      else
        s += number(p[0] + float(3 * k)) + " " + number(p[1]) + " " + number(p[2]) + "\n";
    }
  }
  return s;
}

/// Their faces, whose indices are of `index_type` in binary.
std::string fin_faces(int fins, const std::string& index_type, bool binary)
{
  std::string s;
  for(int k = 0; k < fins; ++k)
  {
    const int a = 5 * k;
    const std::vector<std::vector<int> > t = {{a, a + 1, a + 2}, {a + 1, a, a + 3}, {a, a + 1, a + 4}};
    for(const std::vector<int>& f : t)
    {
      if(!binary)
      {
        s += face_text(f) + "\n";
        continue;
      }
      s += char(3);
      for(int v : f)
        s += index_type == "char" ? bytes_of(std::int8_t(v), false) : bytes_of(std::int32_t(v), false);
    }
  }
  return s;
}

/// `fins` separate fins, three triangles on one edge each (five vertices), as
/// a PLY whose index type is `index_type`: the repair copies vertices.
std::string fins_ply(int fins, const std::string& index_type, bool binary)
{
  std::string s = std::string("ply\nformat ") + (binary ? "binary_little_endian" : "ascii") + " 1.0\nelement vertex " +
                  std::to_string(5 * fins) + "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                  std::to_string(3 * fins) + "\nproperty list uchar " + index_type + " vertex_indices\nend_header\n";
  s += fin_vertices(fins, binary);
  return s + fin_faces(fins, index_type, binary);
}

/// A 10 x 10 grid of 20 units a cell in uchar coordinates: curvature diffusion
/// bulges its straight sides out, past 0 and 200.
std::string square_uchar_ply()
{
  const Grid g{10};
  std::string s = "ply\nformat ascii 1.0\nelement vertex 121\nproperty uchar x\nproperty uchar y\nproperty uchar z\n"
                  "element face 200\nproperty list uchar int vertex_indices\nend_header\n";
  for(int j = 0; j < g.rows(); ++j)
    for(int i = 0; i < g.rows(); ++i)
      s += std::to_string(20 * i) + " " + std::to_string(20 * j) + " " + std::to_string(100 + (i * 7 + j * 3) % 5) +
           "\n";
  for(const std::vector<int>& f : g.triangles())
    s += face_text(f) + "\n";
  return s;
}

/// A noisy 6 x 6 grid whose normals are stored as char (0 0 127: up).
std::string normals_char_ply()
{
  const Grid g{6};
  std::string s = "ply\nformat ascii 1.0\nelement vertex 49\nproperty float x\nproperty float y\nproperty float z\n"
                  "property char nx\nproperty char ny\nproperty char nz\nelement face 72\n"
                  "property list uchar int vertex_indices\nend_header\n";
  for(int j = 0; j < g.rows(); ++j)
    for(int i = 0; i < g.rows(); ++i)
      s += std::to_string(i) + " " + std::to_string(j) + " " + number(height(i, j)) + " 0 0 127\n";
  for(const std::vector<int>& f : g.triangles())
    s += face_text(f) + "\n";
  return s;
}

/// The triangles of a 3 x 3 grid as a soup: three vertices of their own
/// each, and a texture coordinate for each corner; `l` and `p` lines on the
/// soup's vertices, which the repair merges.
std::string soup_obj()
{
  const Grid g{3};
  std::string v, vt, f;
  int next = 1;
  for(const std::vector<int>& t : g.triangles())
  {
    f += "f";
    for(int c : t)
    {
      const int i = c % g.rows(), j = c / g.rows();
      v += "v " + std::to_string(i) + " " + std::to_string(j) + " " + number(height(i, j)) + "\n";
      vt += "vt " + number(i / 3.) + " " + number(j / 3.) + "\n";
      f += " " + std::to_string(next) + "/" + std::to_string(next), ++next;
    }
    f += "\n";
  }
  // A face on one vertex twice, which the repair removes, sends the soup
  // through it: it merges the soup's vertices. The first triangle's vertices
  // are (0,0) (1,0) (1,1); the fourth's first is (1,0).
  return "# a soup\nmtllib soup.mtl\n" + v + vt + "usemtl skin\n" + f + "f 1/1 1/1 2/2\nl 1 10 3\np 2\n";
}

/// The triangles of a 3 x 3 grid as a PLY soup with an edge element on its vertices.
std::string soup_edges_ply()
{
  const Grid g{3};
  const std::vector<std::vector<int> > t = g.triangles();
  std::string v, f;
  int next = 0;
  for(const std::vector<int>& tri : t)
  {
    f += "3";
    for(int c : tri)
    {
      const int i = c % g.rows(), j = c / g.rows();
      v += std::to_string(i) + " " + std::to_string(j) + " " + number(height(i, j)) + "\n";
      f += " " + std::to_string(next++);
    }
    f += "\n";
  }
  f += "3 0 0 1\n";  // on one vertex twice: the repair merges the soup
  return "ply\nformat ascii 1.0\nelement vertex " + std::to_string(next) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(t.size() + 1) +
         "\nproperty list uchar int vertex_indices\nelement edge 2\nproperty int vertex1\nproperty int vertex2\n"
         "property uchar red\nend_header\n" + v + f + "0 9 200\n2 10 100\n";
}

/// A 4 x 4 grid of triangles, as an OFF or OBJ body: vertices (`prefix` before each) and faces.
std::string grid_off(double scale, const std::string& header, double w = 1.)
{
  const Grid g{4};
  std::string s = header + "\n";
  for(int j = 0; j < g.rows(); ++j)
    for(int i = 0; i < g.rows(); ++i)
      s += number(scale * i * w) + " " + number(scale * j * w) + " " + number(scale * height(i, j) * w) +
           (w != 1. ? " " + number(w) : "") + "\n";
  for(const std::vector<int>& f : g.triangles())
    s += face_text(f) + "\n";
  return s;
}

/// A 4 x 4 grid as OBJ with the faces `faces`, every line ended by a LF.
std::string grid_obj(const std::vector<std::vector<int> >& faces)
{
  const Grid g{4};
  std::string s;
  for(int j = 0; j < g.rows(); ++j)
    for(int i = 0; i < g.rows(); ++i)
      s += "v " + std::to_string(i) + " " + std::to_string(j) + " " + number(height(i, j)) + "\n";
  for(const std::vector<int>& f : faces)
    s += "f " + face_text(f, 1).substr(2) + "\n";
  return s;
}

/// A 4 x 4 grid as binary OFF (big-endian): with texture coordinates and
/// normals, quads with a colour each (which the repair triangulates) and
/// bytes after the last face; or with w = 2 and triangles whose colours have
/// 0, 1, 3 or 4 values.
std::string binary_off(bool quads)
{
  const Grid g{4};
  std::string s = quads ? "# a scan\nSTNOFF BINARY\n" : "N4OFF BINARY\n";
  const std::vector<std::vector<int> > faces = quads ? g.quads() : g.triangles();
  put(s, std::int32_t(g.vertices()), true), put(s, std::int32_t(faces.size()), true), put(s, std::int32_t(0), true);
  const float w = quads ? 1.f : 2.f;
  for(int j = 0; j < g.rows(); ++j)
    for(int i = 0; i < g.rows(); ++i)
    {
      for(float x : {float(i), float(j), float(height(i, j))})
        put(s, w * x, true);
      if(!quads)
        put(s, w, true);
      for(float n : {0.f, 0.f, 1.f})
        put(s, n, true);
      if(quads)
        put(s, i / 4.f, true), put(s, 1.f - j / 3.f, true);
    }
  for(std::size_t f = 0; f < faces.size(); ++f)
  {
    put(s, std::int32_t(faces[f].size()), true);
    for(int v : faces[f])
      put(s, std::int32_t(v), true);
    const int colours[4] = {0, 1, 3, 4};
    const int n = quads ? 3 : colours[f % 4];
    put(s, std::int32_t(n), true);
    for(int c = 0; c < n; ++c)
      put(s, float(f) / 32.f + float(c) / 8.f, true);
  }
  return quads ? s + "end\n" : s;
}

/// Every PLY scalar type and list property, on vertices and faces, an extra
/// element and comments, in `format`; the faces are quads, which the repair triangulates.
std::string all_types_ply(const std::string& format)
{
  const Grid g{3};
  const bool ascii = format == "ascii", big = format == "binary_big_endian";
  std::string s = "ply\nformat " + format + " 1.0\ncomment every type\nobj_info of PLY\nelement vertex 16\n"
                  "property float x\nproperty float y\nproperty float z\nproperty char a\nproperty uchar b\n"
                  "property short c\nproperty ushort d\nproperty int e\nproperty uint f\nproperty float g\n"
                  "property double h\nproperty list uchar short l\nelement face 9\n"
                  "property list ushort uint vertex_indices\nproperty list uchar float texcoord\n"
                  "property int flag\nelement material 2\nproperty uchar red\nproperty list uchar char name\n"
                  "end_header\n";
  const auto value = [&](auto x) {
    if(ascii)
      s += (s.back() == '\n' ? "" : " ") + number(double(x));
    else
      put(s, x, big);
  };
  const auto end = [&] {
    if(ascii)
      s += "\n";
  };
  for(int j = 0; j < g.rows(); ++j)
    for(int i = 0; i < g.rows(); ++i)
    {
      const int k = g.index(i, j);
      value(float(i)), value(float(j)), value(float(height(i, j)));
      value(std::int8_t(-k)), value(std::uint8_t(200 + k)), value(std::int16_t(-1000 * k)),
          value(std::uint16_t(60000 + k)), value(std::int32_t(-100000 * k)), value(std::uint32_t(4000000000u + k)),
          value(float(k) / 3.f), value(double(k) / 7.);
      value(std::uint8_t(k % 3));
      for(int m = 0; m < k % 3; ++m)
        value(std::int16_t(k * 10 + m));
      end();
    }
  const std::vector<std::vector<int> > q = g.quads();
  for(std::size_t f = 0; f < q.size(); ++f)
  {
    value(std::uint16_t(4));
    for(int v : q[f])
      value(std::uint32_t(v));
    value(std::uint8_t(8));
    for(int m = 0; m < 8; ++m)
      value(float(f) + float(m) / 8.f);
    value(std::int32_t(-int(f) - 1));
    end();
  }
  for(int m = 0; m < 2; ++m)
  {
    value(std::uint8_t(10 + m)), value(std::uint8_t(2)), value(std::int8_t('a' + m)), value(std::int8_t('z'));
    end();
  }
  return s;
}

} // namespace

int main(int argc, char* argv[])
{
  if(argc != 2)
  {
    std::cerr << "usage: make_round_trip_files DIR" << std::endl;
    return 2;
  }
  dir = std::string(argv[1]) + "/";
  write("quads_noeol.ply", quads_ply("\n", false));
  write("quads_crlf.ply", quads_ply("\r\n", true));
  write("fins_uchar.ply", fins_ply(51, "uchar", false));
  write("fins_char.ply", fins_ply(25, "char", true));
  // The vertices last, without a final line end: the repair copies some of them.
  std::string last = "ply\nformat ascii 1.0\nelement face 9\nproperty list uchar int vertex_indices\nelement vertex 15\n"
                     "property float x\nproperty float y\nproperty float z\nend_header\n" +
                     fin_faces(3, "int", false) + fin_vertices(3, false);
  write("vertices_last.ply", last.substr(0, last.size() - 1));
  write("square_uchar.ply", square_uchar_ply());
  write("normals_char.ply", normals_char_ply());
  write("soup.obj", soup_obj());
  write("soup_edges.ply", soup_edges_ply());
  std::string trailing = normals_char_ply();
  write("trailing.ply", trailing + "bytes after the last element\n");
  const Grid g{4};
  std::string quads = "OFF 25 16 0\n";
  for(int j = 0; j < g.rows(); ++j)
    for(int i = 0; i < g.rows(); ++i)
      quads += std::to_string(i) + " " + std::to_string(j) + " " + number(height(i, j)) + "\n";
  for(const std::vector<int>& f : g.quads())
    quads += face_text(f) + "\n";
  write("keyword_counts.off", quads);
  write("bom.obj", "\xEF\xBB\xBF" + grid_obj(g.triangles()));
  // Found by fuzz_tool_obj: the last line ends in CRs and no LF, and the repair adds faces after it.
  std::string cr = grid_obj(g.quads());
  write("quads_cr_noeol.obj", cr.substr(0, cr.size() - 1) + "\r\r");
  std::string empty = "ply\nformat binary_little_endian 1.0\nelement junk 18446744073709551615\nelement vertex 25\n"
                      "property float x\nproperty float y\nproperty float z\nelement face 32\n"
                      "property list uchar int vertex_indices\nend_header\n";
  for(int j = 0; j < g.rows(); ++j)
    for(int i = 0; i < g.rows(); ++i)
      put(empty, float(i), false), put(empty, float(j), false), put(empty, float(height(i, j)), false);
  for(const std::vector<int>& f : g.triangles())
  {
    empty += char(3);
    for(int v : f)
      put(empty, std::int32_t(v), false);
  }
  write("empty_element.ply", empty);
  write("homogeneous.off", grid_off(1., "4OFF\n25 32 0", 2.));
  // Found by fuzz_tool_*: a face's colour after a repair, a polygon on one place twice.
  std::string fin = "COFF\n5 3 0\n0 0 0 1 2 3 4\n1 0 0 1 2 3 4\n0.5 1 0 1 2 3 4\n0.5 -1 0 1 2 3 4\n0.5 0 1 1 2 3 4\n"
                    "3 0 1 2 255 0 0\n3 1 0 3 0 255 0\n3 0 1 4 0 0 255\n";
  write("coloured_fin.off", fin);
  std::string mixed = quads_ply("\n", true);  // a header with line ends of its own, kept as they came
  mixed.replace(0, 4, "ply\r\n");
  mixed.replace(mixed.find("property float x\n"), 17, "property float x\r\r\n");
  write("header_line_ends.ply", mixed);
  write("pinched_pentagon.obj", "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 0 0\nf 1 2 3 4 5\n");
  write("huge.off", grid_off(1e300, "OFF\n25 32 0"));
  write("tiny.off", grid_off(1e-300, "OFF\n25 32 0"));
  write("binary_quads.off", binary_off(true));
  write("binary_triangles.off", binary_off(false));
  // Found by fuzz_tool_off: a coordinate at the end of a float's range, which a move takes past it.
  std::string float_max = "OFF BINARY\n";
  for(std::int32_t count : {3, 1, 0})
    put(float_max, count, true);
  for(float x : {FLT_MAX, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f})
    put(float_max, x, true);
  for(std::int32_t i : {3, 0, 1, 2, 0})
    put(float_max, i, true);
  write("binary_float_max.off", float_max);
  for(const char* format : {"ascii", "binary_little_endian", "binary_big_endian"})
    write(std::string("all_types_") + format + ".ply", all_types_ply(format));
  return 0;
}
