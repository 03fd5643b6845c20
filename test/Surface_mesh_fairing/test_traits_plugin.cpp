// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// User-written models of FairingCurvatureTraits and FairingIrregularityTraits
// plug into fair_mesh(), and fair_mesh() really uses them.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <memory>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace P = SMF::parameters;
typedef SMF::Vector_3d V3;

// A different curvature estimate: the umbrella vector x - centroid(ring) as
// the flow, and the move along it that scales the flow to the target. The
// whole model: one estimate type, the two estimates, one move.
struct Umbrella_curvature_traits
{
  struct Estimate
  {
    V3 flow_ = V3::Zero(), centroid = V3::Zero();
    const V3& flow() const { return flow_; }
    bool is_degenerate() const { return flow_ == V3::Zero(); }
  };
  typedef Estimate Curvature;

  std::shared_ptr<std::size_t> surface_calls = std::make_shared<std::size_t>(0);

  Estimate surface_curvature(const V3& x, const SMF::Ring& ring) const
  {
    ++*surface_calls;
    Estimate e;
    for(std::size_t i = 0; i < ring.size(); ++i)
      e.centroid += ring[i];
    e.centroid /= double(ring.size());
    e.flow_ = x - e.centroid;
    return e;
  }
  Estimate curve_curvature(const V3& prev, const V3& x, const V3& next) const
  {
    Estimate e;
    e.centroid = 0.5 * (prev + next);
    e.flow_ = x - e.centroid;
    return e;
  }
  std::shared_ptr<std::size_t> degenerate_moves = std::make_shared<std::size_t>(0);
  SMF::Move_result move(const V3&, const Estimate& e, double H_target) const
  {
    if(e.is_degenerate())
      ++*degenerate_moves;  // the engine should have kept the vertex
    return SMF::Move_result::moved(e.centroid + (H_target / e.flow_.norm()) * e.flow_);
  }
};

// Moves every vertex to centroid + factor (x - centroid): a negative factor
// pushes it through the plane of its ring, folding its faces.
struct Through_curvature_traits : Umbrella_curvature_traits
{
  double factor;
  explicit Through_curvature_traits(double f) : factor(f) {}
  SMF::Move_result move(const V3&, const Estimate& e, double) const
  {
    return SMF::Move_result::moved(e.centroid + factor * e.flow_);
  }
};

// An irregularity that lifts every vertex along +z by lambda_u times its
// distance to its first ring neighbour (a length, so that the model is
// equivariant under scaling, as the concept asks).
struct Lift_irregularity_traits
{
  struct Irregularity
  {
    V3 U = V3::Zero();
    const V3& flow() const { return U; }
    bool is_degenerate() const { return false; }
  };
  Irregularity surface_irregularity(const V3& x, const SMF::Ring& ring) const
  {
    Irregularity u;
    u.U = V3(0., 0., (ring[0] - x).norm());
    return u;
  }
  Irregularity curve_irregularity(const V3&, const V3&, const V3&) const { return Irregularity(); }
  SMF::Move_result move(const V3& x, const Irregularity& u, double lambda_u) const
  {
    return SMF::Move_result::moved(x + lambda_u * u.U);
  }
};

typedef Mesh::Property_map<Mesh::Vertex_index, bool> Constrained_map;

// Constrains every vertex of m but `free_vertex`.
Constrained_map all_constrained_but(Mesh& m, Mesh::Vertex_index free_vertex)
{
  Constrained_map constrained = m.add_property_map<Mesh::Vertex_index, bool>("v:c", true).first;
  put(constrained, free_vertex, false);
  return constrained;
}

// One curvature iteration on an octahedron with one vertex lifted and all
// others constrained: with the umbrella traits the apex goes where the
// umbrella formula says, and the traits were called for the vertices it reads.
void user_curvature_traits_are_used()
{
  Mesh m = make_octahedron(1.);
  const Mesh::Vertex_index apex(4);  // (0, 0, 1)
  m.point(apex) = Point(0., 0., 1.5);
  const Constrained_map constrained = all_constrained_but(m, apex);
  Umbrella_curvature_traits traits;
  SMF::fair_mesh(m, P::curvature_traits(traits).number_of_iterations(1).vertex_is_constrained_map(constrained));
  SMF_CHECK(*traits.surface_calls == 5);  // the apex and its four neighbours: the bottom vertex is not read
  // Ring of the apex: the square z = 0, centroid 0, H = 1.5. Neighbours:
  // (1,0,0) has ring {(0,1,0), (0,0,1.5), (0,-1,0), (0,0,-1)}: centroid
  // (0,0,0.125), flow (1,0,-0.125), |flow| = sqrt(1 + 1/64), on the side of
  // the apex's flow (normal +z)? Its flow.z < 0: sign -1. All four alike.
  const double Hn = std::sqrt(1. + 1. / 64.);
  const double H_target = 0.9 * 1.5 + 0.1 * (-Hn);
  SMF_CHECK_NEAR(m.point(apex).z(), H_target, 1e-14);
  SMF_CHECK_NEAR(m.point(apex).x(), 0., 1e-15);

  Mesh d = make_octahedron(1.);
  d.point(apex) = Point(0., 0., 1.5);
  SMF::fair_mesh(d, P::number_of_iterations(1).vertex_is_constrained_map(all_constrained_but(d, apex)));
  SMF_CHECK(std::abs(d.point(apex).z() - m.point(apex).z()) > 1e-3);  // the default differs
}

