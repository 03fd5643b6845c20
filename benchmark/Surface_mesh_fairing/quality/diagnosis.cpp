// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the paper's misses depend on, through public parameters only: the
// schedule, λ, λu, the iteration count, the flip safety, and (through the
// curvature_traits parameter) what step 4 does with its root. One set of
// sets.h per run: its noisy input (and for some variants its clean mesh) or
// its raw scan, faired by every variant below. Writes JSON; quality_tables.py
// builds the table.
//
// usage: diagnosis --set NAME --out FILE.json [--data DIR]
#include <smf_bench/evaluation.h>
#include <smf_bench/fair_configs.h>
#include <smf_bench/records.h>
#include <smf_bench/set_driver.h>

using namespace smf_bench;

namespace {

struct Variant
{
  Fair_config config;  // its name is the table's label
  std::vector<unsigned int> counts;
  bool on_clean;  // also fair the clean mesh (at 20 and 100 iterations): drift of the method
  bool on_raw;    // also run on raw scans
};

// Every variant but "default" runs without the flip safety, the paper as
// printed, so that they compare the method itself.
std::vector<Variant> variants()
{
  const std::vector<unsigned int> c20_100 = {20, 100};
  Fair_config defaults = package_defaults();
  defaults.name = "default";
  return {
      {defaults, {10, 20, 50, 100, 200}, true, true},
      {schedule_variant("{1,1}", 1, 1), c20_100, false, false},
      {schedule_variant("curvature only {1,0}", 1, 0), c20_100, false, false},
      {schedule_variant("irregularity only {0,1}", 0, 1), c20_100, true, true},
      {schedule_variant("{2,1}", 2, 1), {21, 99}, false, false},
      {schedule_variant("{1,2}", 1, 2), {21, 99}, false, false},
      {schedule_variant("{10,10}", 10, 10), c20_100, false, false},
      {schedule_variant("{1,1} λ=0.3", 1, 1, 0.3), {20, 50, 100}, false, false},
      {schedule_variant("{1,1} λ=0.03", 1, 1, 0.03), c20_100, false, false},
      {schedule_variant("{1,1} λu=0.1", 1, 1, 0.1, 0.1), c20_100, true, true},
      {schedule_variant("{1,1} λu=0.5", 1, 1, 0.1, 0.5), c20_100, false, false},
      {guard_variant("guard: unguarded wrapper", Guard::NONE, 0.), {20}, false, true},
      {guard_variant("guard: no-fold clamp 0.5", Guard::NO_FOLD, 0.5), {20}, false, true},
      {guard_variant("guard: step cap 0.25", Guard::CAP, 0.25), {20}, false, true},
      {guard_variant("guard: step cap 0.1", Guard::CAP, 0.1), {20}, false, true},
      {guard_variant("guard: normal component only", Guard::NORMAL, 0.), {20}, false, true},
      {safety_variant(false), c20_100, true, true},
      {safety_variant(true), c20_100, true, true},
  };
}

} // namespace

int main(int argc, char* argv[])
{
  Set_driver d(argc, argv, "diagnosis");
  if(!d.start()) return EXIT_SUCCESS;
  const Input_set& set = d.set;
  const Evaluator eval(set.mesh);
  const Mesh noisy = set.noisy();
  std::vector<Record> records;
  if(!set.raw()) records.push_back({"input", "(input itself)", "", "", 0, 0., eval(noisy), Json()});
  for(const Variant& v : variants())
  {
    if(set.raw() && !v.on_raw) continue;
    for(const bool clean : {false, true})
    {
      if(clean && (!v.on_clean || set.raw())) continue;
      for(unsigned int k : v.counts)
      {
        if(clean && k != 20 && k != 100) continue;
        const Fair_run r = v.config.run(clean ? set.mesh : noisy, k);
        records.push_back({clean ? "clean" : "fair", v.config.name, v.config.name, v.config.setting, k, r.seconds,
                           eval(r.mesh), Json()});
        records.back().extra.set("stats", to_json(r.stats));
      }
    }
  }
  d.json.set("records", to_json(records));
  d.write();
  return EXIT_SUCCESS;
}
