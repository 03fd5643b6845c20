// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Runs a sweep over an index range sequentially or with TBB, with sums that
// are bit-identical whatever the number of threads: the range is cut into
// fixed blocks, each block is summed in order, and the block sums are added
// in block order.

#ifndef CGAL_SURFACE_MESH_FAIRING_INTERNAL_SWEEP_EXECUTOR_H
#define CGAL_SURFACE_MESH_FAIRING_INTERNAL_SWEEP_EXECUTOR_H

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_fairing {
namespace internal {

/// What a sweep adds up.
struct Sweep_tally
{
  double move = 0.;             // sum of |x^{k+1} - x^k|
  double H = 0.;                // sum of curvature magnitudes
  double U = 0.;                // sum of irregularity magnitudes
  std::size_t no_root = 0;      // vertices kept: no admissible root
  std::size_t degenerate = 0;   // vertices kept: degenerate neighbourhood
  std::size_t reverted = 0;     // moves undone: they would have folded a face
  std::size_t shortened = 0;    // moves shortened so as not to fold a face
  std::size_t moved = 0;        // vertices moved by step 4 or 8
  std::size_t refused_faces = 0;             // faces the move filter refused
  std::size_t shortened_curve_vertices = 0;  // curve vertices whose move the safety shortened
  std::size_t rescaled_curves = 0;           // closed curves scaled back to their area

  Sweep_tally& operator+=(const Sweep_tally& o)
  {
    move += o.move; H += o.H; U += o.U; no_root += o.no_root; degenerate += o.degenerate;
    reverted += o.reverted; shortened += o.shortened;
    moved += o.moved; refused_faces += o.refused_faces; shortened_curve_vertices += o.shortened_curve_vertices;
    rescaled_curves += o.rescaled_curves;
    return *this;
  }
};

template <typename ConcurrencyTag>
class Sweep_executor
{
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag is enabled but TBB is unavailable.");
#endif
  static constexpr bool parallel = std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;

public:
  static constexpr std::size_t block_size = 1024;

  /// The number of blocks of `block` indices in a range of `n`.
  static std::size_t blocks(std::size_t n, std::size_t block = block_size) { return (n + block - 1) / block; }

  /// Room for the block sums of ranges of up to `n` indices, allocated once.
  explicit Sweep_executor(std::size_t n) : partial_(blocks(n)) {}

  /// Calls `f(i)` for every `i < n`, in any order, in blocks of `block`
  /// indices (fewer when an index stands for several vertices).
  template <typename F>
  void for_each(std::size_t n, const F& f, std::size_t block = block_size) const
  {
    for_blocks(blocks(n, block), [&](std::size_t b) {
      for(std::size_t i = b * block, e = end_of(b, block, n); i < e; ++i)
        f(i);
    });
  }

  /// Calls `f(b, e, tally)` for the blocks [b, e) of `[0, n)`, each in order
  /// on one thread, and returns the sum of the tallies, added in block order
  /// whatever the threads.
  template <typename F>
  Sweep_tally sum_blocks(std::size_t n, const F& f)
  {
    const std::size_t nb = blocks(n);
    for_blocks(nb, [&](std::size_t b) {
      Sweep_tally t;
      f(b * block_size, end_of(b, block_size, n), t);
      partial_[b] = t;
    });
    Sweep_tally total;
    for(std::size_t b = 0; b < nb; ++b)
      total += partial_[b];
    return total;
  }

  /// Calls `f(i, tally)` for every `i < n` and returns the sum of the
  /// tallies, added in the same order whatever the threads.
  template <typename F>
  Sweep_tally sum(std::size_t n, const F& f)
  {
    return sum_blocks(n, [&](std::size_t b, std::size_t e, Sweep_tally& t) {
      for(std::size_t i = b; i < e; ++i)
        f(i, t);
    });
  }

private:
  // The end of block b of `block` indices in a range of n.
  static std::size_t end_of(std::size_t b, std::size_t block, std::size_t n)
  {
    return std::min((b + 1) * block, n);
  }

  template <typename F>
  static void for_blocks(std::size_t count, const F& f)
  {
#ifdef CGAL_LINKED_WITH_TBB
    if(parallel)
    {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count), [&](const tbb::blocked_range<std::size_t>& r) {
        for(std::size_t b = r.begin(); b != r.end(); ++b)
          f(b);
      });
      return;
    }
#endif
    for(std::size_t b = 0; b < count; ++b)
      f(b);
  }

  std::vector<Sweep_tally> partial_;
};

} // namespace internal
} // namespace Surface_mesh_fairing
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_FAIRING_INTERNAL_SWEEP_EXECUTOR_H
