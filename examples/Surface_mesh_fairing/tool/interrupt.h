// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Ctrl-C (SIGINT) in fair-mesh: the fairing stops after its current
// iteration, nothing is written, and the program exits with 130.

#ifndef SMF_CLI_INTERRUPT_H
#define SMF_CLI_INTERRUPT_H

#include <csignal>
#include <stdexcept>
#include <string>

namespace smf_cli {

/// Set by the handler of SIGINT.
inline volatile std::sig_atomic_t interrupt_requested = 0;

extern "C" inline void request_interrupt(int) { interrupt_requested = 1; }

/// The run was interrupted (exit code 130, as a shell reports a SIGINT).
struct Interrupted : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Handles SIGINT while it lives, with the handler it replaced restored after.
class Interrupt_handler
{
public:
  Interrupt_handler() : previous_(std::signal(SIGINT, request_interrupt)) {}
  Interrupt_handler(const Interrupt_handler&) = delete;
  Interrupt_handler& operator=(const Interrupt_handler&) = delete;
  ~Interrupt_handler()
  {
    if(previous_ != SIG_ERR)
      std::signal(SIGINT, previous_);
  }

private:
  void (*previous_)(int);
};

/// Throws `Interrupted` once SIGINT came; `what` says how far the run got.
inline void stop_if_interrupted(const std::string& what)
{
  if(interrupt_requested)
    throw Interrupted("interrupted " + what + "; nothing was written");
}

} // namespace smf_cli

#endif // SMF_CLI_INTERRUPT_H
