// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// measure_fairing_criteria: the statistics' criteria before and after are
// what fairing_criteria() measures on the input and on the output.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/fairing_criteria.h>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace P = SMF::parameters;

bool same_relative(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }

void check_equal(const SMF::Fairing_criteria& a, const SMF::Fairing_criteria& b)
{
  SMF_CHECK(a.number_of_moving_vertices == b.number_of_moving_vertices && a.number_of_moving_vertices > 0);
  SMF_CHECK(a.H_avg > 0. && same_relative(a.H_avg, b.H_avg));
  SMF_CHECK(a.U_avg > 0. && same_relative(a.U_avg, b.U_avg));
}

struct Counter
{
  std::size_t calls = 0;
  void after_iteration(const SMF::Iteration_report&, const SMF::Vertex_positions&) { ++calls; }
};

// With the default visitor and one of its own, a schedule that starts with
// either criterion, and constrained vertices (left out of the means).
template <typename NP>
void measured_as_fairing_criteria(const NP& np)
{
  Mesh m = noisy_patch(14, 3);
  auto fixed = m.add_property_map<Mesh::Vertex_index, bool>("v:fixed", false).first;
  for(auto v : vertices(m))
    fixed[v] = std::size_t(v) % 5 == 0;
  const auto full = np.vertex_is_constrained_map(fixed).measure_fairing_criteria(true);
  const SMF::Fairing_criteria before = SMF::fairing_criteria(m, full);
  const SMF::Fairing_statistics s = SMF::fair_mesh(m, full);
  check_equal(s.criteria_before, before);
  check_equal(s.criteria_after, SMF::fairing_criteria(m, full));
  SMF_CHECK(s.criteria_after.H_avg < s.criteria_before.H_avg);
}

// Without an iteration, both are the criteria of the input.
void measured_without_iterations()
{
  Mesh m = noisy_patch(14, 3);
  const auto np = P::number_of_iterations(0).measure_fairing_criteria(true);
  const SMF::Fairing_statistics s = SMF::fair_mesh(m, np);
  SMF_CHECK(s.number_of_iterations == 0);
  check_equal(s.criteria_before, SMF::fairing_criteria(m, np));
  check_equal(s.criteria_after, s.criteria_before);
}

void not_measured_by_default()
{
  Mesh m = noisy_patch(14, 3);
  const SMF::Fairing_statistics s = SMF::fair_mesh(m);
  SMF_CHECK(s.criteria_before.H_avg == 0. && s.criteria_before.U_avg == 0. &&
            s.criteria_before.number_of_moving_vertices == 0);
  SMF_CHECK(s.criteria_after.H_avg == 0. && s.criteria_after.U_avg == 0. &&
            s.criteria_after.number_of_moving_vertices == 0);
}

int main()
{
  Counter counter;
  return run_tests(
      {{"criteria before and after, defaults", [] { measured_as_fairing_criteria(P::number_of_iterations(20)); }},
       {"criteria before and after, with a visitor",
        [&] { measured_as_fairing_criteria(P::visitor(std::ref(counter)).number_of_iterations(6)); }},
       {"criteria before and after, irregularity first",
        [] { measured_as_fairing_criteria(P::fairing_schedule(SMF::Fairing_schedule{0, 1}).number_of_iterations(3)); }},
       {"criteria before and after, stopped early",
        [] { measured_as_fairing_criteria(P::maximum_running_time(0.)); }},
       {"criteria before and after, no iteration", measured_without_iterations},
       {"criteria are 0 when not measured", not_measured_by_default}});
}
