// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Numbers in the words of fair-mesh's summary and progress.

#ifndef SMF_CLI_TEXT_H
#define SMF_CLI_TEXT_H

#include <CGAL/Surface_mesh_fairing/parameters.h>

#include <cstddef>
#include <iomanip>
#include <sstream>
#include <string>

namespace smf_cli {

/// "1 iteration", "2 iterations".
inline std::string count_text(std::size_t n, const std::string& noun)
{
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

/// Seconds as "4.2 s" or "3 min 12 s".
inline std::string duration_text(double seconds)
{
  std::ostringstream os;
  if(seconds < 60.)
    os << std::fixed << std::setprecision(seconds < 10. ? 1 : 0) << seconds << " s";
  else
    os << int(seconds / 60.) << " min " << int(seconds) % 60 << " s";
  return os.str();
}

/// `x` with 4 significant digits.
inline std::string short_number(double x)
{
  std::ostringstream os;
  os.precision(4);
  os << x;
  return os.str();
}

/// A length in mesh units and in mean edge lengths.
inline std::string length_text(double length, double edge)
{
  return short_number(length) + (edge > 0. ? " (" + short_number(length / edge) + " mean edge lengths)" : "");
}

/// A schedule as `C:I`.
inline std::string schedule_text(const CGAL::Surface_mesh_fairing::Fairing_schedule& s)
{
  return std::to_string(s.curvature_iterations) + ":" + std::to_string(s.irregularity_iterations);
}

} // namespace smf_cli

#endif // SMF_CLI_TEXT_H
