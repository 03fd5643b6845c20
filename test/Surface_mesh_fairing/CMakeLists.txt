# SPDX-License-Identifier: GPL-3.0-or-later
# One executable per property; each prints "N passed, M failed" and exits 1 on failure.
set(SMF_TESTS)
function(smf_add_test name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PRIVATE Surface_mesh_fairing)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

smf_add_test(test_curvature)
smf_add_test(test_quadratic_root)
smf_add_test(test_fair_mesh)
smf_add_test(test_traits_plugin)
if(TARGET CGAL::TBB_support)
  smf_add_test(test_parallel)
endif()
smf_add_test(test_robustness)
# The quality benchmark's metrics, which users may reuse (fairing_metrics).
smf_add_test(test_quality_metrics)
target_include_directories(test_quality_metrics PRIVATE
                           ${PROJECT_SOURCE_DIR}/benchmark/Surface_mesh_fairing/lib/include)
if(SMF_BUILD_FUZZER)
  add_subdirectory(fuzz)
endif()
