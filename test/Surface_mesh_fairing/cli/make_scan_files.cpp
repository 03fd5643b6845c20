// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes small files like those of scanners and photogrammetry into a
// directory, for fair_mesh_attributes.cmake and fair_mesh_repair.cmake: a
// noisy n x n grid as PLY (ASCII, binary little- and big-endian) with
// colours, a confidence, a face label, a comment and obj_info; as a
// textured OBJ of quads with groups and materials; as COFF with colours;
// quads; a non-manifold edge; holes touching at a vertex.
// Usage: make_scan_files DIR
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const int n = 12;  // cells per side
const int rows = n + 1;

int index(int i, int j) { return j * rows + i; }

/// A fixed pseudo-random height of up to a fifth of an edge.
double height(int i, int j) { return double((i * 73856093 ^ j * 19349663) % 1000) * 2e-4 - 0.1; }

/// The confidence of vertex (i, j): 1 on the band i < 3, which must not move, less elsewhere.
double confidence(int i, int j) { return i < 3 ? 1. : 0.25 + 0.5 * double((i + 2 * j) % 5) / 4.; }

std::vector<std::vector<int> > triangles()
{
  std::vector<std::vector<int> > t;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
    {
      t.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1)});
      t.push_back({index(i, j), index(i + 1, j + 1), index(i, j + 1)});
    }
  return t;
}

template <typename T>
void put(std::string& out, T x, bool big_endian)
{
  char b[sizeof(T)];
  std::memcpy(b, &x, sizeof(T));
  const std::uint16_t one = 1;
  const bool little_machine = *reinterpret_cast<const unsigned char*>(&one) == 1;
  if(big_endian == little_machine)
    for(std::size_t k = 0; k < sizeof(T) / 2; ++k)
      std::swap(b[k], b[sizeof(T) - 1 - k]);
  out.append(b, sizeof(T));
}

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
  if(argc != 2)
  {
    std::cerr << "usage: make_scan_files DIR" << std::endl;
    return 2;
  }
  const std::string dir = std::string(argv[1]) + "/";
  write_ply(dir + "scan_ascii.ply", "ascii");
  write_ply(dir + "scan_le.ply", "binary_little_endian");
  write_ply(dir + "scan_be.ply", "binary_big_endian");
  write_obj(dir + "textured.obj");
  write_off(dir + "coloured.off", triangles(), true);
  std::vector<std::vector<int> > quads;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
      quads.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)});
  write_off(dir + "quads.off", quads, false);
  std::vector<std::vector<int> > fin = triangles();
  fin.push_back({index(5, 5), index(6, 6), index(5, 7)});  // a third face on the edge (5,5)-(6,6)
  write_off(dir + "nonmanifold.off", fin, false);
  std::vector<std::vector<int> > pinched;  // the holes of cells (4,4) and (5,5) touch at vertex (5,5)
  const std::vector<std::vector<int> > all = triangles();
  for(std::size_t f = 0; f < all.size(); ++f)
    if(f / 2 != std::size_t(4 * n + 4) && f / 2 != std::size_t(5 * n + 5))
      pinched.push_back(all[f]);
  write_off(dir + "pinched.off", pinched, false);
  return 0;
}
