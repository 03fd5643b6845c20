// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A reference mesh against which the quality drivers evaluate the meshes they
// make from it (same connectivity, other positions).
#ifndef SMF_BENCH_EVALUATION_H
#define SMF_BENCH_EVALUATION_H

#include <smf_bench/curvature.h>
#include <smf_bench/metrics.h>

#include <smf_test/meshes.h>

#include <vector>

namespace smf_bench {

class Evaluator
{
public:
  explicit Evaluator(const smf_test::Mesh& reference) : conn_(flatten(reference)), ref_(conn_) {}

  const Flat_mesh& connectivity() const { return conn_; }
  Flat_mesh flat(const smf_test::Mesh& m) const { return with_positions(conn_, smf_test::positions(m)); }
  Metrics operator()(const smf_test::Mesh& m) const { return ref_.evaluate(flat(m)); }

  /// The vertices with x² + y² < r² on the reference.
  std::vector<std::size_t> disc(double r) const
  {
    std::vector<std::size_t> vs;
    for(std::size_t v = 0; v < conn_.p.size(); ++v)
      if(conn_.p[v].x() * conn_.p[v].x() + conn_.p[v].y() * conn_.p[v].y() < r * r) vs.push_back(v);
    return vs;
  }
  /// Integrated Gaussian curvature of `m` over the vertices `vs`.
  double angle_defect(const smf_test::Mesh& m, const std::vector<std::size_t>& vs) const
  {
    return total_angle_defect(flat(m), vs);
  }

private:
  Flat_mesh conn_;
  Reference ref_;
};

} // namespace smf_bench

#endif // SMF_BENCH_EVALUATION_H
