// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A user's FairingMoveFilter replaces the fold safety: it is called, what it
// accepts is applied as without a safety, what it refuses is undone; the
// default filter passed explicitly is the default; without
// use_safety_constraints no filter is asked.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <memory>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace P = SMF::parameters;

// Accepts, or refuses, every face, and counts the calls.
struct Counting_filter
{
  bool refuse = false;
  std::shared_ptr<std::size_t> calls = std::make_shared<std::size_t>(0);
  bool accept(const SMF::Face_move& f) const
  {
    ++*calls;
    SMF_CHECK(f.moves(0) || f.moves(1) || f.moves(2));  // only faces with a move are asked
    return !refuse;
  }
};

Mesh noisy_sphere()
{
  Mesh m = make_sphere(3, 1.);
  add_noise(m, 0.3 * mean_edge_length(m), 5);
  return m;
}

void accepting_filter_is_no_safety()
{
  Mesh with_filter = noisy_sphere(), without_safety = with_filter;
  const Counting_filter filter;
  const SMF::Fairing_statistics s = SMF::fair_mesh(with_filter, P::number_of_iterations(6).move_filter(filter));
  SMF::fair_mesh(without_safety, P::number_of_iterations(6).use_safety_constraints(false));
  SMF_CHECK(*filter.calls > 0);
  SMF_CHECK(positions(with_filter) == positions(without_safety));
  SMF_CHECK(s.number_of_reverted_moves == 0 && s.number_of_shortened_moves == 0);
}

void refusing_filter_undoes_every_move()
{
  const Mesh input = noisy_sphere();
  Mesh m = input;
  Counting_filter filter;
  filter.refuse = true;
  const SMF::Fairing_statistics s = SMF::fair_mesh(m, P::number_of_iterations(3).move_filter(filter));
  SMF_CHECK(*filter.calls > 0);
  SMF_CHECK(positions(m) == positions(input));
  SMF_CHECK(s.number_of_reverted_moves > 0);
}

void default_filter_is_the_default()
{
  Mesh explicit_filter = noisy_sphere(), implicit = explicit_filter;
  SMF::fair_mesh(explicit_filter, P::number_of_iterations(6).move_filter(SMF::Fold_move_filter()));
  SMF::fair_mesh(implicit, P::number_of_iterations(6));
  SMF_CHECK(positions(explicit_filter) == positions(implicit));
}

void no_safety_asks_no_filter()
{
  const Mesh input = noisy_sphere();
  Mesh m = input;
  Counting_filter filter;
  filter.refuse = true;
  SMF::fair_mesh(m, P::number_of_iterations(3).move_filter(filter).use_safety_constraints(false));
  SMF_CHECK(*filter.calls == 0);
  SMF_CHECK(positions(m) != positions(input));
}

int main()
{
  return run_tests({{"a filter that accepts everything = no safety", accepting_filter_is_no_safety},
                    {"a filter that refuses everything undoes every move", refusing_filter_undoes_every_move},
                    {"Fold_move_filter passed explicitly = the default", default_filter_is_the_default},
                    {"use_safety_constraints(false) asks no filter", no_safety_asks_no_filter}});
}
