// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Laplacian_curvature_traits (the second FairingCurvatureTraits model) has
// the properties its documentation states, and presets::accurate(), which
// uses it, fairs a noisy sphere without shrinking it.
#include <smf_test/rings.h>

#include <CGAL/Surface_mesh_fairing/Laplacian_curvature_traits.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/presets.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <algorithm>
#include <random>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef SMF::Vector_3d V3;

const SMF::Laplacian_weights both[] = {SMF::Laplacian_weights::COTANGENT, SMF::Laplacian_weights::UNIFORM};

// Property (2): H = 1/r on a fine sphere (valence-6 vertices), pointing outwards;
// the LENGTH flow is the umbrella vector, the sagitta e^2 / (2r) of the ring.
void sphere_curvature()
{
  {
    const Mesh m = make_sphere(4, 2.);
    const auto rc = rings_of(m);
    const SMF::Laplacian_curvature_traits length(SMF::Laplacian_weights::UNIFORM, true, SMF::Laplacian_magnitude::UMBRELLA_LENGTH);
    const SMF::Laplacian_curvature_traits curvature(SMF::Laplacian_weights::UNIFORM, true);
    for(auto v : rc.surface_moving)
    {
      const SMF::Ring ring = rc.ring_of(v, rc.x);
      const auto k = length.surface_curvature(rc.x[v], ring);
      double e2 = 0.;
      for(std::size_t i = 0; i < ring.size(); ++i) e2 += (ring[i] - rc.x[v]).squaredNorm();
      e2 /= double(ring.size());
      SMF_CHECK(k.flow().dot(rc.x[v]) > 0.);
      SMF_CHECK_NEAR(2. * k.flow().norm() / e2, curvature.surface_curvature(rc.x[v], ring).flow().norm(), 1e-9);
    }
  }
  const double r = 2.;
  const Mesh m = make_sphere(4, r);
  const auto rc = rings_of(m);
  for(SMF::Laplacian_weights w : both)
    for(bool normal : {false, true})
    {
      const SMF::Laplacian_curvature_traits ct(w, normal);
      std::vector<double> H;
      for(auto v : rc.surface_moving)
        if(rc.ring_begin[v + 1] - rc.ring_begin[v] == 6)
        {
          const auto k = ct.surface_curvature(rc.x[v], rc.ring_of(v, rc.x));
          SMF_CHECK(!k.is_degenerate());
          SMF_CHECK(k.flow().dot(rc.x[v]) > 0.);
          H.push_back(r * k.flow().norm());
        }
      std::sort(H.begin(), H.end());
      std::cout << "  " << (w == SMF::Laplacian_weights::UNIFORM ? "uniform" : "cotangent") << (normal ? " normal" : "")
                << ", valence-6 H * r: min " << H.front() << ", median " << H[H.size() / 2] << ", max " << H.back()
                << std::endl;
      SMF_CHECK_NEAR(H[H.size() / 2], 1., 0.02);
      // Uniform weights are exact on regular rings only (up to 1.37 beside the valence-5 vertices).
      if(w == SMF::Laplacian_weights::COTANGENT) SMF_CHECK(H.front() > 0.99 && H.back() < 1.01);
    }
}

// A rigid motion and a uniform scaling of the ring: the flow turns with it and
// scales by 1/s, the move is the moved move.
void equivariance()
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1., 1.);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.9, V3(1, 2, -1).normalized()).toRotationMatrix();
  const V3 shift(3., -7., 11.);
  for(int trial = 0; trial < 200; ++trial)
  {
    std::vector<V3> p(7), q(7);
    for(int i = 0; i < 6; ++i)
    {
      const double a = 2. * std::acos(-1.) * i / 6.;
      p[i] = V3(std::cos(a) + 0.2 * u(rng), std::sin(a) + 0.2 * u(rng), 0.3 * u(rng));
    }
    p[6] = V3(0.2 * u(rng), 0.2 * u(rng), 0.4 * u(rng));
    for(double s : {1e-3, 1., 250.})
    {
      for(int i = 0; i < 7; ++i) q[i] = s * (R * p[i]) + shift;
      const std::uint32_t idx[6] = {0, 1, 2, 3, 4, 5};
      for(SMF::Laplacian_weights w : both)
        for(bool normal : {false, true})
          for(SMF::Laplacian_magnitude h : {SMF::Laplacian_magnitude::CURVATURE, SMF::Laplacian_magnitude::UMBRELLA_LENGTH})
        {
          const SMF::Laplacian_curvature_traits ct(w, normal, h);
          const auto k = ct.surface_curvature(p[6], SMF::Ring(p.data(), idx, 6));
          const auto l = ct.surface_curvature(q[6], SMF::Ring(q.data(), idx, 6));
          if(k.is_degenerate()) continue;
          SMF_CHECK(!l.is_degenerate());
          const double f = h == SMF::Laplacian_magnitude::UMBRELLA_LENGTH ? s : 1. / s;  // a length or a curvature
          SMF_CHECK((l.flow() - R * k.flow() * f).norm() <= 1e-9 * k.flow().norm() * f);
          const double target = 0.6 * k.flow().norm();
          const auto a = ct.move(p[6], k, target), b = ct.move(q[6], l, target * f);
          SMF_CHECK(a.status == b.status);
          if(a.status == SMF::Move_status::MOVED)
            SMF_CHECK((b.position - (s * (R * a.position) + shift)).norm() <= 1e-9 * s);
        }
    }
  }
}

