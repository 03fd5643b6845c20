// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Bad and degenerate input, table-driven: each case states what fair_mesh()
// must do. Whatever happens, no NaN or Inf is written, and a call that throws
// leaves the mesh as it was. Then: equivariance, and the flip safety.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_triangle_soup.h>

#include <CGAL/Aff_transformation_3.h>

#include <limits>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace P = SMF::parameters;

enum class Outcome { THROWS, RUNS };

struct Case
{
  const char* name;
  std::function<Mesh()> make;
  Outcome outcome;
  // Extra checks on a run: statistics, input and output positions.
  std::function<void(const SMF::Fairing_statistics&, const std::vector<Point>&, const Mesh&)> check;
};

bool all_finite(const Mesh& m)
{
  for(const Point& p : positions(m))
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      return false;
  return true;
}

Mesh small_noisy_patch()
{
  Mesh m = make_patch(6, [](double x, double y) { return 0.2 * x * y; });
  add_noise(m, 0.05, 1);
  return m;
}

Mesh with_point(Mesh m, std::size_t i, const Point& p)
{
  m.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(i))) = p;
  return m;
}

// The vertex of the patch grid at (i, j), n = 6.
std::size_t grid(std::size_t i, std::size_t j) { return j * 7 + i; }

Mesh two_triangles_touching_at_a_vertex()
{
  return make_mesh({Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(-1, 0, 0), Point(0, -1, 0.1)},
                   {{0, 1, 2}, {0, 3, 4}});
}

// Two fans of a vertex that leave it pinched: two boundary loops touch there.
Mesh pinched_patches()
{
  std::vector<Point> p = {Point(0, 0, 0)};
  std::vector<Triangle> t;
  const double pi = std::acos(-1.);
  for(int side = 0; side < 2; ++side)
    for(int i = 0; i <= 4; ++i)
    {
      const double a = side * pi + pi * 0.8 * i / 4. + 0.1;
      p.push_back(Point(std::cos(a), std::sin(a), 0.05 * i));
    }
  for(int side = 0; side < 2; ++side)
    for(int i = 0; i < 4; ++i)
      t.push_back({0, std::size_t(1 + 5 * side + i), std::size_t(2 + 5 * side + i)});
  return make_mesh(p, t);
}

