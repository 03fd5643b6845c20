#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The cost of one iteration of fair_mesh() in two build trees, side by side:
# builds fair_outputs (this folder) against each tree's headers and CGAL, then
#  1. with valgrind: the instructions, D1 and LL misses of one default
#     iteration on bunny00, estimates stored (fair_mesh()'s default) and not
#     (fair-mesh's --memory low), with a 1 MiB last-level cache so that the
#     arrays do not fit, as on a large mesh: deterministic, whatever the load;
#  2. ROUNDS interleaved runs of `fair_outputs --time` (CPU time per vertex of
#     a curvature, an irregularity and a default iteration) on bunny00 and on
#     the scans of SMF_DATA that are there: the medians and minima of B / A.
#   bash compare_speed.sh BUILD_A BUILD_B [ROUNDS]     (default 10 rounds)
# Work files go to SMF_COMPARE_WORK (default <repo>/build-compare-speed).
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: compare_speed.sh BUILD_A BUILD_B [ROUNDS]" >&2; exit 2; }
# shellcheck source=compare_common.sh
source "$(dirname "${BASH_SOURCE[0]}")/compare_common.sh"
work="${SMF_COMPARE_WORK:-$root/build-compare-speed}"
rounds="${3:-10}"
rm -rf "$work"
mkdir -p "$work"
build_driver "$(cd "$1" && pwd)" a
build_driver "$(cd "$2" && pwd)" b
bunny="$(cd "$1" && pwd)/cgal_data/data/meshes/bunny00.off"

# The per-iteration counts of `fair_outputs --bench MESH N [low]`: (N = 11) - (N = 1), over 10.
callgrind_counts() {
  local n
  for n in 1 11; do
    valgrind --tool=callgrind --cache-sim=yes --LL=1048576,16,64 --callgrind-out-file="$work/cg_$n.out" \
      "$work/driver_$1/fair_outputs" --bench "$bunny" "$n" ${2:+"$2"} > /dev/null 2>&1
  done
  python3 - "$work/cg_1.out" "$work/cg_11.out" <<'EOF'
import sys
def totals(f):
    for line in open(f):
        if line.startswith('events:'): events = line.split()[1:]
        if line.startswith('summary:'): return dict(zip(events, map(int, line.split()[1:])))
a, b = totals(sys.argv[1]), totals(sys.argv[2])
d = {k: (b[k] - a[k]) / 10 for k in a}
print(int(d['Ir']), int(d['D1mr'] + d['D1mw']), int(d['DLmr'] + d['DLmw']))
EOF
}

if command -v valgrind > /dev/null; then
  echo
  echo "Callgrind, one default iteration of bunny00 (1 MiB LL): instructions, D1 misses, LL misses"
  echo
  echo "| estimates | A Ir | B Ir | B/A | A D1 | B D1 | B/A | A LL | B LL | B/A |"
  echo "|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|"
  for mode in stored low; do
    arg=""; [ "$mode" = low ] && arg=low
    read -r ia da la <<< "$(callgrind_counts a "$arg")"
    read -r ib db lb <<< "$(callgrind_counts b "$arg")"
    awk -v m="$mode" -v ia="$ia" -v ib="$ib" -v da="$da" -v db="$db" -v la="$la" -v lb="$lb" 'BEGIN {
      printf "| %s | %d | %d | %.4f | %d | %d | %.4f | %d | %d | %.4f |\n", m, ia, ib, ib / ia, da, db, db / da, la, lb, lb / la }'
  done
fi

meshes=("$bunny")
for scan in igea_cyberware horse_cyberware; do
  [ -f "$data/$scan.off" ] && meshes+=("$data/$scan.off")
done
echo
echo "Interleaved CPU time, $rounds rounds (ns per vertex of one iteration; median and minimum over the rounds)"
echo
echo "| mesh | iteration | A median | B median | B/A | A min | B min | B/A |"
echo "|---|---|--:|--:|--:|--:|--:|--:|"
for mesh in "${meshes[@]}"; do
  for r in $(seq "$rounds"); do
    for t in $([ $((r % 2)) -eq 0 ] && echo a b || echo b a); do
      "$work/driver_$t/fair_outputs" --time "$mesh" 5 | sed "s/^/$t /"
    done
  done > "$work/times.txt"
  python3 - "$work/times.txt" "$(basename "$mesh" .off)" <<'EOF'
import sys, statistics
rows = {}
for line in open(sys.argv[1]):
    w = line.split()
    for k in range(1, 7, 2):
        rows.setdefault((w[0], w[k]), []).append(float(w[k + 1]))
for it in ['curvature', 'irregularity', 'default']:
    a, b = rows[('a', it)], rows[('b', it)]
    ma, mb, na, nb = statistics.median(a), statistics.median(b), min(a), min(b)
    print(f"| {sys.argv[2]} | {it} | {ma:.1f} | {mb:.1f} | {mb / ma:.3f} | {na:.1f} | {nb:.1f} | {nb / na:.3f} |")
EOF
done
