// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fair_mesh() configurations the benchmarks run: a name, the setting
// shown in the tables, and the named parameter pack, held behind one call
// signature. A new configuration is a function below (a pack and its
// labels) and, to run it on the quality sets, a line in denoise_configs()
// or raw_scan_configs().
#ifndef SMF_BENCH_FAIR_CONFIGS_H
#define SMF_BENCH_FAIR_CONFIGS_H

#include <smf_bench/timing.h>

#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/presets.h>

#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace smf_bench {

namespace SMF = CGAL::Surface_mesh_fairing;

/// Records what fair_mesh() reports after each iteration.
struct Recorder
{
  std::vector<SMF::Iteration_report> reports;
  void after_iteration(const SMF::Iteration_report& r) { reports.push_back(r); }
};

struct Fair_run
{
  smf_test::Mesh mesh;
  SMF::Fairing_statistics stats;
  double seconds = 0.;
  std::vector<SMF::Iteration_report> history;  // with record = true
};

struct Fair_config
{
  std::string id;       // file stem: defaults, no_safety, noise, ...
  std::string name;     // "package defaults", "use_safety_constraints(false)", ...
  std::string method;   // the table's method column
  std::string setting;  // λ, λu, schedule and the rest, for the CSV
  std::function<SMF::Fairing_statistics(smf_test::Mesh&, unsigned int, Recorder*)> fair;

  /// `k` iterations on a copy of `input`, timed.
  Fair_run run(const smf_test::Mesh& input, unsigned int k, bool record = false) const
  {
    Fair_run r;
    r.mesh = input;
    Recorder rec;
    const Clock::time_point t0 = Clock::now();
    r.stats = fair(r.mesh, k, record ? &rec : nullptr);
    r.seconds = seconds_since(t0);
    r.history = std::move(rec.reports);
    return r;
  }
};

/// A configuration from a pack of SMF::parameters; the iteration count (and
/// a recording visitor) are added to it at each call.
template <typename NP>
Fair_config make_config(const std::string& id, const std::string& name, const std::string& method,
                        const std::string& setting, const NP& np)
{
  return {id, name, method, setting, [np](smf_test::Mesh& m, unsigned int k, Recorder* rec) {
            const auto p = np.number_of_iterations(k);
            return rec ? SMF::fair_mesh(m, p.visitor(std::ref(*rec))) : SMF::fair_mesh(m, p);
          }};
}

// The paper's parameters for every experiment.
constexpr double paper_lambda = 0.1;
constexpr double paper_lambda_u = 0.01;

/// "λ=0.1 λu=0.01 schedule {1,1}, <extra>": how a setting reads in the CSVs.
inline std::string setting_label(double lambda, double lambda_u, const SMF::Fairing_schedule* schedule,
                                 const std::string& extra = std::string())
{
  std::ostringstream os;
  os << "λ=" << lambda << " λu=" << lambda_u << " schedule ";
  if(schedule) os << "{" << schedule->curvature_iterations << "," << schedule->irregularity_iterations << "}";
  else os << "default";
  if(!extra.empty()) os << ", " << extra;
  return os.str();
}

inline auto paper_parameters()
{
  return SMF::parameters::curvature_diffusion_rate(paper_lambda).irregularity_diffusion_rate(paper_lambda_u);
}

/// The paper's parameters, everything else at the package's defaults (e.g. its flip safety).
inline Fair_config package_defaults()
{
  return make_config("defaults", "package defaults", "fair_mesh", setting_label(paper_lambda, paper_lambda_u, nullptr),
                     paper_parameters());
}

/// The same without the flip safety: the paper's algorithm as printed.
inline Fair_config without_safety()
{
  return make_config("no_safety", "use_safety_constraints(false)", "fair_mesh, use_safety_constraints(false)",
                     setting_label(paper_lambda, paper_lambda_u, nullptr, "use_safety_constraints false"),
                     paper_parameters().use_safety_constraints(false));
}

/// The manual's option for noisy input (Choosing parameters): presets::noise().
inline Fair_config noise_option()
{
  return make_config("noise", "option for noise (λ=0.3, λu=0.1)", "fair_mesh, option for noise (λ=0.3, λu=0.1)",
                     setting_label(0.3, 0.1, nullptr), SMF::presets::noise());
}

/// The manual's option for the regularity of clean scans: presets::regularity().
inline Fair_config regularity_option()
{
  return make_config("regularity", "option for regularity (λu=0.1)", "fair_mesh, option for regularity (λu=0.1)",
                     setting_label(paper_lambda, 0.1, nullptr), SMF::presets::regularity());
}

/// What the denoising sets and the raw scans run at their primary count,
/// besides package_defaults() at every count; the tables check the targets for each.
inline std::vector<Fair_config> denoise_configs() { return {without_safety(), noise_option()}; }
inline std::vector<Fair_config> raw_scan_configs() { return {without_safety(), regularity_option()}; }

} // namespace smf_bench

#endif // SMF_BENCH_FAIR_CONFIGS_H
