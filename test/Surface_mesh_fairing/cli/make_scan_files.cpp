// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes small files like those of scanners and photogrammetry into a
// directory, for fair_mesh_attributes.cmake and fair_mesh_repair.cmake: a
// noisy n x n grid as PLY (ASCII, binary little- and big-endian) with
// colours, a confidence, a face label, a comment and obj_info; as a
// textured OBJ of quads with groups and materials; as COFF with colours;
// quads; a non-manifold edge; holes touching at a vertex. N (default 12)
// sets the cells per side: small grids are the fuzz targets' seeds.
// Usage: make_scan_files DIR [N]
#include "test_files.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using test_files::height;
using test_files::put;

int n = 12;  // cells per side
int rows = n + 1;

int index(int i, int j) { return test_files::Grid{n}.index(i, j); }

/// The confidence of vertex (i, j): 1 on the band i < 3, which must not move, less elsewhere.
double confidence(int i, int j) { return i < 3 ? 1. : 0.25 + 0.5 * double((i + 2 * j) % 5) / 4.; }

std::vector<std::vector<int> > triangles() { return test_files::Grid{n}.triangles(); }

void write_ply(const std::string& path, const std::string& format)
{
  const std::vector<std::vector<int> > t = triangles();
  std::ostringstream h;
  h << "ply\nformat " << format << " 1.0\ncomment written by make_scan_files\nobj_info a test scan\n"
    << "element vertex " << rows * rows << "\nproperty float x\nproperty float y\nproperty float z\n"
    << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty float confidence\n"
    << "element face " << t.size() << "\nproperty list uchar int vertex_indices\nproperty uchar label\nend_header\n";
  std::string out = h.str();
  const bool ascii = format == "ascii", big = format == "binary_big_endian";
  for(int j = 0; j < rows; ++j)
    for(int i = 0; i < rows; ++i)
    {
      const unsigned char rgb[3] = {(unsigned char)(20 * i), (unsigned char)(20 * j), 200};
      if(ascii)
      {
        char line[128];
        std::snprintf(line, sizeof(line), "%d %d %g %d %d %d %g\n", i, j, height(i, j), rgb[0], rgb[1], rgb[2],
                      confidence(i, j));
        out += line;
        continue;
      }
      put(out, float(i), big), put(out, float(j), big), put(out, float(height(i, j)), big);
      out.append(reinterpret_cast<const char*>(rgb), 3);
      put(out, float(confidence(i, j)), big);
    }
  for(std::size_t f = 0; f < t.size(); ++f)
  {
    if(ascii)
      out += "3 " + std::to_string(t[f][0]) + " " + std::to_string(t[f][1]) + " " + std::to_string(t[f][2]) + " " +
             std::to_string(f % 7) + "\n";
    else
    {
      out += char(3);
      for(int v : t[f])
        put(out, std::int32_t(v), big);
      out += char(f % 7);
    }
  }
  std::ofstream(path, std::ios::binary) << out;
}

void write_obj(const std::string& path)
{
  std::ofstream os(path);
  os << "# a textured scan\nmtllib scan.mtl\no scan\n";
  for(int j = 0; j < rows; ++j)
    for(int i = 0; i < rows; ++i)
      os << "v " << i << " " << j << " " << height(i, j) << "\n";
  for(int j = 0; j < rows; ++j)
    for(int i = 0; i < rows; ++i)
      os << "vt " << double(i) / n << " " << double(j) / n << "\n";
  os << "g left\nusemtl skin\n";
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
    {
      if(i == n / 2 && j == 0)
        os << "g right\nusemtl cloth\n";
      const int a = index(i, j) + 1, b = index(i + 1, j) + 1, c = index(i + 1, j + 1) + 1, d = index(i, j + 1) + 1;
      os << "f " << a << "/" << a << " " << b << "/" << b << " " << c << "/" << c << " " << d << "/" << d << "\n";
    }
}

/// An OFF grid; `faces` as given, `colours` adds a colour to each vertex and face.
void write_off(const std::string& path, const std::vector<std::vector<int> >& faces, bool colours)
{
  std::ofstream os(path);
  os << (colours ? "COFF\n" : "OFF\n") << rows * rows << " " << faces.size() << " 0\n";
  for(int j = 0; j < rows; ++j)
    for(int i = 0; i < rows; ++i)
    {
      os << i << " " << j << " " << height(i, j);
      if(colours)
        os << " " << 20 * i << " " << 20 * j << " 200 255";
      os << "\n";
    }
  for(std::size_t f = 0; f < faces.size(); ++f)
  {
    os << faces[f].size();
    for(int v : faces[f])
      os << " " << v;
    if(colours)
      os << " " << f % 256 << " 0 0";
    os << "\n";
  }
}

} // namespace

int main(int argc, char* argv[])
{
  if(argc != 2 && argc != 3)
  {
    std::cerr << "usage: make_scan_files DIR [N]" << std::endl;
    return 2;
  }
  if(argc == 3)
  {
    n = std::atoi(argv[2]);
    rows = n + 1;
  }
  const std::string dir = std::string(argv[1]) + "/";
  write_ply(dir + "scan_ascii.ply", "ascii");
  write_ply(dir + "scan_le.ply", "binary_little_endian");
  write_ply(dir + "scan_be.ply", "binary_big_endian");
  write_obj(dir + "textured.obj");
  write_off(dir + "coloured.off", triangles(), true);
  write_off(dir + "quads.off", test_files::Grid{n}.quads(), false);
  const int a = std::max(n / 2 - 1, 1);  // 5 for the default grid
  std::vector<std::vector<int> > fin = triangles();
  fin.push_back({index(a, a), index(a + 1, a + 1), index(a, a + 2)});  // a third face on the edge (a,a)-(a+1,a+1)
  write_off(dir + "nonmanifold.off", fin, false);
  std::vector<std::vector<int> > pinched;  // the holes of cells (a-1,a-1) and (a,a) touch at vertex (a,a)
  const std::vector<std::vector<int> > all = triangles();
  for(std::size_t f = 0; f < all.size(); ++f)
    if(f / 2 != std::size_t((a - 1) * n + a - 1) && f / 2 != std::size_t(a * n + a))
      pinched.push_back(all[f]);
  write_off(dir + "pinched.off", pinched, false);
  return 0;
}
