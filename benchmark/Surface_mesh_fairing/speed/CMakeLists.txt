# SPDX-License-Identifier: GPL-3.0-or-later
# Speed benchmark: fair_mesh() against a flat-array floor, Taubin and CGAL's
# smoothers, one mesh per run of iteration_cost; the cost of the flip safety.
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

# The targets of issue 11, public API only; with SMF_BEFORE_INCLUDE_DIR (the
# include/ folder of an older checkout, e.g. from `git worktree add`) also
# engine_cost_before, the same driver on those headers, for engine_ab.sh.
add_executable(engine_cost engine_cost.cpp)
target_link_libraries(engine_cost PRIVATE smf_bench)
set(SMF_BEFORE_INCLUDE_DIR "" CACHE PATH "include/ of the checkout engine_cost_before is built against")
if(SMF_BEFORE_INCLUDE_DIR)
  add_executable(engine_cost_before engine_cost.cpp)
  target_include_directories(engine_cost_before BEFORE PRIVATE ${SMF_BEFORE_INCLUDE_DIR})
  target_link_libraries(engine_cost_before PRIVATE smf_bench)
endif()

# Where the extra heap goes, array by array and phase by phase (internal API).
add_executable(engine_memory engine_memory.cpp)
target_link_libraries(engine_memory PRIVATE smf_bench)
# The default traits' curvature estimate, one vertex at a time and in lanes (internal API).
add_executable(estimate_lanes estimate_lanes.cpp)
target_link_libraries(estimate_lanes PRIVATE smf_bench)
# The one-time cost of a call, phase by phase (internal API).
add_executable(one_time_cost one_time_cost.cpp)
target_link_libraries(one_time_cost PRIVATE smf_bench)

add_executable(safety_cost safety_cost.cpp)
target_link_libraries(safety_cost PRIVATE smf_bench)

# Smoke test so the harness cannot rot: small meshes, 1 repetition, tables
# and plot into the build tree.
if(BUILD_TESTING AND Python3_Interpreter_FOUND)
  add_test(NAME speed_benchmark_quick COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_speed_benchmark.sh --quick)
  set_tests_properties(speed_benchmark_quick PROPERTIES TIMEOUT 900 LABELS benchmark
    ENVIRONMENT "SMF_BIN_DIR=${CMAKE_CURRENT_BINARY_DIR};SMF_RESULTS=${CMAKE_CURRENT_BINARY_DIR}/quick_results;PYTHON=${Python3_EXECUTABLE}")
endif()
