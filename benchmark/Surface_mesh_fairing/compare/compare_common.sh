# SPDX-License-Identifier: GPL-3.0-or-later
# Sourced by compare_outputs.sh and compare_speed.sh.
#   build_driver BUILD NAME   builds the drivers of this folder against the
#                             headers and the CGAL of the build tree BUILD,
#                             into $work/driver_NAME; sets src, driver
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
data="${SMF_DATA:-$root/../shared/data/meshes}"

cache_value() { sed -n "s/^$2:[A-Z]*=//p" "$1/CMakeCache.txt" | head -1; }
program() { find "$1" -name "$2" -type f -perm -u+x | head -1; }

build_driver() {
  local cgal
  src="$(cache_value "$1" CMAKE_HOME_DIRECTORY)"
  cgal="$(cache_value "$1" CGAL_DIR)"
  driver="$work/driver_$2"
  echo "== $2: $1 (sources $src, CGAL $cgal)"
  cmake -S "$here" -B "$driver" -DSMF_INCLUDE_DIR="$src/include" -DCGAL_DIR="$cgal" > "$driver.log" 2>&1 \
    || { cat "$driver.log"; exit 1; }
  cmake --build "$driver" --target fair_outputs -j "${JOBS:-2}" >> "$driver.log" 2>&1 || { cat "$driver.log"; exit 1; }
}
