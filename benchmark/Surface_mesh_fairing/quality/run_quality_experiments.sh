#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Quality benchmark of Surface_mesh_fairing: builds the drivers (Release,
# -DSMF_BUILD_BENCHMARKS=ON), runs each on its sets, builds the tables with
# quality_tables.py, the plots with gnuplot and the renders with f3d, into
# results/ beside this script. Re-runnable; every input is generated or read.
# Only summary.md, targets.md, loops.md and features.md are rewritten here.
#
#   run_quality_experiments.sh [--only saddle,vase,bunny,horse,open_scan,face_scan,histograms,loops,features]
#
# Environment: BUILD_DIR (default <repo>/build_quality), JOBS (build jobs, default 2),
# SMF_DATA (default ../shared/data/meshes beside the repository; missing meshes are skipped),
# SMF_BIN_DIR (drivers built already: no configure, no build), SMF_RESULTS (output folder),
# PYTHON (default /usr/bin/python3). Optional tools: gnuplot (plots), xvfb-run + f3d (renders),
# montage (render sheets).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=../scripts/run_common.sh
source "$here/../scripts/run_common.sh"
smf_setup "$here"
only=""
if [ "${1:-}" = "--only" ]; then only=",${2:?--only needs a list},"; fi
start=$(date +%s)
smf_build quality denoise raw_scan loops features fairing_metrics
meshes="$out/meshes"
mkdir -p "$meshes"
rm -f "$meshes/renders.txt"

# experiment: driver set ...   (the experiments --only selects)
plan=(
  "saddle: denoise saddle"
  "vase: denoise vase"
  "bunny: denoise bunny"
  "horse: denoise horse"
  "open_scan: denoise open_scan"
  "face_scan: raw_scan face_scan"
  "histograms: raw_scan rangescan; raw_scan nicolo_scan; raw_scan dragon50k"
)
for entry in "${plan[@]}"; do
  experiment="${entry%%:*}"
  [ -z "$only" ] || [[ "$only" == *",$experiment,"* ]] || continue
  t0=$(date +%s)
  IFS=';' read -ra runs <<< "${entry#*:}"
  for run in "${runs[@]}"; do
    read -r driver set <<< "$run"
    "$bin/$driver" --set "$set" --data "$data" --out "$out/${driver}_$set.json" --meshes "$meshes"
  done
  echo "-- $experiment done in $(( $(date +%s) - t0 )) s"
done | tee "$out/run.log"
# the loop and feature drivers take no set
for driver in loops features; do
  [ -z "$only" ] || [[ "$only" == *",$driver,"* ]] || continue
  t0=$(date +%s)
  "$bin/$driver" --data "$data" --out "$out/$driver.json"
  [ "$driver" != features ] || "$bin/features" --organic --data "$data" --out "$out/features_organic.json"
  echo "-- $driver done in $(( $(date +%s) - t0 )) s"
done | tee -a "$out/run.log"

core="$(smf_core)"
"$python" "$here/quality_tables.py" "$out" --core "$core"
"$python" "$here/loops_features_tables.py" "$out" --core "$core"

# the CLI on one pair, as a usage example
if [ -f "$meshes/bunny_0_clean.ply" ]; then
  "$bin/fairing_metrics" "$meshes/bunny_0_clean.ply" "$meshes/bunny_2_fair20.ply" > "$out/fairing_metrics_bunny_fair20.txt"
fi

