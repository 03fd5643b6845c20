// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fairs a Polyhedron_3 with a schedule of its own, read from any format CGAL reads.
// Usage: fair_polyhedron_example [INPUT [OUTPUT [ITERATIONS]]]
// Exit codes: 0 done, 1 input or output error, 2 bad command line.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include "cli/example_arguments.h"
#include "cli/mesh_io.h"

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polyhedron_3<K> Polyhedron;
namespace SMF = CGAL::Surface_mesh_fairing;

int main(int argc, char* argv[])
{
  return smf_cli::run_program("fair_polyhedron_example", [&] {
    // Checks the arguments, and that the input can be read and the output written.
    const auto args = smf_cli::parse_example_arguments(
        argc, argv, "fair_polyhedron_example",
        "Fairs a CGAL::Polyhedron_3, four curvature iterations for each irregularity iteration.",
        "faired_polyhedron.off");
    if(!args)
      return smf_cli::EXIT_DONE;  // --help

    Polyhedron poly;
    smf_cli::read_triangle_mesh(args->input, poly);
    std::cout << args->input << ": " << poly.size_of_vertices() << " vertices, " << poly.size_of_facets()
              << " faces\n";

    // Four curvature iterations for each irregularity iteration.
    const SMF::Fairing_statistics stats = SMF::fair_mesh(
        poly, SMF::parameters::number_of_iterations(args->iterations).fairing_schedule(SMF::Fairing_schedule{4, 1}));
    std::cout << stats;

    smf_cli::Pending_file output(args->output);
    smf_cli::write_mesh(output, poly);
    output.commit();
    std::cout << "written to " << args->output << "\n";
    return smf_cli::EXIT_DONE;
  });
}
