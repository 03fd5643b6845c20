// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The CAD set of issue 31 (fandisk, block, casting, trim_star, rocker_arm at
// 0.3 E, fandisk at 0.7 E, the creased sphere of smf_bench/creased_sphere.h
// at 0.3 E, impulsive noise on block) under both noise models of
// smf_bench/noise.h, faired by guided and bilateral normal filtering at their
// authors' defaults (smf_bench/normal_filtering.h) and by the methods of
// fairing_methods(), against the clean model. Prints results/cad.md.
//
// usage: cad [--data DIR] [--only NAME,...] [--quick] [--spread N] [--sensitivity N]
//   --quick          no best-count rows (the smoke test)
//   --spread N       instead, the peers on fandisk over seeds 1..N
//   --sensitivity N  instead (or too), the peers on fandisk with one setting changed, seeds 1..N
//   --time SPEC      instead, the peers' run time on a mesh spec (cgal:fandisk, data:igea_cyberware+loop2)
//   --organic        instead, presets::cad() against presets::noise() on the organic scans at 0.2 E
#include <smf_bench/creased_sphere.h>
#include <smf_bench/markdown.h>
#include <smf_bench/mesh_io.h>
#include <smf_bench/metrics.h>
#include <smf_bench/noise.h>
#include <smf_bench/normal_filtering.h>
#include <smf_bench/snapshots.h>

#include <CGAL/Surface_mesh_fairing/detect_feature_curves.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/presets.h>

#include <chrono>
#include <functional>
#include <iostream>
#include <sstream>

using namespace smf_bench;

