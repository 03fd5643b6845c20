#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# fair-mesh --preset cad (the normal guidance) against --preset noise, end to
# end in the same run, on igea (../shared/data/meshes) Loop-subdivided K times
# for each K of SMF_TOOL_SIZES (default "2 3 4": 2.1M, 8.6M and 34.4M vertices,
# binary float PLY, about 14 GB at the peak for K = 4): the times and the peak
# memory from each run's JSON report, on 2 threads, and how the time per vertex
# grows with the mesh. Writes results/cad_scale.md.
# Usage: run_cad_scale.sh   (environment: scripts/run_common.sh)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
. "$here/../scripts/run_common.sh"
smf_setup "$here"
smf_tool_setup
{
  echo "# fair-mesh --preset cad against --preset noise at scale (core $(smf_core))"
  echo
  echo "End to end, --threads 2, binary float PLY in and out, one run each, noise first; times in seconds"
  echo "from --report; µs/V: total time per vertex; cad / noise: the ratio of the total times."
  echo
  echo "| mesh | vertices | preset | iterations | read | fair | write | total | µs/V | cad / noise | peak MB | B per vertex |"
  echo "|---|--:|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|"
  for k in ${SMF_TOOL_SIZES:-2 3 4}; do
    in="$work/igea_loop$k.ply"
    [ -f "$in" ] || "$bin/make_large_mesh" "data:igea_cyberware+loop$k" "$in" "$data" > /dev/null
    for preset in noise cad; do
      "$tool_bin" --threads 2 --quiet --preset $preset --report "$work/cad_scale$k.$preset.json" "$in" "$work/faired$k.ply"
    done
    rm -f "$work/faired$k.ply"
    python3 - "igea+loop$k" "$work/cad_scale$k.noise.json" "$work/cad_scale$k.cad.json" <<'PY'
import json, sys
noise = json.load(open(sys.argv[2]))["timings"]["total"]
for preset, path in (("noise", sys.argv[2]), ("cad", sys.argv[3])):
    r = json.load(open(path))
    t, v = r["timings"], r["input"]["vertices"]
    print("| %s | %d | %s | %d | %.2f | %.2f | %.2f | %.2f | %.2f | %s | %.0f | %.0f |" % (
        sys.argv[1], v, preset, r["statistics"]["number_of_iterations"], t["read"], t["fair"], t["write"],
        t["total"], 1e6 * t["total"] / v, "%.2f" % (t["total"] / noise) if preset == "cad" else "—",
        r["peak_memory_bytes"] / 1e6, r["peak_memory_bytes"] / v))
PY
  done
} | tee "$out/cad_scale.md"
