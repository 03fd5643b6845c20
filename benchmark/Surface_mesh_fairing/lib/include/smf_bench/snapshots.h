// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The meshes after several iteration counts from one fair_mesh() run: a
// visitor copies the positions of Iteration_report at each count, so a grid
// of counts costs the largest count once. A count after the run stopped
// (step 10) gets the final mesh, as number_of_iterations(count) would.
#ifndef SMF_BENCH_SNAPSHOTS_H
#define SMF_BENCH_SNAPSHOTS_H

#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/Fairing_visitor_base.h>

#include <functional>
#include <vector>

namespace smf_bench {

namespace SMF = CGAL::Surface_mesh_fairing;

/// Copies of the mesh at the iteration counts `counts` (ascending).
class Snapshot_visitor : public SMF::Fairing_visitor_base
{
public:
  Snapshot_visitor(const smf_test::Mesh& input, const std::vector<unsigned int>& counts) : input_(input), counts_(counts) {}

  void after_iteration(const SMF::Iteration_report& r, const SMF::Vertex_positions& positions)
  {
    if(meshes.size() == counts_.size() || r.iteration != counts_[meshes.size()]) return;
    meshes.push_back(input_);
    std::size_t i = 0;
    for(auto v : vertices(meshes.back()))
    {
      const SMF::Vector_3d x = positions[i++];
      meshes.back().point(v) = smf_test::Point(x[0], x[1], x[2]);
    }
  }

  std::vector<smf_test::Mesh> meshes;

private:
  const smf_test::Mesh& input_;
  const std::vector<unsigned int>& counts_;
};

/// The meshes after each of `counts` (ascending) iterations: `run(mesh, k_max,
/// visitor)` must call fair_mesh() on `mesh` with number_of_iterations(k_max)
/// and visitor(std::ref(visitor)).
template <typename Run>
std::vector<smf_test::Mesh> fair_at_counts(const smf_test::Mesh& input, const std::vector<unsigned int>& counts, Run run)
{
  Snapshot_visitor visitor(input, counts);
  smf_test::Mesh m = input;
  run(m, counts.back(), visitor);
  while(visitor.meshes.size() < counts.size()) visitor.meshes.push_back(m);
  return visitor.meshes;
}

} // namespace smf_bench

#endif // SMF_BENCH_SNAPSHOTS_H
