// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The two kinds of failure of fair-mesh and their exit
// codes: every failure ends as one line on stderr, never as an abort.

#ifndef SMF_CLI_ERRORS_H
#define SMF_CLI_ERRORS_H

#include "interrupt.h"

#include <CGAL/exceptions.h>

#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>

namespace smf_cli {

/// The documented exit codes.
enum Exit_code
{
  EXIT_DONE = 0,      ///< the mesh was faired and written
  EXIT_FILE_ERROR = 1, ///< an input or output problem, nothing was written
  EXIT_USAGE = 2,     ///< a bad command line, nothing was read
  EXIT_INTERRUPTED = 130 ///< stopped by SIGINT (Ctrl-C), nothing was written
};

/// The exit codes, for --help.
inline const char* exit_codes_help()
{
  return "Exit codes: 0 done, 1 input or output error (nothing written), 2 bad command line, 130 interrupted\n"
         "(Ctrl-C: the fairing stops after its current iteration and nothing is written).\n";
}

/// A bad command line (exit code 2).
struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// A file that cannot be read, faired or written (exit code 1).
struct File_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// What the program is doing ("reading scan.ply"), for the message of a
/// failure that says nothing to a user by itself, such as running out of memory.
inline std::string& current_step()
{
  static std::string step;
  return step;
}

/// " while STEP", or nothing.
inline std::string while_step()
{
  return current_step().empty() ? "" : " while " + current_step();
}

/// Runs `body`, which returns an exit code, and turns every exception into
/// one line on stderr and the exit code of its kind.
template <typename Body>
int run_program(const std::string& program, Body&& body)
{
  try
  {
    return body();
  }
  catch(const Usage_error& e)
  {
    std::cerr << program << ": " << e.what() << " (see " << program << " --help)" << std::endl;
    return EXIT_USAGE;
  }
  catch(const Interrupted& e)
  {
    std::cerr << program << ": " << e.what() << std::endl;
    return EXIT_INTERRUPTED;
  }
  catch(const File_error& e)
  {
    std::cerr << program << ": " << e.what() << std::endl;
  }
  catch(const CGAL::Failure_exception& e)  // a CGAL check outside the fairing itself
  {
    std::cerr << program << ": the input was rejected: " << e.message() << std::endl;
  }
  catch(const std::bad_alloc&)
  {
    std::cerr << program << ": out of memory" << while_step() << std::endl;
  }
  catch(const std::exception& e)  // from the standard library: not a message for users alone
  {
    std::cerr << program << ": internal error" << while_step() << " (" << e.what() << ")" << std::endl;
  }
  return EXIT_FILE_ERROR;
}

} // namespace smf_cli

#endif // SMF_CLI_ERRORS_H
