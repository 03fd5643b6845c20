#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Speed benchmark of fair_mesh(): builds the driver (Release,
# -DSMF_BUILD_BENCHMARKS=ON), runs iteration_cost once per mesh, and writes
# speed.md, speed.csv and speed_ns_per_vertex.png into results/ beside this
# script (speed_tables.py, gnuplot). Only speed.md is committed.
#
#   run_speed_benchmark.sh [--quick] [iteration_cost options, e.g. --reps 3]
#   --quick: small meshes, 1 repetition (the smoke test of ctest -L benchmark)
#
# Environment: BUILD_DIR (default <repo>/build_speed), JOBS (build jobs, default 2),
# SMF_DATA (default ../shared/data/meshes beside the repository; missing meshes are skipped),
# SMF_BIN_DIR (drivers built already: no configure, no build), SMF_RESULTS (output folder),
# PYTHON (default /usr/bin/python3).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=../scripts/run_common.sh
source "$here/../scripts/run_common.sh"
smf_setup "$here"
quick=()
if [ "${1:-}" = "--quick" ]; then quick=(--quick); shift; fi
smf_build speed iteration_cost
rm -f "$out"/iteration_cost_*.json

# name spec [--series]: the generated size series (10k -> 1M vertices), then the other meshes.
if [ ${#quick[@]} -gt 0 ]; then
  meshes=("patch_49 patch:49 --series" "patch_99 patch:99 --series" "bunny00 cgal:bunny00")
  reps=(--reps 1)
else
  meshes=("patch_99 patch:99 --series" "patch_172 patch:172 --series" "patch_315 patch:315 --series"
          "patch_547 patch:547 --series" "patch_707 patch:707 --series" "patch_999 patch:999 --series"
          "bunny00 cgal:bunny00" "horse_cyberware data:horse_cyberware" "igea_cyberware data:igea_cyberware"
          "patch_927_1.7M patch:927")
  reps=()
fi
order=""
for m in "${meshes[@]}"; do
  read -r name spec series <<< "$m"
  order="$order${order:+,}$name"
  json="$out/iteration_cost_$name.json"
  # shellcheck disable=SC2086
  "$bin/iteration_cost" --mesh "$spec" --name "$name" $series --data "$data" --out "$json" "${reps[@]}" "$@" \
    || printf '{"mesh": {"name": "%s", "failed": "iteration_cost exited with status %s"}}\n' "$name" "$?" > "$json"
done

core="$(smf_core)"
status=0
"$python" "$here/speed_tables.py" "$out" "${quick[@]}" --core "$core" --order "$order" || status=$?
if command -v gnuplot > /dev/null; then
  (cd "$out" && { gnuplot speed.gp 2> /dev/null || sed 's/pngcairo/png/' speed.gp | gnuplot; }) \
    || echo "gnuplot failed: no plot" >&2
else
  echo "gnuplot not found (apt-get install gnuplot-nox): no plot" >&2
fi
cat "$out/speed.md"
echo "results in $out"
exit $status
