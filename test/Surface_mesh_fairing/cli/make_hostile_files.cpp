// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes into a directory the files a hostile user feeds fair-mesh, one per
// class of failure it once had (fair_mesh_hostile.cmake says what each must
// give): counts that crash, hang or allocate gigabytes, and values that are
// not numbers. Each is a triangle with one thing wrong.
// Usage: make_hostile_files DIR
#include "test_files.h"

#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <string>

namespace {

std::string dir;

void write(const std::string& name, const std::string& bytes)
{
  std::ofstream(dir + name, std::ios::binary) << bytes;
}

using test_files::bytes_of;

const std::string vertices3 = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
const std::string ascii_points = "0 0 0\n1 0 0\n0 1 0\n";

std::string ascii_ply(const std::string& face_list, const std::string& points, const std::string& face)
{
  return "ply\nformat ascii 1.0\n" + vertices3 + "element face 1\nproperty list " + face_list +
         " vertex_indices\nend_header\n" + points + face;
}

std::string binary_points(bool big)
{
  std::string s;
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  for(float x : xyz)
    s += bytes_of(x, big);
  return s;
}

std::string binary_ply(bool big, const std::string& face_list, const std::string& before_vertex)
{
  return std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") + " 1.0\n" +
         before_vertex + vertices3 + "element face 1\nproperty list " + face_list + " vertex_indices\nend_header\n" +
         binary_points(big);
}

std::string triangle(bool big)
{
  return std::string(1, char(3)) + bytes_of(std::int32_t(0), big) + bytes_of(std::int32_t(1), big) +
         bytes_of(std::int32_t(2), big);
}

/// The keyword line and counts of a binary OFF file (big-endian, as all its values).
std::string binary_off(std::int32_t vertices, std::int32_t faces, const std::string& keyword = "OFF")
{
  return keyword + " BINARY\n" + bytes_of(vertices, true) + bytes_of(faces, true) + bytes_of(std::int32_t(0), true);
}

/// A binary OFF face record, or what starts one: its 32-bit integers.
std::string binary_face(std::initializer_list<std::int32_t> values)
{
  std::string s;
  for(std::int32_t i : values)
    s += bytes_of(i, true);
  return s;
}

const std::string off_points = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";
const std::string obj_points = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
const std::string ts_header =
    "GOCAD TSurf 1\nHEADER {\nname:hostile\n}\nTFACE\nVRTX 1 0 0 0\nVRTX 2 1 0 0\nVRTX 3 0 1 0\n";

} // namespace

