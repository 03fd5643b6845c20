// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Does the stop stop well (issue 10 item 5)? For the denoising sets bunny,
// horse and open_scan of sets.h (and bunny at sigma = 0.5 E), at the package
// defaults and with presets::noise(), 400 iterations allowed:
//  - the run with the stop rule (step 10 and minimal_move_decrease): where it
//    stops, why, and the mean distance to the clean surface there;
//  - the same run with minimal_move_decrease(0), all 400 iterations, the mean
//    distance evaluated after every iteration: its smallest value and where.
// The stop rule does not change the moves, so both runs agree up to the stop.
// The raw scans (no reference) give their stop iteration only.
// Writes JSON; stopping_tables.py builds results/stopping.md.
//
// usage: stopping --out FILE.json [--data DIR]
#include <smf_bench/args.h>
#include <smf_bench/fair_configs.h>
#include <smf_bench/json.h>
#include <smf_bench/metrics.h>
#include <smf_bench/sets.h>

#include <CGAL/Surface_mesh_fairing/Fairing_visitor_base.h>

#include <iostream>

using namespace smf_bench;

namespace {

constexpr unsigned int allowed = 400;

/// The mean distance to the clean surface after every iteration (/ E_ref).
class Distance_visitor : public SMF::Fairing_visitor_base
{
public:
  explicit Distance_visitor(const Reference& ref) : ref_(ref) {}

  void after_iteration(const SMF::Iteration_report& r)
  {
    q_.resize(r.number_of_positions());
    for(std::size_t i = 0; i < q_.size(); ++i)
    {
      const SMF::Vector_3d x = r.position(i);
      q_[i] = Point(x[0], x[1], x[2]);
    }
    distances.push_back(ref_.mean_distance(q_));
  }

  std::vector<double> distances;  // [k - 1]: after iteration k

private:
  const Reference& ref_;
  std::vector<Point> q_;
};

const char* reason_name(SMF::Stop_reason r)
{
  return r == SMF::Stop_reason::CONVERGED              ? "converged"
         : r == SMF::Stop_reason::MINIMAL_AVERAGE_MOVE ? "minimal average move"
                                                       : "maximum number of iterations";
}

/// The stop of `np` on `input`: iterations, reason, and (with `ref`) the distance there.
template <typename NP>
Json stop_of(const NP& np, const smf_test::Mesh& input, const Reference* ref)
{
  smf_test::Mesh m = input;
  const SMF::Fairing_statistics s = SMF::fair_mesh(m, np.number_of_iterations(allowed));
  Json j;
  j.set("stop_iteration", s.number_of_iterations).set("stop_reason", reason_name(s.stop_reason));
  if(ref) j.set("distance_at_stop", ref->mean_distance(flatten(m).p));
  return j;
}

template <typename NP>
Json study(const Input_set& set, const std::string& label, double sigma, const std::string& config, const NP& np)
{
  Input_set s = set;
  s.sigma = sigma;
  const smf_test::Mesh noisy = s.noisy();
  const Reference ref(flatten(set.mesh));
  Json j = stop_of(np, noisy, &ref);
  Distance_visitor v(ref);
  smf_test::Mesh m = noisy;
  SMF::fair_mesh(m, np.number_of_iterations(allowed).minimal_move_decrease(0.).visitor(std::ref(v)));
  const auto best = std::min_element(v.distances.begin(), v.distances.end());
  const std::size_t best_k = std::size_t(best - v.distances.begin()) + 1;
  j.set("set", set.name).set("mesh", label).set("sigma", sigma).set("config", config).set("seed", s.seed);
  j.set("input_distance", ref.mean_distance(flatten(noisy).p));
  j.set("best_distance", *best).set("best_iteration", best_k);
  std::cout << "  " << j.str() << std::endl;
  return j.set("distances", v.distances);
}

/// Whether the mesh of `set` is there (else `missing` notes why).
bool found(const Input_set& set, std::vector<Json>& missing)
{
  if(!set.missing.empty()) missing.push_back(Json().set("set", set.name).set("missing", set.missing));
  return set.missing.empty();
}

std::vector<Json> denoising_records(const std::string& data, std::vector<Json>& missing)
{
  const std::vector<std::pair<std::string, std::string>> sets = {
      {"bunny", "bunny00"}, {"horse", "horse"}, {"open_scan", "julius"}};
  std::vector<Json> records;
  for(const auto& [name, label] : sets)
  {
    const Input_set set = make_set(name, data);
    if(!found(set, missing)) continue;
    records.push_back(study(set, label, set.sigma, "defaults", paper_parameters()));
    records.push_back(study(set, label, set.sigma, "presets::noise()", SMF::presets::noise()));
    if(name == "bunny") records.push_back(study(set, label, 0.5, "defaults", paper_parameters()));
  }
  return records;
}

std::vector<Json> raw_scan_records(const std::string& data, std::vector<Json>& missing)
{
  std::vector<Json> records;
  for(const std::string& name : set_names())
  {
    const Input_set set = make_set(name, data);
    if(!set.raw() || !found(set, missing)) continue;
    records.push_back(
        stop_of(paper_parameters(), set.mesh, nullptr).set("set", name).set("vertices", num_vertices(set.mesh)));
    std::cout << "  raw " << name << ": " << records.back().str() << std::endl;
  }
  return records;
}

} // namespace

int main(int argc, char* argv[])
{
  Args args(argc, argv, "stopping --out FILE.json [--data DIR]");
  const std::string out = args.get("--out"), data = args.get("--data", SMF_DEFAULT_MESH_DIR);
  args.done();
  std::vector<Json> missing;
  const std::vector<Json> records = denoising_records(data, missing), raw = raw_scan_records(data, missing);
  Json()
      .set("driver", "stopping")
      .set("allowed_iterations", allowed)
      .set("records", records)
      .set("raw_scans", raw)
      .set("missing", missing)
      .write(out);
  return EXIT_SUCCESS;
}
