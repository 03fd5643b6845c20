# SPDX-License-Identifier: GPL-3.0-or-later
# Fairs real scans (holes, islands, slivers) and checks that nothing breaks.
# Usage: scan_robustness [MESH_DIR [ITERATIONS]]   (default: ../shared/data/meshes beside the repository)
add_executable(scan_robustness scan_robustness.cpp)
target_link_libraries(scan_robustness PRIVATE smf_bench)