int main(int argc, char* argv[])
{
  if(argc != 2)
  {
    std::cerr << "usage: make_hostile_files DIR" << std::endl;
    return 2;
  }
  dir = std::string(argv[1]) + "/";
  // Crashes: list counts out of range, and indices CGAL's readers pass on unchecked.
  write("negative_count.ply", ascii_ply("uchar int", ascii_points, "-1 0 1 2\n"));
  write("huge_count.ply", ascii_ply("uchar int", ascii_points, "3999999999999999999996 0 1 2\n"));
  write("negative_char_count.ply", binary_ply(false, "char int", "") + bytes_of(std::int8_t(-1), false));
  write("negative_int_count.ply", binary_ply(true, "int int", "") + bytes_of(std::int32_t(-5), true) +
                                      bytes_of(std::int32_t(0), true) + bytes_of(std::int32_t(1), true));
  write("index_99.ts", ts_header + "TRGL 1 2 99\nEND\n");
  write("index_0.ts", ts_header + "TRGL 0 1 2\nEND\n");
  // Counts that ask for more than the file holds: hangs and gigabytes.
  write("huge_element.ply", "ply\nformat ascii 1.0\nelement junk 18446744073709551615\nproperty int a\n" + vertices3 +
                                "element face 1\nproperty list uchar int vertex_indices\nend_header\n" + ascii_points +
                                "3 0 1 2\n");
  write("huge_vertex_count.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                                 "property float x\nproperty float y\nproperty float z\nelement face 1\n"
                                 "property list uchar int vertex_indices\nend_header\n" + binary_points(false) +
                                     triangle(false));
  write("huge_face.off", off_points + "1000000000 0 1 2\n");
  write("huge_counts.off", "OFF\n1000000000 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  write("binary.off", binary_off(3, 1) + binary_points(true) + binary_face({2147483647, 0}));
  write("binary_huge_vertices.off", binary_off(2147483647, 1) + binary_points(true) + binary_face({3, 0, 1, 2, 0}));
  write("binary_huge_faces.off", binary_off(3, 2147483647) + binary_points(true) + binary_face({3, 0, 1, 2, 0}));
  // Binary OFF cut short, with indices and counts out of range, and the variants it refuses.
  write("binary_cut_counts.off", "OFF BINARY\n" + bytes_of(std::int32_t(3), true));
  write("binary_cut_face.off", binary_off(3, 1) + binary_points(true) + binary_face({3, 0, 1}));
  write("binary_cut_colour.off", binary_off(3, 1) + binary_points(true) + binary_face({3, 0, 1, 2, 3, 0}));
  write("binary_index.off", binary_off(3, 1) + binary_points(true) + binary_face({3, 0, 1, 3, 0}));
  write("binary_negative_index.off", binary_off(3, 1) + binary_points(true) + binary_face({3, 0, -1, 2, 0}));
  write("binary_negative_count.off", binary_off(3, -1) + binary_points(true) + binary_face({3, 0, 1, 2, 0}));
  write("binary_negative_face.off", binary_off(3, 1) + binary_points(true) + binary_face({-3, 0, 1, 2, 0}));
  write("binary_colour_5.off", binary_off(3, 1) + binary_points(true) + binary_face({3, 0, 1, 2, 5, 0, 0, 0, 0, 0}));
  write("binary_coff.off", binary_off(3, 1, "COFF") + binary_points(true) + binary_face({3, 0, 1, 2, 0}));
  // A pentagon whose corners 0 and 3 coincide in its plane: CGAL's triangulation of it loops.
  write("crossing_polygon.off",
        "OFF\n5 1 0\n2 2 -0.5068\n1 1 -0.0612\n1 2 0.0574\n2 2 -0.0224\n0 0 -0.1\n5 0 1 2 3 4\n");
  // Values that are not numbers, or not whole ones.
  write("coordinate_abc.ply", ascii_ply("uchar int", "abc 0 0\n1 0 0\n0 1 0\n", "3 0 1 2\n"));
  write("fractional_index.ply", ascii_ply("uchar int", ascii_points, "3 0 1.5 2\n"));
  write("fractional_count.ply", ascii_ply("uchar int", ascii_points, "2.5 0 1 2\n"));
  write("fractional_element.ply", "ply\nformat ascii 1.0\nelement vertex 3.5\nproperty float x\nproperty float y\n"
                                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                  "end_header\n" + ascii_points + "3 0 1 2\n");
  write("count_inf.off", "OFF\ninf 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  write("fractional_index.off", off_points + "3 0 1.5 2\n");
  write("coordinate_abc.off", "OFF\n3 1 0\n0 abc 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  write("fractional_index.obj", obj_points + "f 1 2.5 3\n");
  write("coordinate_nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  // Found by fuzz_tool_*: values the writer parses, references out of range, a mark where the output may move it.
  write("edge_abc.ply", "ply\nformat ascii 1.0\n" + vertices3 +
                            "element face 1\nproperty list uchar int vertex_indices\n"
                        "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n" + ascii_points +
                        "3 0 1 2\n0 abc\n");
  write("texture_back.obj", obj_points + "vt 0 0\nf 1/-2 2/-2 3/-2\n");
  write("texture_past.obj", obj_points + "vt 0 0\nf 1/1 2/1 3/2\n");
  write("stray_bom.obj", "v 0 0 0\nv 1 0 0\n\xEF\xBB\xBFv 0 1 0\nv 0 1 0\nf 1 2 4\n");
  return 0;
}
