// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Cost of the flip safety (use_safety_constraints, on by default): fair_mesh()
// with and without it on the same noisy input, in the same process. Prints a
// Markdown row per mesh: the minimum over the repetitions of the wall time of
// a whole fair_mesh() call, the ratio, and the moves the safety shortened and
// undid. Usage:
//   safety_cost [--iterations K] [--repetitions R] MESH SIGMA [MESH SIGMA ...]
// SIGMA is the noise relative to the mean edge length (0: the mesh as read).
#include <smf_test/meshes.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <string>
#include <vector>

namespace SMF = CGAL::Surface_mesh_fairing;
namespace P = SMF::parameters;

double fastest_call(const smf_test::Mesh& input, unsigned int k, int repetitions, bool safety,
                    SMF::Fairing_statistics& stats)
{
  double best = HUGE_VAL;
  for(int r = 0; r < repetitions; ++r)
  {
    smf_test::Mesh m = input;
    const auto t0 = std::chrono::steady_clock::now();
    stats = SMF::fair_mesh(m, P::number_of_iterations(k).use_safety_constraints(safety));
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

int main(int argc, char* argv[])
{
  unsigned int k = 20;
  int repetitions = 15;
  std::vector<std::pair<std::string, double> > inputs;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--iterations" && i + 1 < argc) k = unsigned(std::stoul(argv[++i]));
    else if(a == "--repetitions" && i + 1 < argc) repetitions = std::stoi(argv[++i]);
    else if(i + 1 < argc) { inputs.emplace_back(a, std::stod(argv[i + 1])); ++i; }
    else { std::cerr << "usage: safety_cost [--iterations K] [--repetitions R] MESH SIGMA [MESH SIGMA ...]\n"; return 1; }
  }
  std::cout << "| mesh | σ / E | iterations | without (ms) | with (ms) | ratio | shortened | undone |\n"
               "|---|--:|--:|--:|--:|--:|--:|--:|\n";
  for(const auto& in : inputs)
  {
    smf_test::Mesh m;
    if(!CGAL::IO::read_polygon_mesh(in.first, m) || !CGAL::is_triangle_mesh(m))
    {
      std::cerr << "cannot read a triangle mesh from " << in.first << "\n";
      return 1;
    }
    if(in.second > 0.)
      smf_test::add_noise(m, in.second * smf_test::mean_edge_length(m), 7);
    SMF::Fairing_statistics off, on;
    const double t_off = fastest_call(m, k, repetitions, false, off);
    const double t_on = fastest_call(m, k, repetitions, true, on);
    std::cout << "| " << in.first.substr(in.first.find_last_of('/') + 1) << " | " << in.second << " | " << k << " | "
              << 1e3 * t_off << " | " << 1e3 * t_on << " | " << t_on / t_off << " | " << on.number_of_shortened_moves
              << " | " << on.number_of_reverted_moves << " |" << std::endl;
  }
  return 0;
}
