#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# fair-mesh end to end on igea (../shared/data/meshes) Loop-subdivided twice
# (2,149,490 vertices, binary float PLY, 82 MB) and, with SMF_TOOL_LARGER=1,
# three times (8.6M vertices): read, measure, fair and write times of 20
# default iterations on 2 threads, and the peak memory, from the JSON report.
# Writes results/tool.md. Usage: run_tool_benchmark.sh   (environment: scripts/run_common.sh)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
. "$here/../scripts/run_common.sh"
smf_setup "$here"
smf_build tool make_large_mesh fair-mesh
tool_bin="$(dirname "$(dirname "$(dirname "$bin")")")/examples/Surface_mesh_fairing/fair-mesh"
[ -x "$tool_bin" ] || tool_bin="$bin/fair-mesh"
work="${TMPDIR:-/tmp}/smf_tool_benchmark"
mkdir -p "$work"
sizes="2"
[ "${SMF_TOOL_LARGER:-0}" = 1 ] && sizes="2 3"
{
  echo "# fair-mesh end to end (core $(smf_core))"
  echo
  echo "20 default iterations, --threads 2, binary float PLY in and out; times in seconds from --report."
  echo
  echo "| mesh | vertices | read | measure | fair | write | outside fairing / fairing | peak MB | B per vertex |"
  echo "|---|---|---|---|---|---|---|---|---|"
  for k in $sizes; do
    in="$work/igea_loop$k.ply"
    [ -f "$in" ] || "$bin/make_large_mesh" "data:igea_cyberware+loop$k" "$in" "$data" > /dev/null
    /usr/bin/time -v "$tool_bin" --threads 2 --quiet --report "$work/report$k.json" "$in" "$work/faired$k.ply" \
      2> "$work/time$k.txt"
    python3 - "$work/report$k.json" "igea+loop$k" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
t = r["timings"]
outside = t["read"] + t["measure"] + t["write"]
v = r["input"]["vertices"]
print("| %s | %d | %.2f | %.2f | %.2f | %.2f | %.2f | %.0f | %.0f |" % (
    sys.argv[2], v, t["read"], t["measure"], t["fair"], t["write"], outside / t["fair"],
    r["peak_memory_bytes"] / 1e6, r["peak_memory_bytes"] / v))
PY
  done
} | tee "$out/tool.md"
