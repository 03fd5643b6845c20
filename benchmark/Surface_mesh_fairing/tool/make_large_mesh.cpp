// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes a mesh of the benchmarks (smf_bench::mesh_from_spec, e.g.
// data:igea_cyberware+loop2) as a binary little-endian PLY with float
// coordinates, as scanners write them.
// Usage: make_large_mesh SPEC OUT.ply [MESH_DIR]
#include <smf_bench/mesh_io.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

template <typename T>
void append(std::vector<char>& out, T x)
{
  char bytes[sizeof(T)];
  std::memcpy(bytes, &x, sizeof(T));  // the benchmark machines are little-endian, as the header says
  out.insert(out.end(), bytes, bytes + sizeof(T));
}

bool write_float_ply(const std::string& path, const smf_bench::Mesh& m)
{
  std::ofstream os(path, std::ios::binary);
  os << "ply\nformat binary_little_endian 1.0\ncomment " << "made by make_large_mesh\nelement vertex "
     << num_vertices(m) << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << num_faces(m)
     << "\nproperty list uchar int vertex_indices\nend_header\n";
  std::vector<char> out;
  out.reserve(12 * num_vertices(m) + 13 * num_faces(m));
  for(auto v : vertices(m))
    for(int c = 0; c < 3; ++c)
      append(out, float(m.point(v)[c]));
  for(auto f : faces(m))
  {
    append(out, std::uint8_t(3));
    for(auto v : vertices_around_face(halfedge(f, m), m))
      append(out, std::int32_t(std::size_t(v)));
  }
  os.write(out.data(), std::streamsize(out.size()));
  return bool(os.flush());
}

} // namespace

int main(int argc, char* argv[])
{
  if(argc < 3)
  {
    std::cerr << "usage: make_large_mesh SPEC OUT.ply [MESH_DIR]" << std::endl;
    return 2;
  }
  smf_bench::Mesh m;
  if(smf_bench::mesh_from_spec(argv[1], argc > 3 ? argv[3] : SMF_DEFAULT_MESH_DIR, m).empty())
  {
    std::cerr << argv[1] << " not found" << std::endl;
    return 1;
  }
  if(!write_float_ply(argv[2], m))
  {
    std::cerr << "cannot write " << argv[2] << std::endl;
    return 1;
  }
  std::cout << argv[2] << ": " << num_vertices(m) << " vertices, " << num_faces(m) << " faces" << std::endl;
  return 0;
}
