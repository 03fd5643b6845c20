// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature curves on noisy CAD meshes (issue 10 item 6): CGAL's fandisk and the
// shared block, casting, trim_star and rocker_arm, with noise sigma = 0.3 E
// (seed 3), evaluated against the clean model. fair_mesh() with
//  clean     the clean model's sharp edges (PMP::detect_sharp_edges, 60 deg)
//  detected  the curves SMF::detect_feature_curves() finds on the noisy mesh
//            at its defaults, with its precision and recall against clean
//  none      no features
// each with the paper's lambda = 0.1 (lambda_u = 0.01) and presets::noise()
// (lambda = 0.3, lambda_u = 0.1), at the counts of `fair_grid` (one run each);
// Taubin over its counts and bilateral normal filtering over its grid
// (sigma_s, normal and vertex iterations), and also in repeated passes
// (smf_bench/bilateral.h); presets::cad() with the detected curves, one run
// to its own stop. Writes a JSON record per result;
// loops_features_tables.py picks each method's best setting (smallest mean
// normal error) for results/features.md.
//
// With --organic, the organic sets (bunny, horse, open_scan and the raw scans
// face_scan, rangescan, nicolo_scan) instead:
// fair_mesh at its defaults and the set's primary count, with the curves
// detect_feature_curves() finds at its defaults and without (fair-mesh with
// and without --features auto).
//
// usage: features --out FILE.json [--data DIR] [--meshes DIR] [--only NAME] [--organic]
//   --meshes: writes each noisy mesh and the best result of each fair_mesh
//   configuration there (PLY, listed in renders.txt; the manual's figure is
//   made by figures/manual_figures.cpp).
#include <smf_bench/args.h>
#include <smf_bench/bilateral.h>
#include <smf_bench/evaluation.h>
#include <smf_bench/fair_configs.h>
#include <smf_bench/mesh_io.h>
#include <smf_bench/records.h>
#include <smf_bench/sets.h>
#include <smf_bench/snapshots.h>

#include <CGAL/Surface_mesh_fairing/detect_feature_curves.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>

#include <iostream>

using namespace smf_bench;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

typedef Mesh::Property_map<Mesh::Edge_index, bool> Edge_flags;

const std::vector<unsigned int> fair_grid = {10, 20, 50, 100, 200, 400};
const std::vector<unsigned int> taubin_grid = {1, 2, 5, 10, 20, 50, 100, 200};
const std::vector<double> bilateral_sigma_s = {0.2, 0.35, 0.5};
const std::vector<unsigned int> bilateral_normal_iterations = {5, 10, 20};
const std::vector<unsigned int> bilateral_vertex_iterations = {10, 20};
const std::vector<unsigned int> bilateral_passes = {10, 20, 40, 80};
constexpr double clean_angle = 60.;

struct Features
{
  std::string name;  // the property of the noisy mesh, "" for none
  std::size_t edges = 0, of_clean = 0;
  double precision = 0., recall = 0.;
};

// Marks the sharp edges of `source` as property `name` of `m` (a copy of it: same edge indices).
Features mark_sharp_edges(Mesh& source, Mesh& m, const std::string& name, double angle, const Edge_flags* clean)
{
  Edge_flags found = source.add_property_map<Mesh::Edge_index, bool>("e:found", false).first;
  PMP::detect_sharp_edges(source, angle, found);
  Edge_flags flags = m.add_property_map<Mesh::Edge_index, bool>(name, false).first;
  Features f{name};
  for(Mesh::Edge_index e : edges(m))
  {
    flags[e] = found[e];
    f.edges += found[e];
    f.of_clean += found[e] && clean && (*clean)[e];
  }
  source.remove_property_map(found);
  return f;
}

// The curves detect_feature_curves() finds on `m` at its defaults, as property `name`.
Features detect_curves(Mesh& m, const std::string& name, const Edge_flags& clean)
{
  Edge_flags flags = m.add_property_map<Mesh::Edge_index, bool>(name, false).first;
  const SMF::Feature_curves_report r =
      SMF::detect_feature_curves(m, flags, SMF::parameters::reference_feature_map(clean));
  return Features{name, r.feature_edges, r.true_positives, r.precision(), r.recall()};
}

struct Cad_run
{
  const std::string name;
  const Mesh clean;
  const Evaluator eval;
  Mesh noisy;
  std::vector<Record> records;
  Json features;

