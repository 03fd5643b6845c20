// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Why the engine numbers vertices with its own Morton radix sort
// (internal/cache_order.h) rather than CGAL::hilbert_sort: on one mesh, the
// time of each sort, the CPU time of a default iteration in each order, and
// how far the results of 20 iterations lie apart. It runs the engine as a
// front end without named parameters does: read_face_graph(), prepare() (or
// the same steps with the Hilbert order), run_fairing().
//
// usage: cache_order MESH.off [ROUNDS]   (prints a Markdown row: mesh, vertices, Morton and Hilbert sort
// times in s, CPU ns per vertex of a default iteration in each order and their ratio, the vertices whose
// positions after 20 iterations differ, the largest difference over the bounding box diagonal, and the
// relative difference of the last average move)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numeric>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMF = CGAL::Surface_mesh_fairing;
namespace I = SMF::internal;

namespace {

typedef std::vector<I::Ring_complex::Index> Order;

/// The new index of each vertex along CGAL's Hilbert curve (median policy), as morton_order() gives it.
Order hilbert_order(const std::vector<SMF::Vector_3d>& x)
{
  typedef CGAL::Simple_cartesian<double> Kernel;
  std::vector<Kernel::Point_3> p;
  p.reserve(x.size());
  for(const SMF::Vector_3d& v : x)
    p.emplace_back(v[0], v[1], v[2]);
  std::vector<std::size_t> sorted(x.size());
  std::iota(sorted.begin(), sorted.end(), std::size_t(0));
  typedef CGAL::Spatial_sort_traits_adapter_3<Kernel, CGAL::Pointer_property_map<Kernel::Point_3>::type> Traits;
  CGAL::hilbert_sort(sorted.begin(), sorted.end(), Traits(CGAL::make_property_map(p)),
                     CGAL::Hilbert_sort_median_policy());
  Order new_of_old(x.size());
  for(std::size_t n = 0; n < sorted.size(); ++n)
    new_of_old[sorted[n]] = I::Ring_complex::Index(n);
  return new_of_old;
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double seconds() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
double cpu_seconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

/// The mesh as the engine sees it, ready to run: prepare(), in Morton order or, with `hilbert`, in Hilbert order.
I::Ring_complex prepared(const Mesh& m, const I::Engine_settings& settings, bool hilbert)
{
  I::Ring_complex rc = I::read_face_graph(faces(m), m, I::read_face_graph_input(m, SMF::parameters::default_values())).rc;
  if(!hilbert)
  {
    I::prepare(rc, settings);
    return rc;
  }
  I::renumber(rc, hilbert_order(rc.x));  // the steps of prepare() that matter here
  I::hold_small_closed_curves(rc);
  return rc;
}

/// Runs k default iterations on `rc`; returns the CPU time.
double run(I::Ring_complex rc, std::size_t k, SMF::Fairing_statistics* stats = nullptr)
{
  I::Engine_settings settings;
  settings.number_of_iterations = k;
  settings.minimal_average_move = 0.;
  I::Fairing_policies<SMF::Kostliva_curvature_traits, SMF::Kostliva_irregularity_traits, SMF::Fold_move_filter,
                      SMF::Fairing_visitor_base>
      policies{{}, {}, SMF::Fold_move_filter(), {}};
  const double t0 = cpu_seconds();
  const SMF::Fairing_statistics s = I::run_fairing<CGAL::Sequential_tag>(rc, settings, policies);
  if(stats != nullptr)
    *stats = s;
  return cpu_seconds() - t0;
}

/// The positions of `rc` in the input's numbering, in mesh units.
std::vector<SMF::Vector_3d> positions(const I::Ring_complex& rc)
{
  std::vector<SMF::Vector_3d> p(rc.number_of_vertices());
  for(std::size_t i = 0; i < p.size(); ++i)
    p[i] = rc.units.position_to_mesh(rc.x[rc.units.engine_index(i)]);
  return p;
}

} // namespace

int main(int argc, char* argv[])
{
  Mesh m;
  if(argc < 2 || !CGAL::IO::read_polygon_mesh(argv[1], m))
  {
    std::fprintf(stderr, "usage: cache_order MESH.off [ROUNDS]\n");
    return EXIT_FAILURE;
  }
  const unsigned rounds = argc > 2 ? unsigned(std::stoul(argv[2])) : 5;
  const I::Engine_settings settings;
  const I::Ring_complex input = I::read_face_graph(faces(m), m, I::read_face_graph_input(m, SMF::parameters::default_values())).rc;
  std::vector<double> morton_s, hilbert_s;
  for(unsigned r = 0; r < rounds; ++r)
  {
    const double t0 = seconds();
    const Order a = I::morton_order(input.x);
    const double t1 = seconds();
    const Order b = hilbert_order(input.x);
    const double t2 = seconds();
    morton_s.push_back(t1 - t0);
    hilbert_s.push_back(t2 - t1);
    if(a.size() != b.size())
      return EXIT_FAILURE;
  }
  const I::Ring_complex morton = prepared(m, settings, false), hilbert = prepared(m, settings, true);
  const std::size_t K = 10;
  std::vector<double> morton_ns, hilbert_ns;
  run(morton, 1 + K), run(hilbert, 1 + K);  // the first touch of fresh pages
  for(unsigned r = 0; r < rounds; ++r)
    for(bool h : {r % 2 == 0, r % 2 != 0})
    {
      const I::Ring_complex& rc = h ? hilbert : morton;
      const double per_iteration = (run(rc, 1 + K) - run(rc, 1)) / double(K);
      (h ? hilbert_ns : morton_ns).push_back(1e9 * per_iteration / double(num_vertices(m)));
    }
  SMF::Fairing_statistics sm, sh;
  I::Ring_complex faired_m = morton, faired_h = hilbert;
  I::Engine_settings twenty;
  I::Fairing_policies<SMF::Kostliva_curvature_traits, SMF::Kostliva_irregularity_traits, SMF::Fold_move_filter,
                      SMF::Fairing_visitor_base>
      policies{{}, {}, SMF::Fold_move_filter(), {}};
  sm = I::run_fairing<CGAL::Sequential_tag>(faired_m, twenty, policies);
  sh = I::run_fairing<CGAL::Sequential_tag>(faired_h, twenty, policies);
  const std::vector<SMF::Vector_3d> pm = positions(faired_m), ph = positions(faired_h);
  const CGAL::Bbox_3 box = CGAL::bbox_3(m.points().begin(), m.points().end());
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  double largest = 0.;
  std::size_t differing = 0;
  for(std::size_t i = 0; i < pm.size(); ++i)
  {
    largest = std::max(largest, (pm[i] - ph[i]).norm() / diagonal);
    differing += pm[i] != ph[i];
  }
  const double move_difference =
      std::abs(sm.last_average_move - sh.last_average_move) / std::max(sm.last_average_move, 1e-300);
  std::printf("| %s | %zu | %.4f | %.4f | %.1f | %.1f | %.3f | %zu | %.2g | %s%.2g |\n", argv[1], num_vertices(m),
              median(morton_s), median(hilbert_s), median(morton_ns), median(hilbert_ns),
              median(hilbert_ns) / median(morton_ns), differing, largest,
              sm.number_of_iterations == sh.number_of_iterations ? "" : "other iteration count, ", move_difference);
  return EXIT_SUCCESS;
}
