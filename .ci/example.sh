#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the fair-mesh tool alone (not the tests) into build/ and fairs
# CGAL's bunny00 with it, showing the progress. The arguments go to
# fair-mesh, file names relative to the working directory, where the result
# goes (faired_bunny00.off by default):
#   bash .ci/example.sh [OPTIONS] [INPUT [OUTPUT]]      (bash .ci/example.sh --help)
# build/ is the directory of .ci/test.sh, which then builds the rest.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"

bash "$repo/.ci/install_dependencies.sh"

echo "example.sh: configuring build/ (a few seconds; the first time it unpacks CGAL's data set)"
cmake -S "$repo" -B "$repo/build" -DCMAKE_BUILD_TYPE=Release --log-level=WARNING

echo "example.sh: building fair-mesh only (3 C++ files with CGAL, Eigen and TBB: about a minute on 2 idle" \
     "cores the first time, seconds afterwards)"
start=$SECONDS
cmake --build "$repo/build" --target fair-mesh -j"$(nproc)" &
build=$!
# The compiler prints nothing for a minute: say that it is still at work.
while kill -0 "$build" 2>/dev/null; do
  sleep 1
  elapsed=$((SECONDS - start))
  if [ $((elapsed % 15)) -eq 0 ] && kill -0 "$build" 2>/dev/null; then
    echo "example.sh: still compiling, ${elapsed} s"
  fi
done
wait "$build"

progress=(--progress)
for arg in "$@"; do
  if [ "$arg" = --progress ]; then progress=(); fi
done
echo "example.sh: built in $((SECONDS - start)) s; running fair-mesh ${progress[*]} $*"
exec "$repo/build/examples/Surface_mesh_fairing/tool/fair-mesh" "${progress[@]}" "$@"
