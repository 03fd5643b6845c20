#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Makes the user manual's figures, the PNG files beside this script, again:
# builds the figure driver of the benchmark (benchmark/Surface_mesh_fairing/
# figures) and the Moebius strip example, runs them, renders the meshes with
# f3d under Xvfb, plots with gnuplot and assembles the panels with montage.
# Prints the numbers the captions quote. A maintainer script, not a test: it
# installs f3d, xvfb, gnuplot-nox, imagemagick and a font through
# .ci/install_dependencies.sh.
#
#   make_figures.sh [SCAN]
#
# SCAN: the open scan of the boundary figure (default: the Demosthenes
# photoscan of ../shared/data/meshes beside the repository, CC BY 4.0).
# Environment: BUILD_DIR (default build-figures at the root of the
# repository), JOBS (default 2).
set -euo pipefail

fig="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$fig/../../.." && pwd)"
build="${BUILD_DIR:-$root/build-figures}"
jobs="${JOBS:-2}"
scan="${1:-$root/../shared/data/meshes/demosthenes_photoscan_lowres.off}"
work="$build/figure_meshes"
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf

bash "$root/.ci/install_dependencies.sh" libopenmesh-dev f3d xvfb xauth gnuplot-nox imagemagick fonts-dejavu-core
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSMF_BUILD_BENCHMARKS=ON > "$build/figures.cmake.log" 2>&1 \
  || { cat "$build/figures.cmake.log"; exit 1; }
cmake --build "$build" --target manual_figures fair_triangle_soup_example -j "$jobs"

rm -rf "$work" && mkdir -p "$work"
"$build/benchmark/Surface_mesh_fairing/figures/manual_figures" "$work" "$scan"
(cd "$work" && "$build/examples/Surface_mesh_fairing/fair_triangle_soup_example" moebius_0_noisy.off 0 > /dev/null \
   && "$build/examples/Surface_mesh_fairing/fair_triangle_soup_example" moebius_1_fair_mesh_40.off 40 \
   | grep -E "moving|boundary loops")

# render NAME [f3d options]: NAME.ply or NAME.off of $work to $work/NAME.png.
# Matte surfaces (roughness) with ambient occlusion; the driver's face colours.
render() {
  local name="$1" file
  shift
  file="$work/$name.ply"  # the mesh, not a render of it for an earlier figure
  [ -f "$file" ] || file="$work/$name.off"
  xvfb-run -a f3d "$file" --bg-color=1,1,1 --roughness=0.9 -q -a -c --scalars=RGBA --comp=-2 \
    --resolution=800,600 --output="$work/$name.png" "$@" > /dev/null 2>&1
}

