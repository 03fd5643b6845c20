// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// H_avg, U_avg and the average move after every iteration (paper Fig. 5), on
// the noisy input of a set of sets.h, with and without the flip safety.
//
// usage: history --set NAME --out FILE.json [--iterations K] [--data DIR]
#include <smf_bench/fair_configs.h>
#include <smf_bench/set_driver.h>

using namespace smf_bench;

int main(int argc, char* argv[])
{
  Set_driver d(argc, argv, "history", "[--iterations K]");
  const unsigned int k = unsigned(d.args.get_unsigned("--iterations", 600));
  if(!d.start()) return EXIT_SUCCESS;
  const Mesh noisy = d.set.noisy();
  std::vector<Json> runs;
  for(const Fair_config& c : {package_defaults(), without_safety()})
  {
    std::vector<Json> reports;
    for(const SMF::Iteration_report& r : c.run(noisy, k, true).history)
      reports.push_back(Json()
                            .set("iteration", r.iteration)
                            .set("criterion", r.criterion == SMF::Fairing_criterion::CURVATURE ? "H" : "U")
                            .set("H_avg", r.H_avg)
                            .set("U_avg", r.U_avg)
                            .set("average_move", r.average_move));
    runs.push_back(Json().set("config", c.id).set("reports", reports));
  }
  d.json.set("runs", runs);
  d.write();
  return EXIT_SUCCESS;
}
