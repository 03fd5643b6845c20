# SPDX-License-Identifier: GPL-3.0-or-later
# Sourced by the run scripts of the harnesses. Their environment:
#   BUILD_DIR (default <repo>/build_HARNESS), JOBS (build jobs, default 2),
#   SMF_DATA (default ../shared/data/meshes beside the repository; missing meshes are skipped),
#   SMF_BIN_DIR (drivers built already: no configure, no build), SMF_RESULTS (output folder).
#   smf_setup HARNESS_DIR      sets root, data, out (made)
#   smf_build HARNESS TARGET.. configures BUILD_DIR (default
#                              <repo>/build_HARNESS), builds the targets, sets bin; with
#                              SMF_BIN_DIR set, only sets bin
#   smf_tool_setup             builds the tool's harness (smf_build tool make_large_mesh
#                              fair-mesh), sets tool_bin and work (made), where the large meshes go
#   smf_core                   prints the core commit the numbers are for: the last that changed include/
smf_setup() {
  root="$(cd "$1/../../.." && pwd)"
  data="${SMF_DATA:-$root/../shared/data/meshes}"
  out="${SMF_RESULTS:-$1/results}"
  mkdir -p "$out"
}

smf_build() {
  local harness="$1" build="${BUILD_DIR:-$root/build_$1}"
  shift
  if [ -n "${SMF_BIN_DIR:-}" ]; then bin="$SMF_BIN_DIR"; return; fi
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSMF_BUILD_BENCHMARKS=ON > "$build.cmake.log" 2>&1 \
    || { cat "$build.cmake.log"; return 1; }
  cmake --build "$build" --target "$@" -j "${JOBS:-2}"
  bin="$build/benchmark/Surface_mesh_fairing/$harness"
}

smf_tool_setup() {
  smf_build tool make_large_mesh fair-mesh
  tool_bin="$(dirname "$(dirname "$(dirname "$bin")")")/examples/Surface_mesh_fairing/tool/fair-mesh"
  [ -x "$tool_bin" ] || tool_bin="$bin/fair-mesh"
  work="${TMPDIR:-/tmp}/smf_tool_benchmark"
  mkdir -p "$work"
}

smf_core() {
  local changed
  changed="$(git -C "$root" status --short -- include 2>/dev/null | wc -l)"
  echo "$(git -C "$root" log -1 --format=%h -- include 2>/dev/null || echo unknown)$([ "$changed" -eq 0 ] || echo " + $changed uncommitted files in include/")"
}
