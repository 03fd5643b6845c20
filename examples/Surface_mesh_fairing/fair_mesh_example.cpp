// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fairs a mesh read from any format CGAL reads (off, obj, ply, stl, ts).
// Usage: fair_mesh_example [INPUT [OUTPUT [ITERATIONS]]]
// Exit codes: 0 done, 1 input or output error, 2 bad command line.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include "cli/example_arguments.h"
#include "cli/mesh_io.h"

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SMF = CGAL::Surface_mesh_fairing;

int main(int argc, char* argv[])
{
  return smf_cli::run_program("fair_mesh_example", [&] {
    // Checks the arguments, and that the input can be read and the output written.
    const auto args = smf_cli::parse_example_arguments(argc, argv, "fair_mesh_example",
                                                       "Fairs a CGAL::Surface_mesh with the default parameters.",
                                                       "faired.off");
    if(!args)
      return smf_cli::EXIT_DONE;  // --help

    Mesh mesh;
    smf_cli::read_triangle_mesh(args->input, mesh);
    std::cout << args->input << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces\n";

    const SMF::Fairing_statistics stats =
        SMF::fair_mesh(mesh, SMF::parameters::number_of_iterations(args->iterations));
    std::cout << stats;

    smf_cli::Pending_file output(args->output);
    smf_cli::write_mesh(output, mesh);
    output.commit();
    std::cout << "written to " << args->output << "\n";
    return smf_cli::EXIT_DONE;
  });
}
