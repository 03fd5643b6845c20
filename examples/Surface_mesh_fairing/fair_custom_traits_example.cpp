// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Plugs curvature traits of one's own into fair_mesh(): the default traits,
// with each move limited to a fraction of the vertex's distance to the point
// of its move line where its curvature is 0.
// Usage: fair_custom_traits_example [INPUT]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMF = CGAL::Surface_mesh_fairing;

/// [traits]
struct Clamped_curvature_traits : SMF::Kostliva_curvature_traits
{
  double max_ratio = 0.5;

  // Hides the base's move() (inner and curve vertices alike): the engine
  // calls the traits through their static type. k.w is the move direction
  // scaled to the distance from the zero-curvature point, so the limit is
  // relative: scale-equivariant.
  SMF::Move_result move(const SMF::Vector_3d& x, const Curvature& k, double H_target) const
  {
    SMF::Move_result r = SMF::Kostliva_curvature_traits::move(x, k, H_target);
    const double max_move = max_ratio * k.w.norm();
    if(r.status == SMF::Move_status::MOVED && (r.position - x).norm() > max_move)
      r.position = x + max_move * (r.position - x).normalized();
    return r;
  }
};
/// [traits]

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/bunny00.off");

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "Cannot read a triangle mesh from " << input << "\n";
    return EXIT_FAILURE;
  }

  /// [use_traits]
  Clamped_curvature_traits traits;
  traits.max_ratio = 0.25;
  const SMF::Fairing_statistics stats = SMF::fair_mesh(mesh, SMF::parameters::curvature_traits(traits));
  /// [use_traits]

  std::cout << stats;
  return EXIT_SUCCESS;
}
