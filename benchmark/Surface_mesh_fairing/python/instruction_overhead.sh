#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The Python module's overhead in instructions (valgrind's callgrind), which
# other processes on the machine do not disturb: one warm call of C++
# fair_mesh() (smf_python_reference with 2 repeats minus 1) against one warm
# call of smf.fair_mesh() (2 calls minus 1), sequential, ITERATIONS iterations.
#   BUILD=build PYTHON=/usr/bin/python3 bash instruction_overhead.sh MESH [ITERATIONS]
set -euo pipefail
mesh="$(realpath "$1")"
iterations="${2:-20}"
build="$(realpath "${BUILD:-build}")"
reference="$build/python/smf_python_reference"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
count() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 >/dev/null | awk '/refs:/ {gsub(",", "", $4); print $4}'; }
"$reference" "$mesh" "$work" "$iterations" 0.1 0.01 none 1
cpp1=$(count "$reference" "$mesh" "$work" "$iterations" 0.1 0.01 none 1)
cpp2=$(count "$reference" "$mesh" "$work" "$iterations" 0.1 0.01 none 2)
cat > "$work/calls.py" <<PY
import sys
import numpy as np
import surface_mesh_fairing as smf
v = np.fromfile("$work/vertices.f64").reshape(-1, 3)
f = np.fromfile("$work/faces.i64", dtype=np.int64).reshape(-1, 3)
for _ in range(int(sys.argv[1])):
    smf.fair_mesh(v, f, threads=1, iterations=$iterations)
PY
export PYTHONPATH="$build/python/site"
py1=$(count "${PYTHON:-python3}" "$work/calls.py" 1)
py2=$(count "${PYTHON:-python3}" "$work/calls.py" 2)
cpp=$((cpp2 - cpp1)); py=$((py2 - py1))
echo "| $(basename "$mesh") | $cpp | $py | $(awk "BEGIN { printf \"%+.2f %%\", 100 * ($py - $cpp) / $cpp }") |"
