#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Before/after table of the engine (issue 11): runs engine_cost (this
# checkout) and engine_cost_before (the same driver built against an older
# checkout's headers, cmake -DSMF_BEFORE_INCLUDE_DIR=<old>/include) in turns,
# ROUNDS times per mesh, and writes results/engine_ab.md (engine_ab.py).
#
#   BIN_DIR=<build>/benchmark/Surface_mesh_fairing/speed engine_ab.sh [mesh spec ...]
#   default meshes: cgal:bunny00 data:igea_cyberware; ROUNDS (default 2), REPS (default 5);
#   SMF_BEFORE, SMF_AFTER: what the two binaries are, for the table's header
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
bin="${BIN_DIR:?set BIN_DIR to the folder of engine_cost and engine_cost_before}"
out="${SMF_RESULTS:-$here/results}/engine_ab"
data="${SMF_DATA:-$here/../../../../shared/data/meshes}"
mkdir -p "$out"
rm -f "$out"/*.json
meshes=("$@")
[ ${#meshes[@]} -gt 0 ] || meshes=(cgal:bunny00 data:igea_cyberware)
for m in "${meshes[@]}"; do
  name="${m#*:}"
  for r in $(seq 1 "${ROUNDS:-2}"); do
    for which in before after; do
      exe="$bin/engine_cost"; [ "$which" = before ] && exe="$bin/engine_cost_before"
      "$exe" --mesh "$m" --data "$data" --reps "${REPS:-5}" --label "$which" --out "$out/${name}_${which}_$r.json"
    done
  done
done
"${PYTHON:-python3}" "$here/engine_ab.py" "$out" > "$(dirname "$out")/engine_ab.md"
cat "$(dirname "$out")/engine_ab.md"
