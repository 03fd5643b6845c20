// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A user's program built against the installed package through
// CGAL::Surface_mesh_fairing alone: the target must bring Eigen, TBB when
// there is TBB, and headers that agree with the version CMake found.
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/Surface_mesh_fairing/version.h>
#include <CGAL/version.h>

#include <string>

#ifndef CGAL_EIGEN3_ENABLED
#error "CGAL::Surface_mesh_fairing must bring CGAL::Eigen3_support"
#endif
#if defined(SMF_EXPECT_TBB) && !defined(CGAL_LINKED_WITH_TBB)
#error "TBB is installed: CGAL::Surface_mesh_fairing must bring CGAL::TBB_support"
#endif

using namespace smf_test;
namespace SMF = CGAL::Surface_mesh_fairing;

// version.h states the version in three forms; CMake read the first.
void version_macros_agree()
{
  const int major = CGAL_SURFACE_MESH_FAIRING_VERSION_MAJOR, minor = CGAL_SURFACE_MESH_FAIRING_VERSION_MINOR,
            patch = CGAL_SURFACE_MESH_FAIRING_VERSION_PATCH;
  SMF_CHECK(std::string(CGAL_SURFACE_MESH_FAIRING_VERSION) == SMF_EXPECTED_VERSION);
  SMF_CHECK(std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch) ==
            SMF_EXPECTED_VERSION);
  SMF_CHECK(CGAL_SURFACE_MESH_FAIRING_VERSION_NR == major * 10000 + minor * 100 + patch);
}

// The headers compiled are those of the CGAL that CMake found.
void cgal_headers_agree()
{
  std::cout << "  CGAL " << CGAL_VERSION_STR << std::endl;
  SMF_CHECK(std::string(CGAL_VERSION_STR).rfind(SMF_EXPECTED_CGAL_VERSION, 0) == 0);
}

Mesh noisy_sphere()
{
  Mesh m = make_sphere(3, 1.);
  add_noise(m, 0.2 * mean_edge_length(m), 1);
  return m;
}

// A chained pack of the package's and CGAL's parameters; the noise must fall
// (by ~2 in 20 iterations on this sphere, see test_fair_mesh).
void noisy_sphere_is_faired()
{
  Mesh m = noisy_sphere();
  const double before = rms_sphere_distance(m, 1.);
  const SMF::Fairing_statistics s =
      SMF::fair_mesh(m, SMF::parameters::curvature_diffusion_rate(0.1).number_of_iterations(20));
  const double after = rms_sphere_distance(m, 1.);
  std::cout << "  RMS distance to the sphere " << before << " -> " << after << std::endl;
  SMF_CHECK(s.number_of_iterations == 20);
  SMF_CHECK(before / after >= 1.5);
}

#ifdef SMF_EXPECT_TBB
// Parallel_tag compiles and links only with CGAL::TBB_support.
void parallel_sweeps_agree()
{
  Mesh sequential = noisy_sphere(), parallel = noisy_sphere();
  SMF::fair_mesh(sequential, SMF::parameters::number_of_iterations(5));
  SMF::fair_mesh<CGAL::Parallel_tag>(parallel, SMF::parameters::number_of_iterations(5));
  SMF_CHECK(positions(parallel) == positions(sequential));
}
#endif

int main()
{
  return run_tests({{"version_macros_agree", version_macros_agree},
                    {"cgal_headers_agree", cgal_headers_agree},
                    {"noisy_sphere_is_faired", noisy_sphere_is_faired},
#ifdef SMF_EXPECT_TBB
                    {"parallel_sweeps_agree", parallel_sweeps_agree},
#endif
  });
}
