// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The outputs of the package's entries on a set of meshes, written as files
// whose bytes say whether two versions of the headers compute the same
// doubles: positions with 17 significant digits, every statistic, every
// visitor report. compare_outputs.sh builds this driver against two source
// trees and compares what they write. Only API that every 1.0 version of the
// package has is used.
//
// usage: fair_outputs OUT_DIR NAME=MESH.off...   (the outputs, see run_mesh())
//        fair_outputs --bench MESH.off N [low]   (N default iterations, for callgrind; low: estimates not stored)
//        fair_outputs --time MESH.off ROUNDS     (CPU time of one iteration, see time_iterations())
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Surface_mesh_fairing/detect_feature_curves.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_polyline.h>
#include <CGAL/Surface_mesh_fairing/fair_triangle_soup.h>
#include <CGAL/Surface_mesh_fairing/fairing_criteria.h>
#include <CGAL/Surface_mesh_fairing/presets.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace P = SMF::parameters;

namespace {

std::string out_dir;

std::string g17(double v)
{
  char s[40];
  std::snprintf(s, sizeof s, "%.17g", v);
  return s;
}

void write_stats(std::ostream& os, const SMF::Fairing_statistics& s)
{
  os << "iterations " << s.number_of_iterations << " stop " << int(s.stop_reason) << " last " << g17(s.last_average_move)
     << " cycle " << g17(s.last_cycle_average_move) << " theta " << g17(s.minimal_average_move) << " E "
     << g17(s.mean_edge_length) << " no_root " << s.number_of_no_admissible_root_moves << " degenerate "
     << s.number_of_degenerate_moves << " reverted " << s.number_of_reverted_moves << " shortened "
     << s.number_of_shortened_moves << " inner " << s.number_of_moving_inner_vertices << " curve "
     << s.number_of_moving_curve_vertices << " loops " << s.number_of_boundary_loops << " curves "
     << s.number_of_curves << " corners " << s.number_of_corners << " before " << g17(s.criteria_before.H_avg) << " "
     << g17(s.criteria_before.U_avg) << " " << s.criteria_before.number_of_moving_vertices << " after "
     << g17(s.criteria_after.H_avg) << " " << g17(s.criteria_after.U_avg) << " "
     << s.criteria_after.number_of_moving_vertices << "\n";
}

template <typename Points>
void write_points(const std::string& name, const Points& points, const SMF::Fairing_statistics& s)
{
  std::ofstream os(out_dir + "/" + name + ".txt");
  write_stats(os, s);
  for(const auto& p : points)
    os << g17(p.x()) << " " << g17(p.y()) << " " << g17(p.z()) << "\n";
}

void write_mesh(const std::string& name, const Mesh& m, const SMF::Fairing_statistics& s)
{
  write_points(name, m.points(), s);
}

/// Records each report; takes the positions argument of the versions that pass one.
struct Report_log
{
  std::vector<std::string> lines;
  template <typename... Positions>
  void after_iteration(const SMF::Iteration_report& r, const Positions&...)
  {
    lines.push_back(std::to_string(r.iteration) + " " + std::to_string(int(r.criterion)) + " " + g17(r.H_avg) + " " +
                    g17(r.U_avg) + " " + g17(r.average_move));
  }
};

/// Calls f(tag name, thread count, fair) for Sequential_tag and for Parallel_tag on 1 and 2 threads.
template <typename F>
void for_each_concurrency(const F& f)
{
  f("seq", 1, [](auto& m, const auto& np) { return SMF::fair_mesh(m, np); });
#ifdef CGAL_LINKED_WITH_TBB
  for(int threads : {1, 2})
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    f("par" + std::to_string(threads), threads,
      [](auto& m, const auto& np) { return SMF::fair_mesh<CGAL::Parallel_tag>(m, np); });
  }
#endif
}

/// Every preset, and the detected feature curves at the noise rates for up to 200 iterations.
void presets(const std::string& name, const Mesh& input)
{
  Mesh features_of = input;
  auto sharp = features_of.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  const SMF::Feature_curves_report found = SMF::detect_feature_curves(features_of, sharp);
  {
    std::ofstream os(out_dir + "/" + name + "_features.txt");
    os << found.feature_edges << " edges, " << found.corners << " corners\n";
    for(auto e : edges(features_of))
      if(sharp[e])
        os << std::size_t(e) << "\n";
  }
  auto run = [&](const std::string& preset, const auto& np) {
    for_each_concurrency([&](const std::string& tag, int, const auto& fair) {
      Mesh m = input;
      auto map = m.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
      for(auto e : edges(m))
        map[e] = sharp[e];
      const SMF::Fairing_statistics s =
          preset == "curves" ? fair(m, np.edge_is_constrained_map(map)) : fair(m, np);
      write_mesh(name + "_" + preset + "_" + tag, m, s);
    });
  };
  run("paper", SMF::presets::paper());
  run("noise", SMF::presets::noise());
  run("regularity", SMF::presets::regularity());
  run("accurate", SMF::presets::accurate());
  run("cad", SMF::presets::cad());
  run("curves", SMF::presets::noise().number_of_iterations(200));
}

