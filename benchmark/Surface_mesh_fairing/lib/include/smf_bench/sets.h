// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The inputs of the quality experiments (paper Fig. 1, 5, 6, 7, 9, 10): a clean
// mesh and the noise added to it, or a raw scan faired as it is. make_set()
// builds one by name; a new set is an entry of its table.
#ifndef SMF_BENCH_SETS_H
#define SMF_BENCH_SETS_H

#include <smf_bench/mesh_io.h>

#include <smf_test/meshes.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace smf_bench {

struct Input_set
{
  std::string title, note;
  Mesh mesh;          // the reference: the clean mesh, or the raw scan
  double sigma = 0.;  // Gaussian noise / E_avg per vertex and coordinate; 0: a raw scan
  unsigned int seed = 0;
  std::vector<unsigned int> counts;  // the paper's iteration counts (and a few more)
  unsigned int primary = 20;         // the count the presets are run at
  double region_radius = 0.;         // > 0: the angle defect of the disc x² + y² < r² is reported
  std::string missing;               // not empty: the mesh was not found, why

  bool raw() const { return sigma == 0.; }
  /// The input of the fairing: the mesh plus its noise (fixed seed).
  Mesh noisy() const
  {
    Mesh m = mesh;
    if(!raw()) smf_test::add_noise(m, sigma * smf_test::mean_edge_length(mesh), seed);
    return m;
  }
};

/// A vase: a closed solid of revolution, the icosphere mapped radially.
inline Mesh make_vase(unsigned int levels)
{
  Mesh m = smf_test::make_sphere(levels, 1.);
  for(auto v : vertices(m))
  {
    const smf_test::Point p = m.point(v);
    const double z = p.z(), rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
    const double r = std::sqrt(std::max(0., 1. - std::pow(z, 8))) * (0.62 + 0.3 * std::cos(3.4 * (z + 0.4)));
    const double s = rho > 0. ? r / rho : 0.;
    m.point(v) = smf_test::Point(s * p.x(), s * p.y(), 1.6 * z);
  }
  return m;
}

/// The names make_set() knows, in the order of the tables.
inline std::vector<std::string> set_names()
{
  return {"saddle", "vase", "bunny", "horse", "open_scan", "face_scan", "rangescan", "nicolo_scan", "dragon50k"};
}

/// The set `name`; meshes of the shared data set are read from `dir`.
inline Input_set make_set(const std::string& name, const std::string& dir)
{
  Input_set s;
  auto noisy = [&s](const std::string& title, const std::string& note, double sigma, unsigned int seed,
                    std::vector<unsigned int> counts) {
    s.title = title, s.note = note, s.sigma = sigma, s.seed = seed, s.counts = std::move(counts);
    s.primary = s.counts.front();
  };
  auto read = [&s](const std::string& file, const std::string& missing) {
    if(file.empty() || !read_triangle_mesh(file, s.mesh)) s.missing = missing;
  };
  auto raw_scan = [&](const std::string& file, const std::string& title) {
    noisy(title, "", 0., 0, {20, 100});
    read(data_mesh(dir, file), file + " not found in " + dir);
  };
  if(name == "saddle")
  {
    noisy("Saddle z = x² − y², σ = 2 E_avg (Fig. 5)",
          "Open 41×41 grid patch over [−1,1]², boundary faired as a curve by fair_mesh, fixed for the peers.", 2., 1,
          {150, 600});
    s.mesh = smf_test::make_patch(40, [](double x, double y) { return x * x - y * y; });
    s.region_radius = 0.3;
  }
  else if(name == "vase")
  {
    noisy("Vase (closed solid of revolution), σ = E_avg (Fig. 6)", "Icosphere (5 Loop levels) mapped onto a vase profile.",
          1., 11, {100});
    s.mesh = make_vase(5);
  }
  else if(name == "bunny")
  {
    noisy("Bunny (CGAL bunny00), σ = E_avg / 5 (Fig. 7)", "", 0.2, 21, {10, 20, 1000});
    s.primary = 20;
    read(cgal_mesh("bunny00.off"), "CGAL's bunny00.off not found");
  }
  else if(name == "horse")
  {
    noisy("Horse (Cyberware), σ = E_avg / 4 (Fig. 9)",
          "The paper does not state the horse's iteration count; 20 (the package default) is checked.", 0.25, 31,
          {20, 50});
    read(data_mesh(dir, "horse_cyberware.off"), "horse_cyberware.off not found in " + dir);
  }
  else if(name == "open_scan")
  {
    noisy("Open scan julius_scan (open bust), σ = E_avg / 5, 20 iterations (Fig. 10 setting)",
          "Scan with one boundary loop.", 0.2, 41, {20});
    read(data_mesh(dir, "julius_scan.off"), "julius_scan.off not found in " + dir);
  }
  else if(name == "face_scan")
    raw_scan("face_scan_euclid.off", "Real open face scan face_scan_euclid, 20 iterations (Fig. 10)");
  else if(name == "rangescan")
    raw_scan("bunny_rangescan_bun000.off",
             "Raw range scan bunny_rangescan_bun000 (one range image), 20 iterations (Fig. 1)");
  // the most irregular meshes of the data set (edge-length CV 0.40 and 0.74)
  else if(name == "nicolo_scan")
    raw_scan("nicolo_scan.off", "Irregular open scan nicolo_scan, 20 iterations (Fig. 1)");
  else if(name == "dragon50k")
    raw_scan("dragon_stanford_50k.off", "Irregular decimated dragon_stanford_50k, 20 iterations (Fig. 1)");
  else
    throw std::invalid_argument("unknown set " + name);
  return s;
}

} // namespace smf_bench

#endif // SMF_BENCH_SETS_H
