#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# fair-mesh end to end on igea (../shared/data/meshes) Loop-subdivided K times
# for each K of SMF_TOOL_SIZES (default 2: 2,149,490 vertices, binary float PLY,
# 82 MB; 3: 8.6M; 4: 34.4M, 10 GB at the peak): read, measure, fair and write times of 20
# default iterations on 2 threads, and the peak memory, from the JSON report
# of the median of three runs, with --memory low (the default) and fast.
# Writes results/tool.md. Usage: run_tool_benchmark.sh   (environment: scripts/run_common.sh)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
. "$here/../scripts/run_common.sh"
smf_setup "$here"
smf_tool_setup
sizes="${SMF_TOOL_SIZES:-2}"
{
  echo "# fair-mesh end to end (core $(smf_core))"
  echo
  echo "20 default iterations, --threads 2, binary float PLY in and out; times in seconds from --report, of the"
  echo "median run of three (by the ratio outside fairing / fairing), with --memory low (the default) and fast."
  echo
  echo "| mesh | --memory | vertices | read | measure | fair | write | outside fairing / fairing | peak MB | B per vertex |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
  for k in $sizes; do
    in="$work/igea_loop$k.ply"
    [ -f "$in" ] || "$bin/make_large_mesh" "data:igea_cyberware+loop$k" "$in" "$data" > /dev/null
    for mode in low fast; do
      for run in 1 2 3; do
        "$tool_bin" --threads 2 --quiet --memory $mode --report "$work/report$k.$run.json" "$in" "$work/faired$k.ply"
      done
      python3 - "igea+loop$k | $mode" "$work"/report$k.?.json <<'PY'
import json, sys
def row(path):
    r = json.load(open(path))
    t = r["timings"]
    return (t["read"] + t["measure"] + t["write"]) / t["fair"], t, r
ratio, t, r = sorted((row(p) for p in sys.argv[2:]), key=lambda x: x[0])[1]  # the median run of three
v = r["input"]["vertices"]
print("| %s | %d | %.2f | %.2f | %.2f | %.2f | %.2f | %.0f | %.0f |" % (
    sys.argv[1], v, t["read"], t["measure"], t["fair"], t["write"], ratio,
    r["peak_memory_bytes"] / 1e6, r["peak_memory_bytes"] / v))
PY
    done
  done
} | tee "$out/tool.md"
