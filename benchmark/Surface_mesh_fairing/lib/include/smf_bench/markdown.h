// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The drivers read their command line with CLI11 and print their tables as
// Markdown: a header row, then one row per result, numbers at a fixed number
// of decimals.
#ifndef SMF_BENCH_MARKDOWN_H
#define SMF_BENCH_MARKDOWN_H

#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace smf_bench {

/// `x` with `decimals` decimals; "—" if it is not a number.
inline std::string fixed(double x, int decimals)
{
  if(!std::isfinite(x)) return "—";
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(decimals);
  os << x;
  return os.str();
}

inline void md_row(const std::vector<std::string>& cells, std::ostream& os = std::cout)
{
  for(const std::string& c : cells) os << "| " << c << " ";
  os << "|\n";
}

/// The header row and the alignment row (numbers right-aligned after the first column).
inline void md_header(const std::vector<std::string>& cells, std::ostream& os = std::cout)
{
  md_row(cells, os);
  for(std::size_t i = 0; i < cells.size(); ++i) os << (i == 0 ? "|---" : "|--:");
  os << "|\n";
}

} // namespace smf_bench

#endif // SMF_BENCH_MARKDOWN_H
