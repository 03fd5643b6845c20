# SPDX-License-Identifier: GPL-3.0-or-later
# Speed benchmark of fair_mesh() against a flat-array floor, Taubin and CGAL PMP
# smoothers (issue 3). Built only with -DSMF_BUILD_BENCHMARKS=ON.
# Full run: benchmark/Surface_mesh_fairing/speed/run_speed_benchmark.sh

if(TARGET CGAL::TBB_support)
  set(_smf_parallel_default ON)
else()
  set(_smf_parallel_default OFF)
endif()
option(SMF_SPEED_BENCHMARK_PARALLEL "Also time CGAL::Parallel_tag rows (needs TBB)" ${_smf_parallel_default})
set(SMF_SHARED_MESH_DIR "${PROJECT_SOURCE_DIR}/../shared/data/meshes" CACHE PATH
    "Folder with horse_cyberware.off and igea_cyberware.off (used only when present)")

add_executable(fairing_speed_benchmark fairing_speed_benchmark.cpp)
target_include_directories(fairing_speed_benchmark PRIVATE
                           ${PROJECT_SOURCE_DIR}/test/Surface_mesh_fairing/include)
target_link_libraries(fairing_speed_benchmark PRIVATE Surface_mesh_fairing CGAL::Data)
if(TARGET CGAL::TBB_support)
  target_link_libraries(fairing_speed_benchmark PRIVATE CGAL::TBB_support)
endif()
target_compile_definitions(fairing_speed_benchmark PRIVATE
                           SMF_SHARED_MESH_DIR="${SMF_SHARED_MESH_DIR}")
if(SMF_SPEED_BENCHMARK_PARALLEL)
  if(NOT TARGET CGAL::TBB_support)
    message(FATAL_ERROR "SMF_SPEED_BENCHMARK_PARALLEL needs TBB")
  endif()
  target_compile_definitions(fairing_speed_benchmark PRIVATE SMF_SPEED_BENCHMARK_PARALLEL=1)
endif()

# Smoke test so the harness cannot rot: small meshes, 1 repetition.
if(BUILD_TESTING)
  add_test(NAME fairing_speed_benchmark_quick
           COMMAND fairing_speed_benchmark --quick --out ${CMAKE_CURRENT_BINARY_DIR}/quick_results)
  set_tests_properties(fairing_speed_benchmark_quick PROPERTIES TIMEOUT 900 LABELS benchmark)
endif()

# Cost of the flip safety on noisy input (see the header of safety_cost.cpp).
add_executable(safety_cost safety_cost.cpp)
target_include_directories(safety_cost PRIVATE ${PROJECT_SOURCE_DIR}/test/Surface_mesh_fairing/include)
target_link_libraries(safety_cost PRIVATE Surface_mesh_fairing)
