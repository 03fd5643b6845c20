// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Cost of the flip safety (use_safety_constraints, on by default): fair_mesh()
// with and without it on the same noisy input, in the same process: the
// minimum over the repetitions of the wall time of a whole call, and the
// moves the safety shortened and undid. Writes JSON; speed_tables.py builds
// the table.
//
// usage: safety_cost --out FILE.json [--iterations K] [--repetitions R] [--data DIR] MESH SIGMA [MESH SIGMA ...]
//   MESH: a mesh spec of mesh_io.h (cgal:bunny00, data:NAME, a file); SIGMA: the
//   noise / mean edge length (0: the mesh as read), seed 7.
#include <smf_bench/args.h>
#include <smf_bench/fair_configs.h>
#include <smf_bench/json.h>
#include <smf_bench/mesh_io.h>

#include <algorithm>
#include <iostream>

using namespace smf_bench;

namespace {

// The fastest of `repetitions` calls, and the statistics of the last.
Fair_run fastest(const Fair_config& c, const Mesh& input, unsigned int k, unsigned int repetitions)
{
  Fair_run best = c.run(input, k);
  for(unsigned int r = 1; r < repetitions; ++r)
  {
    Fair_run next = c.run(input, k);
    next.seconds = std::min(next.seconds, best.seconds);
    best = std::move(next);
  }
  return best;
}

} // namespace

int main(int argc, char* argv[])
{
  Args args(argc, argv,
            "safety_cost --out FILE.json [--iterations K] [--repetitions R] [--data DIR] MESH SIGMA [MESH SIGMA ...]");
  const std::string out = args.get("--out"), data = args.get("--data", SMF_DEFAULT_MESH_DIR);
  const unsigned int k = unsigned(args.get_unsigned("--iterations", 20));
  const unsigned int repetitions = unsigned(args.get_unsigned("--repetitions", 15));
  args.done();
  const std::vector<std::string>& inputs = args.positional();
  if(inputs.empty() || inputs.size() % 2 != 0) args.fail(2, "give MESH SIGMA pairs");
  std::vector<Json> rows;
  for(std::size_t i = 0; i < inputs.size(); i += 2)
  {
    Mesh m;
    const double sigma = std::stod(inputs[i + 1]);
    if(mesh_from_spec(inputs[i], data, m).empty())
    {
      std::cerr << "cannot read a triangle mesh from " << inputs[i] << "\n";
      return EXIT_FAILURE;
    }
    if(sigma > 0.) smf_test::add_noise(m, sigma * smf_test::mean_edge_length(m), 7);
    const Fair_run off = fastest(without_safety(), m, k, repetitions);
    const Fair_run on = fastest(package_defaults(), m, k, repetitions);
    std::cout << inputs[i] << " σ " << sigma << ": " << on.seconds / off.seconds << std::endl;
    rows.push_back(Json()
                       .set("mesh", inputs[i])
                       .set("sigma", sigma)
                       .set("iterations", k)
                       .set("repetitions", repetitions)
                       .set("without_ms", 1e3 * off.seconds)
                       .set("with_ms", 1e3 * on.seconds)
                       .set("shortened", on.stats.number_of_shortened_moves)
                       .set("undone", on.stats.number_of_reverted_moves));
  }
  Json().set("driver", "safety_cost").set("rows", rows).write(out);
  return EXIT_SUCCESS;
}
