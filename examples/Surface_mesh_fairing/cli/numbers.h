// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Numbers read from the command line: the whole argument must be the number
// ("10x" is refused, not read as 10), and each must lie in its range.

#ifndef SMF_CLI_NUMBERS_H
#define SMF_CLI_NUMBERS_H

#include "errors.h"

#include <CGAL/Surface_mesh_fairing/parameters.h>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <system_error>

namespace smf_cli {

/// More iterations than any use needs: a typo such as an extra digit, or a
/// negative number, is refused instead of running for hours.
constexpr std::size_t maximum_iterations = 100000;

/// `text` as a whole number from `low` to `high`; `what` names it in the error.
inline std::size_t to_count(const std::string& what, const std::string& text, std::size_t low, std::size_t high)
{
  std::size_t n = 0;
  const char* end = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(text.data(), end, n);
  if(text.empty() || r.ptr != end || r.ec != std::errc() || n < low || n > high)
    throw Usage_error(what + " must be a whole number from " + std::to_string(low) + " to " +
                      std::to_string(high) + ", not '" + text + "'");
  return n;
}

/// `text` as a finite number; `what` names it in the error.
inline double to_number(const std::string& what, const std::string& text)
{
  double x = 0.;
  const char* end = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(text.data(), end, x);
  if(text.empty() || r.ptr != end || r.ec != std::errc() || !std::isfinite(x))
    throw Usage_error(what + " must be a number, not '" + text + "'");
  return x;
}

/// The maximal number of iterations.
inline std::size_t to_iterations(const std::string& what, const std::string& text)
{
  return to_count(what, text, 0, maximum_iterations);
}

/// A diffusion rate, which the paper takes in the open interval (0, 1).
inline double to_rate(const std::string& what, const std::string& text)
{
  const double x = to_number(what, text);
  if(!(x > 0. && x < 1.))
    throw Usage_error(what + " must lie strictly between 0 and 1, not '" + text + "'");
  return x;
}

/// A non-negative number.
inline double to_non_negative(const std::string& what, const std::string& text)
{
  const double x = to_number(what, text);
  if(x < 0.)
    throw Usage_error(what + " must not be negative, not '" + text + "'");
  return x;
}

/// A fraction in [0, 1).
inline double to_fraction(const std::string& what, const std::string& text)
{
  const double x = to_number(what, text);
  if(!(x >= 0. && x < 1.))
    throw Usage_error(what + " must lie in [0, 1), not '" + text + "'");
  return x;
}

/// An angle in degrees, strictly between 0 and 180.
inline double to_angle(const std::string& what, const std::string& text)
{
  const double x = to_number(what, text);
  if(!(x > 0. && x < 180.))
    throw Usage_error(what + " must lie strictly between 0 and 180 degrees, not '" + text + "'");
  return x;
}

/// A schedule `C:I`: C curvature iterations, then I irregularity
/// iterations, at least one of them.
inline CGAL::Surface_mesh_fairing::Fairing_schedule to_schedule(const std::string& what, const std::string& text)
{
  const std::size_t colon = text.find(':');
  if(colon == std::string::npos)
    throw Usage_error(what + " must be C:I (curvature and irregularity iterations a cycle), not '" + text + "'");
  CGAL::Surface_mesh_fairing::Fairing_schedule s;
  s.curvature_iterations = to_count(what + " C", text.substr(0, colon), 0, maximum_iterations);
  s.irregularity_iterations = to_count(what + " I", text.substr(colon + 1), 0, maximum_iterations);
  if(s.curvature_iterations + s.irregularity_iterations == 0)
    throw Usage_error(what + " must run at least one iteration a cycle, not '" + text + "'");
  return s;
}

} // namespace smf_cli

#endif // SMF_CLI_NUMBERS_H
