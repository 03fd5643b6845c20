// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The root of the step-4 quadratic, checked against an independent reference:
// bisection on the exact curvature along the move line, evaluated from the
// definitions eq. (10) and eq. (4) written out here, not from the traits.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/Kostliva_curvature_traits.h>
#include <CGAL/Surface_mesh_fairing/internal/quadratic_root.h>

#include <Eigen/Eigenvalues>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
typedef SMF::Vector_3d V3;

const SMF::Kostliva_curvature_traits ct;

// Relative tolerance on the reproduced curvature, |H(alpha) - H'| / max(|H'|, H),
// widened where the curvature is so steep along the line that the uncertainty
// of the position (1e-15 relative, times cond(B) for the ring's centre)
// changes it by more.
constexpr double curvature_tolerance = 1e-9;

typedef Eigen::Matrix<long double, 3, 1> V3L;

V3L wide(const V3& v) { return v.cast<long double>(); }

// Eq. (10) from its definition, 3/2 sum B_i (x - x_i) / sum (x - x_i)^T B_i (x - x_i),
// in long double: near the centre of a ring the sum cancels, and the reference
// must not lose the digits the traits are checked for.
V3 surface_flow(const V3& x, const std::vector<V3>& ring)
{
  V3L num = V3L::Zero();
  long double den = 0.;
  for(std::size_t i = 0; i < ring.size(); ++i)
  {
    const V3L b = wide(ring[i]) - wide(ring[(i + 1) % ring.size()]);
    const V3L e = wide(x) - wide(ring[i]);
    const V3L Be = b.squaredNorm() * e - b.dot(e) * b;
    num += Be;
    den += e.dot(Be);
  }
  return (1.5L * num / den).cast<double>();
}

// Eq. (4): 2 (d1 + d2) / (d1^2 + d2^2), in long double as above.
V3 curve_flow(const V3& prev, const V3& x, const V3& next)
{
  const V3L d1 = wide(x) - wide(prev), d2 = wide(x) - wide(next);
  return (2.L * (d1 + d2) / (d1.squaredNorm() + d2.squaredNorm())).cast<double>();
}

// The signed curvature at a point, positive on the side of the flow at x,
// and along the move line x + alpha dir.
struct Line
{
  std::function<V3(const V3&)> flow_at;
  V3 x, dir, reference;
  double at(const V3& p) const
  {
    const V3 H = flow_at(p);
    return H.dot(reference) < 0. ? -H.norm() : H.norm();
  }
  double operator()(double alpha) const { return at(x + alpha * dir); }
};

