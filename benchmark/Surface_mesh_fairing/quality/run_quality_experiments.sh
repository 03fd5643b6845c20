#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Quality benchmark of Surface_mesh_fairing: builds the drivers (Release,
# -DSMF_BUILD_BENCHMARKS=ON) and writes the tables they print into results/
# beside this script: summary.md (the sets of smf_bench/sets.h), loops.md,
# features.md, cad.md. Every input is generated or read; missing meshes are skipped.
#
#   run_quality_experiments.sh [--only saddle,vase,bunny,horse,open_scan,face_scan,rangescan,nicolo_scan,dragon50k,loops,features,cad]
#   (environment: scripts/run_common.sh)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=../scripts/run_common.sh
source "$here/../scripts/run_common.sh"
smf_setup "$here"
only="${2:-}"
[ "${1:-}" != "--only" ] || [ -n "$only" ] || { echo "--only needs a list" >&2; exit 2; }
wanted() { [ -z "$only" ] || [[ ",$only," == *",$1,"* ]]; }
smf_build quality quality loops features cad
header="Core $(smf_core), run $(date -u '+%Y-%m-%d %H:%M UTC')."
# stamped: the header under the title a driver prints
stamped() { awk -v h="$header" 'NR == 3 { print h; print "" } { print }'; }

sets=(saddle vase bunny horse open_scan face_scan rangescan nicolo_scan dragon50k)
if [ -z "$only" ] || [ -n "$(for s in "${sets[@]}"; do wanted "$s" && echo "$s"; done)" ]; then
  { echo "# Surface_mesh_fairing quality benchmark"; echo; echo "$header"; echo
    for s in "${sets[@]}"; do
      if wanted "$s"; then "$bin/quality" --set "$s" --data "$data"; fi
    done; } > "$out/summary.md"
fi
if wanted loops; then
  "$bin/loops" --data "$data" | stamped > "$out/loops.md"
fi
if wanted features; then
  { "$bin/features" --data "$data" | stamped; "$bin/features" --organic --data "$data"; } > "$out/features.md"
fi
if wanted cad; then
  { "$bin/cad" --data "$data" | stamped; "$bin/cad" --spread 5 --sensitivity 5
    "$bin/cad" --time data:igea_cyberware --data "$data"
    echo "Command: \`quality/run_quality_experiments.sh --only cad\` at $(git -C "$root" log -1 --format=%h)."; } > "$out/cad.md"
fi
echo "results in $out"
