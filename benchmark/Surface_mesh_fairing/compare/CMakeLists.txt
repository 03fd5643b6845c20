# SPDX-License-Identifier: GPL-3.0-or-later
# The drivers of compare_outputs.sh and compare_speed.sh, a project of its
# own so that they build against the headers of any source tree of the
# package (SMF_INCLUDE_DIR) with the same flags: Release, the CGAL of
# CGAL_DIR, TBB if found.
cmake_minimum_required(VERSION 3.14)
project(smf_compare LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(SMF_INCLUDE_DIR "" CACHE PATH "The include/ directory of the package's source tree to test")
if(NOT EXISTS "${SMF_INCLUDE_DIR}/CGAL/Surface_mesh_fairing/fair_mesh.h")
  message(FATAL_ERROR "SMF_INCLUDE_DIR=${SMF_INCLUDE_DIR} holds no CGAL/Surface_mesh_fairing/fair_mesh.h")
endif()
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
find_package(TBB QUIET)
include(CGAL_TBB_support)
add_executable(fair_outputs fair_outputs.cpp)
target_include_directories(fair_outputs BEFORE PRIVATE ${SMF_INCLUDE_DIR})
target_link_libraries(fair_outputs PRIVATE CGAL::CGAL CGAL::Eigen3_support)
if(TARGET CGAL::TBB_support)
  target_link_libraries(fair_outputs PRIVATE CGAL::TBB_support)
endif()
# Why the engine keeps its own Morton sort (results/engine_choices.md); it
# reads the engine's internals, so it builds against this tree's headers only.
add_executable(cache_order EXCLUDE_FROM_ALL cache_order.cpp)
target_include_directories(cache_order BEFORE PRIVATE ${SMF_INCLUDE_DIR})
target_link_libraries(cache_order PRIVATE CGAL::CGAL CGAL::Eigen3_support)
