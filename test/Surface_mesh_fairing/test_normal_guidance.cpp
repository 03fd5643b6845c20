// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// use_normal_guidance on a noisy cube, whose 12 creases are not given: off,
// it changes nothing; on, it keeps the creases (lower normal error than the
// noise preset), folds no face the noise left unfolded, keeps the volume and
// fairs a boundary loop as a curve of its own size (and on CGAL's fandisk
// and couplingdown, folds no more faces than the noise); a bad sigma throws
// before the mesh changes; the parallel sweeps agree with the sequential ones.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_triangle_soup.h>
#include <CGAL/Surface_mesh_fairing/presets.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <limits>
#include <set>
#include <string>
#include <random>

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace P = SMF::parameters;

// Gaussian noise of standard deviation sigma along each vertex normal, as
// the standard noisy CAD sets have it.
void add_normal_noise(Mesh& m, double sigma, unsigned int seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0., sigma);
  std::vector<Vector> normal;
  for(auto v : vertices(m))
    normal.push_back(PMP::compute_vertex_normal(v, m));
  for(auto v : vertices(m))
    m.point(v) = m.point(v) + n(rng) * normal[std::size_t(v)];
}

Mesh noisy_cube()
{
  Mesh m = make_cube(12);
  add_normal_noise(m, 0.3 * mean_edge_length(m), 7);
  return m;
}

// The mean angle in degrees between the face normals of m and of the same faces of `clean`,
// and how many point against them.
std::pair<double, std::size_t> normal_error(const Mesh& m, const Mesh& clean)
{
  double sum = 0.;
  std::size_t flips = 0;
  for(auto f : faces(m))
  {
    const double c = PMP::compute_face_normal(f, m) * PMP::compute_face_normal(f, clean);
    sum += std::acos(std::max(-1., std::min(1., c))) * 180. / CGAL_PI;
    flips += c < 0. ? 1 : 0;
  }
  return {sum / double(num_faces(m)), flips};
}

auto guided() { return SMF::presets::noise().irregularity_diffusion_rate(0.2).use_normal_guidance(true); }

void check_off_is_the_paper()
{
  Mesh a = noisy_cube(), b = a, c = a;
  const SMF::Fairing_statistics sa = SMF::fair_mesh(a, SMF::presets::noise());
  const SMF::Fairing_statistics sb = SMF::fair_mesh(b, SMF::presets::noise().use_normal_guidance(false));
  SMF::fair_mesh(c, guided());
  const std::vector<Point> pa = positions(a), pb = positions(b), pc = positions(c);
  for(std::size_t i = 0; i < pa.size(); ++i)
    for(int d = 0; d < 3; ++d)
      SMF_CHECK(std::memcmp(&pa[i][d], &pb[i][d], sizeof(double)) == 0);
  SMF_CHECK(sa.number_of_iterations == sb.number_of_iterations && sb.number_of_normal_field_iterations == 0);
  SMF_CHECK(pa != pc);
}

void check_keeps_the_creases()
{
  const Mesh clean = make_cube(12), noisy = noisy_cube();
  Mesh paper = noisy, ours = noisy;
  SMF::fair_mesh(paper, SMF::presets::noise());
  SMF::Fairing_statistics s = SMF::fair_mesh(ours, guided());
  const auto before = normal_error(noisy, clean), without = normal_error(paper, clean), with = normal_error(ours, clean);
  std::cout << "normal error noisy " << before.first << " noise preset " << without.first << " guided " << with.first
            << "; flips " << before.second << " " << without.second << " " << with.second << "; field iterations "
            << s.number_of_normal_field_iterations << " of " << s.number_of_iterations << std::endl;
  SMF_CHECK(with.first < 0.5 * without.first);
  SMF_CHECK(with.second <= before.second);
  SMF_CHECK(s.number_of_normal_field_iterations > 0 && s.number_of_normal_field_iterations < s.number_of_iterations);
  SMF_CHECK_NEAR(PMP::volume(ours) / PMP::volume(clean), 1., 0.005);
}

// A mesh of CGAL's data set with noise of 0.3 E, per coordinate or along the
// normal, faired by presets::cad(): the normal error and folds of the noisy
// and of the faired mesh against the clean one, and the faired volume ratio.
struct Cad_run
{
  std::pair<double, std::size_t> noisy, faired;
  double volume;
};

