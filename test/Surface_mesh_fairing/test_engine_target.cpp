// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 3 of Alg. 2 as the engine computes it from its packed records: H_bar
// averages the curvatures of the surface neighbours only (Sec. 4), so where
// every surface vertex has the same curvature, every target equals it,
// next to a boundary too: a curve vertex must not count as a neighbour of
// curvature 0.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <memory>
#include <vector>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
typedef SMF::Vector_3d V3;

// The same flow, +z of magnitude 1, at every surface vertex; moves keep the
// vertices and record the surface targets.
struct Constant_curvature_traits
{
  struct Estimate
  {
    V3 flow_ = V3::UnitZ();
    bool surface = true;
    const V3& flow() const { return flow_; }
    bool is_degenerate() const { return false; }
  };
  typedef Estimate Curvature;

  std::shared_ptr<std::vector<double> > surface_targets = std::make_shared<std::vector<double> >();

  Estimate surface_curvature(const V3&, const SMF::Ring&) const { return Estimate(); }
  Estimate curve_curvature(const V3&, const V3&, const V3&) const
  {
    Estimate e;
    e.surface = false;
    return e;
  }
  SMF::Move_result move(const V3& x, const Estimate& e, double H_target) const
  {
    if(e.surface)
      surface_targets->push_back(H_target);
    return SMF::Move_result::moved(x);
  }
};

void targets_next_to_a_boundary()
{
  for(bool parallel : {false, true})
  {
    Mesh m = make_patch(30, [](double x, double y) { return 0.1 * x * y; });
    Constant_curvature_traits traits;
    const auto np = SMF::parameters::curvature_traits(traits)
                        .number_of_iterations(1)
                        .fairing_schedule(SMF::Fairing_schedule{1, 0})
                        .curvature_diffusion_rate(0.3);
    if(parallel)
      SMF::fair_mesh<CGAL::Parallel_if_available_tag>(m, np);
    else
      SMF::fair_mesh(m, np);
    const std::vector<double>& t = *traits.surface_targets;
    SMF_CHECK(!t.empty());
    for(double H_target : t)
      SMF_CHECK(std::abs(H_target - 1.) < 1e-14);  // (1 - 0.3) 1 + 0.3 H_bar, H_bar = 1
  }
}

int main()
{
  return run_tests({{"H_bar reads surface neighbours only, next to a boundary too", targets_next_to_a_boundary}});
}
