#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the Debian 12 packages the package, its tests and examples need,
# fair-mesh's CLI11 and nlohmann::json (header-only, in Debian 12, 13 and sid),
# pybind11, numpy, pytest and meshio for the Python module, and those named as
# arguments, when they are missing.
set -euo pipefail
packages=(cmake g++ make libcgal-dev libeigen3-dev libboost-dev libtbb-dev libcgal-demo doxygen libjs-mathjax
          libcli11-dev nlohmann-json3-dev pybind11-dev python3-dev python3-numpy python3-pytest python3-meshio "$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