/// The faces whose vertices all lie within a quarter of the bounding box's diagonal of the first vertex.
std::vector<Mesh::Face_index> region_of(const Mesh& m)
{
  const CGAL::Bbox_3 b = CGAL::bbox_3(m.points().begin(), m.points().end());
  const double r = 0.25 * std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                                    CGAL::square(b.zmax() - b.zmin()));
  const K::Point_3 centre = m.point(*vertices(m).begin());
  std::vector<Mesh::Face_index> region;
  for(Mesh::Face_index f : faces(m))
  {
    bool inside = true;
    for(Mesh::Vertex_index v : vertices_around_face(halfedge(f, m), m))
      inside = inside && CGAL::squared_distance(m.point(v), centre) < r * r;
    if(inside)
      region.push_back(f);
  }
  return region;
}

void regions(const std::string& name, const Mesh& input)
{
  const std::vector<Mesh::Face_index> region = region_of(input);
  for(bool border : {false, true})
    for_each_concurrency([&](const std::string& tag, int, const auto&) {
      Mesh m = input;
      const auto np = P::number_of_iterations(30).fair_region_border(border);
      const SMF::Fairing_statistics s = tag == "seq" ? SMF::fair_mesh(region, m, np)
                                                     : SMF::fair_mesh<CGAL::Parallel_if_available_tag>(region, m, np);
      write_mesh(name + "_region" + (border ? "_border_" : "_held_") + tag, m, s);
    });
}

void soups(const std::string& name, const Mesh& input)
{
  std::vector<std::array<std::size_t, 3> > triangles;
  for(Mesh::Face_index f : faces(input))
  {
    std::array<std::size_t, 3> t;
    std::size_t k = 0;
    for(Mesh::Vertex_index v : vertices_around_face(halfedge(f, input), input))
      t[k++] = std::size_t(v);
    triangles.push_back(t);
  }
  for(const char* tag : {"seq", "par"})
  {
    std::vector<K::Point_3> points(input.points().begin(), input.points().end());
    const auto np = P::number_of_iterations(20);
    const SMF::Fairing_statistics s = std::string(tag) == "seq"
                                          ? SMF::fair_triangle_soup(points, triangles, np)
                                          : SMF::fair_triangle_soup<CGAL::Parallel_if_available_tag>(points, triangles, np);
    write_points(name + "_soup_" + tag, points, s);
  }
}

/// The options beyond the presets: a visitor's reports, the criteria, a rigidity map, no safety, no stored
/// estimates, Alg. 1 as printed, a schedule, the Laplacian traits with cotangent weights.
void options(const std::string& name, const Mesh& input)
{
  {
    Mesh m = input;
    Report_log log;
    const SMF::Fairing_statistics s =
        SMF::fair_mesh(m, P::number_of_iterations(12).measure_fairing_criteria(true).visitor(std::ref(log)));
    write_mesh(name + "_visited", m, s);
    std::ofstream os(out_dir + "/" + name + "_reports.txt");
    for(const std::string& l : log.lines)
      os << l << "\n";
    const SMF::Fairing_criteria c = SMF::fairing_criteria(input), a = SMF::fairing_criteria(m);
    os << "criteria " << g17(c.H_avg) << " " << g17(c.U_avg) << " " << c.number_of_moving_vertices << " after "
       << g17(a.H_avg) << " " << g17(a.U_avg) << "\n";
  }
  auto rigidity = [&](Mesh& m) {
    auto r = m.add_property_map<Mesh::Vertex_index, double>("v:rigidity", 0.).first;
    for(Mesh::Vertex_index v : vertices(m))
      r[v] = double(std::size_t(v) % 5) / 5.;
    return r;
  };
  auto run = [&](const std::string& option, const auto& np) {
    Mesh m = input;
    write_mesh(name + "_" + option, m, SMF::fair_mesh(m, np));
  };
  Mesh rigid = input;
  write_mesh(name + "_rigidity", rigid, SMF::fair_mesh(rigid, P::vertex_rigidity_map(rigidity(rigid))));
  run("no_safety", P::use_safety_constraints(false));
  run("not_stored", P::store_curvature_estimates(false).fairing_schedule(SMF::Fairing_schedule{3, 1}));
  run("as_printed", P::preserve_curve_area(false));
  run("cotangent", P::curvature_traits(SMF::Laplacian_curvature_traits()));
  run("no_fold_angle", P::move_filter(SMF::Fold_move_filter(0.)));
}