std::vector<Case> cases()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto unchanged = [](const SMF::Fairing_statistics&, const std::vector<Point>& in, const Mesh& out) {
    SMF_CHECK(positions(out) == in);
  };
  auto moved = [](const SMF::Fairing_statistics&, const std::vector<Point>& in, const Mesh& out) {
    SMF_CHECK(positions(out) != in);
  };
  return {
      {"empty mesh", [] { return Mesh(); }, Outcome::RUNS,
       [](const SMF::Fairing_statistics& s, const std::vector<Point>&, const Mesh&) {
         SMF_CHECK(s.number_of_iterations == 0 && s.stop_reason == SMF::Stop_reason::MINIMAL_AVERAGE_MOVE);
       }},
      {"isolated vertices only",
       [] {
         Mesh m;
         m.add_vertex(Point(0, 0, 0));
         m.add_vertex(Point(1, 2, 3));
         return m;
       },
       Outcome::RUNS, unchanged},
      {"isolated vertex beside a patch",
       [] {
         Mesh m = small_noisy_patch();
         m.add_vertex(Point(5, 5, 5));
         return m;
       },
       Outcome::RUNS,
       [](const SMF::Fairing_statistics&, const std::vector<Point>& in, const Mesh& out) {
         SMF_CHECK(positions(out).back() == in.back() && positions(out) != in);
       }},
      {"single triangle (a boundary loop of 3 edges, held by preserve_curve_area)",
       [] { return make_mesh({Point(0, 0, 0), Point(1, 0, 0), Point(0.2, 0.7, 0)}, {{0, 1, 2}}); },
       Outcome::RUNS,
       [](const SMF::Fairing_statistics& s, const std::vector<Point>& in, const Mesh& out) {
         SMF_CHECK(s.number_of_boundary_loops == 1 && s.number_of_curves == 1);
         SMF_CHECK(s.number_of_moving_curve_vertices == 0 && positions(out) == in);
       }},
      {"tetrahedron with a face removed (3-edge hole)",
       [] {
         return make_mesh({Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0.3, 0.3, 1)},
                          {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}});
       },
       Outcome::RUNS, [](const SMF::Fairing_statistics& s, const std::vector<Point>&, const Mesh&) {
         SMF_CHECK(s.number_of_boundary_loops == 1);
       }},
      {"two boundary loops touching at a vertex", pinched_patches, Outcome::RUNS,
       [](const SMF::Fairing_statistics&, const std::vector<Point>& in, const Mesh& out) {
         SMF_CHECK(positions(out)[0] == in[0]);  // the pinch stays
         SMF_CHECK(positions(out) != in);
       }},
      {"two triangles sharing only a vertex", two_triangles_touching_at_a_vertex, Outcome::RUNS,
       [](const SMF::Fairing_statistics&, const std::vector<Point>& in, const Mesh& out) {
         SMF_CHECK(positions(out)[0] == in[0]);
       }},
      {"a quad", [] {
         Mesh m;
         CGAL::make_quad(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), m);
         return m;
       }, Outcome::THROWS, nullptr},
      {"triangles and a quad", [] {
         Mesh m = small_noisy_patch();
         CGAL::make_quad(Point(3, 0, 0), Point(4, 0, 0), Point(4, 1, 0), Point(3, 1, 0), m);
         return m;
       }, Outcome::THROWS, nullptr},
      {"invalid halfedge structure", [] {
         Mesh m = small_noisy_patch();
         const Mesh::Halfedge_index h = *halfedges(m).begin();
         m.set_next(h, h);
         return m;
       }, Outcome::THROWS, nullptr},
      {"NaN coordinate", [=] { return with_point(small_noisy_patch(), 10, Point(nan, 0, 0)); }, Outcome::THROWS, nullptr},
      {"infinite coordinate", [=] { return with_point(small_noisy_patch(), 3, Point(0, inf, 0)); }, Outcome::THROWS,
       nullptr},
      {"duplicate points (zero-length edge)",
       [] {
         Mesh m = small_noisy_patch();
         return with_point(m, grid(3, 3), m.point(Mesh::Vertex_index(grid(4, 3))));
       },
       Outcome::RUNS, moved},
      {"all neighbours of a vertex at one point",
       [] {
         Mesh m = small_noisy_patch();
         for(std::size_t i = 2; i <= 4; ++i)
           for(std::size_t j = 2; j <= 4; ++j)
             m = with_point(m, grid(i, j), Point(0.1, 0.1, 0.1));
         return m;
       },
       Outcome::RUNS,
       [](const SMF::Fairing_statistics& s, const std::vector<Point>&, const Mesh&) {
         SMF_CHECK(s.number_of_degenerate_moves > 0);
       }},
      {"zero-area triangles: colinear ring",
       [] {
         Mesh m = make_patch(6, [](double, double) { return 0.; });
         // squash row j = 3 onto the line of row j = 2 and j = 4 colinear too
         for(std::size_t i = 0; i <= 6; ++i)
           for(std::size_t j = 2; j <= 4; ++j)
             m = with_point(m, grid(i, j), Point(-1. + i / 3., 0., 0.));
         return m;
       },
       Outcome::RUNS,
       [](const SMF::Fairing_statistics& s, const std::vector<Point>&, const Mesh&) {
         SMF_CHECK(s.number_of_degenerate_moves > 0);
       }},
      {"needle triangles",
       [] {
         Mesh m = small_noisy_patch();
         return with_point(m, grid(3, 3), m.point(Mesh::Vertex_index(grid(4, 3))) + Vector(1e-9, 1e-12, 0));
       },
       Outcome::RUNS, moved},
      {"flat closed mesh (all points in a plane)",
       [] {
         Mesh m = make_octahedron(1.);
         for(auto v : vertices(m))
           m.point(v) = Point(m.point(v).x(), m.point(v).y(), 0.);
         return m;
       },
       Outcome::RUNS, nullptr},
      {"every vertex constrained", small_noisy_patch, Outcome::RUNS, unchanged},
      {"coordinates near 1e-300",
       [] {
         Mesh m = small_noisy_patch();
         for(auto v : vertices(m))
           m.point(v) = CGAL::ORIGIN + (m.point(v) - CGAL::ORIGIN) * 1e-300;
         return m;
       },
       Outcome::RUNS, nullptr},
      {"coordinates near 1e300",
       [] {
         Mesh m = small_noisy_patch();
         for(auto v : vertices(m))
           m.point(v) = CGAL::ORIGIN + (m.point(v) - CGAL::ORIGIN) * 1e300;
         return m;
       },
       Outcome::RUNS, nullptr},
      {"a coordinate near the largest double (1e308)",
       [] { return make_mesh({Point(0, 0, 0), Point(1e308, 0, 0), Point(0, 1, 0)}, {{0, 1, 2}}); }, Outcome::RUNS,
       nullptr},
      {"extreme noise (folded triangles)",
       [] {
         Mesh m = make_sphere(2, 1.);
         add_noise(m, 3. * mean_edge_length(m), 3);
         return m;
       },
       Outcome::RUNS, moved},
  };
}

