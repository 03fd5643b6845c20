// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes the meshes and the data behind the user manual's figures, in the
// settings of the quality benchmark, for doc/Surface_mesh_fairing/fig/
// make_figures.sh to render and plot:
//   bunny_*.ply     CGAL's bunny00 with noise sigma = E_avg/5 (seed 21), then
//                   fair_mesh() with the defaults and the noise preset, and two peers
//   scan_*.ply      an open scan with noise sigma = E_avg/5 (seed 41), faired and
//                   smoothed by Taubin; the boundary loops drawn as red tubes
//   saddle_*.ply    the saddle z = x^2 - y^2 with noise sigma = 2 E_avg (seed 1),
//                   and after 150 iterations, with the defaults and the noise
//                   preset; saddle_history.dat, the paper's Fig. 5, for the defaults
//   fandisk_*.ply   CGAL's fandisk with noise sigma = 0.3 E_avg (seed 3, as the
//                   features driver of the quality benchmark), faired by
//                   presets::noise() without features, with the curves of
//                   detect_feature_curves(), and with the clean model's sharp edges
//   rigidity_*.ply  bunny00 with noise sigma = E_avg/5 (seed 21) and a confidence
//                   band across its middle (blue), faired without and with the
//                   confidence as vertex_rigidity_map
// and prints the figures the captions quote.
// Usage: manual_figures OUT_DIR SCAN.off
#include <smf_bench/mesh_io.h>
#include <smf_bench/metrics.h>
#include <smf_bench/peers.h>
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/detect_feature_curves.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/fairing_criteria.h>
#include <CGAL/Surface_mesh_fairing/presets.h>
#include <CGAL/IO/Color.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace SMF = CGAL::Surface_mesh_fairing;
typedef smf_test::Mesh Mesh;
typedef smf_test::Point Point;
typedef smf_test::Vector Vector;
typedef CGAL::IO::Color Color;

std::string out_dir;

// The mesh of `path`, or the end of the program.
Mesh read(const std::string& path)
{
  Mesh m;
  if(smf_bench::read_triangle_mesh(path, m)) return m;
  std::cerr << "cannot read " << path << "\n";
  std::exit(EXIT_FAILURE);
}

Mesh noisy_copy(const Mesh& clean, double sigma_rel, unsigned int seed)
{
  Mesh noisy = clean;
  smf_test::add_noise(noisy, sigma_rel * smf_test::mean_edge_length(clean), seed);
  return noisy;
}

template <typename Apply>
Mesh processed(const Mesh& input, Apply apply)
{
  Mesh m = input;
  apply(m);
  return m;
}

// The mesh in grey and its boundary edges as red hexagonal tubes of the given
// radius, with one colour per face (f3d shows it with --scalars=RGBA -c --comp=-2).
// With `tint`, a face is drawn blue by the mean of its vertices' values in [0, 1].
void write_ply(const Mesh& m, const std::string& name, double tube_radius = 0.,
               const std::vector<double>* tint = nullptr)
{
  Mesh out = m;
  auto colour = out.add_property_map<Mesh::Face_index, Color>("f:color", Color(200, 200, 200)).first;
  if(tint)
    for(Mesh::Face_index f : faces(m))
    {
      double t = 0.;
      for(Mesh::Vertex_index v : vertices_around_face(halfedge(f, m), m)) t += (*tint)[v] / 3.;
      put(colour, f, Color((unsigned char)(200 - 140 * t), (unsigned char)(200 - 90 * t), (unsigned char)(200 + 40 * t)));
    }
  const double pi = CGAL_PI;
  for(Mesh::Halfedge_index h : halfedges(m))
  {
    if(!(tube_radius > 0.) || !is_border(h, m)) continue;
    const Point p = m.point(source(h, m)), q = m.point(target(h, m));
    const Vector d = q - p;
    const Vector u = smf_bench::unit(CGAL::cross_product(d, std::abs(d.x()) < std::abs(d.y()) ? Vector(1, 0, 0) : Vector(0, 1, 0)));
    const Vector v = smf_bench::unit(CGAL::cross_product(d, u));
    std::vector<Mesh::Vertex_index> ring;
    for(const Point& c : {p, q})
      for(int k = 0; k < 6; ++k)
        ring.push_back(out.add_vertex(c + tube_radius * (std::cos(k * pi / 3) * u + std::sin(k * pi / 3) * v)));
    for(int k = 0; k < 6; ++k)
    {
      const int l = (k + 1) % 6;
      for(Mesh::Face_index f : {out.add_face(ring[k], ring[l], ring[6 + l]), out.add_face(ring[k], ring[6 + l], ring[6 + k])})
        put(colour, f, Color(220, 30, 30));
    }
  }
  const std::string path = out_dir + "/" + name + ".ply";
  if(!CGAL::IO::write_PLY(path, out, CGAL::parameters::face_color_map(colour).stream_precision(10)))
  {
    std::cerr << "cannot write " << path << "\n";
    std::exit(EXIT_FAILURE);
  }
}