# ------------------------------------------------------------------ plots
if command -v gnuplot > /dev/null; then
  term="set terminal pngcairo size 1000,600 font ',11' noenhanced; set datafile separator ','; set key outside right; set grid"
  for hist in "$out"/*_history.csv; do
    [ -f "$hist" ] || continue
    set_name="$(basename "$hist" _history.csv)"
    gnuplot -e "$term; set output '$out/${set_name}_history.png';
      set title '$set_name: H_avg and U_avg per iteration (Fig. 5); log scales';
      set xlabel 'iteration'; set ylabel 'H_avg'; set y2label 'U_avg'; set ytics nomirror; set y2tics;
      set logscale y; set logscale y2;
      plot '$hist' every ::1 using 1:3 with lines lw 2 title 'H_avg',
           '' every ::1 using 1:4 axes x1y2 with lines lw 2 title 'U_avg',
           '' every ::1 using 1:6 with lines lw 1 dt 2 title 'H_avg, no safety',
           '' every ::1 using 1:7 axes x1y2 with lines lw 1 dt 2 title 'U_avg, no safety'"
  done
  for grid in "$out"/*_grid.csv; do
    [ -f "$grid" ] || continue
    set_name="$(basename "$grid" _grid.csv)"
    plots=""
    while IFS= read -r method; do
      plots="$plots${plots:+, }'$grid' using 3:(strcol(2) eq '$method' ? \$5 : 1/0) with linespoints lw 2 title '$method'"
    done < <(tail -n +2 "$grid" | cut -d, -f2 | awk '!seen[$0]++')
    gnuplot -e "$term; set output '$out/${set_name}_convergence.png';
      set title '$set_name: mean vertex-to-reference distance against the iteration count';
      set xlabel 'iterations'; set ylabel 'mean distance / E_avg'; set logscale x; set logscale y;
      plot $plots"
  done
  for ma in "$out"/*_minangle.csv; do
    [ -f "$ma" ] || continue
    set_name="$(basename "$ma" _minangle.csv)"
    n=$(head -1 "$ma" | awk -F, '{print NF}')
    gnuplot -e "$term; set output '$out/${set_name}_minangle.png';
      set title '$set_name: minimum angle of the triangles (share per 5 degree bin)';
      set xlabel 'minimum angle (degrees)'; set ylabel 'share of triangles'; set xrange [0:60];
      plot for [i=2:$n] '$ma' using 1:i with linespoints lw 2 title columnhead(i)"
  done
  for h in "$out"/*_histograms.csv; do
    [ -f "$h" ] || continue
    set_name="$(basename "$h" _histograms.csv)"
    gnuplot -e "$term; set output '$out/${set_name}_histograms.png'; set multiplot layout 1,2 title '$set_name: before / after 20 iterations (Fig. 1; red: E_avg, resp. equilateral area)';
      set key inside top left; set logscale x; set style fill transparent solid 0.4;
      set arrow 1 from 1, graph 0 to 1, graph 1 nohead lc rgb 'red' lw 2;
      set xlabel 'edge length / E_avg'; set ylabel 'edges';
      plot '$h' using 1:2 with boxes title 'before', '' using 1:3 with boxes title 'after';
      set xlabel 'triangle area / (sqrt(3)/4 E_avg^2)'; set ylabel 'triangles';
      plot '$h' using 4:5 with boxes title 'before', '' using 4:6 with boxes title 'after';
      unset multiplot"
  done
else
  echo "gnuplot not found: no plots" >&2
fi

# ------------------------------------------------------------------ renders
if command -v xvfb-run > /dev/null && command -v f3d > /dev/null && [ -f "$meshes/renders.txt" ]; then
  tiles="$out/render_tiles"
  rm -rf "$tiles" && mkdir -p "$tiles"
  while read -r name ply view; do
    # shellcheck disable=SC2086
    xvfb-run -a f3d "$ply" $view --output="$tiles/$name.png" --resolution=800,600 > /dev/null 2>&1 \
      || echo "render of $name failed" >&2
  done < "$meshes/renders.txt"
  for prefix in $(ls "$tiles" | sed -E 's/_[0-9]_.*//' | sort -u); do
    if command -v montage > /dev/null; then
      montage -label '%t' -font DejaVu-Sans -pointsize 14 "$tiles/${prefix}"_[0-9]_*.png -tile x1 \
        -geometry 400x300+3+3 -colorspace Gray -depth 8 "$out/${prefix}_renders.png" \
        || echo "montage of $prefix failed" >&2
    else
      mkdir -p "$out/renders" && cp "$tiles/${prefix}"_[0-9]_*.png "$out/renders/"
    fi
  done
else
  echo "xvfb-run/f3d not found: no renders" >&2
fi

echo "core $core; $(( $(date +%s) - start )) s; results in $out"