Cad_run fair_cad_part(const char* name, bool per_coordinate)
{
  Mesh clean;
  SMF_CHECK(CGAL::IO::read_polygon_mesh(CGAL::data_file_path(std::string("meshes/") + name), clean));
  Mesh noisy = clean;
  if(per_coordinate)
    add_noise(noisy, 0.3 * mean_edge_length(clean), 1);
  else
    add_normal_noise(noisy, 0.3 * mean_edge_length(clean), 1);
  Mesh ours = noisy;
  SMF::fair_mesh(ours, SMF::presets::cad());
  const Cad_run r{normal_error(noisy, clean), normal_error(ours, clean), PMP::volume(ours) / PMP::volume(clean)};
  std::cout << name << (per_coordinate ? " per coordinate" : " along the normal") << ": normal error noisy "
            << r.noisy.first << " cad " << r.faired.first << "; flips " << r.noisy.second << " " << r.faired.second
            << "; volume " << r.volume << std::endl;
  return r;
}

// Fandisk along the normal: no more folds than the noise made, the normal
// error under a tenth of the noisy one (the guidance angle keeps the small
// faces beside the right-angled creases on their side; without it 0.105 of
// it), the volume kept.
void check_fandisk()
{
  const Cad_run r = fair_cad_part("fandisk.off", false);
  SMF_CHECK(r.faired.second <= r.noisy.second);
  SMF_CHECK(r.faired.first < 0.1 * r.noisy.first);
  SMF_CHECK_NEAR(r.volume, 1., 0.005);
}

// Fandisk per coordinate, the harder noise (827 folded faces): none left. The
// noise collapses faces, and a collapsed face counted in a tangent frame as
// much as any made a corner of a plane vertex, whose moves are dropped (3
// folds stayed before the frames were weighted by area).
void check_fandisk_per_coordinate() { SMF_CHECK(fair_cad_part("fandisk.off", true).faired.second == 0); }

// Couplingdown, a coarse mechanical part of thin triangles, along the normal:
// faces turned against the held field folded a little each iteration, past
// the move filter (376 folded faces against the noise's 312 without the
// field's guard); the safety keeps them under the noise's.
void check_coarse_part_unfolded()
{
  const Cad_run r = fair_cad_part("couplingdown.off", false);
  SMF_CHECK(r.faired.second <= r.noisy.second);
}

// The cube without its top face: the square rim at z = 1 is a closed curve.
void check_boundary_is_a_curve()
{
  Mesh clean = make_cube(12);
  std::vector<Mesh::Face_index> top;
  for(auto f : faces(clean))
  {
    double z = 0.;
    for(auto v : vertices_around_face(halfedge(f, clean), clean))
      z += clean.point(v).z() / 3.;
    if(z > 1. - 1e-9)
      top.push_back(f);
  }
  for(auto f : top)
    CGAL::Euler::remove_face(halfedge(f, clean), clean);
  clean.collect_garbage();
  Mesh m = clean;
  add_noise(m, 0.1 * mean_edge_length(m), 7);  // per coordinate: the rim's normals are horizontal
  const auto rim_height = [](const Mesh& tm) {
    double sum = 0.;
    std::size_t n = 0;
    for(auto v : vertices(tm))
      if(is_border(v, tm))
      {
        sum += std::abs(tm.point(v).z() - 1.);
        ++n;
      }
    return sum / double(n);
  };
  const double noisy_height = rim_height(m);
  Mesh paper = m;
  SMF::fair_mesh(paper, SMF::presets::noise());
  const SMF::Fairing_statistics s = SMF::fair_mesh(m, guided());
  SMF_CHECK(s.number_of_curves == 1);
  std::vector<Mesh::Halfedge_index> rim;  // a border halfedge of each boundary loop
  std::set<Mesh::Halfedge_index> seen;
  for(auto h : halfedges(m))
    if(is_border(h, m) && seen.insert(h).second)
    {
      rim.push_back(h);
      for(auto g : halfedges_around_face(h, m))
        seen.insert(g);
    }
  SMF_CHECK(rim.size() == 1);
  Vector area(0., 0., 0.);  // twice the vector area of the loop
  for(auto h : halfedges_around_face(rim.front(), m))
    area = area + CGAL::cross_product(m.point(source(h, m)) - CGAL::ORIGIN, m.point(target(h, m)) - CGAL::ORIGIN);
  std::cout << "rim: area " << std::sqrt(area.squared_length()) / 2. << " of 4, height off z = 1 "
            << rim_height(m) << " (noisy " << noisy_height << ", noise preset " << rim_height(paper) << ")" << std::endl;
  SMF_CHECK_NEAR(std::sqrt(area.squared_length()) / 2., 4., 0.04);
  SMF_CHECK(rim_height(m) < noisy_height && rim_height(m) < 1.1 * rim_height(paper));
}

