// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One denoising set of sets.h (the clean mesh plus Gaussian noise), faired by
// fair_mesh() with the package defaults at the set's counts and over a grid,
// by the other configurations of denoise_configs() at the primary count, and
// by every peer over its grid of counts; each result evaluated against the
// clean mesh. Writes a JSON record per result; quality_tables.py builds the tables.
//
// usage: denoise --set NAME --out FILE.json [--data DIR] [--meshes DIR]
//   --meshes: write the meshes to render there (see save_for_render()).
#include <smf_bench/evaluation.h>
#include <smf_bench/fair_configs.h>
#include <smf_bench/peers.h>
#include <smf_bench/records.h>
#include <smf_bench/set_driver.h>

#include <algorithm>
#include <iostream>

using namespace smf_bench;

namespace {

// fair_mesh's own grid of counts (its best count is information only).
const std::vector<unsigned int> fair_grid = {5, 10, 20, 50, 100, 200, 500};
const std::vector<unsigned int> peer_grid = {1, 2, 5, 10, 20, 50, 100};
// smooth_shape factorises a sparse system per iteration: its grid is cut on big meshes.
const std::vector<unsigned int> short_peer_grid = {1, 2, 5, 10, 20};
constexpr std::size_t big_mesh = 20000;

struct Denoising
{
  const Input_set& set;
  const std::string& meshes;
  const Evaluator eval;
  const std::vector<std::size_t> region;
  std::vector<Record> records;

  Denoising(const Input_set& s, const std::string& m)
    : set(s), meshes(m), eval(s.mesh),
      region(s.region_radius > 0. ? eval.disc(s.region_radius) : std::vector<std::size_t>())
  {}

  Record& add(const std::string& kind, const std::string& method, unsigned int k, double seconds, const Mesh& m)
  {
    records.push_back({kind, method, "", "", k, seconds, eval(m), Json()});
    if(!region.empty()) records.back().extra.set("region_angle_defect", eval.angle_defect(m, region));
    return records.back();
  }

  Fair_run fair(const Fair_config& c, const Mesh& input, unsigned int k)
  {
    Fair_run r = c.run(input, k);
    Record& rec = add("fair", c.method, k, r.seconds, r.mesh);
    rec.config = c.name;
    rec.setting = c.setting;
    rec.extra.set("stats", to_json(r.stats));
    std::cout << "  " << c.method << " " << k << " it: " << r.seconds << " s, d/E " << rec.metrics.mean_distance
              << std::endl;
    return r;
  }

  // A peer over its grid; returns the mesh at its best count (smallest mean distance).
  Mesh peer(const Peer& p, const Mesh& noisy, double& best_distance)
  {
    const std::vector<unsigned int>& grid = p.restart && num_vertices(noisy) > big_mesh ? short_peer_grid : peer_grid;
    best_distance = HUGE_VAL;
    Mesh best = run_peer_grid(p, noisy, grid, [&](unsigned int n, double seconds, const Mesh& m) {
      Record& rec = add("peer", p.name, n, seconds, m);
      rec.setting = p.setting;
      best_distance = std::min(best_distance, rec.metrics.mean_distance);
      return rec.metrics.mean_distance;
    });
    std::cout << "  " << p.name << ": best d/E " << best_distance << std::endl;
    return best;
  }

  void run()
  {
    const Mesh noisy = set.noisy();
    add("reference", "reference (clean)", 0, 0., set.mesh);
    add("input", "noisy input", 0, 0., noisy);
    save_for_render(meshes, set.mesh, set.name + "_0_clean", set.view);
    save_for_render(meshes, noisy, set.name + "_1_noisy", set.view);

    std::vector<unsigned int> counts = set.counts;
    for(unsigned int k : fair_grid)
      if(std::find(counts.begin(), counts.end(), k) == counts.end()) counts.push_back(k);
    for(unsigned int k : counts)
    {
      const Fair_run r = fair(package_defaults(), noisy, k);
      if(std::find(set.counts.begin(), set.counts.end(), k) != set.counts.end())
        save_for_render(meshes, r.mesh, set.name + (k == set.primary ? "_2_fair" : "_4_fair") + std::to_string(k),
                        set.view);
    }
    for(const Fair_config& c : denoise_configs())
      save_for_render(meshes, fair(c, noisy, set.primary).mesh,
                      set.name + "_2_fair" + std::to_string(set.primary) + "_" + c.id, set.view);

    Mesh best_peer;
    std::string best_name;
    double best = HUGE_VAL;
    for(const Peer& p : quality_peers(smf_test::mean_edge_length(set.mesh)))
    {
      double d = 0.;
      Mesh m = peer(p, noisy, d);
      if(d < best) best = d, best_peer = std::move(m), best_name = p.name;
    }
    std::replace(best_name.begin(), best_name.end(), ' ', '_');
    save_for_render(meshes, best_peer, set.name + "_3_best_peer_" + best_name, set.view);
  }
};

} // namespace

int main(int argc, char* argv[])
{
  Set_driver d(argc, argv, "denoise");
  if(!d.start()) return EXIT_SUCCESS;
  if(d.set.raw()) d.args.fail(2, d.name + " is a raw scan: run raw_scan");
  Denoising run(d.set, d.meshes);
  run.run();
  d.json.set("records", to_json(run.records)).set("region_vertices", run.region.size());
  d.write();
  return EXIT_SUCCESS;
}
