// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A user's FairingMoveFilter (a functor on a face's points) replaces the fold
// safety: it is called, what it accepts is applied as without a safety, what
// it refuses is undone; a lambda serves as a filter; the
// default filter passed explicitly is the default; without
// use_safety_constraints no filter is asked; the default filter refuses
// slivers, and a noisy open patch keeps every smallest angle above 1 degree.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <memory>
#include <vector>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace P = SMF::parameters;

// Accepts, or refuses, every face, and counts the calls.
struct Counting_filter
{
  bool refuse = false;
  std::shared_ptr<std::size_t> calls = std::make_shared<std::size_t>(0);
  template <typename SurfaceNormal>
  bool operator()(const SMF::Face_points& before, const SMF::Face_points& after, const SurfaceNormal&) const
  {
    ++*calls;
    SMF_CHECK(before[0] != after[0] || before[1] != after[1] || before[2] != after[2]);  // only faces with a move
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

// A generic lambda that refuses the moves of a face once a corner moves
// farther than `limit` bounds every move of an iteration by it.
void lambda_bounds_the_moves()
{
  Mesh input = make_sphere(3, 0.7);
  add_noise(input, 0.3 * mean_edge_length(input), 5);
  auto largest_move = [&](const Mesh& m) {
    double d = 0.;
    for(auto v : vertices(m))
      d = std::max(d, std::sqrt(CGAL::squared_distance(m.point(v), input.point(v))));
    return d;
  };
  Mesh free = input, bounded = input;
  SMF::fair_mesh(free, P::number_of_iterations(1).use_safety_constraints(false));
  const double limit = 0.25 * largest_move(free);
  // The filter sees engine units: the mesh's divided by a power of two, here 1 (every |coordinate| < 1).
  const auto short_moves = [limit](const auto& before, const auto& after, const auto&) {
    for(std::size_t i = 0; i < 3; ++i)
      if((after[i] - before[i]).norm() > limit)
        return false;
    return true;
  };
  const SMF::Fairing_statistics s = SMF::fair_mesh(bounded, P::number_of_iterations(1).move_filter(short_moves));
  std::cout << "  largest move " << largest_move(free) << " without a filter, " << largest_move(bounded)
            << " with a bound of " << limit << std::endl;
  SMF_CHECK(largest_move(bounded) <= limit && largest_move(bounded) > 0.);
  SMF_CHECK(s.number_of_shortened_moves + s.number_of_reverted_moves > 0);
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

// Fold_move_filter on one face, corner 2 moving from `from` to `to`.
// The surface around the face points along +z, or along -z (the face, counter-clockwise in z = 0, is folded).
bool fold_filter_accepts(const SMF::Vector_3d& from, const SMF::Vector_3d& to, double minimal_angle,
                         bool folded = false)
{
  const SMF::Vector_3d old_points[3] = {{0., 0., 0.}, {1., 0., 0.}, from};
  const SMF::Vector_3d new_points[3] = {{0., 0., 0.}, {1., 0., 0.}, to};
  const std::array<std::uint32_t, 3> face = {{0, 1, 2}};
  const SMF::Fold_move_filter filter(minimal_angle);
  return filter(SMF::Face_points(old_points, face), SMF::Face_points(new_points, face),
                [&] { return std::optional<SMF::Vector_3d>(SMF::Vector_3d(0., 0., folded ? -1. : 1.)); });
}

void default_filter_refuses_slivers()
{
  const SMF::Vector_3d apex(0.5, 0.8, 0.), sliver(0.5, 0.005, 0.), thinner(0.5, 0.002, 0.), wider(0.5, 0.01, 0.);
  SMF_CHECK(fold_filter_accepts(apex, SMF::Vector_3d(0.3, 0.6, 0.), 1.));
  SMF_CHECK(!fold_filter_accepts(apex, sliver, 1.));       // about 0.6 degrees
  SMF_CHECK(fold_filter_accepts(apex, sliver, 0.));        // folds only
  SMF_CHECK(!fold_filter_accepts(sliver, thinner, 1.));    // a sliver may not get thinner
  SMF_CHECK(fold_filter_accepts(sliver, wider, 1.));       // but may widen
  SMF_CHECK(!fold_filter_accepts(apex, SMF::Vector_3d(0.5, -0.3, 0.), 0.));  // a fold
  SMF_CHECK(fold_filter_accepts(apex, sliver, 1., true));  // a folded face may thin out on its way back
  SMF_CHECK(fold_filter_accepts(apex, SMF::Vector_3d(0.5, -0.3, 0.), 1., true));  // and flip back
}

// Whether each face's smallest angle is below one degree.
std::vector<bool> slivers(const Mesh& m)
{
  std::vector<bool> thin;
  for(auto f : faces(m))
  {
    std::vector<Point> p;
    for(auto v : vertices_around_face(halfedge(f, m), m))
      p.push_back(m.point(v));
    double smallest = CGAL_PI;
    for(int i = 0; i < 3; ++i)
    {
      const auto a = p[(i + 1) % 3] - p[i], b = p[(i + 2) % 3] - p[i];
      smallest = std::min(smallest, std::acos(std::clamp(a * b / std::sqrt(a.squared_length() * b.squared_length()), -1., 1.)));
    }
    thin.push_back(smallest < CGAL_PI / 180.);
  }
  return thin;
}

// The faces thin in `faired` but not in `input`.
std::size_t new_slivers(const Mesh& input, const Mesh& faired)
{
  const std::vector<bool> before = slivers(input), after = slivers(faired);
  std::size_t n = 0;
  for(std::size_t f = 0; f < before.size(); ++f)
    n += after[f] && !before[f];
  return n;
}

void noisy_patch_gets_no_sliver()
{
  Mesh input = make_patch(24, [](double x, double y) { return 0.3 * std::sin(3. * x) * std::cos(2. * y); });
  add_noise(input, 0.4 * mean_edge_length(input), 11);
  Mesh guarded = input, folds_only = input;
  SMF::fair_mesh(guarded, P::number_of_iterations(20));
  const SMF::Fold_move_filter fold_only(0.);
  SMF::fair_mesh(folds_only, P::number_of_iterations(20).move_filter(fold_only));
  std::cout << "  faces made thinner than 1 degree: " << new_slivers(input, guarded) << ", testing folds only "
            << new_slivers(input, folds_only) << "\n";
  SMF_CHECK(new_slivers(input, guarded) == 0);
}

int main()
{
  return run_tests({{"a filter that accepts everything = no safety", accepting_filter_is_no_safety},
                    {"a filter that refuses everything undoes every move", refusing_filter_undoes_every_move},
                    {"a lambda bounding the moves bounds them", lambda_bounds_the_moves},
                    {"Fold_move_filter passed explicitly = the default", default_filter_is_the_default},
                    {"use_safety_constraints(false) asks no filter", no_safety_asks_no_filter},
                    {"Fold_move_filter refuses slivers", default_filter_refuses_slivers},
                    {"a noisy open patch gets no sliver", noisy_patch_gets_no_sliver}});
}
