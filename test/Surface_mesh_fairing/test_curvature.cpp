// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The curvature and irregularity of the default traits against the values the
// paper states for regular shapes (Sec. 2.1, 2.2, 3.1) and ../shared/paper/NOTES.md checks.
#include <smf_test/rings.h>

#include <CGAL/Surface_mesh_fairing/Kostliva_curvature_traits.h>
#include <CGAL/Surface_mesh_fairing/Kostliva_irregularity_traits.h>

#include <CGAL/Aff_transformation_3.h>

#include <random>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
typedef SMF::Vector_3d V3;

const SMF::Kostliva_curvature_traits ct;
const SMF::Kostliva_irregularity_traits it;

// A rigid motion: rotation about a random axis, then a translation.
K::Aff_transformation_3 motion(double angle, const Vector& axis, const Vector& shift)
{
  const Vector a = axis / std::sqrt(axis.squared_length());
  const double c = std::cos(angle), s = std::sin(angle), t = 1. - c;
  return K::Aff_transformation_3(t * a.x() * a.x() + c, t * a.x() * a.y() - s * a.z(), t * a.x() * a.z() + s * a.y(), shift.x(),
                                 t * a.x() * a.y() + s * a.z(), t * a.y() * a.y() + c, t * a.y() * a.z() - s * a.x(), shift.y(),
                                 t * a.x() * a.z() - s * a.y(), t * a.y() * a.z() + s * a.x(), t * a.z() * a.z() + c, shift.z());
}

// Property (2) of Sec. 3.1: on a regular polyhedron H = 1/r, pointing away
// from the centre, at every vertex, wherever and however the solid is placed.
void check_regular_polyhedron(Mesh m, double r)
{
  const Point centre(0.3, -1.2, 2.5);
  const auto T = motion(0.7, Vector(1, 2, 3), centre - CGAL::ORIGIN);
  for(auto v : vertices(m))
    put(get(CGAL::vertex_point, m), v, T(get(CGAL::vertex_point, m, v)));
  const auto rc = rings_of(m);
  SMF_CHECK(rc.surface_moving.size() == num_vertices(m));
  const V3 c(centre.x(), centre.y(), centre.z());
  for(auto v : rc.surface_moving)
  {
    const auto k = ct.surface_curvature(rc.x[v], rc.ring_of(v, rc.x));
    SMF_CHECK(!k.is_degenerate());
    SMF_CHECK_NEAR(k.flow().norm(), 1. / r, 1e-12 / r);
    SMF_CHECK_NEAR(k.flow().normalized().dot((rc.x[v] - c).normalized()), 1., 1e-12);
  }
}

void regular_polyhedra()
{
  for(double r : {1e-3, 0.5, 1., 7., 1e4})
  {
    check_regular_polyhedron(make_tetrahedron(r), r);
    check_regular_polyhedron(make_octahedron(r), r);
    check_regular_polyhedron(make_icosahedron(r), r);
  }
}

// Property (3) of Sec. 2.1: on a regular polygon H = 1/r, from the centre.
void regular_polygon()
{
  const double pi = std::acos(-1.);
  for(int n : {3, 4, 7, 50})
    for(double r : {0.01, 1., 300.})
    {
      auto at = [&](int i) {
        return V3(5. + r * std::cos(2 * pi * i / n), -2. + r * std::sin(2 * pi * i / n), 1.);
      };
      for(int i = 0; i < n; ++i)
      {
        const auto k = ct.curve_curvature(at(i - 1), at(i), at(i + 1));
        SMF_CHECK(!k.is_degenerate());
        // The second difference d1 + d2 loses digits of the coordinates
        // (offset 5, radius down to 0.01, 50 sides): 1e-9 relative.
        SMF_CHECK_NEAR(k.flow().norm(), 1. / r, 1e-9 / r);
        SMF_CHECK_NEAR(k.flow().normalized().dot((at(i) - V3(5., -2., 1.)).normalized()), 1., 1e-12);
      }
    }
}

// ../shared/paper/NOTES.md: the apex of a pyramid over a regular n-gon of apothem a and
// height h has H = 1.5 h / (a^2 + h^2), largest at h = a (Fig. 4(b)).
void pyramid_apex()
{
  const double pi = std::acos(-1.);
  for(int n : {3, 4, 6, 9})
    for(double h : {0.05, 0.5, 1., 2., 10.})
    {
      const double R = 1.3, a = R * std::cos(pi / n);
      std::vector<V3> base;
      std::vector<std::uint32_t> idx;
      for(int i = 0; i < n; ++i)
      {
        base.push_back(V3(R * std::cos(2 * pi * i / n), R * std::sin(2 * pi * i / n), 0.));
        idx.push_back(std::uint32_t(i));
      }
      const auto k = ct.surface_curvature(V3(0, 0, h), SMF::Ring(base.data(), idx.data(), idx.size()));
      SMF_CHECK_NEAR(k.flow().norm(), 1.5 * h / (a * a + h * h), 1e-12);
      SMF_CHECK(k.flow()[2] > 0.);
    }
}

