// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes a mesh of the benchmarks (smf_bench::mesh_from_spec, e.g.
// data:igea_cyberware+loop2) as a binary PLY with float coordinates, as
// scanners write them.
// Usage: make_large_mesh SPEC OUT.ply [MESH_DIR]
#include <smf_bench/mesh_io.h>

#include <CGAL/IO/PLY.h>
#include <CGAL/Simple_cartesian.h>

#include <fstream>
#include <iostream>
#include <vector>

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
  std::vector<CGAL::Simple_cartesian<float>::Point_3> points;
  for(const smf_test::Point& p : smf_test::positions(m))
    points.emplace_back(float(p.x()), float(p.y()), float(p.z()));
  std::ofstream os(argv[2], std::ios::binary);
  CGAL::IO::set_binary_mode(os);
  if(!CGAL::IO::write_PLY(os, points, smf_test::triangles_of(m)) || !os.flush())
  {
    std::cerr << "cannot write " << argv[2] << std::endl;
    return 1;
  }
  std::cout << argv[2] << ": " << num_vertices(m) << " vertices, " << num_faces(m) << " faces" << std::endl;
  return 0;
}