# figure OUT COLUMNS COLOURSPACE "F3D OPTIONS" NAME LABEL [NAME LABEL...]:
# renders each NAME with the options, then assembles labelled tiles, all
# cropped to the union of their trim boxes so that they keep one scale;
# COLOURSPACE Gray keeps grey renders small, sRGB keeps the red tubes.
figure() {
  local out="$1" columns="$2" colourspace="$3" options="$4" args=() x0=100000 y0=100000 x1=0 y1=0 w h x y
  shift 4
  while [ $# -gt 0 ]; do
    # shellcheck disable=SC2086
    render "$1" $options
    IFS='x+' read -r w h x y <<< "$(identify -format '%@' "$work/$1.png")"
    x0=$(( x < x0 ? x : x0 )) y0=$(( y < y0 ? y : y0 ))
    x1=$(( x + w > x1 ? x + w : x1 )) y1=$(( y + h > y1 ? y + h : y1 ))
    args+=(-label "$2" "$work/$1.png")
    shift 2
  done
  montage -font "$font" -pointsize 15 "${args[@]}" -crop "$(( x1 - x0 ))x$(( y1 - y0 ))+$x0+$y0" +repage \
    -tile "${columns}x" -geometry 400x300+6+6 -colorspace "$colourspace" -depth 8 "$out"
}

# Fig. 1: noise on CGAL's bunny00, the paper's Fig. 7 setting, and two peers.
figure "$fig/bunny_noise.png" 3 Gray "$(cat "$work/bunny_view.txt")" \
  bunny_0_clean "clean" bunny_1_noisy "noisy, sigma = E/5" bunny_2_fair_mesh_20 "fair_mesh, 20 iterations" \
  bunny_3_noise_preset_20 "fair_mesh, presets::noise(), 20 it." bunny_4_taubin_20 "Taubin, 20 iterations" \
  bunny_5_openmesh_c1_50 "OpenMesh Jacobi C1, 50 iterations"
# Fig. 1b: presets::accurate() against the two peers it is measured with (issue 12).
figure "$fig/accurate_bunny.png" 4 Gray "$(cat "$work/bunny_view.txt")" \
  bunny_1_noisy "noisy, sigma = E/5" bunny_6_accurate_40 "presets::accurate(), 40 it." \
  bunny_5_openmesh_c1_50 "OpenMesh Jacobi C1, 50 iterations" bunny_4_taubin_20 "Taubin, 20 iterations"
montage "$work/bunny_2_fair_mesh_20.png" -trim -geometry 140x105+0+0 -depth 8 "$fig/fairing_icon.png"

# Fig. 2: an open scan's boundary loop (red) before and after.
figure "$fig/open_scan_boundary.png" 4 sRGB "$(cat "$work/scan_view.txt")" \
  scan_0_clean "clean" scan_1_noisy "noisy, sigma = E/5" scan_2_fair_mesh_20 "fair_mesh, 20 iterations" \
  scan_3_taubin_20 "Taubin, 20 iterations"

# Fig. 3: the paper's Fig. 5, the noisy saddle and H_avg, U_avg per iteration.
figure "$work/saddle_renders.png" 4 Gray "$(cat "$work/saddle_view.txt")" \
  saddle_0_clean "clean" saddle_1_noisy "noisy, sigma = 2 E" saddle_2_fair_mesh_150 "fair_mesh, at most 150 it." \
  saddle_3_noise_preset_150 "presets::noise(), at most 150 it."
gnuplot -e "set terminal pngcairo size 1000,330 font 'DejaVu Sans,11' noenhanced; set output '$work/saddle_plot.png';
  set xlabel 'iteration'; set ylabel 'H_avg'; set y2label 'U_avg'; set ytics nomirror; set y2tics;
  set logscale y; set logscale y2; set key top right; set grid;
  plot '$work/saddle_history.dat' using 1:3 with lines lw 2 title 'H_avg (left)',
       '' using 1:4 axes x1y2 with lines lw 2 title 'U_avg (right)'"
montage "$work/saddle_renders.png" "$work/saddle_plot.png" -tile 1x -geometry +0+0 -colorspace Gray -depth 8 \
  "$fig/saddle_criteria.png"

# Fig. 5: feature curves on a noisy fandisk (results/features.md of the quality benchmark).
figure "$fig/fandisk_features.png" 2 Gray "$(cat "$work/fandisk_view.txt")" \
  fandisk_0_noisy "noisy, sigma = 0.3 E" fandisk_1_no_features_50 "presets::noise(), no features, 50 it." \
  fandisk_2_detected_features_100 "curves of detect_feature_curves(), 100 it." \
  fandisk_3_clean_features_100 "the clean model's sharp edges, 100 it."

# Normal guidance: presets::cad() with no curve given against guided normal filtering.
for mesh in fandisk sphere; do
  figure "$work/guidance_$mesh.png" 3 Gray "$(cat "$work/guidance_${mesh}_view.txt")" \
    "guidance_${mesh}_0_noisy" "noisy" "guidance_${mesh}_1_cad" "presets::cad(), no curve given" \
    "guidance_${mesh}_2_guided_filtering" "guided normal filtering"
done
montage "$work/guidance_fandisk.png" "$work/guidance_sphere.png" -tile 1x -geometry +0+0 -colorspace Gray -depth 8 \
  "$fig/cad_guidance.png"

# Rigidity: a confidence band (blue) kept in place by vertex_rigidity_map.
figure "$fig/rigidity_band.png" 3 sRGB "$(cat "$work/rigidity_view.txt")" \
  rigidity_0_noisy "noisy, confidence band (blue)" rigidity_1_fair_mesh_20 "fair_mesh, 20 it., no map" \
  rigidity_2_rigidity_20 "fair_mesh, 20 it., vertex_rigidity_map"
convert "$fig/rigidity_band.png" +dither -colors 96 "PNG8:$fig/rigidity_band.png"  # 96 colours, a quarter of the size

# Fig. 4: the Moebius strip of the soup example.
figure "$fig/moebius.png" 2 Gray "--up=+Z --camera-elevation-angle=35 --camera-azimuth-angle=30" \
  moebius_0_noisy "noisy Moebius strip (a soup)" moebius_1_fair_mesh_40 "fair_triangle_soup, 40 iterations"

ls -l "$fig"/*.png
