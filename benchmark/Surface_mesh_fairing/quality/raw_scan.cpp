// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One raw scan of sets.h (paper Fig. 1, 10): no noise added, the scan itself is
// the reference. fair_mesh() with the package defaults at the set's counts and
// the configurations of raw_scan_configs() at the primary count; histograms of
// the edge lengths and triangle areas before and after the primary count.
// Writes JSON; quality_tables.py builds the tables.
//
// usage: raw_scan --set NAME --out FILE.json [--data DIR] [--meshes DIR]
#include <smf_bench/evaluation.h>
#include <smf_bench/fair_configs.h>
#include <smf_bench/records.h>
#include <smf_bench/set_driver.h>

#include <algorithm>
#include <cmath>

using namespace smf_bench;

namespace {

// Counts of log10(x / unit) in `bins` bins over [lo, hi] (outliers in the end bins).
std::vector<double> log_histogram(const std::vector<double>& x, double unit, double lo, double hi, int bins)
{
  std::vector<double> h(bins, 0.);
  for(double v : x)
  {
    const double l = std::log10(std::max(v / unit, 1e-300));
    const int b = int(std::floor((l - lo) / (hi - lo) * bins));
    h[std::min(bins - 1, std::max(0, b))] += 1.;
  }
  return h;
}

// Edge lengths / E_avg and areas / (sqrt(3)/4 E_avg^2), before and after, log-spaced bins.
std::vector<Json> histograms(const Flat_mesh& before, const Flat_mesh& after)
{
  const int bins = 60;
  const double E = before.mean_edge_length(), A = std::sqrt(3.) / 4. * E * E;
  const std::vector<double> e0 = log_histogram(edge_lengths(before), E, -2., 1., bins),
                            e1 = log_histogram(edge_lengths(after), E, -2., 1., bins),
                            a0 = log_histogram(face_areas(before), A, -4., 1., bins),
                            a1 = log_histogram(face_areas(after), A, -4., 1., bins);
  std::vector<Json> rows;
  for(int b = 0; b < bins; ++b)
    rows.push_back(Json()
                       .set("edge_rel", std::pow(10., -2. + 3. * (b + 0.5) / bins))
                       .set("edges_before", e0[b])
                       .set("edges_after", e1[b])
                       .set("area_rel", std::pow(10., -4. + 5. * (b + 0.5) / bins))
                       .set("areas_before", a0[b])
                       .set("areas_after", a1[b]));
  return rows;
}

} // namespace

int main(int argc, char* argv[])
{
  Set_driver d(argc, argv, "raw_scan");
  if(!d.start()) return EXIT_SUCCESS;
  const Input_set& set = d.set;
  if(!set.raw()) d.args.fail(2, d.name + " is a denoising set: run denoise");
  const Evaluator eval(set.mesh);
  std::vector<Record> records = {{"reference", "raw input (= reference)", "", "", 0, 0., eval(set.mesh), Json()}};
  auto fair = [&](const Fair_config& c, unsigned int k) {
    Fair_run r = c.run(set.mesh, k);
    records.push_back({"fair", c.method, c.name, c.setting, k, r.seconds, eval(r.mesh), Json()});
    records.back().extra.set("stats", to_json(r.stats));
    return r;
  };
  const Fair_run primary = fair(package_defaults(), set.primary);
  for(const Fair_config& c : raw_scan_configs()) fair(c, set.primary);
  for(unsigned int k : set.counts)
    if(k != set.primary) fair(package_defaults(), k);
  d.json.set("records", to_json(records)).set("histograms", histograms(eval.connectivity(), eval.flat(primary.mesh)));
  d.write();
  save_for_render(d.meshes, set.mesh, set.name + "_0_input", set.view);
  save_for_render(d.meshes, primary.mesh, set.name + "_1_fair" + std::to_string(set.primary), set.view);
  return EXIT_SUCCESS;
}
