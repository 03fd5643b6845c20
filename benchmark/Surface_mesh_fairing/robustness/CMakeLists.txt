# SPDX-License-Identifier: GPL-3.0-or-later
# Fairs real scans (holes, islands, slivers) and checks that nothing breaks.
# Usage: scan_robustness [MESH_DIR]   (default: ../shared/data/meshes beside the repository)
add_executable(scan_robustness scan_robustness.cpp)
target_include_directories(scan_robustness PRIVATE ${PROJECT_SOURCE_DIR}/test/Surface_mesh_fairing/include)
target_link_libraries(scan_robustness PRIVATE Surface_mesh_fairing)
target_compile_definitions(scan_robustness PRIVATE
                           SMF_DEFAULT_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes")
