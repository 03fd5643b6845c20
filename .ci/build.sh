#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Configures and builds the package (Release) into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build -j"$(nproc)"