void check_bad_sigma()
{
  for(double sigma : {0., -0.35, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
  {
    Mesh m = noisy_cube();
    const std::vector<Point> before = positions(m);
    bool thrown = false;
    try
    {
      SMF::fair_mesh(m, guided().normal_filter_sigma(sigma));
    }
    catch(const CGAL::Precondition_exception&)
    {
      thrown = true;
    }
    SMF_CHECK(thrown);
    SMF_CHECK(positions(m) == before);
  }
}

void check_parallel_agrees()
{
  Mesh a = noisy_cube(), b = a;
  SMF::fair_mesh<CGAL::Sequential_tag>(a, guided());
  SMF::fair_mesh<CGAL::Parallel_if_available_tag>(b, guided());
  const std::vector<Point> pa = positions(a), pb = positions(b);
  for(std::size_t i = 0; i < pa.size(); ++i)
    for(int d = 0; d < 3; ++d)
      SMF_CHECK(same_arithmetic(pa[i][d], pb[i][d]));
}

// The soup and the region entries take it: the soup's field keeps the
// creases as the mesh's does, and a region's outside stays where it was.
void check_soup_and_region()
{
  const Mesh clean = make_cube(12), noisy = noisy_cube();
  std::vector<Point> soup = positions(noisy);
  SMF::fair_triangle_soup(soup, triangles_of(noisy), guided());
  Mesh from_soup = noisy;
  for(auto v : vertices(from_soup))
    from_soup.point(v) = soup[std::size_t(v)];
  Mesh paper = noisy;
  SMF::fair_mesh(paper, SMF::presets::noise());
  SMF_CHECK(normal_error(from_soup, clean).first < 0.5 * normal_error(paper, clean).first);
  Mesh m = noisy;
  std::vector<Mesh::Face_index> region;
  for(auto f : faces(m))
    if(m.point(target(halfedge(f, m), m)).x() > 0.)
      region.push_back(f);
  SMF::fair_mesh(region, m, guided());
  std::size_t outside = 0, moved = 0;
  for(auto v : vertices(m))
    if(noisy.point(v).x() < -0.1)
    {
      ++outside;
      moved += m.point(v) != noisy.point(v) ? 1 : 0;
    }
  SMF_CHECK(outside > 0 && moved == 0);
  SMF_CHECK(positions(m) != positions(noisy));
}

// The field's iterations come first, each reported as such, on top of k_max.
void check_reports()
{
  struct Criteria : SMF::Fairing_visitor_base
  {
    std::vector<SMF::Fairing_criterion> seen;
    void after_iteration(const SMF::Iteration_report& r, const SMF::Vertex_positions&) { seen.push_back(r.criterion); }
  } visitor;
  Mesh m = noisy_cube();
  const SMF::Fairing_statistics s = SMF::fair_mesh(m, guided().visitor(std::ref(visitor)));
  SMF_CHECK(visitor.seen.size() == s.number_of_iterations);
  SMF_CHECK(s.number_of_iterations == s.number_of_normal_field_iterations + 20);  // k_max counts the others
  for(std::size_t k = 0; k < visitor.seen.size(); ++k)
    SMF_CHECK((visitor.seen[k] == SMF::Fairing_criterion::NORMAL_FIELD) == (k < s.number_of_normal_field_iterations));
}

int main()
{
  return run_tests({{"off, the run is the paper's", check_off_is_the_paper},
                    {"the creases kept, no new flip, the volume kept", check_keeps_the_creases},
                    {"fandisk: no new fold, its creases kept", check_fandisk},
                    {"a coarse part: no new fold", check_coarse_part_unfolded},
                    {"fandisk per coordinate: no fold", check_fandisk_per_coordinate},
                    {"a boundary loop faired as a curve of its size", check_boundary_is_a_curve},
                    {"the soup and the region entries take it", check_soup_and_region},
                    {"a bad sigma throws before the mesh changes", check_bad_sigma},
                    {"parallel sweeps agree", check_parallel_agrees},
                    {"the field's iterations reported first, on top of k_max", check_reports}});
}
