// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Issue 12: candidates for a more accurate fairing, each at its best (oracle)
// iteration count over a grid, with the peers Taubin and OpenMesh Jacobi C1 in
// the same run. Writes one JSON record per evaluated mesh; accuracy_tables.py
// builds results/accuracy.md.
//
// usage: accuracy --set NAME --out FILE.json [--data DIR] [--only ID;ID;...] (substrings of the candidates' ids)
#include <smf_bench/evaluation.h>
#include <smf_bench/fair_configs.h>
#include <smf_bench/peers.h>
#include <smf_bench/records.h>
#include <smf_bench/set_driver.h>

#include <CGAL/Surface_mesh_fairing/Laplacian_curvature_traits.h>

#include <iostream>
#include <sstream>

using namespace smf_bench;

namespace {

const std::vector<unsigned int> fair_grid = {5, 10, 20, 30, 40, 50, 70, 100, 200};
const std::vector<unsigned int> peer_grid = {1, 2, 5, 10, 20, 50, 100, 200};

// A candidate: the rates, the schedule, the curvature model and the flip safety.
struct Candidate
{
  double lambda, lambda_u;
  SMF::Fairing_schedule schedule;
  enum Model { KOSTLIVA, COTANGENT, UNIFORM, UMBRELLA_LENGTH } model;
  bool normal_moves = false;
  bool safety = true;

  std::string id() const
  {
    std::ostringstream os;
    os << (model == KOSTLIVA ? "Kostliva" : model == COTANGENT ? "cotangent" : model == UNIFORM ? "uniform" : "umbrella length")
       << (normal_moves ? " normal" : "") << " λ=" << lambda << " λu=" << lambda_u << " {"
       << schedule.curvature_iterations << "," << schedule.irregularity_iterations << "}"
       << (safety ? "" : " no safety");
    return os.str();
  }

  Fair_config config() const
  {
    const auto np = SMF::parameters::curvature_diffusion_rate(lambda)
                        .irregularity_diffusion_rate(lambda_u)
                        .fairing_schedule(schedule)
                        .use_safety_constraints(safety);
    const std::string name = id();
    if(model == KOSTLIVA) return make_config(name, name, name, name, np);
    const SMF::Laplacian_weights w =
        model == COTANGENT ? SMF::Laplacian_weights::COTANGENT : SMF::Laplacian_weights::UNIFORM;
    const SMF::Laplacian_magnitude h =
        model == UMBRELLA_LENGTH ? SMF::Laplacian_magnitude::LENGTH : SMF::Laplacian_magnitude::CURVATURE;
    return make_config(name, name, name, name,
                       np.curvature_traits(SMF::Laplacian_curvature_traits(w, normal_moves, h)));
  }
};

// The candidates, in the order of the table.
std::vector<Fair_config> candidates()
{
  std::vector<Fair_config> c = {package_defaults(), noise_option()};
  const SMF::Fairing_schedule alternate{1, 1};
  for(double l : {0.3, 0.5})
    for(double lu : {0.01, 0.1}) c.push_back(Candidate{l, lu, alternate, Candidate::KOSTLIVA}.config());
  c.push_back(Candidate{0.3, 0.1, {2, 1}, Candidate::KOSTLIVA}.config());
  c.push_back(Candidate{0.3, 0.1, {1, 2}, Candidate::KOSTLIVA}.config());
  for(Candidate::Model m : {Candidate::COTANGENT, Candidate::UNIFORM})
    for(bool n : {false, true})
      for(double l : {0.1, 0.3, 0.5, 0.9})
        for(double lu : {0.01, 0.1}) c.push_back(Candidate{l, lu, alternate, m, n}.config());
  for(double l : {0.2, 0.3})
    for(double lu : {0.05, 0.2}) c.push_back(Candidate{l, lu, alternate, Candidate::UNIFORM, true}.config());
  c.push_back(Candidate{0.2, 0.1, alternate, Candidate::UNIFORM, true}.config());
  c.push_back(Candidate{0.3, 0.1, {2, 1}, Candidate::UNIFORM, true}.config());
  c.push_back(Candidate{0.3, 0.1, alternate, Candidate::COTANGENT, false, false}.config());
  for(double l : {0.2, 0.3, 0.5, 0.7})
    for(double lu : {0.05, 0.1}) c.push_back(Candidate{l, lu, alternate, Candidate::UMBRELLA_LENGTH, true}.config());
  c.push_back(Candidate{0.5, 0.1, alternate, Candidate::UMBRELLA_LENGTH, false}.config());
  for(double l : {0.7}) c.push_back(Candidate{l, 0.1, alternate, Candidate::UNIFORM, true}.config());
  c.push_back(Candidate{0.3, 0.1, {1, 0}, Candidate::COTANGENT}.config());
  c.push_back(Candidate{0.3, 0.1, {2, 1}, Candidate::COTANGENT}.config());
  return c;
}

bool selected(const std::string& only, const std::string& id)
{
  if(only.empty()) return true;
  std::stringstream ss(only);
  for(std::string s; std::getline(ss, s, ';');)
    if(id.find(s) != std::string::npos) return true;
  return false;
}

struct Study
{
  const Input_set& set;
  const Evaluator eval;
  std::vector<Record> records;

  explicit Study(const Input_set& s) : set(s), eval(s.mesh) {}

  Record& add(const std::string& kind, const std::string& method, unsigned int k, double seconds, const Mesh& m)
  {
    records.push_back({kind, method, "", "", k, seconds, eval(m), Json()});
    return records.back();
  }

  void candidate(const Fair_config& c, const Mesh& noisy)
  {
    double best = HUGE_VAL;
    unsigned int best_k = 0;
    for(unsigned int k : fair_grid)
    {
      const Fair_run r = c.run(noisy, k);
      Record& rec = add("fair", c.method, k, r.seconds, r.mesh);
      rec.config = c.id;
      rec.setting = c.setting;
      rec.extra.set("stats", to_json(r.stats));
      if(rec.metrics.mean_distance < best) best = rec.metrics.mean_distance, best_k = k;
    }
    std::cout << "  " << c.method << ": best d/E " << best << " at " << best_k << std::endl;
  }

  void peer(const Peer& p, const Mesh& noisy)
  {
    double best = HUGE_VAL;
    run_peer_grid(p, noisy, peer_grid, [&](unsigned int n, double seconds, const Mesh& m) {
      Record& rec = add("peer", p.name, n, seconds, m);
      rec.setting = p.setting;
      best = std::min(best, rec.metrics.mean_distance);
      return rec.metrics.mean_distance;
    });
    std::cout << "  " << p.name << ": best d/E " << best << std::endl;
  }

  void run(const std::string& only)
  {
    const Mesh noisy = set.noisy();
    add("reference", "reference (clean)", 0, 0., set.mesh);
    add("input", "noisy input", 0, 0., noisy);
    peer(taubin_peer(0.5, -0.53), noisy);
#ifdef SMF_BENCH_WITH_OPENMESH
    peer(openmesh_peer(true), noisy);
#endif
    for(const Fair_config& c : candidates())
      if(selected(only, c.id)) candidate(c, noisy);
  }
};

} // namespace

int main(int argc, char* argv[])
{
  Set_driver d(argc, argv, "accuracy", "[--only ID;...]");
  const std::string only = d.args.get("--only", "");
  if(!d.start()) return EXIT_SUCCESS;
  if(d.set.raw()) d.args.fail(2, d.name + " is a raw scan: the study needs a clean reference");
  Study s(d.set);
  s.run(only);
  d.json.set("records", to_json(s.records));
  d.write();
  return EXIT_SUCCESS;
}