namespace {

namespace NF = smf_bench::normal_filtering;

constexpr unsigned int seed = 1;
const std::vector<unsigned int> fair_grid = {10, 20, 50, 100, 200, 400};

/// A column of the tables: `run` fairs the noisy mesh in place and says how
/// (iterations, stop); a new library option is one more entry of fairing_methods().
struct Method
{
  std::string name;
  std::function<std::string(Mesh&)> run;
};

std::string iterations(const SMF::Fairing_statistics& s)
{
  return std::to_string(s.number_of_iterations) + " it." +
         (s.stop_reason == SMF::Stop_reason::MAXIMUM_NUMBER_OF_ITERATIONS ? "" : " (stopped)");
}

/// `np` with the curves of detect_feature_curves() at its defaults as
/// constrained edges: how `fair-mesh --preset cad` ran before use_normal_guidance.
template <typename NP>
SMF::Fairing_statistics fair_with_detected_curves(Mesh& m, const NP& np)
{
  auto curves = m.add_property_map<Mesh::Edge_index, bool>("e:cad_detected", false).first;
  SMF::detect_feature_curves(m, curves);
  const SMF::Fairing_statistics s = SMF::fair_mesh(m, np.edge_is_constrained_map(curves));
  m.remove_property_map(curves);
  return s;
}

std::vector<Method> peer_methods()
{
  return {{"guided normal filtering", [](Mesh& m) { NF::guided_normal_filtering(m); return std::string("20 × (1 + 10) it."); }},
          {"bilateral normal filtering", [](Mesh& m) { NF::bilateral_normal_filtering(m); return std::string("20 + 10 it."); }}};
}

/// The library's side, each at its own stop rule.
std::vector<Method> fairing_methods()
{
  return {{"presets::noise()", [](Mesh& m) { return iterations(SMF::fair_mesh(m, SMF::presets::noise())); }},
          {"presets::cad() (use_normal_guidance)", [](Mesh& m) { return iterations(SMF::fair_mesh(m, SMF::presets::cad())); }},
          {"presets::noise(), 200 it., detected curves",
           [](Mesh& m) { return iterations(fair_with_detected_curves(m, SMF::presets::noise().number_of_iterations(200))); }}};
}

struct Cad_input
{
  std::string name, note;
  std::string file;     // empty: generated
  double sigma = 0.3;   // times E
  double share = 1.;    // of the vertices moved
  bool per_coordinate = true;  // also under the per-coordinate model
};

std::vector<Cad_input> cad_inputs(const std::string& data)
{
  return {{"fandisk", "", cgal_mesh("fandisk.off")},
          {"block", "", data_mesh(data, "block.off")},
          {"casting", "", data_mesh(data, "casting.off")},
          {"trim_star", "", data_mesh(data, "trim_star.off")},
          {"rocker_arm", "", data_mesh(data, "rocker_arm.off")},
          {"fandisk_0.7", "", cgal_mesh("fandisk.off"), 0.7, 1., false},
          {"creased_sphere", "", ""},
          {"block_impulsive", "3/4 of the vertices moved", data_mesh(data, "block.off"), 0.4, 0.75}};
}

bool clean_mesh(const Cad_input& in, Mesh& m)
{
  if(in.name == "creased_sphere")
  {
    m = make_creased_sphere();
    return true;
  }
  return read_triangle_mesh(in.file, m);
}

double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

struct Check
{
  bool ok = true;
  std::string why;
};

/// What the targets of presets::cad() compare, for one noisy mesh.
struct Target_row
{
  std::string mesh;
  Metrics input, guided, noise, cad;
};

std::string mark(bool ok) { return ok ? "yes" : "**no**"; }

/// presets::cad() against its targets: normal error and distance at most
/// guided filtering's, no more flipped faces than the input (none on fandisk
/// and block at 0.3 E), volume within 0.5 %, edge-length CV at most the noise preset's.
void print_targets(const std::vector<Target_row>& rows)
{
  std::cout << "### presets::cad() against its targets\n\n";
  md_header({"mesh, σ", "normal err ° cad / guided", "≤", "d/E cad / guided", "≤", "flipped cad / input", "ok",
             "volume", "ok", "CV cad / noise", "≤"});
  for(const Target_row& r : rows)
  {
    const bool zero = r.mesh == "fandisk, 0.3 E" || r.mesh == "block, 0.3 E";
    const bool flips = r.cad.flipped_faces <= r.input.flipped_faces && (!zero || r.cad.flipped_faces == 0);
    md_row({r.mesh, fixed(r.cad.normal_error_deg, 2) + " / " + fixed(r.guided.normal_error_deg, 2),
            mark(r.cad.normal_error_deg <= r.guided.normal_error_deg),
            fixed(r.cad.mean_distance, 4) + " / " + fixed(r.guided.mean_distance, 4),
            mark(r.cad.mean_distance <= r.guided.mean_distance),
            std::to_string(r.cad.flipped_faces) + " / " + std::to_string(r.input.flipped_faces), mark(flips),
            fixed(r.cad.volume_ratio, 4), mark(std::abs(r.cad.volume_ratio - 1.) <= 0.005),
            fixed(r.cad.edge_cv, 3) + " / " + fixed(r.noise.edge_cv, 3), mark(r.cad.edge_cv <= r.noise.edge_cv)});
  }
  std::cout << "\n";
}

void row(const std::string& mesh, const std::string& method, const std::string& how, const Metrics& r, double time)
{
  md_row({mesh, method, how, fixed(r.normal_error_deg, 2), fixed(r.mean_distance, 4), std::to_string(r.flipped_faces),
          fixed(r.volume_ratio, 4), fixed(r.edge_cv, 3), fixed(100. * r.thin_share, 1) + " %",
          time < 0. ? "—" : fixed(time, 2)});
}

/// The smallest normal error over fair_grid of `np` without its stop rule, and its count.
template <typename NP>
std::pair<Metrics, unsigned int> best_count(const Mesh& noisy, const Reference& eval, const NP& np, bool curves)
{
  const std::vector<Mesh> out = fair_at_counts(noisy, fair_grid, [&](Mesh& m, unsigned int k, auto& v) {
    const auto p = np.number_of_iterations(k).minimal_move_decrease(0.).relative_minimal_average_move(0.).visitor(std::ref(v));
    return curves ? fair_with_detected_curves(m, p) : SMF::fair_mesh(m, p);  // guidance: its field's iterations on top
  });
  std::pair<Metrics, unsigned int> best(eval(out[0]), fair_grid[0]);
  for(std::size_t i = 1; i < out.size(); ++i)
  {
    const Metrics r = eval(out[i]);
    if(r.normal_error_deg < best.first.normal_error_deg) best = {r, fair_grid[i]};
  }
  return best;
}

void run_input(const Cad_input& in, const Mesh& clean, Noise_model model, bool quick, Check& check,
               std::vector<Target_row>& targets)
{
  const Reference eval(clean);
  const double E = smf_test::mean_edge_length(clean);
  Mesh noisy = clean;
  add_noise(noisy, model, in.sigma * E, seed, in.share);
  const std::string mesh = in.name + ", " + fixed(in.sigma, 1) + " E";
  const Metrics input = eval(noisy);
  row(mesh, "noisy input", in.note.empty() ? "—" : in.note, input, -1.);
  Target_row target{mesh, input, {}, {}, {}};
  std::vector<Method> methods = peer_methods();
  for(const Method& m : fairing_methods()) methods.push_back(m);
  for(const Method& method : methods)
  {
    Mesh m = noisy;
    const auto t = std::chrono::steady_clock::now();
    const std::string how = method.run(m);
    const double time = seconds_since(t);
    const Metrics r = eval(m);
    row(mesh, method.name, how, r, time);
    if(method.name == "guided normal filtering") target.guided = r;
    if(method.name == "presets::noise()") target.noise = r;
    if(method.name == "presets::cad() (use_normal_guidance)") target.cad = r;
    if(!(r.normal_error_deg < input.normal_error_deg) || !std::isfinite(r.mean_distance))
      check.ok = false, check.why += " " + in.name + "/" + method.name;
  }
  targets.push_back(target);
  if(quick) return;
  const auto noise = best_count(noisy, eval, SMF::presets::noise(), false);
  row(mesh, "presets::noise(), best count", std::to_string(noise.second) + " it. (no stop rule)", noise.first, -1.);
  const auto cad = best_count(noisy, eval, SMF::presets::cad(), false);
  row(mesh, "presets::cad(), best count", std::to_string(cad.second) + " it. (no stop rule)", cad.first, -1.);
}

/// presets::cad() against presets::noise() on organic scans at 0.2 E along
/// the normal: whether a user who does not know what a scan holds can use cad.
void organic(const std::string& data, const std::string& only)
{
  std::cout << "## Organic scans, 0.2 E along the normal\n\n"
            << "Mean distance d/E of each preset at its own stop rule; ratio = cad / noise.\n\n";
  md_header({"scan", "vertices", "noisy d/E", "noise d/E", "cad d/E", "ratio", "noise time s", "cad time s"});
  for(const char* name : {"cgal:bunny00", "data:julius_scan", "data:nicolo_scan", "data:igea_cyberware"})
  {
    const std::string spec = name;
    if(!only.empty() && (("," + only + ",").find("," + spec.substr(spec.find(':') + 1) + ",") == std::string::npos)) continue;
    Mesh clean;
    if(mesh_from_spec(spec, data, clean).empty())
    {
      md_row({spec, "not found", "—", "—", "—", "—", "—", "—"});
      continue;
    }
    const Reference eval(clean);
    Mesh noisy = clean;
    add_noise(noisy, Noise_model::along_normal, 0.2 * smf_test::mean_edge_length(clean), seed);
    Mesh a = noisy, b = noisy;
    auto t = std::chrono::steady_clock::now();
    SMF::fair_mesh(a, SMF::presets::noise());
    const double ta = seconds_since(t);
    t = std::chrono::steady_clock::now();
    SMF::fair_mesh(b, SMF::presets::cad());
    const double tb = seconds_since(t);
    const double dn = eval(a).mean_distance, dc = eval(b).mean_distance;
    md_row({spec, std::to_string(num_vertices(clean)), fixed(eval(noisy).mean_distance, 4), fixed(dn, 4), fixed(dc, 4),
            fixed(dc / dn, 3), fixed(ta, 2), fixed(tb, 2)});
  }
  std::cout << "\n";
}

/// The peers on fandisk at 0.3 E and 0.7 E over seeds 1..n: normal error and flips.
void spread(unsigned int n)
{
  Mesh clean;
  if(!read_triangle_mesh(cgal_mesh("fandisk.off"), clean)) throw std::runtime_error("fandisk.off not found");
  const Reference eval(clean);
  const double E = smf_test::mean_edge_length(clean);
  std::cout << "## The peers on fandisk over seeds 1 to " << n << "\n\n"
            << "Normal error in degrees (flipped faces), each seed's noisy mesh.\n\n";
  std::vector<std::string> header = {"noise", "method"};
  for(unsigned int s = 1; s <= n; ++s) header.push_back("seed " + std::to_string(s));
  header.push_back("mean");
  md_header(header);
  for(Noise_model model : {Noise_model::along_normal, Noise_model::per_coordinate})
    for(double sigma : {0.3, 0.7})
    {
      if(model == Noise_model::per_coordinate && sigma > 0.5) continue;
      std::vector<std::vector<std::string> > rows(3);
      std::vector<double> sum(3, 0.);
      for(unsigned int s = 1; s <= n; ++s)
      {
        Mesh noisy = clean;
        add_noise(noisy, model, sigma * E, s);
        Mesh g = noisy, b = noisy;
        NF::guided_normal_filtering(g);
        NF::bilateral_normal_filtering(b);
        const Metrics r[3] = {eval(noisy), eval(g), eval(b)};
        for(int i = 0; i < 3; ++i)
        {
          rows[i].push_back(fixed(r[i].normal_error_deg, 2) + " (" + std::to_string(r[i].flipped_faces) + ")");
          sum[i] += r[i].normal_error_deg;
        }
      }
      const char* names[3] = {"noisy input", "guided normal filtering", "bilateral normal filtering"};
      for(int i = 0; i < 3; ++i)
      {
        std::vector<std::string> cells = {noise_model_name(model) + ", " + fixed(sigma, 1) + " E", names[i]};
        cells.insert(cells.end(), rows[i].begin(), rows[i].end());
        cells.push_back(fixed(sum[i] / double(n), 2));
        md_row(cells);
      }
    }
  std::cout << "\n";
}

/// Guided and bilateral filtering on fandisk at 0.3 E along the normal, seeds
/// 1..n, with one setting changed at a time: how far the defaults are from a
/// figure that a different reading of the papers would give.
void sensitivity(unsigned int n)
{
  Mesh clean;
  if(!read_triangle_mesh(cgal_mesh("fandisk.off"), clean)) throw std::runtime_error("fandisk.off not found");
  const Reference eval(clean);
  const double E = smf_test::mean_edge_length(clean);
  std::vector<Mesh> noisy(n, clean);
  for(unsigned int s = 0; s < n; ++s) add_noise(noisy[s], Noise_model::along_normal, 0.3 * E, s + 1);
  std::cout << "## Sensitivity of the peers on fandisk, 0.3 E along the normal\n\n"
            << "Mean normal error in degrees over seeds 1 to " << n << " (smallest, largest), one setting changed.\n\n";
  md_header({"method", "change", "normal err °", "range"});
  auto report = [&](const std::string& method, const std::string& change, const std::function<void(Mesh&)>& run) {
    double sum = 0., lo = HUGE_VAL, hi = 0.;
    for(const Mesh& m : noisy)
    {
      Mesh g = m;
      run(g);
      const double e = eval(g).normal_error_deg;
      sum += e, lo = std::min(lo, e), hi = std::max(hi, e);
    }
    md_row({method, change, fixed(sum / double(n), 2), fixed(lo, 2) + " – " + fixed(hi, 2)});
  };
  const std::vector<std::pair<std::string, std::function<void(NF::Guided_settings&)> > > guided = {
      {"none (the defaults)", [](NF::Guided_settings&) {}},
      {"30 vertex iterations", [](NF::Guided_settings& s) { s.vertex_iterations = 30; }},
      {"40 normal iterations", [](NF::Guided_settings& s) { s.normal_iterations = 40; }},
      {"σ_r = 0.25", [](NF::Guided_settings& s) { s.sigma_r = 0.25; }},
      {"σ_r = 0.45", [](NF::Guided_settings& s) { s.sigma_r = 0.45; }},
      {"radius 3 d", [](NF::Guided_settings& s) { s.radius = 3.; }},
      {"radius 3 d, σ_s = 1.5 d", [](NF::Guided_settings& s) { s.radius = 3., s.sigma_s = 1.5; }}};
  for(const auto& g : guided)
    report("guided", g.first, [&](Mesh& m) {
      NF::Guided_settings s;
      g.second(s);
      NF::guided_normal_filtering(m, s);
    });
  const std::vector<std::pair<std::string, std::function<void(NF::Bilateral_settings&)> > > bilateral = {
      {"none (the defaults)", [](NF::Bilateral_settings&) {}},
      {"30 vertex iterations", [](NF::Bilateral_settings& s) { s.vertex_iterations = 30; }},
      {"40 normal iterations", [](NF::Bilateral_settings& s) { s.normal_iterations = 40; }},
      {"σ_s = 0.25", [](NF::Bilateral_settings& s) { s.sigma_s = 0.25; }},
      {"σ_s = 0.45", [](NF::Bilateral_settings& s) { s.sigma_s = 0.45; }}};
  for(const auto& b : bilateral)
    report("bilateral", b.first, [&](Mesh& m) {
      NF::Bilateral_settings s;
      b.second(s);
      NF::bilateral_normal_filtering(m, s);
    });
  std::cout << "\n";
}

/// The wall time of each peer on the mesh `spec` (smf_bench/mesh_io.h) with noise of 0.3 E along the normal.
void time_peers(const std::string& spec, const std::string& data)
{
  Mesh clean;
  const std::string what = mesh_from_spec(spec, data, clean);
  if(what.empty()) throw std::runtime_error(spec + " not found");
  Mesh noisy = clean;
  add_noise(noisy, Noise_model::along_normal, 0.3 * smf_test::mean_edge_length(clean), seed);
  std::cout << "## Run time of the peers\n\n" << what << ", " << num_vertices(clean) << " vertices, 0.3 E along the normal, seed "
            << seed << ", one thread.\n\n";
  md_header({"method", "time s"});
  for(const Method& method : peer_methods())
  {
    Mesh m = noisy;
    const auto t = std::chrono::steady_clock::now();
    method.run(m);
    md_row({method.name, fixed(seconds_since(t), 2)});
  }
  std::cout << "\n";
}

} // namespace

