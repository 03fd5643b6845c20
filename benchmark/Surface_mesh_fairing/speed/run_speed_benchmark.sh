#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Speed benchmark of fair_mesh(): builds the driver (Release,
# -DSMF_BUILD_BENCHMARKS=ON) and runs iteration_cost once per mesh (a process
# each, so that its peak RSS is that mesh's) into results/speed.md.
#
#   run_speed_benchmark.sh [--quick] [iteration_cost options, e.g. --reps 3]
#   --quick: small meshes, 1 repetition (the smoke test of ctest -L benchmark)
#   (environment: scripts/run_common.sh)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=../scripts/run_common.sh
source "$here/../scripts/run_common.sh"
smf_setup "$here"
if [ "${1:-}" = "--quick" ]; then
  shift
  meshes=("patch_49 patch:49" "patch_99 patch:99" "bunny00 cgal:bunny00")
  set -- --reps 1 "$@"
else
  meshes=("patch_99 patch:99" "patch_172 patch:172" "patch_315 patch:315" "patch_547 patch:547"
          "patch_707 patch:707" "patch_999 patch:999" "bunny00 cgal:bunny00" "horse_cyberware data:horse_cyberware"
          "igea_cyberware data:igea_cyberware" "patch_927_1.7M patch:927")
fi
smf_build speed iteration_cost
{
  echo "# fair_mesh speed benchmark"
  echo
  echo "Core $(smf_core), run $(date -u '+%Y-%m-%d %H:%M UTC'), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)," \
       "$(nproc) logical CPUs, load average $(cut -d' ' -f1 /proc/loadavg) at the start. Times are medians of one" \
       "iteration; the floor is one Jacobi uniform-Laplacian pass over" \
       "flat arrays, what no one-ring method beats."
  echo
  for m in "${meshes[@]}"; do
    read -r name spec <<< "$m"
    "$bin/iteration_cost" --mesh "$spec" --name "$name" --data "$data" "$@"
  done
} > "$out/speed.md"
cat "$out/speed.md"