void run_mesh(const std::string& name, const std::string& path)
{
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(path, m) || !CGAL::is_triangle_mesh(m))
  {
    std::cerr << "cannot read " << path << "\n";
    std::exit(EXIT_FAILURE);
  }
  presets(name, m);
  regions(name, m);
  soups(name, m);
  options(name, m);
}

/// A noisy closed and a noisy open polyline.
void polylines()
{
  for(bool closed : {true, false})
  {
    std::vector<K::Point_3> p;
    const std::size_t n = 200;
    for(std::size_t i = 0; i < n; ++i)
    {
      const double a = 6.283185307179586 * double(i) / double(n), e = 0.03 * std::sin(37. * a);
      p.push_back(K::Point_3((1. + e) * std::cos(a), (1. + e) * std::sin(a), 0.1 * std::cos(11. * a)));
    }
    if(closed)
      p.push_back(p.front());
    const SMF::Fairing_statistics s = SMF::fair_polyline(p, P::number_of_iterations(40));
    write_points(closed ? "polyline_closed" : "polyline_open", p, s);
  }
}

double cpu_seconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

/// The CPU time of one iteration of fair_mesh() with the schedule `schedule`, in ns per vertex: per round,
/// (T(1 + K iterations) - T(1 iteration)) / K on fresh copies, so that the extraction and write-back cancel;
/// the median of `rounds` rounds.
double time_iterations(const Mesh& input, const SMF::Fairing_schedule& schedule, unsigned rounds)
{
  const unsigned K = 10;
  auto run = [&](unsigned k) {
    Mesh m = input;
    const double t0 = cpu_seconds();
    SMF::fair_mesh(m, P::number_of_iterations(k).fairing_schedule(schedule).minimal_average_move(0.));
    return cpu_seconds() - t0;
  };
  run(1 + K);  // the first touch of fresh pages
  std::vector<double> per_iteration;
  for(unsigned r = 0; r < rounds; ++r)
  {
    const double a = r % 2 == 0 ? run(1) : run(1 + K), b = r % 2 == 0 ? run(1 + K) : run(1);
    per_iteration.push_back((r % 2 == 0 ? b - a : a - b) / K);
  }
  std::sort(per_iteration.begin(), per_iteration.end());
  return 1e9 * per_iteration[per_iteration.size() / 2] / double(num_vertices(input));
}

} // namespace

int main(int argc, char* argv[])
{
  if(argc == 4 && std::string(argv[1]) == "--time")
  {
    Mesh m;
    if(!CGAL::IO::read_polygon_mesh(argv[2], m))
      return EXIT_FAILURE;
    const unsigned rounds = unsigned(std::stoul(argv[3]));
    std::printf("curvature %.2f irregularity %.2f default %.2f ns/V\n", time_iterations(m, {1, 0}, rounds),
                time_iterations(m, {0, 1}, rounds), time_iterations(m, {1, 1}, rounds));
    return EXIT_SUCCESS;
  }
  if((argc == 4 || argc == 5) && std::string(argv[1]) == "--bench")
  {
    Mesh m;
    if(!CGAL::IO::read_polygon_mesh(argv[2], m))
      return EXIT_FAILURE;
    const SMF::Fairing_statistics s = SMF::fair_mesh(
        m, P::number_of_iterations(std::stoul(argv[3])).minimal_average_move(0.).store_curvature_estimates(argc == 4));
    return s.number_of_iterations == std::stoul(argv[3]) ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  if(argc < 3)
  {
    std::cerr << "usage: fair_outputs OUT_DIR NAME=MESH.off... | fair_outputs --bench MESH.off N\n";
    return EXIT_FAILURE;
  }
  out_dir = argv[1];
  for(int i = 2; i < argc; ++i)
  {
    const std::string a = argv[i];
    const std::size_t eq = a.find('=');
    run_mesh(a.substr(0, eq), a.substr(eq + 1));
  }
  polylines();
  return EXIT_SUCCESS;
}