// Writes NAME_view.txt: f3d options for a camera that looks at `centre` from
// `distance` along `direction`, `up` up, so that every mesh of a figure is
// seen from the same place and at the same scale.
void write_view(const std::string& name, const Vector& centre, const Vector& direction, double distance,
                const Vector& up)
{
  const Vector eye = centre + distance / std::sqrt(direction.squared_length()) * direction;
  std::ofstream(out_dir + "/" + name + "_view.txt")
      << "--camera-focal-point=" << centre.x() << "," << centre.y() << "," << centre.z()
      << " --camera-position=" << eye.x() << "," << eye.y() << "," << eye.z()
      << " --camera-view-up=" << up.x() << "," << up.y() << "," << up.z() << "\n";
}

// The camera of write_view() that frames the bounding box of `m` (f3d's view angle is 30 degrees).
void write_view(const std::string& name, const Mesh& m, const Vector& direction, const Vector& up)
{
  const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(m);
  const Vector centre((b.xmin() + b.xmax()) / 2, (b.ymin() + b.ymax()) / 2, (b.zmin() + b.zmax()) / 2);
  const double radius = std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                                  CGAL::square(b.zmax() - b.zmin())) / 2;
  write_view(name, centre, direction, 3.2 * radius, up);
}

// The camera of write_view() on the boundary loops of `m`: from outside, along
// the normal of the loops (Newell's) turned 50 degrees towards +z, +y up.
void write_boundary_view(const std::string& name, const Mesh& m)
{
  Vector normal(0, 0, 0), centre(0, 0, 0), mesh_centre(0, 0, 0);
  std::vector<Point> loop;
  for(Mesh::Halfedge_index h : halfedges(m))
    if(is_border(h, m))
    {
      const Point p = m.point(source(h, m)), q = m.point(target(h, m));
      normal = normal + CGAL::cross_product(p - CGAL::ORIGIN, q - CGAL::ORIGIN);
      centre = centre + (p - CGAL::ORIGIN);
      loop.push_back(p);
    }
  for(Mesh::Vertex_index v : vertices(m)) mesh_centre = mesh_centre + (m.point(v) - CGAL::ORIGIN);
  centre = centre / double(loop.size());
  mesh_centre = mesh_centre / double(num_vertices(m));
  if(normal * (centre - mesh_centre) < 0) normal = -normal;
  normal = smf_bench::unit(normal);
  double radius = 0.;
  for(const Point& p : loop) radius = std::max(radius, std::sqrt((p - CGAL::ORIGIN - centre).squared_length()));
  const Vector front = smf_bench::unit(Vector(0, 0, 1) - (Vector(0, 0, 1) * normal) * normal);
  const double angle = 50. * std::acos(-1.) / 180.;
  write_view(name, centre, std::cos(angle) * normal + std::sin(angle) * front, 7. * radius, Vector(0, 1, 0));
}

void bunny()
{
  Mesh clean = read(CGAL::data_file_path("meshes/bunny00.off"));
  const Mesh noisy = noisy_copy(clean, 0.2, 21);
  write_view("bunny", clean, Vector(0, 0, 1), Vector(0, 1, 0));
  write_ply(clean, "bunny_0_clean");
  write_ply(noisy, "bunny_1_noisy");
  write_ply(processed(noisy, [](Mesh& m) { SMF::fair_mesh(m); }), "bunny_2_fair_mesh_20");
  write_ply(processed(noisy, [](Mesh& m) { SMF::fair_mesh(m, SMF::presets::noise()); }), "bunny_3_noise_preset_20");
  write_ply(processed(noisy, [](Mesh& m) { smf_bench::taubin_peer().apply(m, 20); }), "bunny_4_taubin_20");
  write_ply(processed(noisy, [](Mesh& m) { SMF::fair_mesh(m, SMF::presets::accurate()); }), "bunny_6_accurate_40");
#ifdef SMF_BENCH_WITH_OPENMESH
  write_ply(processed(noisy, [](Mesh& m) { smf_bench::openmesh_c1_peer().apply(m, 50); }),
            "bunny_5_openmesh_c1_50");
#endif
}