void table_of_inputs()
{
  std::size_t n = 0;
  for(const Case& c : cases())
  {
    Mesh m = c.make();
    const std::vector<Point> before = positions(m);
    const bool all_constrained = std::string(c.name) == "every vertex constrained";
    SMF::Fairing_statistics s;
    bool threw = false;
    try
    {
      s = all_constrained
              ? SMF::fair_mesh(m, P::vertex_is_constrained_map(CGAL::Constant_property_map<Mesh::Vertex_index, bool>(true)))
              : SMF::fair_mesh(m, P::number_of_iterations(30));
    }
    catch(const CGAL::Precondition_exception& e)
    {
      threw = true;
      SMF_CHECK(std::string(e.message()).size() > 0);
    }
    const bool ok = (c.outcome == Outcome::THROWS) == threw;
    std::cout << "  " << (ok ? "ok  " : "BAD ") << c.name << ": " << (threw ? "throws" : "runs") << std::endl;
    SMF_CHECK(ok);
    if(threw)
      SMF_CHECK(positions(m) == before || !all_finite(m));  // untouched (NaN != NaN)
    else
    {
      SMF_CHECK(all_finite(m));
      if(c.check)
        c.check(s, before, m);
    }
    ++n;
  }
  SMF_CHECK(n >= 20);
}

// Bad soups throw before anything is written.
void bad_soups()
{
  const std::vector<Point> pts = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1), Point(1, 1, 1)};
  for(const std::vector<Triangle>& tris :
      {std::vector<Triangle>{{0, 1, 7}}, std::vector<Triangle>{{0, 1, 1}},
       std::vector<Triangle>{{0, 1, 2}, {0, 1, 3}, {0, 1, 4}}})  // out of range, repeated, 3 on an edge
  {
    std::vector<Point> p = pts;
    bool threw = false;
    try
    {
      SMF::fair_triangle_soup(p, tris);
    }
    catch(const CGAL::Precondition_exception&)
    {
      threw = true;
    }
    SMF_CHECK(threw && p == pts);
  }
}

// Rotating, translating or uniformly scaling the input transforms the result
// alike, to 1e-9 of the mesh size, for scales 1e-6 ... 1e6.
void equivariance()
{
  Mesh m0 = make_patch(20, [](double x, double y) { return 0.3 * x * x - 0.2 * y; });
  add_noise(m0, 0.2 * mean_edge_length(m0), 4);
  Mesh ref = m0;
  SMF::fair_mesh(ref, P::number_of_iterations(15));
  const std::vector<Point> expected = positions(ref);
  const double c = std::cos(0.6), s = std::sin(0.6);
  for(double scale : {1e-6, 1e-3, 1., 1e3, 1e6})
  {
    const K::Aff_transformation_3 T(scale * c, -scale * s, 0., 12. * scale, scale * s, scale * c, 0., -3. * scale,
                                    0., 0., scale, 7. * scale);
    Mesh m = m0;
    for(auto v : vertices(m))
      m.point(v) = T(m.point(v));
    SMF::fair_mesh(m, P::number_of_iterations(15));
    double worst = 0.;
    std::size_t i = 0;
    for(auto v : vertices(m))
      worst = std::max(worst, std::sqrt(CGAL::squared_distance(m.point(v), T(expected[i++]))) / scale);
    std::cout << "  scale " << scale << ": largest deviation / scale " << worst << std::endl;
    SMF_CHECK(worst <= 1e-9);
  }
}

// With the safety (default) no move folds the surface: no face that agreed
// with its surroundings turns by 90 degrees or more in an iteration, while
// faces folded by the noise may flip back. Without it, the same input folds.
// The safety shortens moves before it undoes them, so that it does not keep
// the noise: the result stays about as close to the sphere as without it
// (undoing at once, its first version, left it 2.5 times as far on the
// saddle of the quality benchmark).
void flip_safety()
{
  double error[2] = {0., 0.};
  for(bool safety : {true, false})
  {
    Mesh m = make_sphere(3, 1.);
    add_noise(m, 0.6 * mean_edge_length(m), 12);
    Flip_counter flips(m);
    const auto s = SMF::fair_mesh(
        m, P::number_of_iterations(30).visitor(std::ref(flips)).use_safety_constraints(safety));
    error[safety] = rms_sphere_distance(m, 1.);
    std::cout << "  safety " << safety << ": " << flips.flips << " flips, " << flips.folds << " of them new folds, "
              << s.number_of_shortened_moves << " moves shortened, " << s.number_of_reverted_moves
              << " undone, RMS |r - 1| " << error[safety] << std::endl;
    if(safety)
      SMF_CHECK(flips.folds == 0 && flips.flips > 0 && s.number_of_shortened_moves > 0);
    else
      SMF_CHECK(flips.folds > 0 && s.number_of_shortened_moves == 0 && s.number_of_reverted_moves == 0);
  }
  SMF_CHECK(error[1] <= 1.1 * error[0]);
}

int main()
{
  return run_tests({{"table of bad and degenerate inputs", table_of_inputs},
                    {"bad soups throw, points untouched", bad_soups},
                    {"rotation, translation, scale 1e-6 .. 1e6", equivariance},
                    {"no flipped face with the safety, flips without", flip_safety}});
}
