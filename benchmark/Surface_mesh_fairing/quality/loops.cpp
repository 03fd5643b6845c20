// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Boundary loops keep their size: fair_mesh() with and without
// preserve_curve_area on the raw range scan bun000 and the noisy open bunny,
// each hole a user sees against its reference (smf_bench/loops.h); the
// introduction it prints says how. Prints results/loops.md.
//
// usage: loops [--data DIR]
#include <smf_bench/loops.h>
#include <smf_bench/markdown.h>
#include <smf_bench/mesh_io.h>
#include <smf_bench/snapshots.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/presets.h>

#include <algorithm>

using namespace smf_bench;

namespace {

struct Bucket
{
  const char* label;
  std::size_t lo, hi;
};
const Bucket buckets[] = {{"3", 3, 3}, {"4–7", 4, 7}, {"8–19", 8, 19}, {"≥ 20", 20, std::size_t(-1)}};

void rows(const std::string& mesh, const std::string& method, unsigned int k, const std::vector<Loop_quality>& q)
{
  for(const Bucket& b : buckets)
  {
    std::size_t n = 0, degenerate = 0;
    double area = 0., radius = 0., area_min = HUGE_VAL, radius_min = HUGE_VAL;
    for(const Loop_quality& l : q)
      if(l.vertices >= b.lo && l.vertices <= b.hi)
      {
        ++n, degenerate += l.degenerate_created;
        area += l.area_ratio, radius += l.radius_ratio;
        area_min = std::min(area_min, l.area_ratio), radius_min = std::min(radius_min, l.radius_ratio);
      }
    if(n > 0)
      md_row({mesh, method, std::to_string(k), b.label, std::to_string(n), fixed(area / n, 3), fixed(area_min, 3),
              fixed(radius / n, 3), fixed(radius_min, 3), std::to_string(degenerate)});
  }
}

// "N loops, k below 0.9 of their enclosed area, smallest r".
std::string below(const std::vector<Loop_quality>& q)
{
  std::size_t k = 0;
  double smallest = HUGE_VAL;
  for(const Loop_quality& l : q) k += l.area_ratio < 0.9, smallest = std::min(smallest, l.area_ratio);
  return std::to_string(q.size()) + " loops, " + std::to_string(k) + " below 0.9 of their enclosed area, "
         "smallest " + fixed(smallest, 3);
}

std::vector<std::string> notes;

// The loops of `input` after `counts` iterations, against `reference`.
void fair_loops(const std::string& mesh, const Mesh& reference, const Mesh& input,
                const std::vector<unsigned int>& counts, bool preserve)
{
  const std::vector<Mesh> out = fair_at_counts(input, counts, [preserve](Mesh& m, unsigned int k, auto& v) {
    return SMF::fair_mesh(
        m, SMF::presets::paper().preserve_curve_area(preserve).number_of_iterations(k).visitor(std::ref(v)));
  });
  const std::string method = preserve ? "default" : "preserve_curve_area(false)";
  for(std::size_t i = 0; i < counts.size(); ++i)
  {
    const std::vector<Loop_quality> q = loop_quality(reference, out[i], boundary_loops(reference, true));
    rows(mesh, method, counts[i], q);
    if(counts[i] == 20)
      notes.push_back(mesh + ", " + method + ", 20 iterations: traced holes " + below(q) +
                      "; border cycles of the halfedge structure " +
                      below(loop_quality(reference, out[i], boundary_loops(reference, false))) + ".");
  }
}

} // namespace

int main(int argc, char* argv[])
{
  CLI::App app("Boundary loops keep their size");
  std::string data = SMF_DEFAULT_MESH_DIR;
  app.add_option("--data", data);
  CLI11_PARSE(app, argc, argv);
  std::cout << "# Boundary loops keep their size\n\n"
               "Driver `loops`, metrics `smf_bench/loops.h`. fair_mesh() at the paper's parameters, with "
               "`preserve_curve_area` (the default) and without. Each hole a user sees (traced by turning around "
               "each vertex through the faces, as fair_mesh() fairs them where holes touch) against the same "
               "vertices of the reference: enclosed vector area |½ Σ (p_i − c) × "
               "(p_{i+1} − c)| and mean radius (mean distance to the centroid c), ratios; *degenerate*: triangles "
               "at a loop of the bucket with an area below 1e-12 E² or a minimum angle below 1° that were not so "
               "in the reference. `rangescan`: the raw range scan bun000 (reference: the input); `open_bunny`: the "
               "open Stanford bunny bun_zipper, σ = 0.2 E (reference: the clean bunny).\n\n";
  md_header({"mesh", "method", "iterations", "loop size (vertices)", "loops", "area mean", "area min", "radius mean",
             "radius min", "degenerate created"});
  Mesh scan, bunny;
  if(read_triangle_mesh(data_mesh(data, "bunny_rangescan_bun000.off"), scan))
    for(bool preserve : {true, false}) fair_loops("rangescan", scan, scan, {1, 5, 20}, preserve);
  else
    std::cerr << "bunny_rangescan_bun000.off not found in " << data << "\n";
  if(read_triangle_mesh(data_mesh(data, "bunny_stanford_bun_zipper.off"), bunny))
  {
    Mesh noisy = bunny;
    smf_test::add_noise(noisy, 0.2 * smf_test::mean_edge_length(bunny), 10u);
    rows("open_bunny", "noisy input", 0, loop_quality(bunny, noisy, boundary_loops(bunny, true)));
    for(bool preserve : {true, false}) fair_loops("open_bunny", bunny, noisy, {20}, preserve);
  }
  else
    std::cerr << "bunny_stanford_bun_zipper.off not found in " << data << "\n";
  std::cout << "\n";
  for(const std::string& n : notes) std::cout << "- " << n << "\n";
  return EXIT_SUCCESS;
}
