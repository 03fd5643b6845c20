// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Boundary loops keep their size (issue 10 item 4): fair_mesh() at the
// package defaults, with preserve_curve_area (the default) and without it,
// each boundary loop compared with its reference by smf_bench/loops.h:
//  rangescan  the raw range scan bun000 (the input is the reference),
//             after 1, 5 and 20 iterations;
//  open_bunny the open Stanford bunny (bun_zipper) with noise sigma = 0.2 E
//             (seed 10) against the clean bunny, after 20 iterations; the
//             noisy input itself too, for what the noise did.
// Writes JSON; loops_features_tables.py builds results/loops.md.
//
// usage: loops --out FILE.json [--data DIR]
#include <smf_bench/args.h>
#include <smf_bench/fair_configs.h>
#include <smf_bench/json.h>
#include <smf_bench/loops.h>
#include <smf_bench/mesh_io.h>
#include <smf_bench/snapshots.h>

#include <iostream>

using namespace smf_bench;

namespace {

Json to_json(const Loops_quality& q)
{
  std::vector<Json> loops;
  for(const Loop_quality& l : q.loops)
    loops.push_back(Json()
                        .set("vertices", l.vertices)
                        .set("area_ratio", l.area_ratio)
                        .set("radius_ratio", l.radius_ratio)
                        .set("degenerate_created", l.degenerate_created));
  std::vector<Json> created;
  for(const auto& c : q.created)
    created.push_back(Json()
                          .set("min_angle_before", c[0])
                          .set("area_before", c[1])
                          .set("min_angle_after", c[2])
                          .set("area_after", c[3]));
  return Json().set("degenerate_created", q.degenerate_created).set("created", created).set("loops", loops);
}

// The loops of `input` after `counts` iterations, against `reference`.
std::vector<Json> fair_loops(const std::string& mesh, const Mesh& reference, const Mesh& input,
                             const std::vector<unsigned int>& counts, bool preserve)
{
  const std::vector<Mesh> out = fair_at_counts(input, counts, [preserve](Mesh& m, unsigned int k, auto& v) {
    return SMF::fair_mesh(m, paper_parameters().preserve_curve_area(preserve).number_of_iterations(k).visitor(std::ref(v)));
  });
  const Flat_mesh ref = flatten(reference);
  const std::vector<Loop> loops = border_cycles(reference);
  std::vector<Json> records;
  for(std::size_t i = 0; i < counts.size(); ++i)
  {
    const Loops_quality q = loop_quality(ref, with_positions(ref, smf_test::positions(out[i])), loops);
    records.push_back(to_json(q)
                          .set("mesh", mesh)
                          .set("method", preserve ? "default" : "preserve_curve_area(false)")
                          .set("iterations", counts[i]));
    std::cout << "  " << mesh << (preserve ? " default " : " preserve_curve_area(false) ") << counts[i]
              << " it.: " << q.loops.size() << " loops, " << q.degenerate_created << " degenerate created"
              << std::endl;
  }
  return records;
}

} // namespace

int main(int argc, char* argv[])
{
  Args args(argc, argv, "loops --out FILE.json [--data DIR]");
  const std::string out = args.get("--out"), data = args.get("--data", SMF_DEFAULT_MESH_DIR);
  args.done();
  Json json;
  json.set("driver", "loops");
  std::vector<Json> records;

  Mesh scan, bunny;
  if(read_triangle_mesh(data_mesh(data, "bunny_rangescan_bun000.off"), scan))
    for(bool preserve : {true, false})
      for(Json& r : fair_loops("rangescan", scan, scan, {1, 5, 20}, preserve)) records.push_back(r);
  else
    json.set("rangescan_missing", data + "/bunny_rangescan_bun000.off");

  if(read_triangle_mesh(data_mesh(data, "bunny_stanford_bun_zipper.off"), bunny))
  {
    Mesh noisy = bunny;
    smf_test::add_noise(noisy, 0.2 * smf_test::mean_edge_length(bunny), 10u);
    const Flat_mesh ref = flatten(bunny);
    records.push_back(to_json(loop_quality(ref, flatten(noisy), border_cycles(bunny)))
                          .set("mesh", "open_bunny")
                          .set("method", "noisy input")
                          .set("iterations", 0));
    for(bool preserve : {true, false})
      for(Json& r : fair_loops("open_bunny", bunny, noisy, {20}, preserve)) records.push_back(r);
  }
  else
    json.set("open_bunny_missing", data + "/bunny_stanford_bun_zipper.off");

  json.set("records", records).write(out);
  return EXIT_SUCCESS;
}
