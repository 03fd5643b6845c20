// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How the feature edges a detector marked compare with a reference (the
// sharp edges of a clean model), for the tests and the benchmarks.
#ifndef SMF_TEST_FEATURE_ACCURACY_H
#define SMF_TEST_FEATURE_ACCURACY_H

#include <boost/graph/graph_traits.hpp>

#include <cstddef>

namespace smf_test {

struct Feature_accuracy
{
  std::size_t marked = 0;          // edges marked as features
  std::size_t reference = 0;       // edges of the reference
  std::size_t true_positives = 0;  // marked edges in the reference

  /// The fraction of the marked edges that are in the reference (1 if none is marked).
  double precision() const { return marked ? double(true_positives) / double(marked) : 1.; }
  /// The fraction of the reference's edges that are marked (1 if the reference is empty).
  double recall() const { return reference ? double(true_positives) / double(reference) : 1.; }
};

/// The edges of `m` flagged in `marked` against those flagged in `reference` (edge property maps of bool).
template <typename Mesh, typename MarkedMap, typename ReferenceMap>
Feature_accuracy feature_accuracy(const Mesh& m, const MarkedMap& marked, const ReferenceMap& reference)
{
  Feature_accuracy a;
  for(auto e : edges(m))
  {
    const bool in_marked = get(marked, e), in_reference = get(reference, e);
    a.marked += in_marked;
    a.reference += in_reference;
    a.true_positives += in_marked && in_reference;
  }
  return a;
}

} // namespace smf_test

#endif // SMF_TEST_FEATURE_ACCURACY_H