// A vertex whose estimate is degenerate is kept by the engine, which does not
// call the traits' move for it: the apex of an octahedron with its four
// ring neighbours in a square has the umbrella flow zero.
void degenerate_estimates_keep_their_vertex()
{
  Mesh m = make_octahedron(1.);
  const Mesh::Vertex_index apex(4);  // (0, 0, 1)
  m.point(apex) = Point(0., 0., 0.);
  Umbrella_curvature_traits traits;
  const auto s = SMF::fair_mesh(
      m, P::curvature_traits(traits).number_of_iterations(1).vertex_is_constrained_map(all_constrained_but(m, apex)));
  SMF_CHECK(*traits.surface_calls == 5);
  SMF_CHECK(*traits.degenerate_moves == 0);
  SMF_CHECK(s.number_of_degenerate_moves == 1);
  SMF_CHECK(m.point(apex) == Point(0., 0., 0.));
}

// An irregularity iteration with the lifting traits lifts every vertex by
// lambda_u times the distance to its smallest-index neighbour (the first of
// its ring).
void user_irregularity_traits_are_used()
{
  Mesh m = make_sphere(2, 1.);
  const std::vector<Point> before = positions(m);
  std::vector<double> lift;
  for(auto v : vertices(m))
  {
    std::size_t first = num_vertices(m);
    for(auto u : vertices_around_target(v, m))
      first = std::min(first, std::size_t(u));
    lift.push_back(0.25 * std::sqrt(CGAL::squared_distance(m.point(v), before[first])));
  }
  SMF::fair_mesh(m, P::irregularity_traits(Lift_irregularity_traits())
                        .irregularity_diffusion_rate(0.25)
                        .fairing_schedule(SMF::Fairing_schedule{0, 1})
                        .number_of_iterations(1));
  std::size_t i = 0;
  for(const Point& p : positions(m))
  {
    SMF_CHECK_NEAR(p.z() - before[i].z(), lift[i], 1e-14);
    SMF_CHECK(p.x() == before[i].x() && p.y() == before[i].y());
    ++i;
  }
}

// The flip safety halves a move that would fold a face, up to three times,
// then undoes it. The octahedron's apex (0, 0, 1) alone moves, to height
// z = f over its ring's centroid, f the traits' factor; its face towards
// (1,0,0), (0,1,0) has normal (z, z, 1), which turns by 90 degrees or more
// from (1, 1, 1) when z <= -0.5. Halving maps z to (z + 1) / 2: -1.5 -> -0.25
// (one halving); -19 -> -9 -> -4 -> -1.5, still folding after three: undone.
void safety_shortens_then_undoes_folding_moves()
{
  for(const double factor : {-1.5, -19.})
  {
    Mesh m = make_octahedron(1.);
    const Mesh::Vertex_index apex(4);  // (0, 0, 1)
    const Constrained_map constrained = all_constrained_but(m, apex);
    const auto s = SMF::fair_mesh(m, P::curvature_traits(Through_curvature_traits(factor))
                                         .number_of_iterations(1)
                                         .vertex_is_constrained_map(constrained));
    const bool undone = factor < -4.;
    std::cout << "  factor " << factor << ": apex z " << m.point(apex).z() << ", " << s.number_of_shortened_moves
              << " shortened, " << s.number_of_reverted_moves << " undone" << std::endl;
    SMF_CHECK(s.number_of_shortened_moves == (undone ? 0u : 1u) && s.number_of_reverted_moves == (undone ? 1u : 0u));
    SMF_CHECK_NEAR(m.point(apex).z(), undone ? 1. : -0.25, 1e-15);
    Mesh unguarded = make_octahedron(1.);
    SMF::fair_mesh(unguarded, P::curvature_traits(Through_curvature_traits(factor))
                                  .number_of_iterations(1)
                                  .vertex_is_constrained_map(all_constrained_but(unguarded, apex))
                                  .use_safety_constraints(false));
    SMF_CHECK_NEAR(unguarded.point(apex).z(), factor, 1e-15);
  }
}

