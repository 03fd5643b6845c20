// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one-time cost of fair_mesh() (issue 11: <= 2 curvature iterations),
// phase by phase as fair_mesh() runs them: the input checks, the rest of the
// extraction, the Morton renumbering with the engine's allocation, the
// first iteration's extra cost, the write-back;
// in sequential CPU ns per vertex (the fastest of --reps) and in curvature
// iterations ({1,0}, safety on) timed in the same process. Internal API: it
// only builds against the headers it measures.
//
// usage: one_time_cost --mesh SPEC [--reps N] [--out FILE.json] [--data DIR]

#include <smf_bench/args.h>
#include <smf_bench/json.h>
#include <smf_bench/mesh_io.h>
#include <smf_bench/timing.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <limits>
#include <stdexcept>

using namespace smf_bench;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace SI = CGAL::Surface_mesh_fairing::internal;

namespace {

struct Phases
{
  double check = 0., read = 0., engine = 0., iterations = 0., write_back = 0.;
};

// One call of fair_mesh() with k curvature iterations, phase by phase, CPU ms.
Phases call(const Mesh& original, unsigned k)
{
  Mesh mesh = original;
  const auto np = SMF::parameters::number_of_iterations(k)
                      .fairing_schedule(SMF::Fairing_schedule{1, 0})
                      .minimal_average_move(0.)
                      .minimal_move_decrease(0.);
  Phases p;
  const Stamp t0 = Stamp::now();
  if(!SI::is_consistent_face_graph(mesh) || !CGAL::is_triangle_mesh(mesh))
    throw std::runtime_error("invalid input");
  const Stamp t1 = Stamp::now();
  p.check = t1.cpu - t0.cpu;
  std::vector<Mesh::Vertex_index> vertex_of;
  SI::Ring_complex rc = SI::read_face_graph(faces(mesh), mesh, np, vertex_of);
  const Stamp t2 = Stamp::now();
  p.read = t2.cpu - t1.cpu - p.check;  // read_face_graph() checks again
  Stamp t5, t6;
  SI::with_engine<CGAL::Sequential_tag>(rc, np, [&](auto& e) {
    t5 = Stamp::now();
    e.run();
    t6 = Stamp::now();
    return 0;
  });
  const Stamp t7 = Stamp::now();
  p.engine = t5.cpu - t2.cpu;  // with_engine() renumbers, then allocates
  p.iterations = t6.cpu - t5.cpu;
  SI::write_back(rc, vertex_of, mesh, np);
  p.write_back = Stamp::now().cpu - t7.cpu;
  return p;
}

Phases fastest(const Mesh& mesh, unsigned k, unsigned reps)
{
  Phases best;
  const double inf = std::numeric_limits<double>::max();
  best = {inf, inf, inf, inf, inf};
  for(unsigned r = 0; r < reps; ++r)
  {
    const Phases p = call(mesh, k);
    best.check = std::min(best.check, p.check);
    best.read = std::min(best.read, p.read);
    best.engine = std::min(best.engine, p.engine);
    best.iterations = std::min(best.iterations, p.iterations);
    best.write_back = std::min(best.write_back, p.write_back);
  }
  return best;
}

} // namespace

int main(int argc, char* argv[])
{
  Args args(argc, argv, "one_time_cost --mesh SPEC [--reps N] [--out FILE.json] [--data DIR]", {});
  const std::string spec = args.get("--mesh"), out = args.get("--out", "");
  const unsigned reps = unsigned(args.get_unsigned("--reps", 5));
  const std::string data = args.get("--data", SMF_DEFAULT_MESH_DIR);
  args.done();
  Mesh mesh = mesh_from_spec_or_exit(spec, data);
  const double ns_per_v = 1e6 / double(num_vertices(mesh));
  call(mesh, 1);  // warm-up
  const unsigned K = 8;
  const Phases one = fastest(mesh, 1, reps), many = fastest(mesh, 1 + K, reps);
  const double iteration = (many.iterations - one.iterations) / K;
  const double first = one.iterations - iteration;  // what the first iteration costs beyond the others
  const struct { const char* name; double ms; } rows[] = {
      {"input checks", one.check}, {"extraction (rest)", one.read},
      {"Morton renumbering, engine allocation", one.engine}, {"first iteration beyond the others", first},
      {"write-back", one.write_back}};
  Json j;
  j.set("mesh", spec).set("vertices", num_vertices(mesh)).set("curvature_iteration_ns_per_V", iteration * ns_per_v);
  std::cout << spec << ": curvature iteration " << std::fixed << std::setprecision(1) << iteration * ns_per_v
            << " ns/V\n\n| phase | ns/V | curvature iterations |\n|---|--:|--:|\n";
  double total = 0.;
  for(const auto& r : rows)
  {
    std::cout << "| " << r.name << " | " << r.ms * ns_per_v << " | " << std::setprecision(2) << r.ms / iteration
              << " |\n" << std::setprecision(1);
    j.set(r.name, r.ms * ns_per_v);
    total += r.ms;
  }
  std::cout << "| one-time cost | " << total * ns_per_v << " | " << std::setprecision(2) << total / iteration << " |\n";
  j.set("one_time_ns_per_V", total * ns_per_v).set("one_time_in_iterations", total / iteration);
  if(!out.empty())
    j.write(out);
  return EXIT_SUCCESS;
}
