#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Configures and builds the package (Release, warnings as errors): against the
# system's CGAL into build/, or against the CGAL of another Debian suite into
# build-SUITE/.
#   bash .ci/build.sh [SUITE] [CMAKE ARGUMENTS]    SUITE: trixie (CGAL 6.0.1), sid (6.2.x)
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install_dependencies.sh
build=build
cgal=()
if [ $# -gt 0 ] && [[ "$1" != -* ]]; then
  build="build-$1"
  cgal=(-DCGAL_DIR="$(bash .ci/fetch_cgal.sh "$1")")
  shift
fi
# The Python module is required, for Debian's interpreter, which has the packages installed above.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DSMF_WARNINGS_AS_ERRORS=ON "${cgal[@]}" \
      -DSMF_BUILD_PYTHON=ON -DPython3_EXECUTABLE=/usr/bin/python3 "$@"
cmake --build "$build" -j"$(nproc)"