// On a fine valence-6 sphere H tends to 1/r (../shared/paper/NOTES.md). A Loop-subdivided,
// projected icosahedron has uneven rings near the 12 valence-5 vertices,
// where H overshoots (at level 4 the 90% quantile is 1.27/r, the largest
// 2.5/r, growing with the level): the check is on the bulk, the median.
void fine_sphere()
{
  for(unsigned int level = 2; level <= 4; ++level)
  {
    const Mesh m = make_sphere(level, 2.);
    const auto rc = rings_of(m);
    std::vector<double> H;
    for(auto v : rc.surface_moving)
      if(rc.ring_begin[v + 1] - rc.ring_begin[v] == 6)
        H.push_back(2. * ct.surface_curvature(rc.x[v], rc.ring_of(v, rc.x)).flow().norm());
    SMF_CHECK(H.size() + 12 == rc.surface_moving.size());
    std::sort(H.begin(), H.end());
    std::cout << "  level " << level << ", valence-6 H * r: min " << H.front() << ", median "
              << H[H.size() / 2] << ", 90% " << H[H.size() * 9 / 10] << ", max " << H.back() << std::endl;
    SMF_CHECK_NEAR(H[H.size() / 2], 1., 0.02);
    SMF_CHECK(H.front() > 0.99);
  }
}

// Eq. (7): one curve irregularity step gives U^{k+1} = (1 - lambda_u) U^k.
void curve_irregularity_step()
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1., 1.);
  for(int trial = 0; trial < 1000; ++trial)
  {
    const V3 prev(u(rng), u(rng), u(rng)), next(u(rng), u(rng), u(rng)), x(u(rng), u(rng), u(rng));
    for(double lambda_u : {0.01, 0.3})
    {
      const auto U0 = it.curve_irregularity(prev, x, next);
      const auto r = it.move(x, U0, lambda_u);
      SMF_CHECK(r.status == SMF::Move_status::MOVED);
      const auto U1 = it.curve_irregularity(prev, r.position, next);
      SMF_CHECK((U1.flow() - (1. - lambda_u) * U0.flow()).norm() <= 1e-12 * (1. + U0.flow().norm()));
      // Property (1) of Sec. 2.2: U = 0 iff the two edges have equal length.
      const V3 mid = 0.5 * (prev + next), b = next - prev;
      const V3 eq = mid + (x - mid) - b * (b.dot(x - mid) / b.squaredNorm());
      SMF_CHECK(it.curve_irregularity(prev, eq, next).flow().norm() <= 1e-12);
    }
  }
}

// Step 6: U vanishes on a regular ring at its centre, points back towards
// the centre when the vertex slides in the plane, and step 8 reduces it.
void surface_irregularity()
{
  const double pi = std::acos(-1.);
  std::vector<V3> ring;
  std::vector<std::uint32_t> idx;
  for(int i = 0; i < 6; ++i)
  {
    ring.push_back(V3(std::cos(pi * i / 3), std::sin(pi * i / 3), 0.));
    idx.push_back(std::uint32_t(i));
  }
  const SMF::Ring R(ring.data(), idx.data(), 6);
  SMF_CHECK(it.surface_irregularity(V3(0, 0, 0.2), R).flow().norm() <= 1e-15);
  const V3 x(0.2, 0.1, 0.);
  const auto U = it.surface_irregularity(x, R);
  SMF_CHECK(U.flow().dot(-x) > 0.);
  const auto moved = it.move(x, U, 0.01);
  SMF_CHECK(moved.status == SMF::Move_status::MOVED);
  SMF_CHECK_NEAR((moved.position - x).norm(), 0.02 * U.flow().norm(), 1e-15);
  SMF_CHECK(it.surface_irregularity(moved.position, R).flow().norm() < U.flow().norm());
}

