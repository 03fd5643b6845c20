// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature curves on noisy CAD meshes (fandisk, block, casting, trim_star,
// rocker_arm) against the clean model, and with --organic, --features auto on
// smooth scans against no features; the introduction each mode prints says
// what is compared. Prints results/features.md.
//
// usage: features [--data DIR] [--only NAME] [--organic]
#include <smf_bench/bilateral.h>
#include <smf_bench/markdown.h>
#include <smf_bench/metrics.h>
#include <smf_bench/mesh_io.h>
#include <smf_bench/sets.h>
#include <smf_bench/snapshots.h>
#include <smf_test/feature_accuracy.h>

#include <CGAL/Surface_mesh_fairing/detect_feature_curves.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/presets.h>

#include <iostream>
#include <map>

using namespace smf_bench;

namespace {

typedef Mesh::Property_map<Mesh::Edge_index, bool> Edge_flags;

const std::vector<unsigned int> fair_grid = {10, 20, 50, 100, 200, 400};
const std::vector<unsigned int> taubin_grid = {1, 2, 5, 10, 20, 50, 100, 200};
const std::vector<double> bilateral_sigma_s = {0.2, 0.35, 0.5};
const std::vector<unsigned int> bilateral_passes = {10, 20, 40, 80};
constexpr double clean_angle = 60.;

// The best result of one method over its settings.
struct Best
{
  std::string setting;
  Metrics at;                // at the smallest normal error
  double distance = HUGE_VAL;  // the smallest mean distance, at any setting
  bool empty = true;

  void add(const std::string& what, const Metrics& m)
  {
    if(empty || m.normal_error_deg < at.normal_error_deg) setting = what, at = m;
    distance = std::min(distance, m.mean_distance);
    empty = false;
  }
};

struct Cad_run
{
  const Mesh clean;
  const Reference eval;
  Mesh noisy;
  std::vector<std::pair<std::string, Best>> methods;

  explicit Cad_run(const Mesh& c) : clean(c), eval(c), noisy(c)
  {
    smf_test::add_noise(noisy, 0.3 * smf_test::mean_edge_length(clean), 3u);
  }

  Best& method(const std::string& name)
  {
    for(auto& m : methods)
      if(m.first == name) return m.second;
    methods.push_back({name, Best()});
    return methods.back().second;
  }

  template <typename NP>
  void fair(const std::string& name, const std::string& features, const std::string& setting, const NP& np)
  {
    const std::vector<Mesh> out = fair_at_counts(noisy, fair_grid, [&](Mesh& m, unsigned int k, auto& v) {
      const auto p = np.number_of_iterations(k).visitor(std::ref(v));
      if(features.empty()) return SMF::fair_mesh(m, p);
      return SMF::fair_mesh(m, p.edge_is_constrained_map(smf_test::existing_property_map<Mesh::Edge_index, bool>(m, features)));
    });
    for(std::size_t i = 0; i < out.size(); ++i)
      method(name).add(setting + ", " + std::to_string(fair_grid[i]) + " it.", eval(out[i]));
  }

  void run()
  {
    method("noisy input").add("—", eval(noisy));
    const std::size_t sharp = mark_sharp_edges(clean, noisy, clean_angle, "e:clean");
    const Edge_flags detected = noisy.add_property_map<Mesh::Edge_index, bool>("e:detected", false).first;
    SMF::detect_feature_curves(noisy, detected);
    const smf_test::Feature_accuracy r = smf_test::feature_accuracy(
        noisy, detected, smf_test::existing_property_map<Mesh::Edge_index, bool>(noisy, "e:clean"));
    std::cout << num_vertices(clean) << " vertices, " << sharp << " sharp edges at " << clean_angle
              << "° on the clean model; detect_feature_curves() finds " << r.marked << ", " << r.true_positives
              << " of them sharp on the clean model (precision " << fixed(r.precision(), 3) << ", recall "
              << fixed(r.recall(), 3) << ").\n\n";
    const char* names[] = {"fair_mesh, the clean model's sharp edges (a)",
                           "fair_mesh, curves of detect_feature_curves() (b)", "fair_mesh, no features (c)"};
    const char* properties[] = {"e:clean", "e:detected", ""};
    for(int i = 0; i < 3; ++i)
    {
      fair(names[i], properties[i], "λ = 0.1, λu = 0.01", SMF::presets::paper());
      fair(names[i], properties[i], "presets::noise()", SMF::presets::noise());
    }
    Mesh m = noisy;
    const SMF::Fairing_statistics s = SMF::fair_mesh(m, SMF::presets::cad().edge_is_constrained_map(
                                                            smf_test::existing_property_map<Mesh::Edge_index, bool>(m, "e:detected")));
    method("presets::cad(), curves (b), its own stop").add("stopped at " + std::to_string(s.number_of_iterations) + " it.", eval(m));
    std::vector<Peer> peers = {taubin_peer()};
    for(double sigma_s : bilateral_sigma_s) peers.push_back(bilateral_peer(sigma_s));
    for(const Peer& p : peers)
      run_peer_grid(p, noisy, p.restart ? bilateral_passes : taubin_grid, [&](unsigned int k, const Mesh& faired) {
        method(p.name).add(p.setting + ", " + std::to_string(k) + " it.", eval(faired));
      });
    md_header({"method", "best setting", "normal err °", "d/E", "best d/E", "flipped"});
    for(const auto& b : methods)
      md_row({b.first, b.second.setting, fixed(b.second.at.normal_error_deg, 2), fixed(b.second.at.mean_distance, 4),
              fixed(b.second.distance, 4), std::to_string(b.second.at.flipped_faces)});
    std::cout << "\n";
  }
};

// fair_mesh at its defaults and the set's primary count, with and without the detected curves.
void organic_run(const Input_set& set)
{
  const Reference eval(set.mesh);
  Mesh with = set.noisy(), without = with;
  Edge_flags curves = with.add_property_map<Mesh::Edge_index, bool>("e:detected", false).first;
  const SMF::Feature_curves_report r = SMF::detect_feature_curves(with, curves);
  SMF::fair_mesh(with, SMF::parameters::number_of_iterations(set.primary).edge_is_constrained_map(curves));
  SMF::fair_mesh(without, SMF::parameters::number_of_iterations(set.primary));
  const double a = eval(with).mean_distance, b = eval(without).mean_distance;
  md_row({set.title, std::to_string(set.primary), std::to_string(r.feature_edges), fixed(b, 4), fixed(a, 4),
          fixed(100. * (a / b - 1.), 2) + " %"});
}

} // namespace

