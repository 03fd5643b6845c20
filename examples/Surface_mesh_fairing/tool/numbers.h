// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The numbers of the text formats, parsed strictly: a token is a number
// only if all of it is one. `abc` is not 0, `1.5` is not a count, `-1`
// is not a size, `inf` is not a coordinate.

#ifndef SMF_CLI_NUMBERS_H
#define SMF_CLI_NUMBERS_H

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <system_error>

namespace smf_cli {

/// A token: [begin, end) of a text.
struct Token
{
  const char* begin = nullptr;
  const char* end = nullptr;

  bool empty() const { return begin == end; }
  std::string text() const { return std::string(begin, end); }
};

namespace internal {

/// The token without a leading `+`, which std::from_chars does not take (nor `+-1`).
inline const char* after_plus(const Token& t)
{
  return t.end - t.begin > 1 && *t.begin == '+' && t.begin[1] != '-' ? t.begin + 1 : t.begin;
}

} // namespace internal

/// The whole token as an integer: an optional sign and decimal digits.
inline bool parse_integer(const Token& t, std::int64_t& n)
{
  const char* begin = internal::after_plus(t);
  const std::from_chars_result r = std::from_chars(begin, t.end, n);
  return begin != t.end && r.ptr == t.end && r.ec == std::errc();
}

/// The whole token as a count: a whole number from 0 to `max`.
inline bool parse_count(const Token& t, std::uint64_t& n, std::uint64_t max = UINT64_MAX)
{
  const char* begin = internal::after_plus(t);
  const std::from_chars_result r = std::from_chars(begin, t.end, n);
  return begin != t.end && r.ptr == t.end && r.ec == std::errc() && n <= max;
}

/// The whole token as a finite number (decimal, with an optional exponent).
inline bool parse_real(const Token& t, double& x)
{
  const char* begin = internal::after_plus(t);
  const std::from_chars_result r = std::from_chars(begin, t.end, x);
  return begin != t.end && r.ptr == t.end && r.ec == std::errc() && std::isfinite(x);
}

} // namespace smf_cli

#endif // SMF_CLI_NUMBERS_H
