// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How the quality drivers write what they measured: one JSON record per
// evaluated mesh, with every metric and, for fair_mesh rows, its statistics.
#ifndef SMF_BENCH_RECORDS_H
#define SMF_BENCH_RECORDS_H

#include <smf_bench/json.h>
#include <smf_bench/metrics.h>

#include <CGAL/Surface_mesh_fairing/Fairing_statistics.h>

#include <string>
#include <vector>

namespace smf_bench {

inline Json to_json(const Metrics& m)
{
  Json j;
  j.set("vertices", m.vertices).set("faces", m.faces).set("closed", m.closed);
  j.set("normal_error_deg", m.normal_error_deg);
  j.set("flipped", m.flipped_faces).set("flipped_boundary", m.flipped_boundary_faces);
  j.set("flipped_creased", m.flipped_creased_faces).set("new_folds", m.new_folds);
  j.set("mean_dist", m.mean_distance).set("max_dist", m.max_distance).set("hausdorff", m.hausdorff);
  j.set("volume_ratio", m.volume_ratio).set("area_ratio", m.area_ratio);
  j.set("boundary_length_ratio", m.boundary_length_ratio);
  j.set("edge_cv", m.edge_cv).set("edge_cv_reference", m.edge_cv_reference);
  j.set("thin_share", m.thin_share).set("thin_share_reference", m.thin_share_reference);
  j.set("min_angle_histogram", std::vector<std::size_t>(m.min_angle_histogram.begin(), m.min_angle_histogram.end()));
  j.set("K_agreement", m.K_agreement).set("H_agreement", m.H_agreement).set("shape_agreement", m.shape_agreement);
  j.set("K_salient", m.K_salient).set("H_salient", m.H_salient);
  return j;
}

inline Json to_json(const CGAL::Surface_mesh_fairing::Fairing_statistics& s)
{
  Json j;
  j.set("iterations", s.number_of_iterations);
  j.set("no_root", s.number_of_no_admissible_root_moves).set("degenerate", s.number_of_degenerate_moves);
  j.set("shortened", s.number_of_shortened_moves).set("undone", s.number_of_reverted_moves);
  j.set("boundary_loops", s.number_of_boundary_loops);
  return j;
}

/// One evaluated mesh. `kind`: reference, input, fair (a fair_mesh
/// configuration, named by `config`) or peer (named by `method`).
struct Record
{
  std::string kind, method, config, setting;
  unsigned int iterations = 0;
  double seconds = 0.;
  Metrics metrics;
  Json extra;  // stats of fair_mesh rows, experiment-specific values

  Json json() const
  {
    Json j;
    j.set("kind", kind).set("method", method).set("config", config).set("setting", setting);
    j.set("iterations", iterations).set("seconds", seconds).set("metrics", to_json(metrics));
    return j.set("extra", extra);
  }
};

inline std::vector<Json> to_json(const std::vector<Record>& records)
{
  std::vector<Json> j;
  for(const Record& r : records) j.push_back(r.json());
  return j;
}

} // namespace smf_bench

#endif // SMF_BENCH_RECORDS_H