  Cad_run(const std::string& n, const Mesh& c) : name(n), clean(c), eval(c), noisy(c)
  {
    smf_test::add_noise(noisy, 0.3 * smf_test::mean_edge_length(clean), 3u);
  }

  Record& add(const std::string& kind, const std::string& method, const std::string& config,
              const std::string& setting, unsigned int k, const Mesh& m)
  {
    records.push_back({kind, method, config, setting, k, 0., eval(m), Json()});
    records.back().extra.set("mesh", name);
    return records.back();
  }

  template <typename NP>
  void fair(const Features& f, const std::string& config, const std::string& setting, const NP& np,
            const std::string& meshes)
  {
    const std::vector<Mesh> out = fair_at_counts(noisy, fair_grid, [&](Mesh& m, unsigned int k, auto& v) {
      const auto p = np.number_of_iterations(k).visitor(std::ref(v));
      if(f.name.empty()) return SMF::fair_mesh(m, p);
      return SMF::fair_mesh(m, p.edge_is_constrained_map(smf_test::existing_property_map<Mesh::Edge_index, bool>(m, f.name)));
    });
    const std::string method = "fair_mesh, features: " + (f.name.empty() ? std::string("none") : f.name.substr(2));
    double best = HUGE_VAL;
    std::size_t best_i = 0;
    for(std::size_t i = 0; i < out.size(); ++i)
    {
      const double e = add("fair", method, config, setting, fair_grid[i], out[i]).metrics.normal_error_deg;
      if(e < best) best = e, best_i = i;
    }
    std::cout << "  " << method << ", " << config << ": best normal error " << best << " deg at " << fair_grid[best_i]
              << std::endl;
    save_for_render(meshes, out[best_i], name + "_" + (f.name.empty() ? "none" : f.name.substr(2)) + "_" + config);
  }

  // A peer run afresh on the noisy input at each count; its smallest normal error.
  double fresh_runs(const Peer& p, const std::vector<unsigned int>& counts)
  {
    double best = HUGE_VAL;
    for(unsigned int k : counts)
    {
      Mesh m = noisy;
      p.apply(m, k);
      best = std::min(best, add("peer", p.name, "", p.setting, k, m).metrics.normal_error_deg);
    }
    return best;
  }

  void peers()
  {
    Mesh m = noisy;
    unsigned int done = 0;
    const Peer taubin = taubin_peer();
    for(unsigned int k : taubin_grid)
    {
      taubin.apply(m, k - done);
      done = k;
      add("peer", taubin.name, "", taubin.setting, k, m);
    }
    double best = HUGE_VAL;
    for(double sigma_s : bilateral_sigma_s)
    {
      for(unsigned int vertex_iterations : bilateral_vertex_iterations)
        best = std::min(best, fresh_runs(bilateral_peer(sigma_s, vertex_iterations), bilateral_normal_iterations));
      best = std::min(best, fresh_runs(iterated_bilateral_peer(sigma_s), bilateral_passes));
    }
    std::cout << "  bilateral: best normal error " << best << " deg" << std::endl;
  }

  void run(const std::string& meshes)
  {
    add("input", "noisy input", "", "", 0, noisy);
    Mesh clean_copy = clean;
    const Features on_clean = mark_sharp_edges(clean_copy, noisy, "e:clean", clean_angle, nullptr);
    const Edge_flags clean_flags = smf_test::existing_property_map<Mesh::Edge_index, bool>(noisy, "e:clean");
    const Features detected = detect_curves(noisy, "e:detected", clean_flags);
    features.set("mesh", name)
        .set("vertices", num_vertices(clean))
        .set("clean_angle", clean_angle)
        .set("clean_sharp_edges", on_clean.edges)
        .set("detected_angle", SMF::default_feature_angle)
        .set("detected_sharp_edges", detected.edges)
        .set("detected_of_clean", detected.of_clean)
        .set("precision", detected.precision)
        .set("recall", detected.recall);
    std::cout << "== " << name << ": " << num_vertices(clean) << " vertices, " << on_clean.edges
              << " sharp edges; detected " << detected.edges << ", " << detected.of_clean
              << " of them sharp on the clean model (precision " << detected.precision << ", recall " << detected.recall
              << ")" << std::endl;
    save_for_render(meshes, noisy, name + "_noisy");
    for(const Features& f : {on_clean, detected, Features{}})
    {
      fair(f, "paper", setting_label(paper_lambda, paper_lambda_u, nullptr), paper_parameters(), meshes);
      fair(f, "noise", setting_label(0.3, 0.1, nullptr, "minimal_move_decrease 0.2"), SMF::presets::noise(), meshes);
    }
    cad(detected);
    peers();
  }