// The default traits as a model of one's own: the engine calls its
// `surface_curvature()` one vertex at a time.
struct One_by_one_curvature_traits
{
  typedef SMF::Kostliva_curvature_traits::Curvature Curvature;
  Curvature surface_curvature(const V3& x, const SMF::Ring& ring) const { return k.surface_curvature(x, ring); }
  Curvature curve_curvature(const V3& p, const V3& x, const V3& n) const { return k.curve_curvature(p, x, n); }
  SMF::Move_result move(const V3& x, const Curvature& c, double H) const { return k.move(x, c, H); }
  SMF::Kostliva_curvature_traits k;
};

// The engine's batches of the default traits (lanes of 4 moving vertices,
// then of 4 constrained neighbours, the last batch partial) give the
// positions of the one-vertex path bit for bit (see same_arithmetic()): a noisy icosphere (valences
// 5 and 6 in a batch) with every 7th vertex constrained.
void batched_estimates_equal_one_by_one()
{
  Mesh m = make_sphere(2, 1.);
  add_noise(m, 0.02, 5);
  auto constrained = m.add_property_map<Mesh::Vertex_index, bool>("v:c", false).first;
  for(auto v : vertices(m))
    put(constrained, v, v.idx() % 7 == 3);
  auto run = [&](const auto& np) {
    Mesh r = m;
    SMF::fair_mesh(r, np.number_of_iterations(6).vertex_is_constrained_map(constrained));
    return positions(r);
  };
  const std::vector<Point> batched = run(P::fairing_schedule(SMF::Fairing_schedule{1, 0}));
  const std::vector<Point> one_by_one =
      run(P::fairing_schedule(SMF::Fairing_schedule{1, 0}).curvature_traits(One_by_one_curvature_traits()));
  auto same = [](const std::vector<Point>& a, const std::vector<Point>& b) {
    bool all = a.size() == b.size();
    for(std::size_t i = 0; all && i < a.size(); ++i)
      for(int c = 0; c < 3; ++c)
        all = all && same_arithmetic(a[i][c], b[i][c]);
    return all;
  };
  SMF_CHECK(batched.size() % 4 != 0 && same(batched, one_by_one));
  const auto again = P::fairing_schedule(SMF::Fairing_schedule{1, 0}).store_curvature_estimates(false);
  SMF_CHECK(same(run(again), batched));  // step 4 estimates again, in lanes
  SMF_CHECK(same(run(again.curvature_traits(One_by_one_curvature_traits())), batched));  // one at a time
  std::size_t moved = 0;
  for(std::size_t i = 0; i < batched.size(); ++i)
    moved += batched[i] != m.point(Mesh::Vertex_index(std::uint32_t(i)));
  SMF_CHECK(moved > batched.size() / 2);

  // A class derived from the default is a model of its own: the engine calls
  // its surface_curvature() one vertex at a time, not the base's lanes.
  struct Counting : SMF::Kostliva_curvature_traits
  {
    Curvature surface_curvature(const V3& x, const SMF::Ring& ring) const
    {
      ++*calls;
      return SMF::Kostliva_curvature_traits::surface_curvature(x, ring);
    }
    std::shared_ptr<std::size_t> calls = std::make_shared<std::size_t>(0);
  };
  const Counting counting;
  SMF_CHECK(same(run(P::fairing_schedule(SMF::Fairing_schedule{1, 0}).curvature_traits(counting)), batched));
  const std::size_t moving = batched.size() - (batched.size() + 3) / 7;  // every 7th from index 3 is constrained
  SMF_CHECK(*counting.calls >= 6 * moving);  // every moving vertex, 6 iterations
  const std::size_t stored = *counting.calls;
  SMF_CHECK(same(run(again.curvature_traits(counting)), batched));
  SMF_CHECK(*counting.calls - stored == stored + 6 * moving);  // and once more in each step 4
}

int main()
{
  return run_tests({{"user curvature traits are used", user_curvature_traits_are_used},
                    {"the safety shortens, then undoes, folding moves", safety_shortens_then_undoes_folding_moves},
                    {"user irregularity traits are used", user_irregularity_traits_are_used},
                    {"degenerate estimates keep their vertex", degenerate_estimates_keep_their_vertex},
                    {"batched estimates equal one by one", batched_estimates_equal_one_by_one}});
}