int main(int argc, char* argv[])
{
  CLI::App app("The CAD set under both noise models: normal filtering peers and fair_mesh()");
  std::string data = SMF_DEFAULT_MESH_DIR, only;
  bool quick = false, organic_only = false;
  unsigned int seeds = 0, sensitivity_seeds = 0;
  app.add_option("--data", data), app.add_option("--only", only), app.add_flag("--quick", quick);
  app.add_flag("--organic", organic_only, "instead, presets::cad() against presets::noise() on organic scans");
  std::string timed;
  app.add_option("--spread", seeds), app.add_option("--sensitivity", sensitivity_seeds), app.add_option("--time", timed);
  CLI11_PARSE(app, argc, argv);
  if(!timed.empty())
  {
    time_peers(timed, data);
    return EXIT_SUCCESS;
  }
  if(organic_only)
  {
    organic(data, only);
    return EXIT_SUCCESS;
  }
  if(seeds > 0 || sensitivity_seeds > 0)
  {
    if(seeds > 0) spread(seeds);
    if(sensitivity_seeds > 0) sensitivity(sensitivity_seeds);
    return EXIT_SUCCESS;
  }
  std::cout << "# The CAD set under both noise models\n\n"
               "Driver `cad`. Seed " << seed << ". Noise of standard deviation σ = k E (E the clean mesh's mean edge "
               "length) along each vertex's normal (the published denoising sets' model) or per coordinate "
               "(`smf_test::add_noise`, the other drivers' model); `block_impulsive` moves 3/4 of the vertices "
               "(drawn by the seed) and leaves the rest. `creased_sphere`: `smf_bench/creased_sphere.h`. Against "
               "the clean model (same connectivity): normal err = mean angle between face normals (degrees), d/E = "
               "mean vertex-to-clean-surface distance, flipped = faces whose normal points against the clean one's, "
               "volume = faired / clean, CV = edge-length coefficient of variation, < 20° = share of triangles with "
               "a minimum angle under 20°, time = wall time of the method in seconds (one thread; the detected "
               "curves' row includes `detect_feature_curves()`). Guided (Zhang et al. 2015) and bilateral (Zheng et al. 2011) "
               "normal filtering at their authors' defaults, local scheme (`smf_bench/normal_filtering.h`): guided "
               "filtering 20 times one normal iteration and 10 vertex updates, as the authors' program runs it; "
               "bilateral filtering 20 normal iterations, then 10 vertex updates. The presets at their own stop rule (`presets::noise()` at most 20 "
               "iterations, `presets::cad()` at most 200 besides its normal field's, as `fair-mesh --preset` runs them); *best count*: the "
               "smallest normal error over 10, 20, 50, 100, 200, 400 iterations with the stop rule off, for "
               "reference.\n\n";
  Check check;
  const std::vector<Cad_input> inputs = cad_inputs(data);
  for(Noise_model model : {Noise_model::along_normal, Noise_model::per_coordinate})
  {
    std::vector<Target_row> targets;
    std::cout << "## Noise " << noise_model_name(model) << "\n\n";
    if(model == Noise_model::per_coordinate)
      std::cout << "Fandisk at 0.7 E is left out: per coordinate, noise that large tangles the mesh.\n\n";
    md_header({"mesh, σ", "method", "setting", "normal err °", "d/E", "flipped", "volume", "CV", "< 20°", "time s"});
    for(const Cad_input& in : inputs)
    {
      if(!only.empty() && (("," + only + ",").find("," + in.name + ",") == std::string::npos)) continue;
      if(model == Noise_model::per_coordinate && !in.per_coordinate) continue;
      Mesh clean;
      if(!clean_mesh(in, clean))
      {
        md_row({in.name, "not found", "—", "—", "—", "—", "—", "—", "—", "—"});
        continue;
      }
      run_input(in, clean, model, quick, check, targets);
    }
    std::cout << "\n";
    print_targets(targets);
  }
  if(!check.ok)
  {
    std::cerr << "cad: no lower normal error than the noisy input's, or a non-finite distance:" << check.why << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
