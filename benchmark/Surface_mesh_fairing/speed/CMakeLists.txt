# SPDX-License-Identifier: GPL-3.0-or-later
# Speed benchmark: one iteration of fair_mesh() against a flat-array floor,
# Taubin, CGAL's and OpenMesh's smoothers, one mesh per run of iteration_cost.
# Full run: run_speed_benchmark.sh
if(TARGET CGAL::TBB_support)
  set(_smf_parallel_default ON)
else()
  set(_smf_parallel_default OFF)
endif()
option(SMF_SPEED_BENCHMARK_PARALLEL "Also time CGAL::Parallel_tag rows (needs TBB)" ${_smf_parallel_default})

add_executable(iteration_cost iteration_cost.cpp)
target_link_libraries(iteration_cost PRIVATE smf_bench)
if(SMF_SPEED_BENCHMARK_PARALLEL)
  if(NOT TARGET CGAL::TBB_support)
    message(FATAL_ERROR "SMF_SPEED_BENCHMARK_PARALLEL needs TBB")
  endif()
  target_compile_definitions(iteration_cost PRIVATE SMF_SPEED_BENCHMARK_PARALLEL=1)
endif()

# Smoke test so the harness cannot rot: small meshes, 1 repetition, tables
# into the build tree.
if(BUILD_TESTING)
  add_test(NAME speed_benchmark_quick COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_speed_benchmark.sh --quick)
  set_tests_properties(speed_benchmark_quick PROPERTIES TIMEOUT 900 LABELS benchmark
    ENVIRONMENT "SMF_BIN_DIR=${CMAKE_CURRENT_BINARY_DIR};SMF_RESULTS=${CMAKE_CURRENT_BINARY_DIR}/quick_results")
endif()