int main(int argc, char* argv[])
{
  CLI::App app("Feature curves on noisy CAD meshes, or --features auto on organic meshes");
  std::string data = SMF_DEFAULT_MESH_DIR, only;
  bool organic = false;
  app.add_option("--data", data), app.add_option("--only", only), app.add_flag("--organic", organic);
  CLI11_PARSE(app, argc, argv);
  if(organic)
  {
    std::cout << "## Organic meshes: --features auto against no features\n\n"
                 "Each set of `smf_bench/sets.h` (its noise and seed, a raw scan as it is), fair_mesh at its "
                 "defaults and the set's primary count, with the curves detect_feature_curves() finds and "
                 "without.\n\n";
    md_header({"set", "iterations", "edges detected", "d/E, no features", "d/E, --features auto", "change"});
    for(const char* name : {"bunny", "horse", "open_scan", "face_scan", "rangescan", "nicolo_scan"})
    {
      const Input_set set = make_set(name, data);
      if(set.missing.empty() && (only.empty() || only == name)) organic_run(set);
    }
    return EXIT_SUCCESS;
  }
  std::cout << "# Feature curves on noisy CAD meshes\n\n"
               "Driver `features`. Noise σ = 0.3 E per coordinate (seed 3), every result against the clean model: "
               "normal err = mean angle between the face normals, d/E = mean vertex-to-clean-surface distance over "
               "the clean mean edge length. Each method at its best setting (smallest normal error) over its grid: "
               "fair_mesh over 10, 20, 50, 100, 200, 400 iterations (the stop rule may end a run before) × {λ = 0.1, "
               "presets::noise()}; Taubin (λ = 0.5, μ = −0.53) over 1 … 200 iterations; bilateral normal filtering "
               "(`smf_bench/bilateral.h`, Zheng et al. 2011) in 10, 20, 40, 80 passes of 1 normal and 10 vertex "
               "iterations × σ_s ∈ {0.2, 0.35, 0.5} (one pass of many normal iterations, as published, keeps "
               "much of the noise). *best d/E*: the smallest distance over "
               "the same grid. (a): `PMP::detect_sharp_edges` on the clean model at 60°; (b): "
               "`detect_feature_curves()` on the noisy mesh at its defaults (the tool's `--features auto`); "
               "presets::cad() with (b) runs to its own stop (`fair-mesh --preset cad`).\n\n";
  const std::vector<std::pair<std::string, std::string> > models = {
      {"fandisk", cgal_mesh("fandisk.off")},           {"block", data_mesh(data, "block.off")},
      {"casting", data_mesh(data, "casting.off")},     {"trim_star", data_mesh(data, "trim_star.off")},
      {"rocker_arm", data_mesh(data, "rocker_arm.off")}};
  for(const auto& model : models)
  {
    if(!only.empty() && model.first != only) continue;
    std::cout << "## " << model.first << "\n\n";
    Mesh clean;
    if(!read_triangle_mesh(model.second, clean))
    {
      std::cout << "Skipped: not found.\n\n";
      continue;
    }
    Cad_run(clean).run();
  }
  return EXIT_SUCCESS;
}
