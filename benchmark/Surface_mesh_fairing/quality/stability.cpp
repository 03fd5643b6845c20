// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stability (paper Fig. 6): A = fair_mesh(noisy set, primary count); new noise
// on A; B = fair_mesh(A + noise, K). How close B comes back to A, and both to
// the clean mesh; with and without the flip safety. Writes JSON;
// quality_tables.py builds the tables.
//
// usage: stability --set NAME --out FILE.json [--sigma S] [--seed N] [--iterations K] [--data DIR] [--meshes DIR]
//   S: the second noise / E_avg (0.5), seed 12, K = 50.
#include <smf_bench/evaluation.h>
#include <smf_bench/fair_configs.h>
#include <smf_bench/records.h>
#include <smf_bench/set_driver.h>

#include <cmath>
#include <sstream>

using namespace smf_bench;

namespace {

// N(E), N(E/2), N(0.3 E): Gaussian noise of sigma E_avg.
std::string noise_text(double sigma)
{
  std::ostringstream os;
  const double n = 1. / sigma;
  if(sigma == 1.) os << "N(E)";
  else if(n == std::floor(n)) os << "N(E/" << n << ")";
  else os << "N(" << sigma << " E)";
  return os.str();
}

} // namespace

int main(int argc, char* argv[])
{
  Set_driver d(argc, argv, "stability", "[--sigma S] [--seed N] [--iterations K]");
  const double sigma = d.args.get_double("--sigma", 0.5);
  const unsigned int seed = unsigned(d.args.get_unsigned("--seed", 12));
  const unsigned int k = unsigned(d.args.get_unsigned("--iterations", 50));
  if(!d.start()) return EXIT_SUCCESS;
  const Input_set& set = d.set;
  const Evaluator clean(set.mesh);
  const Mesh noisy = set.noisy();
  const std::string K = std::to_string(k), A_count = std::to_string(set.primary), N = noise_text(sigma);
  std::vector<Record> against_clean, against_A;
  auto add = [](std::vector<Record>& to, const Evaluator& e, const std::string& label, unsigned int it, double s,
                const Mesh& m) { to.push_back({"stability", label, "", "", it, s, e(m), Json()}); };
  for(const Fair_config& c : {package_defaults(), without_safety()})
  {
    const Fair_run A = c.run(noisy, set.primary);
    Mesh A_noisy = A.mesh;
    smf_test::add_noise(A_noisy, sigma * smf_test::mean_edge_length(set.mesh), seed);
    const Fair_run B = c.run(A_noisy, k);
    const Evaluator against(A.mesh);
    if(c.id == "defaults")
    {
      add(against_clean, clean, "A = fair_mesh(clean + " + noise_text(set.sigma) + ", " + A_count + ")", set.primary,
          A.seconds, A.mesh);
      add(against_clean, clean, "A + " + N + " (seed " + std::to_string(seed) + ")", 0, 0., A_noisy);
      add(against_clean, clean, "B = fair_mesh(A + " + N + ", " + K + ")", k, B.seconds, B.mesh);
      add(against_A, against, "A + " + N + " vs A", 0, 0., A_noisy);
      add(against_A, against, "B vs A", k, B.seconds, B.mesh);
      save_for_render(d.meshes, A_noisy, set.name + "_4_A_plus_noise", set.view);
      save_for_render(d.meshes, B.mesh, set.name + "_5_B", set.view);
    }
    else
    {
      add(against_clean, clean, "A' = same as A, " + c.name, set.primary, A.seconds, A.mesh);
      add(against_clean, clean, "B' = same as B, " + c.name, k, B.seconds, B.mesh);
      add(against_A, against, "B' vs A' (" + c.name + ")", k, B.seconds, B.mesh);
      save_for_render(d.meshes, B.mesh, set.name + "_6_B_" + c.id, set.view);
    }
  }
  d.json.set("sigma", sigma).set("seed", seed).set("iterations", k);
  d.json.set("against_clean", to_json(against_clean)).set("against_A", to_json(against_A));
  d.write();
  return EXIT_SUCCESS;
}
