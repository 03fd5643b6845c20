# SPDX-License-Identifier: GPL-3.0-or-later
# The benchmarks: smf_bench, the header-only library of the drivers (lib/:
# metrics, peers, input sets, Markdown output; command lines by CLI11), and
# one small driver per harness folder, built there. OpenMesh (Debian
# libopenmesh-dev) is optional: without it its peers are left out.
set(SMF_SHARED_MESH_DIR "${PROJECT_SOURCE_DIR}/../shared/data/meshes" CACHE PATH
    "Third-party scans (horse, igea, julius, ...), used when present")
find_package(CLI11 2.1 CONFIG REQUIRED)
find_package(OpenMesh QUIET CONFIG)

add_library(smf_bench INTERFACE)
target_include_directories(smf_bench INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/lib/include
                                               ${PROJECT_SOURCE_DIR}/test/Surface_mesh_fairing/include)
target_link_libraries(smf_bench INTERFACE Surface_mesh_fairing CGAL::Data CLI11::CLI11)
target_compile_definitions(smf_bench INTERFACE SMF_DEFAULT_MESH_DIR="${SMF_SHARED_MESH_DIR}")
if(TARGET OpenMeshCore AND TARGET OpenMeshTools)
  message(STATUS "smf_bench: OpenMesh peers enabled")
  target_compile_definitions(smf_bench INTERFACE SMF_BENCH_WITH_OPENMESH _USE_MATH_DEFINES)
  target_link_libraries(smf_bench INTERFACE OpenMeshCore OpenMeshTools)
  # GCC 12 warns in OpenMesh's own PropertyT<T>::push_back() once inlined here.
  target_compile_options(smf_bench INTERFACE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
else()
  message(STATUS "smf_bench: OpenMesh not found, its peers are left out")
endif()

foreach(driver speed/iteration_cost quality/quality quality/loops quality/features quality/cad robustness/scan_robustness
               tool/make_large_mesh figures/manual_figures)
  get_filename_component(name ${driver} NAME)
  get_filename_component(harness ${driver} DIRECTORY)
  add_executable(${name} ${driver}.cpp)
  target_link_libraries(${name} PRIVATE smf_bench)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${harness})
endforeach()
# the Parallel_tag rows of the speed benchmark
if(TARGET CGAL::TBB_support)
  target_compile_definitions(iteration_cost PRIVATE SMF_SPEED_BENCHMARK_PARALLEL=1)
endif()

# Smoke tests so the harnesses cannot rot: small inputs, tables into the build tree.
if(BUILD_TESTING)
  add_test(NAME speed_benchmark_quick COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/speed/run_speed_benchmark.sh --quick)
  add_test(NAME quality_benchmark_quick
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/quality/run_quality_experiments.sh --only saddle)
  # the cad driver on fandisk without the best-count rows (a few seconds): it fails if a
  # method does not lower the noisy input's normal error
  add_test(NAME cad_benchmark_quick COMMAND cad --only fandisk --quick)
  set_tests_properties(cad_benchmark_quick PROPERTIES TIMEOUT 300 LABELS benchmark)
  foreach(harness speed quality)
    set_tests_properties(${harness}_benchmark_quick PROPERTIES TIMEOUT 900 LABELS benchmark ENVIRONMENT
      "SMF_BIN_DIR=${CMAKE_CURRENT_BINARY_DIR}/${harness};SMF_RESULTS=${CMAKE_CURRENT_BINARY_DIR}/${harness}/quick_results")
  endforeach()
endif()
