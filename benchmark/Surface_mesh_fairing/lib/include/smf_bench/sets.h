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
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace smf_bench {

struct Input_set
{
  std::string name;   // file stem of the results
  std::string title;
  std::string note;
  Mesh mesh;          // the reference: the clean mesh, or the raw scan
  double sigma = 0.;  // Gaussian noise / E_avg per vertex and coordinate; 0: a raw scan
  unsigned int seed = 0;
  std::vector<unsigned int> counts;  // the paper's iteration counts (and a few more)
  unsigned int primary = 20;         // the count the targets are checked at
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

namespace internal {

/// Reads the first of the candidate files {path, label} that is there;
/// the label replaces "{}" in the title. Notes `missing` if none is.
inline void read_first(Input_set& s, const std::vector<std::array<std::string, 2>>& candidates,
                       const std::string& missing)
{
  const std::size_t at = s.title.find("{}");
  for(const auto& c : candidates)
    if(!c[0].empty() && read_triangle_mesh(c[0], s.mesh))
    {
      if(at != std::string::npos) s.title.replace(at, 2, c[1]);
      return;
    }
  if(at != std::string::npos) s.title.replace(at, 2, "(none found)");
  s.missing = missing;
}

inline Input_set raw_scan(const std::string& name, const std::string& dir, const std::string& file,
                          const std::string& title)
{
  Input_set s;
  s.name = name;
  s.title = title;
  s.counts = {20, 100};
  s.primary = 20;
  read_first(s, {{data_mesh(dir, file), ""}}, file + " not found in " + dir);
  return s;
}

} // namespace internal

/// The names make_set() knows, in the order of the tables.
inline std::vector<std::string> set_names()
{
  return {"saddle", "vase", "bunny", "horse", "open_scan", "face_scan", "rangescan", "nicolo_scan", "dragon50k"};
}

/// The set `name`; meshes of the shared data set are read from `dir`.
inline Input_set make_set(const std::string& name, const std::string& dir)
{
  Input_set s;
  s.name = name;
  if(name == "saddle")
  {
    s.title = "Saddle z = x² − y², σ = 2 E_avg (Fig. 5)";
    s.note = "Open 41×41 grid patch over [−1,1]², boundary faired as a curve by fair_mesh, fixed for the peers.";
    s.mesh = smf_test::make_patch(40, [](double x, double y) { return x * x - y * y; });
    s.sigma = 2.;
    s.seed = 1;
    s.counts = {150, 600};
    s.primary = 150;
    s.region_radius = 0.3;
  }
  else if(name == "vase")
  {
    s.title = "Vase (closed solid of revolution), σ = E_avg (Fig. 6)";
    s.note = "Icosphere (5 Loop levels) mapped onto a vase profile.";
    s.mesh = make_vase(5);
    s.sigma = 1.;
    s.seed = 11;
    s.counts = {100};
    s.primary = 100;
  }
  else if(name == "bunny")
  {
    s.title = "Bunny (CGAL bunny00), σ = E_avg / 5 (Fig. 7)";
    internal::read_first(s, {{cgal_mesh("bunny00.off"), ""}}, "CGAL's bunny00.off not found");
    s.sigma = 0.2;
    s.seed = 21;
    s.counts = {10, 20, 1000};
    s.primary = 20;
  }
  else if(name == "horse")
  {
    s.title = "Horse (Cyberware), σ = E_avg / 4 (Fig. 9)";
    s.note = "The paper does not state the horse's iteration count; 20 (the package default) is checked.";
    internal::read_first(s, {{data_mesh(dir, "horse_cyberware.off"), ""}},
                         "horse_cyberware.off not found in " + dir);
    s.sigma = 0.25;
    s.seed = 31;
    s.counts = {20, 50};
    s.primary = 20;
  }
  else if(name == "open_scan")
  {
    s.title = "Open scan {}, σ = E_avg / 5, 20 iterations (Fig. 10 setting)";
    s.note = "Scan with one boundary loop.";
    internal::read_first(s,
                         {{data_mesh(dir, "julius_scan.off"), "julius_scan (open bust)"},
                          {data_mesh(dir, "face_scan_euclid.off"), "face_scan_euclid (open face)"},
                          {cgal_mesh("nefertiti.off"), "CGAL nefertiti (open)"}},
                         "no open scan found");
    s.sigma = 0.2;
    s.seed = 41;
    s.counts = {20};
    s.primary = 20;
  }
  else if(name == "face_scan")
    s = internal::raw_scan(name, dir, "face_scan_euclid.off",
                           "Real open face scan face_scan_euclid, 20 iterations (Fig. 10)");
  else if(name == "rangescan")
    s = internal::raw_scan(name, dir, "bunny_rangescan_bun000.off",
                           "Raw range scan bunny_rangescan_bun000 (one range image), 20 iterations (Fig. 1)");
  // the most irregular meshes of the data set (edge-length CV 0.40 and 0.74)
  else if(name == "nicolo_scan")
    s = internal::raw_scan(name, dir, "nicolo_scan.off", "Irregular open scan nicolo_scan, 20 iterations (Fig. 1)");
  else if(name == "dragon50k")
    s = internal::raw_scan(name, dir, "dragon_stanford_50k.off",
                           "Irregular decimated dragon_stanford_50k, 20 iterations (Fig. 1)");
  else
    throw std::invalid_argument("unknown set " + name);
  return s;
}

} // namespace smf_bench

#endif // SMF_BENCH_SETS_H
