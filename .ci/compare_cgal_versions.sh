#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The same arithmetic on every CGAL: fairs CGAL's meshes with the fair-mesh
# (and soup example) of each build directory, sequentially and on 2 threads,
# and fails unless every output file is byte-identical to the first build's.
# Outputs carry 17 significant digits, so equal files mean equal doubles.
#   bash .ci/compare_cgal_versions.sh BUILD_DIR BUILD_DIR...
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { echo "usage: compare_cgal_versions.sh BUILD_DIR BUILD_DIR..." >&2; exit 2; }
work="build-compare"
rm -rf "$work"
runs=0
for build in "$@"; do
  out="$work/$(basename "$build")"
  mkdir -p "$out"
  tool="$build/examples/Surface_mesh_fairing/tool/fair-mesh"
  data="$build/cgal_data/data/meshes"
  for mesh in bunny00 fandisk elephant; do
    for threads in 1 2; do
      "$tool" --quiet --threads "$threads" "$data/$mesh.off" "$out/${mesh}_t$threads.off"
      "$tool" --quiet --threads "$threads" --preset noise --iterations 40 --features 60 \
              "$data/$mesh.off" "$out/${mesh}_noise_t$threads.off"
    done
  done
  "$build/examples/Surface_mesh_fairing/fair_triangle_soup_example" "$out/moebius.off" > /dev/null
done
first="$work/$(basename "$1")"
for build in "${@:2}"; do
  other="$work/$(basename "$build")"
  for file in "$first"/*.off; do
    cmp "$file" "$other/$(basename "$file")"
    runs=$((runs + 1))
  done
done
echo "compare_cgal_versions.sh: $runs outputs of $* byte-identical to those of $1"
