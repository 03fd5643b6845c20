// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The C++ side of the Python tests and of the overhead benchmark: reads a
// mesh into a Surface_mesh as a C++ user does, writes its arrays, fairs it
// with fair_mesh() and writes the result and the time the call took.
//   smf_python_reference INPUT OUTDIR ITERATIONS LAMBDA LAMBDA_U [auto|none [REPEATS]]
// OUTDIR gets vertices.f64 and faces.i64 (the input), faired.f64, and
// stats.txt: iterations, last average move, mean edge length (%.17g), and the
// median of the seconds of REPEATS calls (default 1), each on a copy of the
// mesh read, in this process (as the benchmark times the Python calls).
#include <CGAL/Surface_mesh_fairing/detect_feature_curves.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMF = CGAL::Surface_mesh_fairing;

template <typename T>
void write_raw(const std::string& path, const std::vector<T>& values)
{
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(values.data()), std::streamsize(values.size() * sizeof(T)));
  if(!out)
    throw std::runtime_error("cannot write " + path);
}

std::vector<double> coordinates(const Mesh& mesh)
{
  std::vector<double> x;
  for(Mesh::Vertex_index v : mesh.vertices())
    for(int j = 0; j < 3; ++j)
      x.push_back(mesh.point(v)[j]);
  return x;
}

int main(int argc, char* argv[])
{
  if(argc < 6)
  {
    std::cerr << "usage: smf_python_reference INPUT OUTDIR ITERATIONS LAMBDA LAMBDA_U [auto|none]\n";
    return 2;
  }
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(argv[1], mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "cannot read a triangle mesh from " << argv[1] << "\n";
    return 1;
  }
  const std::string dir = argv[2];
  std::vector<std::int64_t> f;
  for(Mesh::Face_index face : mesh.faces())
    for(Mesh::Vertex_index v : vertices_around_face(mesh.halfedge(face), mesh))
      f.push_back(std::int64_t(std::size_t(v)));
  write_raw(dir + "/vertices.f64", coordinates(mesh));
  write_raw(dir + "/faces.i64", f);

  const Mesh input = mesh;
  const int repeats = argc > 7 ? std::max(1, std::atoi(argv[7])) : 1;
  std::vector<double> seconds;
  SMF::Fairing_statistics s;
  for(int r = 0; r < repeats; ++r)
  {
    mesh = input;
    auto sharp = mesh.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
    const auto start = std::chrono::steady_clock::now();
    if(argc > 6 && std::string(argv[6]) == "auto")
      SMF::detect_feature_curves(mesh, sharp);
    s = SMF::fair_mesh(mesh, SMF::parameters::number_of_iterations(unsigned(std::atoi(argv[3])))
                                 .curvature_diffusion_rate(std::atof(argv[4]))
                                 .irregularity_diffusion_rate(std::atof(argv[5]))
                                 .edge_is_constrained_map(sharp));
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  write_raw(dir + "/faired.f64", coordinates(mesh));
  std::FILE* out = std::fopen((dir + "/stats.txt").c_str(), "w");
  std::fprintf(out, "%zu %.17g %.17g %.9f\n", s.number_of_iterations, s.last_average_move, s.mean_edge_length,
               seconds[seconds.size() / 2]);
  std::fclose(out);
  return 0;
}