void open_scan(const std::string& path)
{
  const Mesh clean = read(path);
  const double E = smf_test::mean_edge_length(clean);
  const Mesh noisy = noisy_copy(clean, 0.2, 41);
  const Mesh faired = processed(noisy, [](Mesh& m) { SMF::fair_mesh(m); });
  const Mesh taubin = processed(noisy, [](Mesh& m) { smf_bench::taubin_peer().apply(m, 20); });
  write_ply(clean, "scan_0_clean", 0.3 * E);
  write_ply(noisy, "scan_1_noisy", 0.3 * E);
  write_ply(faired, "scan_2_fair_mesh_20", 0.3 * E);
  write_ply(taubin, "scan_3_taubin_20", 0.3 * E);
  write_boundary_view("scan", clean);
  std::cout << "scan: " << num_vertices(clean) << " vertices; boundary length / clean: noisy "
            << smf_bench::boundary_length(noisy) / smf_bench::boundary_length(clean) << ", fair_mesh 20 "
            << smf_bench::boundary_length(faired) / smf_bench::boundary_length(clean) << ", Taubin 20 "
            << smf_bench::boundary_length(taubin) / smf_bench::boundary_length(clean) << "\n";
}

void saddle()
{
  struct Recorder : SMF::Fairing_visitor_base
  {
    std::ofstream os;
    void after_iteration(const SMF::Iteration_report& r, const SMF::Vertex_positions&)
    {
      os << r.iteration << " " << (r.criterion == SMF::Fairing_criterion::CURVATURE ? "H" : "U") << " "
         << r.H_avg << " " << r.U_avg << "\n";
    }
  } recorder;
  recorder.os.open(out_dir + "/saddle_history.dat");
  recorder.os << "# iteration criterion H_avg U_avg (at the start of the iteration)\n";

  const Mesh clean = smf_test::make_patch(40, [](double x, double y) { return x * x - y * y; });
  const Mesh noisy = noisy_copy(clean, 2., 1);
  std::size_t iterations = 0;
  const Mesh faired = processed(noisy, [&](Mesh& m) {
    iterations = SMF::fair_mesh(m, SMF::parameters::number_of_iterations(150).visitor(std::ref(recorder)))
                     .number_of_iterations;
  });
  write_view("saddle", clean, Vector(1, -1.7, 1.4), Vector(0, 0, 1));
  write_ply(clean, "saddle_0_clean");
  write_ply(noisy, "saddle_1_noisy");
  write_ply(faired, "saddle_2_fair_mesh_150");
  const Mesh noise = processed(noisy, [](Mesh& m) { SMF::fair_mesh(m, SMF::presets::noise().number_of_iterations(150)); });
  write_ply(noise, "saddle_3_noise_preset_150");
  const SMF::Fairing_criteria before = SMF::fairing_criteria(noisy), after = SMF::fairing_criteria(faired);
  const smf_bench::Reference eval(clean);
  std::cout << "saddle: H_avg " << before.H_avg << " -> " << after.H_avg << ", U_avg " << before.U_avg << " -> "
            << after.U_avg << " after " << iterations << " of 150 iterations; mean distance / E "
            << eval(faired).mean_distance << ", presets::noise() " << eval(noise).mean_distance << "\n";
}

