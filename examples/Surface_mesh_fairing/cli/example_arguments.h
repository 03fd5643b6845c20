// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The command line of the examples, `[INPUT [OUTPUT [ITERATIONS]]]`,
// checked as fair-mesh checks its own.

#ifndef SMF_CLI_EXAMPLE_ARGUMENTS_H
#define SMF_CLI_EXAMPLE_ARGUMENTS_H

#include "arguments.h"
#include "cgal_data.h"
#include "file_checks.h"
#include "numbers.h"

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>

#include <cstddef>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace smf_cli {

/// The checked arguments of an example.
struct Example_arguments
{
  std::string input;
  std::string output;
  std::size_t iterations = CGAL::Surface_mesh_fairing::default_number_of_iterations;
};

/// The arguments of `program`, whose result goes to `default_output`
/// unless OUTPUT is given; nothing if --help asked for the usage, which is
/// printed. The files are checked: the input can be read, the output written.
inline std::optional<Example_arguments> parse_example_arguments(int argc, char* argv[], const std::string& program,
                                                                const std::string& summary,
                                                                const std::string& default_output)
{
  bool help = false;
  const std::vector<Option> options = {{"--help", "", "print this help and exit", [&](const std::string&) { help = true; }}};
  const std::vector<std::string> files = parse_arguments(argc, argv, options, 3, "INPUT, OUTPUT and ITERATIONS");
  if(help)
  {
    std::cout << "Usage: " << program << " [INPUT [OUTPUT [ITERATIONS]]]\n"
              << summary << "\n\n"
              << "  INPUT       the triangle mesh to fair (" << mesh_format_list() << "),\n"
              << "              default " << default_input() << "\n"
              << "  OUTPUT      where the result goes, default " << default_output << "\n"
              << "  ITERATIONS  the maximal number of iterations, 0 to " << maximum_iterations << ", default "
              << CGAL::Surface_mesh_fairing::default_number_of_iterations << "\n";
    print_options(std::cout, options);
    std::cout << exit_codes_help();
    return std::nullopt;
  }
  Example_arguments args;
  args.input = files.size() > 0 ? files[0] : default_input();
  args.output = files.size() > 1 ? files[1] : default_output;
  if(files.size() > 2)
    args.iterations = to_iterations("ITERATIONS", files[2]);
  check_input(args.input);
  check_mesh_output(args.output);
  return args;
}

} // namespace smf_cli

#endif // SMF_CLI_EXAMPLE_ARGUMENTS_H
