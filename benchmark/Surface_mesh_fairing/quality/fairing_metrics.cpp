// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// fairing_metrics REFERENCE FAIRED [--rings R] [--csv]
// Compares two triangle meshes of the same connectivity (see smf_bench/metrics.h).
#include <smf_bench/metrics.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Surface_mesh<smf_bench::Point> Mesh;

int main(int argc, char* argv[])
{
  std::string files[2];
  int nfiles = 0;
  bool csv = false;
  smf_bench::Shape_options so;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--csv") csv = true;
    else if(a == "--rings" && i + 1 < argc) so.rings = unsigned(std::stoul(argv[++i]));
    else if(nfiles < 2) files[nfiles++] = a;
    else nfiles = 3;
  }
  if(nfiles != 2)
  {
    std::cerr << "usage: fairing_metrics REFERENCE FAIRED [--rings R] [--csv]\n";
    return EXIT_FAILURE;
  }
  Mesh m[2];
  for(int i = 0; i < 2; ++i)
    if(!CGAL::IO::read_polygon_mesh(files[i], m[i]) || !CGAL::is_triangle_mesh(m[i]))
    {
      std::cerr << "cannot read a triangle mesh from " << files[i] << "\n";
      return EXIT_FAILURE;
    }
  try
  {
    const smf_bench::Flat_mesh ref = smf_bench::flatten(m[0]), got = smf_bench::flatten(m[1]);
    if(ref.f != got.f)
    {
      std::cerr << "the meshes do not have the same connectivity\n";
      return EXIT_FAILURE;
    }
    const smf_bench::Reference reference(ref, so);
    const smf_bench::Metrics r = reference.evaluate(got);
    if(csv)
    {
      std::cout << "normal_error_deg,flipped,mean_dist,max_dist,hausdorff,volume_ratio,area_ratio,"
                   "boundary_length_ratio,edge_cv,edge_cv_ref,thin_share,thin_share_ref,K_agreement,"
                   "H_agreement,shape_agreement\n"
                << r.normal_error_deg << "," << r.flipped_faces << "," << r.mean_distance << ","
                << r.max_distance << "," << r.hausdorff << "," << r.volume_ratio << "," << r.area_ratio
                << "," << r.boundary_length_ratio << "," << r.edge_cv << "," << r.edge_cv_reference << ","
                << r.thin_share << "," << r.thin_share_reference << "," << r.K_agreement << ","
                << r.H_agreement << "," << r.shape_agreement << "\n";
    }
    else
    {
      std::cout << "reference mean edge length: " << reference.mean_edge_length() << "\n";
      smf_bench::print(std::cout, r);
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
