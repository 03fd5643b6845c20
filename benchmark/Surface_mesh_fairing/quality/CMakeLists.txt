# SPDX-License-Identifier: GPL-3.0-or-later
# Quality benchmark: one driver per experiment (JSON out), tables and plots by
# run_quality_experiments.sh, and the metrics CLI.
foreach(driver denoise raw_scan loops features pinched_holes)
  add_executable(${driver} ${driver}.cpp)
  target_link_libraries(${driver} PRIVATE smf_bench)
endforeach()

add_executable(fairing_metrics fairing_metrics.cpp)
target_link_libraries(fairing_metrics PRIVATE smf_bench)

# Smoke test so the harness cannot rot: the saddle (seconds), its tables and
# the summary, into the build tree.
if(BUILD_TESTING AND Python3_Interpreter_FOUND)
  add_test(NAME quality_benchmark_quick
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_quality_experiments.sh --only saddle)
  set_tests_properties(quality_benchmark_quick PROPERTIES TIMEOUT 300 LABELS benchmark
    ENVIRONMENT "SMF_BIN_DIR=${CMAKE_CURRENT_BINARY_DIR};SMF_RESULTS=${CMAKE_CURRENT_BINARY_DIR}/quick_results;PYTHON=${Python3_EXECUTABLE}")
endif()
