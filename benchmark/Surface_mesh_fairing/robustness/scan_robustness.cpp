// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fairs every OFF mesh of a folder (real scans with holes, islands and slivers)
// with the default parameters and reports, per mesh: whether fair_mesh threw,
// non-finite coordinates written, faces whose normal turned by 90 degrees or
// more in one iteration and the new folds among them (the flip safety should
// make these 0), and the counts of the statistics, as CSV on the standard
// output. Exit status 1 if any mesh failed.
// Usage: scan_robustness [MESH_DIR [ITERATIONS]]
#include <smf_test/meshes.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

typedef smf_test::Mesh Mesh;
namespace SMF = CGAL::Surface_mesh_fairing;

int main(int argc, char* argv[])
{
  const std::string dir = argc > 1 ? argv[1] : SMF_DEFAULT_MESH_DIR;
  const unsigned int iterations = argc > 2 ? unsigned(std::stoul(argv[2])) : 20u;
  std::vector<std::filesystem::path> files;
  if(std::filesystem::is_directory(dir))
    for(const auto& e : std::filesystem::directory_iterator(dir))
      if(e.path().extension() == ".off")
        files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if(files.empty())
  {
    std::cerr << "no .off mesh in " << dir << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "mesh,vertices,boundary_loops,result,non_finite,flips,new_folds,no_root,degenerate,shortened,undone\n";
  int failures = 0;
  for(const auto& f : files)
  {
    Mesh m;
    if(!CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(f.string(), m) || !CGAL::is_triangle_mesh(m))
    {
      std::cout << f.filename().string() << ",,,unreadable,,,,,,,\n";
      continue;
    }
    smf_test::Flip_counter counter(m);
    std::string result = "ok";
    SMF::Fairing_statistics s;
    try
    {
      s = SMF::fair_mesh(m, SMF::parameters::number_of_iterations(iterations).visitor(std::ref(counter)));
    }
    catch(const std::exception& e)
    {
      result = std::string("threw: ") + e.what();
    }
    std::size_t non_finite = 0;
    for(auto v : vertices(m))
      non_finite += !(std::isfinite(m.point(v).x()) && std::isfinite(m.point(v).y()) && std::isfinite(m.point(v).z()));
    const bool failed = result != "ok" || non_finite > 0 || counter.folds > 0;
    failures += failed;
    std::cout << f.filename().string() << "," << num_vertices(m) << "," << s.number_of_boundary_loops << ",\""
              << (failed && result == "ok" ? "FAILED" : result) << "\"," << non_finite << "," << counter.flips << ","
              << counter.folds << "," << s.number_of_no_admissible_root_moves << "," << s.number_of_degenerate_moves
              << "," << s.number_of_shortened_moves << "," << s.number_of_reverted_moves << std::endl;
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
