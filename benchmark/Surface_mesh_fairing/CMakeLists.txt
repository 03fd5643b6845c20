# SPDX-License-Identifier: GPL-3.0-or-later
# The benchmarks: a shared library (lib/) and small drivers per harness.
set(SMF_SHARED_MESH_DIR "${PROJECT_SOURCE_DIR}/../shared/data/meshes" CACHE PATH
    "Third-party scans (horse, igea, julius, ...), used when present")

add_subdirectory(lib)
foreach(dir speed quality robustness tool figures)
  add_subdirectory(${dir})
endforeach()
