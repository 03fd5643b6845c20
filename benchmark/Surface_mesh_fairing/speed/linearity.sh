#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Linearity of the engine (issue 11): engine_cost --sequential on series of
# one mesh at growing sizes (generated patches, and CGAL meshes Loop-subdivided
# by CGAL, whose new vertices come in an order without locality), one process
# per mesh, and results/linearity.md (linearity.py).
#
#   BIN_DIR=<build>/benchmark/Surface_mesh_fairing/speed linearity.sh [mesh spec ...]
#   ROUNDS (default 2): passes over all meshes, in turns; REPS (default 3) per pass
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
bin="${BIN_DIR:?set BIN_DIR to the folder of engine_cost}"
out="${SMF_RESULTS:-$here/results}/linearity"
mkdir -p "$out"
rm -f "$out"/*.json
meshes=("$@")
[ ${#meshes[@]} -gt 0 ] || meshes=(patch:70 patch:224 patch:708 patch:1118
                                    cgal:elephant+loop1 cgal:elephant+loop2 cgal:elephant+loop3 cgal:elephant+loop4
                                    cgal:fandisk cgal:fandisk+loop1 cgal:fandisk+loop2 cgal:fandisk+loop3)
for r in $(seq 1 "${ROUNDS:-2}"); do
  i=0
  for m in "${meshes[@]}"; do
    i=$((i + 1))
    "$bin/engine_cost" --mesh "$m" --sequential --reps "${REPS:-3}" --label linearity --out "$out/$(printf %02d $i)_$r.json"
  done
done
"${PYTHON:-python3}" "$here/linearity.py" "$out" > "$(dirname "$out")/linearity.md"
cat "$(dirname "$out")/linearity.md"
