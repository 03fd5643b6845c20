#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds and runs the fair_mesh speed benchmark (Release), writing
# speed.md, speed.csv and speed_ns_per_vertex.png into results/ next to this
# script. Extra arguments go to the benchmark (e.g. --quick, --reps 3).
#   BUILD_DIR  build directory (default: <repo>/build_speed_benchmark)
#   JOBS       parallel build jobs (default: 2)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../../.." && pwd)
build=${BUILD_DIR:-$repo/build_speed_benchmark}
cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSMF_BUILD_BENCHMARKS=ON
cmake --build "$build" --target fairing_speed_benchmark -j "${JOBS:-2}"
exec "$build/benchmark/Surface_mesh_fairing/speed/fairing_speed_benchmark" --out "$here/results" "$@"
