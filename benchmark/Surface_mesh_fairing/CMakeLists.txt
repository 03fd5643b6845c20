# SPDX-License-Identifier: GPL-3.0-or-later
# The benchmarks: a shared library (lib/) and small drivers per harness.
set(SMF_SHARED_MESH_DIR "${PROJECT_SOURCE_DIR}/../shared/data/meshes" CACHE PATH
    "Third-party scans (horse, igea, julius, ...), used when present")
# The run scripts build their tables with Debian's python3.
find_package(Python3 COMPONENTS Interpreter QUIET)

add_subdirectory(lib)
foreach(dir speed quality robustness tool)
  add_subdirectory(${dir})
endforeach()
add_subdirectory(figures)