  // presets::cad() with the detected curves, to its own stop.
  void cad(const Features& f)
  {
    Mesh m = noisy;
    const SMF::Fairing_statistics s = SMF::fair_mesh(
        m, SMF::presets::cad().edge_is_constrained_map(smf_test::existing_property_map<Mesh::Edge_index, bool>(m, f.name)));
    const Record& r = add("fair_cad", "fair_mesh, presets::cad(), features: detected", "cad", "presets::cad()",
                          unsigned(s.number_of_iterations), m);
    std::cout << "  presets::cad(): stopped at " << s.number_of_iterations << ", normal error "
              << r.metrics.normal_error_deg << " deg" << std::endl;
  }
};

// fair_mesh at its defaults and the set's primary count, with and without the detected curves.
Json organic_run(const Input_set& set)
{
  const Evaluator eval(set.mesh);
  Json j;
  j.set("set", set.name).set("title", set.title).set("iterations", set.primary);
  Mesh with = set.noisy(), without = with;
  Edge_flags curves = with.add_property_map<Mesh::Edge_index, bool>("e:detected", false).first;
  const SMF::Feature_curves_report r = SMF::detect_feature_curves(with, curves);
  SMF::fair_mesh(with, SMF::parameters::number_of_iterations(set.primary).edge_is_constrained_map(curves));
  SMF::fair_mesh(without, SMF::parameters::number_of_iterations(set.primary));
  const Metrics a = eval(with), b = eval(without);
  j.set("detected_edges", r.feature_edges).set("edges", num_edges(with));
  j.set("mean_dist_features", a.mean_distance).set("mean_dist_none", b.mean_distance);
  j.set("normal_error_features", a.normal_error_deg).set("normal_error_none", b.normal_error_deg);
  std::cout << "== " << set.name << ": " << r.feature_edges << " edges detected; d/E " << a.mean_distance << " with, "
            << b.mean_distance << " without (" << 100. * (a.mean_distance / b.mean_distance - 1.) << " %)" << std::endl;
  return j;
}

} // namespace

int main(int argc, char* argv[])
{
  Args args(argc, argv, "features --out FILE.json [--data DIR] [--meshes DIR] [--only NAME] [--organic]", {"--organic"});
  const std::string out = args.get("--out"), data = args.get("--data", SMF_DEFAULT_MESH_DIR),
                    meshes = args.get("--meshes", ""), only = args.get("--only", "");
  const bool organic = args.flag("--organic");
  args.done();
  if(organic)
  {
    std::vector<Json> sets;
    for(const char* name : {"bunny", "horse", "open_scan", "face_scan", "rangescan", "nicolo_scan"})
    {
      const Input_set set = make_set(name, data);
      if(set.missing.empty() && (only.empty() || only == name))
        sets.push_back(organic_run(set));
    }
    Json().set("driver", "features --organic").set("sets", sets).write(out);
    return EXIT_SUCCESS;
  }
  const std::vector<std::pair<std::string, std::string> > models = {
      {"fandisk", cgal_mesh("fandisk.off")},           {"block", data_mesh(data, "block.off")},
      {"casting", data_mesh(data, "casting.off")},     {"trim_star", data_mesh(data, "trim_star.off")},
      {"rocker_arm", data_mesh(data, "rocker_arm.off")}};
  std::vector<Json> records, features, missing;
  for(const auto& model : models)
  {
    if(!only.empty() && model.first != only) continue;
    Mesh clean;
    if(!read_triangle_mesh(model.second, clean))
    {
      std::cout << "== " << model.first << " skipped: not found" << std::endl;
      missing.push_back(Json().set("mesh", model.first));
      continue;
    }
    Cad_run run(model.first, clean);
    run.run(meshes);
    for(const Json& r : to_json(run.records)) records.push_back(r);
    features.push_back(run.features);
  }
  Json()
      .set("driver", "features")
      .set("noise_sigma_over_E", 0.3)
      .set("features", features)
      .set("missing", missing)
      .set("records", records)
      .write(out);
  return EXIT_SUCCESS;
}
