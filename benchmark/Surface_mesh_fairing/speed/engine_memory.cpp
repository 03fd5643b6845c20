// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Where the extra heap of fair_mesh() goes (issue 11, <= 150 B/V): the
// bytes per vertex of every array of the Ring_complex, what the engine
// allocates on top of it, and the peak of each phase of a call (extraction,
// renumbering, engine, write-back), as fair_mesh() runs them. Uses the
// internal API, so it only builds against the headers it measures.
//
// usage: engine_memory --mesh SPEC [--out FILE.json] [--data DIR]

#include <smf_bench/args.h>
#include <smf_bench/heap.h>
#include <smf_bench/json.h>
#include <smf_bench/mesh_io.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <iostream>

using namespace smf_bench;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace SI = CGAL::Surface_mesh_fairing::internal;

namespace {

template <typename T>
double bytes(const std::vector<T>& a)
{
  return double(a.capacity() * sizeof(T));
}

// Live and peak bytes of the heap window since `start`, per vertex.
struct Phase
{
  double live, peak;
};

Phase phase(double nv)
{
  return {double(heap::live.load()) / nv, double(heap::peak.load()) / nv};
}

} // namespace

int main(int argc, char* argv[])
{
  Args args(argc, argv, "engine_memory --mesh SPEC [--out FILE.json] [--data DIR]", {});
  const std::string spec = args.get("--mesh"), out = args.get("--out", "");
  const std::string data = args.get("--data", SMF_DEFAULT_MESH_DIR);
  args.done();
  Mesh mesh = mesh_from_spec_or_exit(spec, data);
  const double nv = double(num_vertices(mesh));
  const auto np = SMF::parameters::number_of_iterations(2).minimal_average_move(0.);

  // fair_mesh(), phase by phase.
  heap::start_window();
  std::vector<Mesh::Vertex_index> vertex_of;
  SI::Ring_complex rc = SI::read_face_graph(faces(mesh), mesh, np, vertex_of);
  const Phase extraction = phase(nv);
  double total_peak = extraction.peak;
  heap::peak.store(heap::live.load());
  Phase engine{}, run{};
  SI::with_engine<CGAL::Sequential_tag>(rc, np, [&](auto& e) {
    engine = phase(nv);  // the peak: of renumbering and the engine's allocation
    heap::peak.store(heap::live.load());
    e.run();
    run = phase(nv);
    return 0;
  });
  heap::peak.store(heap::live.load());
  SI::write_back(rc, vertex_of, mesh, np);
  const Phase write_back = phase(nv);
  heap::stop_window();
  total_peak = std::max({total_peak, engine.peak, run.peak, write_back.peak});
  const double units = nv * (sizeof(std::uint8_t) + sizeof(SI::Ring_complex::Index));  // moved flags, numbering

  const struct { const char* name; double b; } arrays[] = {
      {"x", bytes(rc.x)}, {"ring_begin", bytes(rc.ring_begin)}, {"ring", bytes(rc.ring)},
      {"has_ring", bytes(rc.has_ring)}, {"on_surface", bytes(rc.on_surface)},
      {"surface_moving", bytes(rc.surface_moving)}, {"surface_neighbours", bytes(rc.surface_neighbours)},
      {"curves (slots)", bytes(rc.curve_begin) + bytes(rc.slot_vertex) + bytes(rc.slot_prev) + bytes(rc.slot_next) +
                             bytes(rc.slot_is_end) + bytes(rc.slot_moving) + bytes(rc.slot_estimated)},
      {"triangles", bytes(rc.triangles)}, {"units (moved flags, numbering)", units},
      {"vertex_of (fair_mesh)", bytes(vertex_of)}};
  Json j;
  j.set("mesh", spec).set("vertices", std::size_t(nv));
  std::cout << spec << ", " << std::size_t(nv) << " vertices; bytes per vertex\n\n| array | B/V |\n|---|--:|\n";
  double sum = 0.;
  for(const auto& a : arrays)
  {
    std::cout << "| " << a.name << " | " << std::fixed << std::setprecision(1) << a.b / nv << " |\n";
    j.set(std::string("rc_") + a.name, a.b / nv);
    sum += a.b / nv;
  }
  std::cout << "| Ring_complex + vertex_of | " << sum << " |\n"
            << "| engine (live with it minus the above) | " << engine.live - sum << " |\n\n"
            << "| phase | live after | peak in it |\n|---|--:|--:|\n"
            << "| extraction | " << extraction.live << " | " << extraction.peak << " |\n"
            << "| renumbering + engine allocation | " << engine.live << " | " << engine.peak << " |\n"
            << "| iterations | " << run.live << " | " << run.peak << " |\n"
            << "| write-back | " << write_back.live << " | " << write_back.peak << " |\n"
            << "| whole call | | " << total_peak << " |\n";
  j.set("live_after_extraction", extraction.live).set("peak_extraction", extraction.peak);
  j.set("live_with_engine", engine.live).set("peak_renumber_and_engine", engine.peak);
  j.set("peak_iterations", run.peak).set("peak_write_back", write_back.peak).set("peak", total_peak);
  if(!out.empty())
    j.write(out);
  return EXIT_SUCCESS;
}
