# SPDX-License-Identifier: GPL-3.0-or-later
# Speed benchmark: one iteration of fair_mesh() against a flat-array floor,
# Taubin and CGAL's smoothers, one mesh per run of iteration_cost,
# with CGAL::Parallel_tag rows too when TBB is there. Full run: run_speed_benchmark.sh
add_executable(iteration_cost iteration_cost.cpp)
target_link_libraries(iteration_cost PRIVATE smf_bench)
if(TARGET CGAL::TBB_support)
  target_compile_definitions(iteration_cost PRIVATE SMF_SPEED_BENCHMARK_PARALLEL=1)
endif()

# Smoke test so the harness cannot rot: small meshes, 1 repetition, tables
# into the build tree.
if(BUILD_TESTING)
  add_test(NAME speed_benchmark_quick COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_speed_benchmark.sh --quick)
  set_tests_properties(speed_benchmark_quick PROPERTIES TIMEOUT 900 LABELS benchmark
    ENVIRONMENT "SMF_BIN_DIR=${CMAKE_CURRENT_BINARY_DIR};SMF_RESULTS=${CMAKE_CURRENT_BINARY_DIR}/quick_results")
endif()