// Degenerate neighbourhoods give a zero flow and a flag, never NaN.
void degenerate_neighbourhoods()
{
  std::vector<V3> line = {V3(0, 0, 0), V3(1, 0, 0), V3(2, 0, 0), V3(3, 0, 0)};
  std::vector<std::uint32_t> idx = {0, 1, 2, 3};
  const auto k = ct.surface_curvature(V3(1, 1, 0), SMF::Ring(line.data(), idx.data(), 4));
  SMF_CHECK(k.is_degenerate() && k.flow().allFinite());
  std::vector<V3> same(5, V3(1, 2, 3));
  std::vector<std::uint32_t> idx5 = {0, 1, 2, 3, 4};
  const auto z = ct.surface_curvature(V3(1, 2, 3), SMF::Ring(same.data(), idx5.data(), 5));
  SMF_CHECK(z.is_degenerate() && z.flow().allFinite());
  SMF_CHECK(ct.move(V3(1, 2, 3), z, 1.).status == SMF::Move_status::DEGENERATE);
  const auto c = ct.curve_curvature(V3(1, 0, 0), V3(0, 1, 0), V3(1, 0, 0));
  SMF_CHECK(c.is_degenerate() && c.flow().allFinite());
  SMF_CHECK(ct.move(V3(0, 1, 0), c, 1.).status == SMF::Move_status::DEGENERATE);
  SMF_CHECK(it.curve_irregularity(V3(1, 0, 0), V3(0, 1, 0), V3(1, 0, 0)).is_degenerate());
  SMF_CHECK(it.surface_irregularity(V3(0, 0, 0), SMF::Ring(same.data(), idx5.data(), 5)).is_degenerate());
}

// The batched estimate in lanes equals the scalar one bit for bit (unless
// multiply-adds may be fused, see same_arithmetic()), whatever
// the valences in a batch (padding), a partial batch, rings beyond the 16
// points held in place, and degenerate rings (too short, collinear, a point).
void lanes_equal_the_scalar_estimate()
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coordinate(-1., 1.);
  std::uniform_int_distribution<std::size_t> valence(0, 40), rings_in_batch(1, 4), kind(0, 9);
  std::vector<V3> points;
  std::vector<std::uint32_t> idx;
  std::size_t compared = 0, regular = 0;
  for(int trial = 0; trial < 400; ++trial)
  {
    const std::size_t count = rings_in_batch(rng);
    std::vector<std::size_t> begin;
    points.clear();
    idx.clear();
    for(std::size_t r = 0; r < count; ++r)
    {
      begin.push_back(idx.size());
      const std::size_t n = kind(rng) == 0 ? valence(rng) : 3 + valence(rng) % 8, shape = kind(rng);
      for(std::size_t i = 0; i < n; ++i)
      {
        const double a = 6.283185307179586 * double(i) / double(n);
        V3 p(std::cos(a) + 0.3 * coordinate(rng), std::sin(a) + 0.3 * coordinate(rng), 0.4 * coordinate(rng));
        if(shape == 0)
          p = V3(double(i), 0., 0.);  // collinear
        else if(shape == 1)
          p = V3(0.5, 0.5, 0.5);  // all at one point
        idx.push_back(std::uint32_t(points.size()));
        points.push_back(p);
      }
    }
    begin.push_back(idx.size());
    SMF::internal::Ring_batch<4> batch;
    std::vector<V3> centres;
    for(std::size_t r = 0; r < count; ++r)
      centres.push_back(V3(0.1 * coordinate(rng), 0.1 * coordinate(rng), 0.5 + 0.3 * coordinate(rng)));
    for(std::size_t r = 0; r < count; ++r)
      batch.add(centres[r], SMF::Ring(points.data(), idx.data() + begin[r], begin[r + 1] - begin[r]));
    batch.close();
    SMF_CHECK(batch.number_of_rings() == count);
    SMF::Kostliva_curvature_traits::Curvature lanes[4];
    SMF::internal::kostliva_surface_lanes<SMF::Kostliva_curvature_traits>(batch, lanes);
    for(std::size_t r = 0; r < count; ++r)
    {
      const SMF::Ring ring(points.data(), idx.data() + begin[r], begin[r + 1] - begin[r]);
      SMF_CHECK(batch.ring_size(r) == ring.size() && batch.size() >= ring.size());
      const auto k = ct.surface_curvature(centres[r], ring);
      const auto& b = lanes[r];
      for(int a = 0; a < 3; ++a)
        SMF_CHECK(same_arithmetic(k.H[a], b.H[a]) && same_arithmetic(k.w[a], b.w[a]));
      SMF_CHECK(same_arithmetic(k.rho, b.rho) && same_arithmetic(k.one_minus_rho, b.one_minus_rho));
      SMF_CHECK(k.degenerate == b.degenerate && b.flow().allFinite());
      ++compared;
      regular += !k.degenerate;
    }
  }
  SMF_CHECK(regular > compared / 2 && regular < compared);  // both kinds were compared
}

int main()
{
  return run_tests({{"H = 1/r on regular polyhedra", regular_polyhedra},
                    {"H = 1/r on regular polygons", regular_polygon},
                    {"pyramid apex H = 1.5h/(a^2+h^2)", pyramid_apex},
                    {"valence-6 sphere H -> 1/r", fine_sphere},
                    {"curve irregularity step (1 - lambda_u)", curve_irregularity_step},
                    {"surface irregularity", surface_irregularity},
                    {"degenerate neighbourhoods", degenerate_neighbourhoods},
                    {"the estimate in lanes equals the scalar one", lanes_equal_the_scalar_estimate}});
}
