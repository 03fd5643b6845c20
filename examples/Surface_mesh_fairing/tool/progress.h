// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The progress of fair-mesh on stderr: a bar redrawn in place on a
// terminal, one line per 5 % otherwise (a log file, CI).

#ifndef SMF_CLI_PROGRESS_H
#define SMF_CLI_PROGRESS_H

#include "text.h"

#include <cstddef>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <string>

#if defined(_WIN32)
#include <io.h>
#else
#include <unistd.h>
#endif

namespace smf_cli {

/// Whether stderr is a terminal.
inline bool stderr_is_terminal()
{
#if defined(_WIN32)
  return _isatty(_fileno(stderr)) != 0;
#else
  return isatty(fileno(stderr)) != 0;
#endif
}

/// What fair-mesh reports on stderr while it works.
class Progress
{
public:
  /// Silent unless `enabled`.
  explicit Progress(bool enabled) : enabled_(enabled), terminal_(enabled && stderr_is_terminal()) {}

  /// A step that takes a while without iterations, such as reading.
  void note(const std::string& what)
  {
    if(enabled_)
      os_ << "fair-mesh: " << what << std::endl;
  }

  /// `done` of `total` iterations after `seconds`.
  void update(std::size_t done, std::size_t total, double seconds)
  {
    if(!enabled_ || total == 0)
      return;
    const int percent = int(100 * done / total);
    const std::string eta =
        done == 0 ? "" : ", about " + duration_text(seconds * double(total - done) / double(done)) + " left";
    if(terminal_ && percent != drawn_percent_)  // a redraw per percent, not per iteration
    {
      const int width = 30, filled = width * percent / 100;
      os_ << "\r[" << std::string(std::size_t(filled), '#') << std::string(std::size_t(width - filled), '.') << "] "
          << std::setw(3) << percent << " %  " << done << "/" << total << " iterations, " << duration_text(seconds)
          << eta << "   " << std::flush;
      drawn_percent_ = percent;
    }
    else if(percent >= next_percent_)
    {
      os_ << "fair-mesh: " << percent << " %, " << done << "/" << total << " iterations, " << duration_text(seconds)
          << eta << std::endl;
      next_percent_ = percent - percent % 5 + 5;
    }
  }

  /// Ends the bar: the fairing stopped after `done` iterations.
  void finish(std::size_t done, double seconds)
  {
    if(!enabled_)
      return;
    if(drawn_percent_ >= 0)
      os_ << "\n";
    os_ << "fair-mesh: fairing done, " << count_text(done, "iteration") << " in " << duration_text(seconds) << std::endl;
  }

private:
  std::ostream& os_ = std::cerr;
  bool enabled_;
  bool terminal_;
  int drawn_percent_ = -1;
  int next_percent_ = 5;
};

} // namespace smf_cli

#endif // SMF_CLI_PROGRESS_H
