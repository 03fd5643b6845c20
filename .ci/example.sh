#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Fairs CGAL's bunny00 (or the mesh given as arguments) with the main example.
# Usage: bash .ci/example.sh [INPUT [OUTPUT [ITERATIONS]]]
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/build.sh >/dev/null
./build/examples/Surface_mesh_fairing/fair_mesh_example "$@"
