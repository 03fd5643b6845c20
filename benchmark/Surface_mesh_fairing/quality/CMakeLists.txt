# SPDX-License-Identifier: GPL-3.0-or-later
# Quality benchmark: each driver prints its Markdown table (run_quality_experiments.sh).
foreach(driver quality loops features)
  add_executable(${driver} ${driver}.cpp)
  target_link_libraries(${driver} PRIVATE smf_bench)
endforeach()

# Smoke test so the harness cannot rot: the saddle, in seconds, into the build tree.
if(BUILD_TESTING)
  add_test(NAME quality_benchmark_quick
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_quality_experiments.sh --only saddle)
  set_tests_properties(quality_benchmark_quick PROPERTIES TIMEOUT 300 LABELS benchmark
    ENVIRONMENT "SMF_BIN_DIR=${CMAKE_CURRENT_BINARY_DIR};SMF_RESULTS=${CMAKE_CURRENT_BINARY_DIR}/quick_results")
endif()
