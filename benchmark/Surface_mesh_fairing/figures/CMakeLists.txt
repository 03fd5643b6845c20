# SPDX-License-Identifier: GPL-3.0-or-later
# The driver behind the user manual's figures (doc/Surface_mesh_fairing/fig/
# make_figures.sh). Its peers come from the quality benchmark, OpenMesh's
# Jacobi C1 smoother among them when OpenMesh is installed (its imported
# targets are local to the folder that looks for them).
find_package(OpenMesh QUIET CONFIG)

add_executable(manual_figures manual_figures.cpp)
target_include_directories(manual_figures PRIVATE ${PROJECT_SOURCE_DIR}/test/Surface_mesh_fairing/include)
target_link_libraries(manual_figures PRIVATE Surface_mesh_fairing smf_quality_metrics)
if(TARGET OpenMeshCore AND TARGET OpenMeshTools)
  target_compile_definitions(manual_figures PRIVATE SMF_QUALITY_WITH_OPENMESH _USE_MATH_DEFINES)
  target_link_libraries(manual_figures PRIVATE OpenMeshCore OpenMeshTools)
endif()
