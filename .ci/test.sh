#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The whole test suite, from a fresh clone: install, build, ctest; against the
# system's CGAL (build/), or the CGAL of another Debian suite (build-SUITE/).
#   bash .ci/test.sh [SUITE]      SUITE: trixie (CGAL 6.0.1), sid (6.2.x)
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/build.sh "$@"
ctest --test-dir "build${1:+-$1}" --output-on-failure -j"$(nproc)"
