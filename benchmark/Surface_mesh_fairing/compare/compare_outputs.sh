#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Whether two build trees of the package compute the same doubles: for each
# tree, builds fair_outputs (this folder) against that tree's headers and
# CGAL, runs it (every preset, detected features at the noise rates, Sequential_tag and
# Parallel_tag on 1 and 2 threads, a region with a held and a faired border,
# the soup entry, polylines, a visitor's reports, the criteria, a rigidity
# map and other options) and the tree's own fair-mesh (every preset, 1 and 2
# threads) and soup example, then compares every file byte for byte.
#   bash compare_outputs.sh BUILD_A BUILD_B
# Meshes: CGAL's bunny00 and fandisk from each tree's cgal_data, and the
# range scan bun000 from SMF_DATA (default ../shared/data/meshes beside the
# repository) when it is there. Work files go to SMF_COMPARE_WORK (default
# <repo>/build-compare-outputs). Exits 1 if a file differs or is missing.
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: compare_outputs.sh BUILD_A BUILD_B" >&2; exit 2; }
# shellcheck source=compare_common.sh
source "$(dirname "${BASH_SOURCE[0]}")/compare_common.sh"
work="${SMF_COMPARE_WORK:-$root/build-compare-outputs}"
rm -rf "$work"
mkdir -p "$work"

run_tree() {
  local build out tool soup_example meshes=()
  build="$(cd "$1" && pwd)"
  out="$work/$2"
  mkdir -p "$out"
  build_driver "$build" "$2"
  for mesh in bunny00 fandisk; do meshes+=("$mesh=$build/cgal_data/data/meshes/$mesh.off"); done
  [ -f "$data/bunny_rangescan_bun000.off" ] && meshes+=("bun000=$data/bunny_rangescan_bun000.off")
  "$driver/fair_outputs" "$out" "${meshes[@]}"
  tool="$(program "$build" fair-mesh)"
  for mesh in "${meshes[@]}"; do
    for preset in paper noise regularity accurate cad; do
      for threads in 1 2; do
        "$tool" --quiet --threads "$threads" --preset "$preset" "${mesh#*=}" "$out/tool_${mesh%%=*}_${preset}_t$threads.off"
      done
    done
  done
  soup_example="$(program "$build" fair_triangle_soup_example)"
  "$soup_example" "$out/moebius.off" > /dev/null
}

run_tree "$1" a
run_tree "$2" b
files=0 differ=0
for name in $( (ls "$work/a"; ls "$work/b") | sort -u); do
  files=$((files + 1))
  if ! cmp -s "$work/a/$name" "$work/b/$name"; then
    differ=$((differ + 1))
    echo "differs or missing: $name"
  fi
done
echo "compare_outputs.sh: $((files - differ)) of $files outputs byte-identical between $1 and $2"
[ "$differ" -eq 0 ]
