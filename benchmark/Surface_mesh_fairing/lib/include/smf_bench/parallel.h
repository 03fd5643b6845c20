// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A loop over indices that runs on TBB with CGAL::Parallel_tag, so that the
// hand-written passes of the benchmark (floor, umbrella steps) have parallel rows.
#ifndef SMF_BENCH_PARALLEL_H
#define SMF_BENCH_PARALLEL_H

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <cstddef>
#include <type_traits>

namespace smf_bench {

/// Calls f(i) for i in [0, n), in parallel with CGAL::Parallel_tag.
template <typename ConcurrencyTag, typename F>
void for_each_index(std::size_t n, const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 2048), [&](const tbb::blocked_range<std::size_t>& r) {
      for(std::size_t i = r.begin(); i != r.end(); ++i) f(i);
    });
    return;
  }
#endif
  for(std::size_t i = 0; i < n; ++i) f(i);
}

} // namespace smf_bench

#endif // SMF_BENCH_PARALLEL_H
