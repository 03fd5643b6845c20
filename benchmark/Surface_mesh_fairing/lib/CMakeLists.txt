# SPDX-License-Identifier: GPL-3.0-or-later
# smf_bench: the header-only library of the benchmarks (metrics, peers, input
# sets, timing, Markdown output; command lines by CLI11). OpenMesh (Debian
# libopenmesh-dev) is optional: without it its peers are left out.
find_package(CLI11 2.1 CONFIG REQUIRED)
find_package(OpenMesh QUIET CONFIG)

add_library(smf_bench INTERFACE)
target_include_directories(smf_bench INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include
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
