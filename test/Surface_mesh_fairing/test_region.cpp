// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// fair_mesh(faces, tm, np): only the vertices of the region move; its border
// is held, or faired as a curve with fair_region_border.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace P = SMF::parameters;

typedef Mesh::Face_index face_descriptor;

// The faces all of whose vertices satisfy `inside`.
std::vector<face_descriptor> faces_where(const Mesh& m, const std::function<bool(const Point&)>& inside)
{
  std::vector<face_descriptor> region;
  for(auto f : faces(m))
  {
    bool all = true;
    for(auto v : vertices_around_face(halfedge(f, m), m))
      all = all && inside(m.point(v));
    if(all)
      region.push_back(f);
  }
  return region;
}

enum class Place { OUTSIDE, BORDER, INTERIOR };

// Where each vertex is with respect to the region.
std::vector<Place> places(const Mesh& m, const std::vector<face_descriptor>& region)
{
  std::vector<std::size_t> in(num_vertices(m), 0), all(num_vertices(m), 0);
  std::set<face_descriptor> r(region.begin(), region.end());
  for(auto f : faces(m))
    for(auto v : vertices_around_face(halfedge(f, m), m))
    {
      ++all[std::size_t(v)];
      in[std::size_t(v)] += r.count(f);
    }
  std::vector<Place> p;
  for(std::size_t v = 0; v < num_vertices(m); ++v)
    p.push_back(in[v] == 0 ? Place::OUTSIDE : in[v] < all[v] ? Place::BORDER : Place::INTERIOR);
  return p;
}

Mesh noisy_sphere()
{
  Mesh m = make_sphere(3, 1.);
  add_noise(m, 0.2 * mean_edge_length(m), 21);
  return m;
}

// The cap z > 0.3 of a noisy sphere: outside and border vertices keep their
// exact positions, the interior is faired; with fair_region_border the
// border moves too, and the outside still does not.
void region_of_a_sphere()
{
  const Mesh noisy = noisy_sphere();
  const std::vector<face_descriptor> region = faces_where(noisy, [](const Point& p) { return p.z() > 0.3; });
  const std::vector<Place> place = places(noisy, region);
  for(const bool fair_border : {false, true})
  {
    Mesh m = noisy;
    const auto s = SMF::fair_mesh(region, m, P::number_of_iterations(20).fair_region_border(fair_border));
    std::size_t moved[3] = {0, 0, 0}, count[3] = {0, 0, 0};
    double before = 0., after = 0.;
    for(auto v : vertices(m))
    {
      const std::size_t i = std::size_t(v), k = std::size_t(place[i]);
      ++count[k];
      moved[k] += m.point(v) != noisy.point(v);
      if(place[i] == Place::INTERIOR)
      {
        before += std::abs(std::sqrt((noisy.point(v) - CGAL::ORIGIN).squared_length()) - 1.);
        after += std::abs(std::sqrt((m.point(v) - CGAL::ORIGIN).squared_length()) - 1.);
      }
    }
    std::cout << "  fair_region_border(" << fair_border << "): " << moved[2] << "/" << count[2] << " interior, "
              << moved[1] << "/" << count[1] << " border, " << moved[0] << "/" << count[0]
              << " outside vertices moved; interior distance to the sphere " << before / double(count[2]) << " -> "
              << after / double(count[2]) << std::endl;
    SMF_CHECK(moved[0] == 0 && moved[2] == count[2]);
    SMF_CHECK(fair_border ? moved[1] == count[1] : moved[1] == 0);
    SMF_CHECK(after < 0.6 * before);
    SMF_CHECK(s.number_of_moving_inner_vertices == count[2]);
    SMF_CHECK(s.number_of_moving_curve_vertices == (fair_border ? count[1] : 0));
    SMF_CHECK(s.number_of_curves == (fair_border ? 1u : 0u));
  }
}

// All faces as the region is fair_mesh(tm); no face moves nothing.
void whole_and_empty_regions()
{
  Mesh a = noisy_sphere(), b = a, c = a;
  const auto np = P::number_of_iterations(6);
  SMF::fair_mesh(a, np);
  SMF::fair_mesh(faces(b), b, np);
  SMF_CHECK(positions(a) == positions(b));
  const std::vector<face_descriptor> none;
  const auto s = SMF::fair_mesh(none, c, np);
  SMF_CHECK(positions(c) == positions(noisy_sphere()));
  SMF_CHECK(s.number_of_moving_inner_vertices == 0 && s.number_of_iterations == 0);
}

// The half x < 0.2 of an open patch: the part of the boundary in the region
// is an open curve whose ends, on the held border, stay; with
// fair_region_border the two make one closed curve.
void region_meeting_the_boundary()
{
  Mesh noisy = make_patch(12, [](double x, double y) { return 0.2 * x * y; });
  add_noise(noisy, 0.1 * mean_edge_length(noisy), 23);
  const std::vector<face_descriptor> region = faces_where(noisy, [](const Point& p) { return p.x() < 0.2; });
  const std::vector<Place> place = places(noisy, region);
  Mesh held = noisy, faired = noisy;
  const auto s_held = SMF::fair_mesh(region, held, P::number_of_iterations(10));
  const auto s_faired = SMF::fair_mesh(region, faired, P::number_of_iterations(10).fair_region_border(true));
  SMF_CHECK(s_held.number_of_curves == 1 && s_held.number_of_corners == 2);
  SMF_CHECK(s_faired.number_of_curves == 1 && s_faired.number_of_corners == 0);
  std::size_t boundary_moved = 0;
  for(auto v : vertices(noisy))
  {
    const Place p = place[std::size_t(v)];
    if(p != Place::INTERIOR)
      SMF_CHECK(held.point(v) == noisy.point(v));
    if(p == Place::OUTSIDE)
      SMF_CHECK(faired.point(v) == noisy.point(v));
    if(p == Place::INTERIOR && CGAL::is_border(v, noisy))
      boundary_moved += held.point(v) != noisy.point(v);
  }
  SMF_CHECK(boundary_moved > 0 && boundary_moved == s_held.number_of_moving_curve_vertices);
}

// The region overload and the whole-mesh overload are told apart for named
// (lvalue) packs and ranges, whatever their constness.
void overloads_with_named_arguments()
{
  Mesh a = noisy_sphere(), b = a, c = a;
  auto np = P::number_of_iterations(3).curvature_diffusion_rate(0.2);
  const auto const_np = np;
  std::vector<face_descriptor> region(faces(a).begin(), faces(a).end());
  SMF::fair_mesh(a, np);
  SMF::fair_mesh(region, b, const_np);
  SMF::fair_mesh(region, c);
  SMF_CHECK(positions(a) == positions(b));
  SMF_CHECK(positions(c) != positions(a));
}

int main()
{
  return run_tests({{"a cap of a sphere: border held, or faired", region_of_a_sphere},
                    {"whole and empty regions", whole_and_empty_regions},
                    {"a region meeting the boundary", region_meeting_the_boundary},
                    {"overloads with named packs and ranges", overloads_with_named_arguments}});
}
