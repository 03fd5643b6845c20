// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Where the benchmarks find their meshes: CGAL's data set (unpacked by CMake)
// and the third-party scans of ../shared/data/meshes beside the repository
// (SMF_DEFAULT_MESH_DIR, set by CMake). A mesh that is not there is skipped by
// the caller, with a note.
#ifndef SMF_BENCH_MESH_IO_H
#define SMF_BENCH_MESH_IO_H

#include <smf_test/meshes.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/config.h>
#include <CGAL/subdivision_method_3.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#ifndef SMF_DEFAULT_MESH_DIR
#define SMF_DEFAULT_MESH_DIR "../shared/data/meshes"
#endif

namespace smf_bench {

typedef smf_test::Mesh Mesh;

inline bool file_exists(const std::string& path) { return std::ifstream(path).good(); }

/// Reads a non-empty triangle mesh; false if the file is missing or is not one.
inline bool read_triangle_mesh(const std::string& path, Mesh& m)
{
  if(!file_exists(path)) return false;
  m.clear();
  return CGAL::IO::read_polygon_mesh(path, m) && CGAL::is_triangle_mesh(m) && num_faces(m) > 0;
}

/// `dir/name` if it exists, else "".
inline std::string data_mesh(const std::string& dir, const std::string& name)
{
  return file_exists(dir + "/" + name) ? dir + "/" + name : std::string();
}

/// A mesh of CGAL's data set (meshes/name) if it exists, else "".
inline std::string cgal_mesh(const std::string& name)
{
  const std::string p = CGAL::data_file_path("meshes/" + name);
  return file_exists(p) ? p : std::string();
}

/// The mesh a command line names: patch:N (the open grid patch of
/// smf_test::make_patch, N x N quads over [-1,1]^2, lifted by a smooth bump,
/// with Gaussian noise of 0.1 mean edge length, fixed seed), cgal:NAME
/// (CGAL's meshes/NAME.off), data:NAME (dir/NAME.off) or a file, each
/// optionally followed by +loopK: Loop-subdivided K times by CGAL (new
/// vertices numbered after the old ones, an order without locality).
/// Returns its description, or "" if it is not there.
inline std::string mesh_from_spec(const std::string& spec, const std::string& dir, Mesh& m)
{
  const std::size_t plus = spec.find("+loop");
  if(plus != std::string::npos)
  {
    const std::string base = mesh_from_spec(spec.substr(0, plus), dir, m);
    const unsigned k = unsigned(std::stoul(spec.substr(plus + 5)));
    if(base.empty()) return "";
    CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(k));
    return base + ", Loop-subdivided " + std::to_string(k) + " times";
  }
  const std::size_t colon = spec.find(':');
  const std::string kind = colon == std::string::npos ? "" : spec.substr(0, colon), what = spec.substr(colon + 1);
  if(kind == "patch")
  {
    const double pi = std::acos(-1.);
    m = smf_test::make_patch(std::stoul(what), [pi](double x, double y) { return 0.25 * std::sin(pi * x) * std::sin(pi * y); });
    smf_test::add_noise(m, 0.1 * smf_test::mean_edge_length(m), 12345u);
    return "generated open grid patch " + what + "x" + what + " (bump + noise 0.1 mean edge)";
  }
  const std::string file =
      kind == "cgal" ? cgal_mesh(what + ".off") : kind == "data" ? data_mesh(dir, what + ".off") : spec;
  if(!read_triangle_mesh(file, m)) return "";
  return kind == "cgal" ? "CGAL data meshes/" + what + ".off" : kind == "data" ? "scan " + what + ".off" : file;
}

} // namespace smf_bench

#endif // SMF_BENCH_MESH_IO_H
