# SPDX-License-Identifier: GPL-3.0-or-later
# One executable per property; each prints "N passed, M failed" and exits 1 on failure.
set(SMF_TESTS)
function(smf_add_test name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PRIVATE Surface_mesh_fairing CGAL::Data)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

smf_add_test(test_curvature)
smf_add_test(test_quadratic_root)
smf_add_test(test_fair_mesh)
smf_add_test(test_parameters)
smf_add_test(test_traits_plugin)
smf_add_test(test_laplacian_curvature)
smf_add_test(test_move_filter)
smf_add_test(test_engine_order)
smf_add_test(test_face_array)
smf_add_test(test_engine_target)
smf_add_test(test_features)
smf_add_test(test_detect_feature_curves)
smf_add_test(test_region)
smf_add_test(test_polyline)
smf_add_test(test_loops)
smf_add_test(test_pinched_holes)
smf_add_test(test_rigidity)
smf_add_test(test_normal_guidance)
smf_add_test(test_early_stop)
smf_add_test(test_criteria_measure)
smf_add_test(test_property_maps)
if(TARGET CGAL::TBB_support)
  smf_add_test(test_parallel)
endif()
smf_add_test(test_robustness)
# The quality benchmark's metrics.
smf_add_test(test_quality_metrics)
target_include_directories(test_quality_metrics PRIVATE
                           ${PROJECT_SOURCE_DIR}/benchmark/Surface_mesh_fairing/lib/include)
# The fair-mesh tool and the examples' command lines.
add_subdirectory(cli)
if(SMF_BUILD_FUZZER)
  add_subdirectory(fuzz)
endif()

# The package as other projects take it: installed, moved and found with
# find_package (one consumer build, ~1 min), and added with add_subdirectory
# (configured only).
if(TARGET CGAL::TBB_support)
  set(_smf_expect_tbb ON)
else()
  set(_smf_expect_tbb OFF)
endif()
set(_smf_consumer_args -DSMF_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DSMF_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DSMF_VERSION=${PROJECT_VERSION} -DSMF_EXPECT_TBB=${_smf_expect_tbb} -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DCTEST=${CMAKE_CTEST_COMMAND}
    -DCGAL_DIR=${CGAL_DIR} -DCGAL_VERSION=${CGAL_VERSION})
if(SMF_INSTALL)
  add_test(NAME package_find_package
           COMMAND ${CMAKE_COMMAND} ${_smf_consumer_args} -DMODE=find_package
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_find_package
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  set_tests_properties(package_find_package PROPERTIES LABELS package)
endif()
add_test(NAME package_add_subdirectory
         COMMAND ${CMAKE_COMMAND} ${_smf_consumer_args} -DMODE=add_subdirectory
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_add_subdirectory
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(package_add_subdirectory PROPERTIES LABELS package)
