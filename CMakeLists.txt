# SPDX-License-Identifier: GPL-3.0-or-later
# Surface_mesh_fairing: a header-only CGAL package.
cmake_minimum_required(VERSION 3.14)
project(Surface_mesh_fairing CXX)

# Before find_package(CGAL), which declares BUILD_TESTING OFF otherwise.
include(CTest)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# CGAL's data set ships with Debian's libcgal-demo as an archive: unpack it
# once into the build tree so CGAL::data_file_path() finds bunny00 and co.
set(CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
    "CGAL's data set archive (Debian package libcgal-demo)")
if(NOT DEFINED CGAL_DATA_DIR AND EXISTS "${CGAL_DATA_ARCHIVE}")
  set(_unpacked "${CMAKE_BINARY_DIR}/cgal_data")
  if(NOT EXISTS "${_unpacked}/data/meshes")
    message(STATUS "Unpacking ${CGAL_DATA_ARCHIVE}")
    file(ARCHIVE_EXTRACT INPUT "${CGAL_DATA_ARCHIVE}" DESTINATION "${_unpacked}")
  endif()
  set(CGAL_DATA_DIR "${_unpacked}/data" CACHE PATH "CGAL's data directory")
endif()

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
find_package(TBB QUIET)
include(CGAL_TBB_support)

add_library(Surface_mesh_fairing INTERFACE)
target_include_directories(Surface_mesh_fairing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(Surface_mesh_fairing INTERFACE CGAL::CGAL CGAL::Data CGAL::Eigen3_support)
if(TARGET CGAL::TBB_support)
  target_link_libraries(Surface_mesh_fairing INTERFACE CGAL::TBB_support)
endif()

add_subdirectory(examples/Surface_mesh_fairing)
if(BUILD_TESTING)
  add_subdirectory(test/Surface_mesh_fairing)
endif()
add_subdirectory(doc/Surface_mesh_fairing)
option(SMF_BUILD_BENCHMARKS "Build the speed and quality benchmarks" OFF)
if(SMF_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Surface_mesh_fairing)
endif()
