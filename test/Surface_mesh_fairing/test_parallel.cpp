// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The parallel sweeps give bit-identical results to the sequential path, for
// any number of threads, and so does estimating the curvature again in step 4
// (store_curvature_estimates(false)) in either path; detect_feature_curves()
// marks the same edges in both paths.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/detect_feature_curves.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <tbb/task_arena.h>

#include <algorithm>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace P = SMF::parameters;

template <typename Tag>
std::pair<std::vector<Point>, SMF::Fairing_statistics> fair(Mesh m, int threads, bool store = true)
{
  struct Record : SMF::Fairing_visitor_base
  {
    std::vector<double> values;
    void after_iteration(const SMF::Iteration_report& r, const SMF::Vertex_positions&)
    {
      values.insert(values.end(), {r.H_avg, r.U_avg, r.average_move});
    }
  } record;
  SMF::Fairing_statistics s;
  tbb::task_arena arena(threads);
  arena.execute([&] { s = SMF::fair_mesh<Tag>(
        m, P::number_of_iterations(12).visitor(std::ref(record)).store_curvature_estimates(store)); });
  std::vector<Point> p = positions(m);
  for(double v : record.values)
    p.push_back(Point(v, 0., 0.));  // the reports must agree too
  return {p, s};
}

void check_identical(const Mesh& m)
{
  const auto sequential = fair<CGAL::Sequential_tag>(m, 1);
  auto check = [&](const std::pair<std::vector<Point>, SMF::Fairing_statistics>& other) {
    SMF_CHECK(other.first == sequential.first);  // exact equality of every coordinate
    SMF_CHECK(other.second.number_of_degenerate_moves == sequential.second.number_of_degenerate_moves);
    SMF_CHECK(other.second.number_of_no_admissible_root_moves ==
              sequential.second.number_of_no_admissible_root_moves);
  };
  for(int threads : {1, 2, 3, 8})
  {
    check(fair<CGAL::Parallel_tag>(m, threads));
    check(fair<CGAL::Parallel_tag>(m, threads, false));
  }
  check(fair<CGAL::Sequential_tag>(m, 1, false));
  SMF_CHECK(sequential.first.size() > num_vertices(m));
}

void closed_mesh()
{
  Mesh m = make_sphere(5, 1.);  // 10k vertices: several blocks of the sweeps
  add_noise(m, 0.2 * mean_edge_length(m), 8);
  check_identical(m);
}

void open_mesh()
{
  Mesh m = make_patch(120, [](double x, double y) { return 0.3 * x * y; });
  add_noise(m, 0.2 * mean_edge_length(m), 9);
  check_identical(m);
}

// The flags detect_feature_curves() writes on `m` with `threads` threads.
template <typename Tag, typename NamedParameters>
std::vector<bool> detected(Mesh m, int threads, const NamedParameters& np)
{
  auto found = m.add_property_map<Mesh::Edge_index, bool>("e:found", false).first;
  tbb::task_arena arena(threads);
  arena.execute([&] { SMF::detect_feature_curves<Tag>(m, found, np); });
  std::vector<bool> flags;
  for(auto e : edges(m))
    flags.push_back(found[e]);
  return flags;
}

void feature_curves()
{
  Mesh m = make_cube(24);  // 7k faces: several blocks of the filter's sweeps
  add_noise(m, 0.3 * mean_edge_length(m), 7);
  for(double decrease : {0.1, 0.})  // with and without the support test's fairings
  {
    const auto np = P::minimal_residual_decrease(decrease);
    const std::vector<bool> sequential = detected<CGAL::Sequential_tag>(m, 1, np);
    SMF_CHECK(std::count(sequential.begin(), sequential.end(), true) > 100);  // the cube's edges
    for(int threads : {1, 2, 3, 8})
      SMF_CHECK(detected<CGAL::Parallel_tag>(m, threads, np) == sequential);
  }
}

int main()
{
  return run_tests({{"closed mesh: 1, 2, 3, 8 threads, estimates stored or not = sequential", closed_mesh},
                    {"open mesh: 1, 2, 3, 8 threads, estimates stored or not = sequential", open_mesh},
                    {"detect_feature_curves(): 1, 2, 3, 8 threads = sequential", feature_curves}});
}