// Bisection of line(alpha) = target on [lo, hi], where line increases.
double bisect(const Line& line, double target, double lo, double hi)
{
  for(int i = 0; i < 200; ++i)
  {
    const double mid = 0.5 * (lo + hi);
    (line(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Tally
{
  std::size_t checked = 0, unreachable = 0;
  double worst_curvature_error = 0., worst_alpha_error = 0.;
};

// One case: the traits' move versus the reference on the accepted interval
// (centre, half_width) of alpha, with t = 1 + alpha / step the scale of x - centre.
void check_case(const Line& line, double H, double target, double centre, double half_width,
                double position_uncertainty, const SMF::Move_result& r, Tally& tally)
{
  // The reference peak: the largest signed curvature over the interval,
  // sampled, then refined by golden-section search around the best sample.
  int best = 1;
  for(int i = 1; i < 400; ++i)
    if(line(centre + half_width * (2. * i / 400. - 1.)) > line(centre + half_width * (2. * best / 400. - 1.)))
      best = i;
  double a = centre + half_width * (2. * (best - 1) / 400. - 1.);
  double b = centre + half_width * (2. * (best + 1) / 400. - 1.);
  const double g = 0.5 * (std::sqrt(5.) - 1.);
  for(int i = 0; i < 200; ++i)
  {
    const double c = b - g * (b - a), d = a + g * (b - a);
    (line(c) > line(d) ? b : a) = line(c) > line(d) ? d : c;
  }
  const double peak = line(0.5 * (a + b));
  const double scale = std::max(std::abs(target), H);
  if(std::abs(target) > peak * (1. + 1e-6))
  {
    SMF_CHECK(r.status == SMF::Move_status::NO_ADMISSIBLE_ROOT);
    ++tally.unreachable;
    return;
  }
  if(std::abs(target) > peak * (1. - 1e-6))
    return;  // within sampling error of the peak: either answer is right
  SMF_CHECK(r.status == SMF::Move_status::MOVED);
  // On the accepted interval the signed curvature rises from -peak to +peak.
  const double lo = centre - half_width, hi = centre + half_width;
  const double reference_alpha = bisect(line, target, lo, hi);
  const V3& x = line.x;
  const V3& dir = line.dir;
  const double alpha = (r.position - x).dot(dir) / dir.squaredNorm();
  // What the conditioning of the problem explains: the slope of the
  // curvature along the line times the uncertainty of the position.
  const double h = 1e-7 * half_width;
  const double slope = std::abs(line(alpha + h) - line(alpha - h)) / (2. * h);
  const double rounding = slope * position_uncertainty / dir.norm();
  const double reached = line.at(r.position);
  const double curvature_error = std::abs(reached - target) / (scale + rounding / curvature_tolerance);
  if(!(curvature_error <= curvature_tolerance))
    std::cout << "  H " << H << ", target " << target << ", peak " << peak << ", alpha " << alpha
              << " (bisection " << reference_alpha << ") in " << centre << " +- " << half_width
              << ", reached " << reached << ", slope " << slope << std::endl;
  SMF_CHECK(curvature_error <= curvature_tolerance);
  SMF_CHECK(std::abs(alpha - centre) < half_width);
  tally.worst_curvature_error = std::max(tally.worst_curvature_error, curvature_error);
  tally.worst_alpha_error = std::max(tally.worst_alpha_error, std::abs(alpha - reference_alpha) / half_width);
  ++tally.checked;
}

// The printed quadratic of step 4 in alpha, A alpha^2 + B alpha + C = 0, must
// hold for the alpha the traits chose, to rounding of its terms and of alpha
// (read back from positions, so known to about 1e-15 absolutely).
void check_printed_quadratic(double A, double B, double C, double alpha)
{
  const double residual = A * alpha * alpha + B * alpha + C;
  const double size = std::abs(A) * alpha * alpha + std::abs(B) * std::abs(alpha) + std::abs(C);
  SMF_CHECK(std::abs(residual) <= 1e-9 * size + 1e-13 * (std::abs(A) + std::abs(B)));
}

void check_surface(const V3& x, const std::vector<V3>& ring, double target, Tally& tally)
{
  std::vector<std::uint32_t> idx(ring.size());
  for(std::size_t i = 0; i < ring.size(); ++i)
    idx[i] = std::uint32_t(i);
  const auto k = ct.surface_curvature(x, SMF::Ring(ring.data(), idx.data(), ring.size()));
  if(k.is_degenerate() || !(k.rho > 0.))
    return;
  const V3 H0 = surface_flow(x, ring);
  SMF_CHECK((H0 - k.flow()).norm() <= 1e-9 * H0.norm());
  // Alg. 2's substitution as printed: B, b, c, d = c - b^T B^-1 b, x_hat = B x - b.
  Eigen::Matrix3d B = Eigen::Matrix3d::Zero();
  V3 b = V3::Zero();
  double c = 0.;
  for(std::size_t i = 0; i < ring.size(); ++i)
  {
    const V3 bi = ring[i] - ring[(i + 1) % ring.size()];
    const Eigen::Matrix3d Bi = bi.squaredNorm() * Eigen::Matrix3d::Identity() - bi * bi.transpose();
    B += Bi;
    b += Bi * ring[i];
    c += ring[i].dot(Bi * ring[i]);
  }
  const double d = c - b.dot(B.ldlt().solve(b));
  const V3 x_hat = B * x - b;
  const V3 v = B.ldlt().solve(x_hat);
  const double q = x_hat.dot(v);
  const double P = q / (q + d);
  const double half_width = std::sqrt(k.one_minus_rho / k.rho);
  if(d > 1e-6 * c)  // the printed d cancels otherwise
    SMF_CHECK_NEAR(half_width, std::sqrt(d / q), 1e-6 * std::sqrt(d / q));
  const Line line{[&](const V3& p) { return surface_flow(p, ring); }, x, v, H0};
  const SMF::Move_result r = ct.move(x, k, target);
  // The centre B^-1 b of the ring is known to cond(B) eps |v|.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(B);
  const double cond = eigen.eigenvalues().maxCoeff() / eigen.eigenvalues().minCoeff();
  check_case(line, H0.norm(), target, -1., half_width, 1e-15 * (x.norm() + cond * v.norm()), r, tally);
  if(r.status == SMF::Move_status::MOVED && d > 1e-6 * c)
    check_printed_quadratic(target * P, 2. * target * P - H0.norm(), target - H0.norm(),
                            (r.position - x).dot(v) / v.squaredNorm());
}

void check_curve(const V3& prev, const V3& x, const V3& next, double target, Tally& tally)
{
  const auto k = ct.curve_curvature(prev, x, next);
  if(k.is_degenerate() || !(k.rho > 0.))
    return;
  const V3 H0 = curve_flow(prev, x, next);
  SMF_CHECK((H0 - k.flow()).norm() <= 1e-12 * H0.norm());
  // Alg. 1 step 4 as printed, with P, Q and cos(phi).
  const V3 d1 = x - prev, d2 = x - next, s = d1 + d2;
  const double P = d1.dot(d2) / (d1.squaredNorm() + d2.squaredNorm());
  const double Q = d1.norm() / d2.norm() + d2.norm() / d1.norm();
  const double cos_phi = d1.dot(d2) / (d1.norm() * d2.norm());
  const double printed_half_width = 0.5 * std::sqrt((Q - 2. * cos_phi) / (Q + 2. * cos_phi));
  const double half_width = 0.5 * std::sqrt(k.one_minus_rho / k.rho);
  // The printed form cancels when Q + 2 cos(phi) -> 0 (x near the chord midpoint).
  if(Q + 2. * cos_phi > 1e-3)
    SMF_CHECK_NEAR(half_width, printed_half_width, 1e-9 * printed_half_width);
  const Line line{[&](const V3& p) { return curve_flow(prev, p, next); }, x, s, H0};
  const SMF::Move_result r = ct.move(x, k, target);
  check_case(line, H0.norm(), target, -0.5, half_width, 1e-15 * (x.norm() + s.norm()), r, tally);
  if(r.status == SMF::Move_status::MOVED && Q + 2. * cos_phi > 1e-3)
  {
    const double A = 2. * target + 4. * target * P;
    check_printed_quadratic(A, A - 2. * H0.norm(), target - H0.norm(),
                            (r.position - x).dot(s) / s.squaredNorm());
  }
}

// Targets relative to the current H: equal, nearby, negative, large.
double random_target(std::mt19937& rng, double H)
{
  std::uniform_real_distribution<double> u(-3., 3.);
  switch(rng() % 5)
  {
    case 0: return H;
    case 1: return H * (1. + 0.1 * u(rng));
    case 2: return -H * std::abs(u(rng));
    default: return H * u(rng);
  }
}

void random_surface_rings()
{
  std::mt19937 rng(2008);
  std::uniform_real_distribution<double> u(0., 1.);
  Tally tally;
  for(int trial = 0; trial < 10000; ++trial)
  {
    const std::size_t n = 3 + rng() % 10;
    std::vector<double> angle(n);
    for(double& a : angle)
      a = 2. * std::acos(-1.) * u(rng);
    std::sort(angle.begin(), angle.end());
    std::vector<V3> ring;
    for(double a : angle)
    {
      const double r = 0.3 + 1.2 * u(rng);
      ring.push_back(V3(r * std::cos(a), r * std::sin(a), 0.4 * (u(rng) - 0.5)));
    }
    const V3 x(0.3 * (u(rng) - 0.5), 0.3 * (u(rng) - 0.5), 1.5 * (u(rng) - 0.3));
    const double H = surface_flow(x, ring).norm();
    check_surface(x, ring, random_target(rng, H), tally);
  }
  std::cout << "  surface: " << tally.checked << " roots checked, " << tally.unreachable
            << " unreachable targets, worst relative curvature error " << tally.worst_curvature_error
            << ", worst alpha difference to bisection (relative to the interval) "
            << tally.worst_alpha_error << std::endl;
  SMF_CHECK(tally.checked > 5000 && tally.unreachable > 100);
}

void random_curve_vertices()
{
  std::mt19937 rng(1970);
  std::uniform_real_distribution<double> u(-1., 1.);
  Tally tally;
  for(int trial = 0; trial < 10000; ++trial)
  {
    const V3 prev(u(rng) - 1.5, u(rng), u(rng)), next(u(rng) + 1.5, u(rng), u(rng));
    const V3 x(u(rng), u(rng), u(rng));
    const double H = curve_flow(prev, x, next).norm();
    check_curve(prev, x, next, random_target(rng, H), tally);
  }
  std::cout << "  curve: " << tally.checked << " roots checked, " << tally.unreachable
            << " unreachable targets, worst relative curvature error " << tally.worst_curvature_error
            << ", worst alpha difference to bisection (relative to the interval) "
            << tally.worst_alpha_error << std::endl;
  SMF_CHECK(tally.checked > 5000 && tally.unreachable > 100);
}

// Crafted cases on a hexagonal pyramid (peak at apex height = apothem).
void crafted_cases()
{
  const double pi = std::acos(-1.);
  std::vector<V3> hexagon;
  for(int i = 0; i < 6; ++i)
    hexagon.push_back(V3(std::cos(pi * i / 3), std::sin(pi * i / 3), 0.));
  const double a = std::cos(pi / 6);
  const double peak = 1.5 * a / (2. * a * a);  // H at h = a
  Tally tally;
  for(double h : {0.01, 0.3, 0.8, 2., 5.})  // below and beyond the peak height
  {
    const V3 x(0, 0, h);
    const double H = 1.5 * h / (a * a + h * h);
    for(double target : {H, 0.999999 * peak, 1.001 * peak, 2. * peak, -0.5 * peak, 0., 1e-9 * H})
      check_surface(x, hexagon, target, tally);
  }
  // Target equal to current on the ascending branch: the vertex does not move.
  {
    std::vector<std::uint32_t> idx = {0, 1, 2, 3, 4, 5};
    const SMF::Ring R(hexagon.data(), idx.data(), 6);
    const V3 x(0, 0, 0.3);
    const auto k = ct.surface_curvature(x, R);
    const auto r = ct.move(x, k, k.flow().norm());
    SMF_CHECK(r.status == SMF::Move_status::MOVED && (r.position - x).norm() <= 1e-15);
    // Beyond the peak, the same target comes back to the ascending branch.
    const V3 y(0, 0, 3.);
    const auto ky = ct.surface_curvature(y, R);
    const auto ry = ct.move(y, ky, ky.flow().norm());
    SMF_CHECK(ry.status == SMF::Move_status::MOVED);
    SMF_CHECK_NEAR(ry.position[2], a * a / 3., 1e-12);  // h' with h h' = a^2
  }
  // Nearly flat rings: P -> 0, the quadratic is almost linear.
  for(double h : {1e-6, 1e-9, 1e-12})
    check_surface(V3(0.01, 0, h), hexagon, 0.5, tally);
  // Near-degenerate d: an almost colinear curve, and a thin ring.
  check_curve(V3(-1, 0, 0), V3(0, 1e-7, 0), V3(1, 1e-9, 0), 1e-7, tally);
  check_curve(V3(-1, 0, 0), V3(1e-3, 1e-5, 0), V3(1, 0, 0), 0., tally);
  std::vector<V3> thin = {V3(-1, 0, 0), V3(0, 1e-4, 0), V3(1, 0, 0), V3(0, -1e-4, 0)};
  check_surface(V3(0, 0, 1e-3), thin, 0.5, tally);
  SMF_CHECK(tally.checked >= 25 && tally.unreachable >= 5);
  std::cout << "  crafted: " << tally.checked << " roots checked, " << tally.unreachable
            << " unreachable, worst relative curvature error " << tally.worst_curvature_error << std::endl;
}

// The solver itself: no cancellation when b^2 >> 4ac, the linear case.
void stable_quadratic()
{
  using SMF::internal::solve_quadratic;
  const auto r = solve_quadratic(1., -1e8, 1.);  // roots 1e8 and 1e-8
  SMF_CHECK(r.count == 2);
  SMF_CHECK_NEAR(std::min(r.root[0], r.root[1]), 1e-8, 1e-22);
  SMF_CHECK_NEAR(std::max(r.root[0], r.root[1]), 1e8, 1e-6);
  const auto lin = solve_quadratic(0., 2., -1.);
  SMF_CHECK(lin.count == 1 && lin.root[0] == 0.5);
  SMF_CHECK(solve_quadratic(1., 0., 1.).count == 0);
  SMF_CHECK(solve_quadratic(0., 0., 1.).count == 0);
  const auto tiny = solve_quadratic(1e-300, 1., -1.);  // ~ linear: root 1
  SMF_CHECK(tiny.count == 2 && (std::abs(tiny.root[0] - 1.) < 1e-15 || std::abs(tiny.root[1] - 1.) < 1e-15));
  double alpha = 42.;
  SMF_CHECK(!SMF::internal::admissible_root(1., 0., -4., 0., 1., alpha) && alpha == 42.);  // roots +-2
  SMF_CHECK(SMF::internal::admissible_root(1., 0., -4., 2., 0.5, alpha) && alpha == 2.);
}

int main()
{
  std::cout.precision(3);
  return run_tests({{"stable quadratic", stable_quadratic},
                    {"10,000 random surface rings vs bisection", random_surface_rings},
                    {"10,000 random curve vertices vs bisection", random_curve_vertices},
                    {"crafted cases", crafted_cases}});
}