// The settings of results/features.md at their best counts there.
void fandisk()
{
  Mesh clean = read(CGAL::data_file_path("meshes/fandisk.off"));
  const Mesh noisy = noisy_copy(clean, 0.3, 3);
  const smf_bench::Reference eval(clean);
  const Mesh none = processed(noisy, [](Mesh& m) { SMF::fair_mesh(m, SMF::presets::noise().number_of_iterations(50)); });
  const Mesh detected = processed(noisy, [](Mesh& m) {
    auto curves = m.add_property_map<Mesh::Edge_index, bool>("e:curves", false).first;
    SMF::detect_feature_curves(m, curves);
    SMF::fair_mesh(m, SMF::presets::noise().number_of_iterations(100).edge_is_constrained_map(curves));
  });
  const Mesh known = processed(noisy, [&clean](Mesh& m) {
    smf_bench::mark_sharp_edges(clean, m, 60., "e:sharp");
    SMF::fair_mesh(m, SMF::presets::noise().number_of_iterations(100).edge_is_constrained_map(
                          smf_test::existing_property_map<Mesh::Edge_index, bool>(m, "e:sharp")));
  });
  write_view("fandisk", clean, Vector(-1, 1.2, 1.6), Vector(0, 0, 1));
  write_ply(noisy, "fandisk_0_noisy");
  write_ply(none, "fandisk_1_no_features_50");
  write_ply(detected, "fandisk_2_detected_features_100");
  write_ply(known, "fandisk_3_clean_features_100");
  std::cout << "fandisk: mean normal error (deg) noisy " << eval(noisy).normal_error_deg << ", no features "
            << eval(none).normal_error_deg << ", detected features " << eval(detected).normal_error_deg
            << ", clean model's features " << eval(known).normal_error_deg << "\n";
}

// A scan whose confidence is 1 in the band |y - y_mid| < h/10 (h the height)
// and fades to 0 at h/4, faired 20 iterations without and with it as rigidity.
void rigidity()
{
  Mesh clean = read(CGAL::data_file_path("meshes/bunny00.off"));
  const Mesh noisy = noisy_copy(clean, 0.2, 21);
  const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(clean);
  const double mid = (b.ymin() + b.ymax()) / 2, h = b.ymax() - b.ymin();
  auto confidence = clean.add_property_map<Mesh::Vertex_index, double>("v:confidence", 0.).first;
  std::vector<double> tint(num_vertices(clean));
  for(Mesh::Vertex_index v : vertices(clean))
    tint[v] = confidence[v] = std::clamp((0.25 * h - std::abs(clean.point(v).y() - mid)) / (0.15 * h), 0., 1.);
  const Mesh plain = processed(noisy, [](Mesh& m) { SMF::fair_mesh(m); });
  const Mesh rigid = processed(noisy, [&](Mesh& m) { SMF::fair_mesh(m, SMF::parameters::vertex_rigidity_map(confidence)); });
  double band_plain = 0., band_rigid = 0., largest_rigid = 0., free_plain = 0., free_rigid = 0.;
  std::size_t band = 0, free = 0;
  for(Mesh::Vertex_index v : vertices(clean))
  {
    const double dp = std::sqrt(CGAL::squared_distance(noisy.point(v), plain.point(v)));
    const double dr = std::sqrt(CGAL::squared_distance(noisy.point(v), rigid.point(v)));
    if(confidence[v] == 1.)
      band_plain += dp, band_rigid += dr, largest_rigid = std::max(largest_rigid, dr), ++band;
    else if(confidence[v] == 0.)
      free_plain += dp, free_rigid += dr, ++free;
  }
  const double E = smf_test::mean_edge_length(clean);
  write_view("rigidity", clean, Vector(0, 0, 1), Vector(0, 1, 0));
  write_ply(noisy, "rigidity_0_noisy", 0., &tint);
  write_ply(plain, "rigidity_1_fair_mesh_20", 0., &tint);
  write_ply(rigid, "rigidity_2_rigidity_20", 0., &tint);
  std::cout << "rigidity: " << band << " vertices of confidence 1, " << free << " of confidence 0; mean move / E"
            << " in the band: without the map " << band_plain / band / E << ", with it " << band_rigid / band / E
            << " (largest " << largest_rigid / E << "); at confidence 0: " << free_plain / free / E << " and "
            << free_rigid / free / E << "\n";
}

int main(int argc, char* argv[])
{
  if(argc != 3)
  {
    std::cerr << "Usage: " << argv[0] << " OUT_DIR SCAN.off\n";
    return EXIT_FAILURE;
  }
  out_dir = argv[1];
  bunny();
  open_scan(argv[2]);
  saddle();
  fandisk();
  rigidity();
  return EXIT_SUCCESS;
}
