# SPDX-License-Identifier: GPL-3.0-or-later
# Quality benchmark (issue 4): metrics header + CLI, and the experiments of
# run_quality_experiments.sh. OpenMesh (Debian libopenmesh-dev) is optional:
# without it the OpenMesh peers are left out.
find_package(OpenMesh QUIET CONFIG)

add_library(smf_quality_metrics INTERFACE)
target_include_directories(smf_quality_metrics INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(smf_quality_metrics INTERFACE CGAL::CGAL)

add_executable(fairing_metrics fairing_metrics.cpp)
target_link_libraries(fairing_metrics PRIVATE smf_quality_metrics)

add_executable(quality_experiments quality_experiments.cpp)
target_include_directories(quality_experiments PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/../../../test/Surface_mesh_fairing/include)
target_link_libraries(quality_experiments PRIVATE Surface_mesh_fairing smf_quality_metrics CGAL::Data)
target_compile_definitions(quality_experiments PRIVATE
                           SMF_DEFAULT_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes")
if(TARGET OpenMeshCore AND TARGET OpenMeshTools)
  message(STATUS "quality_experiments: OpenMesh peers enabled")
  target_compile_definitions(quality_experiments PRIVATE SMF_QUALITY_WITH_OPENMESH _USE_MATH_DEFINES)
  target_link_libraries(quality_experiments PRIVATE OpenMeshCore OpenMeshTools)
else()
  message(STATUS "quality_experiments: OpenMesh not found, its peers are left out")
endif()