// Step 4 reaches the target on a smooth ring (to first order), normal moves
// go along the ring normal, a target beyond the reach keeps the vertex, and a
// flat ring of zero area is degenerate.
void moves()
{
  const Mesh m = make_sphere(4, 1.);
  const auto rc = rings_of(m);
  const auto v = rc.surface_moving[100];
  const SMF::Ring ring = rc.ring_of(v, rc.x);
  V3 normal = V3::Zero();
  for(std::size_t i = 0; i < ring.size(); ++i)
    normal += (ring[i] - rc.x[v]).cross(ring[(i + 1) % ring.size()] - rc.x[v]);
  normal.normalize();
  for(SMF::Laplacian_weights w : both)
    for(bool normal_moves : {false, true})
      for(SMF::Laplacian_magnitude h : {SMF::Laplacian_magnitude::CURVATURE, SMF::Laplacian_magnitude::UMBRELLA_LENGTH})
    {
      const SMF::Laplacian_curvature_traits ct(w, normal_moves, h);
      const auto k = ct.surface_curvature(rc.x[v], ring);
      const double H = k.flow().norm();
      for(double f : {0.5, 0.9, -0.3})
      {
        const auto r = ct.move(rc.x[v], k, f * H);
        SMF_CHECK(r.status == SMF::Move_status::MOVED);
        const auto after = ct.surface_curvature(r.position, ring);
        SMF_CHECK_NEAR(after.flow().dot(k.flow()) / H, f * H, 0.02 * H);
        if(normal_moves) SMF_CHECK((r.position - rc.x[v]).cross(normal).norm() <= 1e-12);
      }
      SMF_CHECK(ct.move(rc.x[v], k, 1e6 * H).status == SMF::Move_status::NO_ADMISSIBLE_ROOT);
    }
  const std::vector<V3> line = {V3(0, 0, 0), V3(1, 0, 0), V3(2, 0, 0), V3(3, 0, 0)};
  const std::uint32_t idx[3] = {1, 2, 3};
  for(SMF::Laplacian_weights w : both)
  {
    const SMF::Laplacian_curvature_traits ct(w);
    const auto k = ct.surface_curvature(line[0], SMF::Ring(line.data(), idx, 3));
    SMF_CHECK(k.is_degenerate() && k.flow().allFinite());
    SMF_CHECK(ct.move(line[0], k, 1.).status == SMF::Move_status::DEGENERATE);
  }
}

// The preset keeps the volume of a noisy sphere within 0.1 % and brings it
// closer to the sphere.
void accurate_preset()
{
  auto noisy = [] {
    Mesh m = make_sphere(4, 1.);
    add_noise(m, 0.2 * mean_edge_length(m), 5);
    return m;
  };
  const Mesh input = noisy();
  Mesh m = input;
  const SMF::Fairing_statistics s = SMF::fair_mesh(m, SMF::presets::accurate());
  SMF_CHECK(s.number_of_iterations <= 40);
  const double volume_change = PMP::volume(m) / PMP::volume(input) - 1.;
  std::cout << "  accurate: RMS distance " << rms_sphere_distance(input, 1.) << " -> " << rms_sphere_distance(m, 1.)
            << ", volume change " << 100. * volume_change << " %" << std::endl;
  SMF_CHECK(std::abs(volume_change) < 1e-3);
  SMF_CHECK(rms_sphere_distance(m, 1.) < 0.5 * rms_sphere_distance(input, 1.));
}

int main()
{
  return run_tests({{"H = 1/r on a fine sphere", sphere_curvature},
                    {"equivariance", equivariance},
                    {"step-4 moves", moves},
                    {"presets::accurate()", accurate_preset}});
}
