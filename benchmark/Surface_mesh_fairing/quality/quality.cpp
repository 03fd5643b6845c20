// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One input set of sets.h, as a Markdown section on the standard output. A
// denoising set (the clean mesh plus Gaussian noise) is faired by fair_mesh()
// at the paper's parameters at the set's counts and over a grid, without the
// flip safety and with presets::noise() at the primary count, and smoothed by
// every peer over its grid; each result against the clean mesh, each peer at
// its best count. A raw scan is faired as it is (defaults, no flip safety,
// presets::regularity()) and measured against itself.
//
// usage: quality --set NAME [--data DIR]
#include <smf_bench/markdown.h>
#include <smf_bench/metrics.h>
#include <smf_bench/peers.h>
#include <smf_bench/sets.h>
#include <smf_bench/snapshots.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/presets.h>

#include <algorithm>
#include <functional>
#include <stdexcept>

using namespace smf_bench;
namespace SMF = CGAL::Surface_mesh_fairing;

namespace {

const std::vector<unsigned int> fair_grid = {5, 10, 20, 50, 100, 200, 500};
const std::vector<unsigned int> peer_grid = {1, 2, 5, 10, 20, 50, 100};
// smooth_shape factorises a sparse system per iteration: its grid is cut on big meshes.
const std::vector<unsigned int> short_peer_grid = {1, 2, 5, 10, 20};
constexpr std::size_t big_mesh = 20000;

std::string grid_text(const std::vector<unsigned int>& grid)
{
  std::string t;
  for(unsigned int n : grid) t += (t.empty() ? "" : ",") + std::to_string(n);
  return t;
}

void row(const std::string& method, const std::string& iterations, const Metrics& m)
{
  md_row({method, iterations, fixed(m.mean_distance, 4), fixed(m.hausdorff, 3), fixed(m.normal_error_deg, 2),
          m.closed ? fixed(m.volume_ratio, 5) : fixed(m.area_ratio, 4),
          m.closed ? "—" : fixed(m.boundary_length_ratio, 4), fixed(m.edge_cv, 3), fixed(100. * m.thin_share, 1),
          std::to_string(m.flipped_faces), fixed(m.K_agreement, 3), fixed(m.H_agreement, 3)});
}

/// The metrics at the count with the smallest mean distance.
struct Best_count
{
  Metrics at;
  unsigned int n = 0;
  void add(unsigned int count, const Metrics& m)
  {
    if(n == 0 || m.mean_distance < at.mean_distance) at = m, n = count;
  }
};

template <typename NP>
Mesh faired(const Mesh& input, unsigned int k, const NP& np)
{
  Mesh m = input;
  SMF::fair_mesh(m, np.number_of_iterations(k));
  return m;
}

} // namespace

int main(int argc, char* argv[])
{
  CLI::App app("One input set of the quality benchmark, as Markdown");
  std::string name, data = SMF_DEFAULT_MESH_DIR;
  app.add_option("--set", name)->required()->check(CLI::IsMember(set_names())), app.add_option("--data", data);
  CLI11_PARSE(app, argc, argv);
  const Input_set set = make_set(name, data);
  std::cout << "### " << set.title << "\n\n";
  if(!set.missing.empty())
  {
    std::cout << "Skipped: " << set.missing << ".\n\n";
    return EXIT_SUCCESS;
  }
  const Mesh input = set.noisy();
  const Reference eval(set.mesh);
  const std::string k = std::to_string(set.primary);
  const auto paper = SMF::presets::paper();
  std::cout << set.note << (set.note.empty() ? "" : " ") << num_vertices(set.mesh) << " vertices. "
            << (set.raw() ? "No noise added; metrics against the raw input."
                          : "Gaussian noise σ = " + fixed(set.sigma, 2) + " E per vertex and coordinate (seed " +
                                std::to_string(set.seed) + "); metrics against the clean mesh; each peer at its "
                                "best count (smallest mean distance).")
            << " d/E: mean vertex-to-reference distance over the reference's mean edge length; "
               "K / H agr: sign of the Gaussian / mean curvature kept at the salient vertices.\n\n";
  md_header({"method", "iterations", "mean d/E", "Hausdorff/E", "normal err °",
             set.mesh.is_empty() || CGAL::is_closed(set.mesh) ? "volume ratio" : "area ratio", "boundary ratio",
             "edge CV", "<20° %", "flipped", "K agr", "H agr"});
  row(set.raw() ? "raw input (the reference)" : "reference (clean)", "—", eval(set.mesh));
  if(!set.raw()) row("noisy input", "—", eval(input));
  for(unsigned int n : set.counts) row("fair_mesh", std::to_string(n), eval(faired(input, n, paper)));
  row("fair_mesh, use_safety_constraints(false)", k,
      eval(faired(input, set.primary, paper.use_safety_constraints(false))));
  if(set.raw())
  {
    row("presets::regularity()", k, eval(faired(input, set.primary, SMF::presets::regularity())));
    std::cout << "\n";
    return EXIT_SUCCESS;
  }
  row("presets::noise()", k, eval(faired(input, set.primary, SMF::presets::noise())));

  // fair_mesh over its grid, in one run read by a visitor at each count
  std::vector<unsigned int> grid = fair_grid;
  for(unsigned int n : set.counts)
    if(std::find(grid.begin(), grid.end(), n) == grid.end()) grid.push_back(n);
  std::sort(grid.begin(), grid.end());
  const std::vector<Mesh> runs = fair_at_counts(input, grid, [&](Mesh& m, unsigned int n, auto& v) {
    return SMF::fair_mesh(m, paper.number_of_iterations(n).visitor(std::ref(v)));
  });
  Best_count best;
  for(std::size_t i = 0; i < grid.size(); ++i) best.add(grid[i], eval(runs[i]));
  row("fair_mesh, its best count", std::to_string(best.n) + " (of " + grid_text(grid) + ")", best.at);

  for(const Peer& p : quality_peers(smf_test::mean_edge_length(set.mesh)))
  {
    const std::vector<unsigned int>& g = p.restart && num_vertices(input) > big_mesh ? short_peer_grid : peer_grid;
    Best_count peer;
    run_peer_grid(p, input, g, [&](unsigned int n, const Mesh& m) { peer.add(n, eval(m)); });
    row(p.name, std::to_string(peer.n) + " (of " + grid_text(g) + ")", peer.at);
  }
  if(set.region_radius > 0.)
  {
    std::vector<Vertex> centre;
    for(Vertex v : vertices(set.mesh))
      if(CGAL::square(set.mesh.point(v).x()) + CGAL::square(set.mesh.point(v).y()) < CGAL::square(set.region_radius))
        centre.push_back(v);
    const auto defect = [&](const Mesh& m) { return fixed(total_angle_defect(m, centre), 3); };
    std::cout << "\nTotal angle defect (rad) of the " << centre.size() << " vertices with x² + y² < "
              << set.region_radius << "²: clean " << defect(set.mesh) << ", noisy " << defect(input) << ", fair_mesh "
              << k << " it. " << defect(faired(input, set.primary, paper)) << ".\n";
  }
  std::cout << "\n";
  return EXIT_SUCCESS;
}
