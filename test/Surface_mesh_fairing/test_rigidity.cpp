// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// vertex_rigidity_map: r = 0 moves as without a map (bit for bit), r = 1 as
// a constrained vertex, r in between scales the vertex's moves by 1 - r, on
// the surface and on curves; a value out of [0, 1] is refused before
// anything moves.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_polyline.h>
#include <CGAL/Surface_mesh_fairing/fair_triangle_soup.h>

#include <CGAL/property_map.h>

#include <limits>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace P = SMF::parameters;
typedef Mesh::Vertex_index Vertex;

// A noisy saddle with a boundary loop: surface and curve vertices move.
Mesh noisy_saddle() { return noisy_patch(12, 5); }

// The rigidity map `r(v)` of `m`, as a new property.
template <typename T, typename F>
Mesh::Property_map<Vertex, T> rigidity(Mesh& m, const F& r)
{
  auto map = m.add_property_map<Vertex, T>("v:rigidity", T(0)).first;
  for(Vertex v : vertices(m))
    map[v] = T(r(v));
  return map;
}

void all_zero_is_no_map()
{
  Mesh a = noisy_saddle(), b = a;
  const auto r = rigidity<double>(b, [](Vertex) { return 0.; });
  SMF::fair_mesh(a);
  SMF::fair_mesh(b, P::vertex_rigidity_map(r));
  SMF_CHECK(positions(a) == positions(b));
}

// r in {0, 1} fairs as vertex_is_constrained_map(r == 1); all 1 moves nothing.
void one_is_constrained()
{
  Mesh a = noisy_saddle(), b = a;
  const auto r = rigidity<float>(b, [](Vertex v) { return std::size_t(v) % 3 == 0 ? 1. : 0.; });
  auto fixed = a.add_property_map<Vertex, bool>("v:fixed", false).first;
  for(Vertex v : vertices(a))
    fixed[v] = std::size_t(v) % 3 == 0;
  SMF::fair_mesh(a, P::vertex_is_constrained_map(fixed));
  SMF::fair_mesh(b, P::vertex_rigidity_map(r));
  SMF_CHECK(positions(a) == positions(b));

  Mesh c = noisy_saddle();
  const std::vector<Point> before = positions(c);
  const auto one = rigidity<double>(c, [](Vertex) { return 1.; });
  const SMF::Fairing_statistics s = SMF::fair_mesh(c, P::vertex_rigidity_map(one));
  SMF_CHECK(positions(c) == before);
  SMF_CHECK(s.number_of_moving_inner_vertices == 0 && s.number_of_moving_curve_vertices == 0);
}

// One iteration of each criterion, without what acts on the moves after them
// (the flip safety, the curves' areas): a vertex of rigidity 0.5 moves half
// as far as without a map, one of rigidity 0 as far, bit for bit.
void half_scales_the_moves()
{
  for(const SMF::Fairing_schedule schedule : {SMF::Fairing_schedule{1, 0}, SMF::Fairing_schedule{0, 1}})
  {
    Mesh a = noisy_saddle(), b = a;
    const std::vector<Point> x0 = positions(a);
    const auto r = rigidity<double>(b, [](Vertex v) { return std::size_t(v) % 2 == 0 ? 0.5 : 0.; });
    const auto np = P::number_of_iterations(1).fairing_schedule(schedule).use_safety_constraints(false)
                        .preserve_curve_area(false);
    SMF::fair_mesh(a, np);
    SMF::fair_mesh(b, np.vertex_rigidity_map(r));
    const std::vector<Point> xa = positions(a), xb = positions(b);
    std::size_t moved[2] = {0, 0};  // halved, on the surface and on the boundary
    for(Vertex v : vertices(a))
    {
      const std::size_t i = std::size_t(v);
      if(r[v] == 0.)
      {
        SMF_CHECK(xa[i] == xb[i]);
        continue;
      }
      const Vector full = xa[i] - x0[i], half = xb[i] - x0[i];
      SMF_CHECK(std::sqrt((half - 0.5 * full).squared_length()) <= 1e-12 * (1. + std::sqrt(full.squared_length())));
      moved[CGAL::is_border(v, a) ? 1 : 0] += full.squared_length() > 0.;
    }
    SMF_CHECK(moved[0] > 10 && moved[1] > 10);
  }
}

// The same on a polyline (keyed by point index) and a soup.
void polyline_and_soup()
{
  std::vector<Point> line;
  for(int i = 0; i < 40; ++i)
    line.push_back(Point(std::cos(0.15 * i) + 0.05 * (i % 2), std::sin(0.15 * i), 0.));
  std::vector<Point> a = line, b = line;
  const std::vector<double> r(line.size(), 0.5);
  const auto np = P::number_of_iterations(1).fairing_schedule(SMF::Fairing_schedule{1, 0});
  SMF::fair_polyline(a, np);
  SMF::fair_polyline(b, np.vertex_rigidity_map(CGAL::make_property_map(r)));
  std::size_t moved = 0;
  for(std::size_t i = 0; i < line.size(); ++i)
  {
    const Vector full = a[i] - line[i], half = b[i] - line[i];
    SMF_CHECK(std::sqrt((half - 0.5 * full).squared_length()) <= 1e-12 * (1. + std::sqrt(full.squared_length())));
    moved += full.squared_length() > 0.;
  }
  SMF_CHECK(moved > 30);

  const Mesh m = noisy_saddle();
  std::vector<Point> p = positions(m);
  const std::vector<Point> p0 = p;
  const std::vector<double> one(p.size(), 1.);
  SMF::fair_triangle_soup(p, triangles_of(m), P::vertex_rigidity_map(CGAL::make_property_map(one)));
  SMF_CHECK(p == p0);
}

template <typename F>
void check_refused(const F& fair)
{
  bool thrown = false;
  try
  {
    fair();
  }
  catch(const CGAL::Precondition_exception&)
  {
    thrown = true;
  }
  SMF_CHECK(thrown);
}

void out_of_range_is_refused()
{
  for(const double bad : {-0.1, 1.5, std::numeric_limits<double>::quiet_NaN()})
  {
    Mesh m = noisy_saddle();
    const std::vector<Point> before = positions(m);
    const auto r = rigidity<double>(m, [&](Vertex v) { return std::size_t(v) == 7 ? bad : 0.2; });
    check_refused([&] { SMF::fair_mesh(m, P::vertex_rigidity_map(r)); });
    SMF_CHECK(positions(m) == before);

    std::vector<Point> p = before;
    std::vector<double> values(p.size(), 0.2);
    values[7] = bad;
    check_refused([&] { SMF::fair_triangle_soup(p, triangles_of(m), P::vertex_rigidity_map(CGAL::make_property_map(values))); });
    check_refused([&] { SMF::fair_polyline(p, P::vertex_rigidity_map(CGAL::make_property_map(values))); });
    SMF_CHECK(p == before);
  }
}

int main()
{
  return run_tests({{"rigidity 0 everywhere is no map, bit for bit", all_zero_is_no_map},
                    {"rigidity 1 is a constrained vertex", one_is_constrained},
                    {"rigidity 0.5 halves the moves, surface and curves", half_scales_the_moves},
                    {"rigidity on a polyline and a soup", polyline_and_soup},
                    {"a rigidity out of [0, 1] is refused", out_of_range_is_refused}});
}
