// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the generators of the command-line tests share: binary scalars of
// either byte order, and a noisy grid of n x n cells.

#ifndef SMF_TEST_FILES_H
#define SMF_TEST_FILES_H

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace test_files {

/// Appends `x` in big-endian (`big_endian`) or little-endian byte order.
template <typename T>
void put(std::string& out, T x, bool big_endian)
{
  char b[sizeof(T)];
  std::memcpy(b, &x, sizeof(T));
  const std::uint16_t one = 1;
  const bool little_machine = *reinterpret_cast<const unsigned char*>(&one) == 1;
  if(big_endian == little_machine)
    for(std::size_t k = 0; k < sizeof(T) / 2; ++k)
      std::swap(b[k], b[sizeof(T) - 1 - k]);
  out.append(b, sizeof(T));
}

template <typename T>
std::string bytes_of(T x, bool big_endian)
{
  std::string s;
  put(s, x, big_endian);
  return s;
}

/// A fixed pseudo-random height of up to a fifth of an edge.
inline double height(int i, int j) { return double((i * 73856093 ^ j * 19349663) % 1000) * 2e-4 - 0.1; }

/// The vertices (i, j), 0 <= i, j <= n, of a grid of n x n unit cells, row by row.
struct Grid
{
  int n;
  int rows() const { return n + 1; }
  int vertices() const { return rows() * rows(); }
  int index(int i, int j) const { return j * rows() + i; }
  std::vector<std::vector<int> > triangles() const
  {
    std::vector<std::vector<int> > t;
    for(int j = 0; j < n; ++j)
      for(int i = 0; i < n; ++i)
      {
        t.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1)});
        t.push_back({index(i, j), index(i + 1, j + 1), index(i, j + 1)});
      }
    return t;
  }
  std::vector<std::vector<int> > quads() const
  {
    std::vector<std::vector<int> > q;
    for(int j = 0; j < n; ++j)
      for(int i = 0; i < n; ++i)
        q.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)});
    return q;
  }
};

} // namespace test_files

#endif // SMF_TEST_FILES_H
