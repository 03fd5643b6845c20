# SPDX-License-Identifier: GPL-3.0-or-later
# Surface_mesh_fairing: a header-only CGAL package. Used as the top-level
# project it builds the examples, tests and documentation; added with
# add_subdirectory() it only defines the target CGAL::Surface_mesh_fairing.
cmake_minimum_required(VERSION 3.14)

include(${CMAKE_CURRENT_LIST_DIR}/cmake/smf_read_version.cmake)
smf_read_version(${CMAKE_CURRENT_LIST_DIR}/include/CGAL/Surface_mesh_fairing/version.h SMF_VERSION)
project(Surface_mesh_fairing VERSION ${SMF_VERSION} LANGUAGES CXX)

# PROJECT_IS_TOP_LEVEL needs CMake 3.21.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(SMF_IS_TOP_LEVEL ON)
else()
  set(SMF_IS_TOP_LEVEL OFF)
endif()
option(SMF_INSTALL "Generate the install rules of Surface_mesh_fairing" ${SMF_IS_TOP_LEVEL})

if(SMF_IS_TOP_LEVEL)
  # Before find_package(CGAL), which declares BUILD_TESTING OFF otherwise.
  include(CTest)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  include(${PROJECT_SOURCE_DIR}/cmake/smf_cgal_data.cmake)
endif()
include(GNUInstallDirs)

# The installed config asks for the same versions.
set(SMF_CGAL_MIN_VERSION 5.5)
set(SMF_EIGEN3_MIN_VERSION 3.3)
find_package(CGAL ${SMF_CGAL_MIN_VERSION} REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/smf_eigen3_version.cmake)
smf_eigen3_version(${SMF_EIGEN3_MIN_VERSION} _smf_eigen3_version)
find_package(Eigen3 ${_smf_eigen3_version} REQUIRED)
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "CGAL ${CGAL_VERSION} made no CGAL::Eigen3_support target for Eigen ${Eigen3_VERSION}")
endif()
find_package(TBB QUIET)
include(CGAL_TBB_support)

add_library(Surface_mesh_fairing INTERFACE)
add_library(CGAL::Surface_mesh_fairing ALIAS Surface_mesh_fairing)
target_include_directories(Surface_mesh_fairing INTERFACE
                           $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(Surface_mesh_fairing INTERFACE cxx_std_17)
target_link_libraries(Surface_mesh_fairing INTERFACE CGAL::CGAL CGAL::Eigen3_support)
# The installed config looks for TBB where the package is used.
if(TARGET CGAL::TBB_support)
  target_link_libraries(Surface_mesh_fairing INTERFACE $<BUILD_INTERFACE:CGAL::TBB_support>)
endif()

if(SMF_INSTALL)
  include(${PROJECT_SOURCE_DIR}/cmake/smf_install.cmake)
endif()

if(SMF_IS_TOP_LEVEL)
  # The package's headers compile without a warning on every CGAL it supports;
  # the examples, tests and benchmarks show it, and CI makes warnings errors.
  option(SMF_WARNINGS_AS_ERRORS "Build the package's own programs with -Werror" OFF)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    add_compile_options(-Wall -Wextra $<$<BOOL:${SMF_WARNINGS_AS_ERRORS}>:-Werror>)
  endif()
  add_subdirectory(examples/Surface_mesh_fairing)
  if(BUILD_TESTING)
    add_subdirectory(test/Surface_mesh_fairing)
  endif()
  add_subdirectory(doc/Surface_mesh_fairing)
  # The Python module (python/): AUTO builds it when pybind11, Python's headers and numpy are found, ON
  # requires them (CI).
  set(SMF_BUILD_PYTHON AUTO CACHE STRING "Build the Python module surface_mesh_fairing: AUTO, ON or OFF")
  set_property(CACHE SMF_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)
  if(SMF_BUILD_PYTHON)  # AUTO or ON
    find_package(Python3 3.7 QUIET COMPONENTS Interpreter Development.Module NumPy)
    if(Python3_FOUND)
      find_package(pybind11 2.6 CONFIG QUIET)
    endif()
    if(Python3_FOUND AND pybind11_FOUND)
      add_subdirectory(python)
    else()
      set(_smf_python_missing "the Python module needs Python 3 with numpy and its headers, and pybind11 (Debian: "
          "python3-dev python3-numpy pybind11-dev; for another interpreter than the first python3 on the PATH: "
          "-DPython3_EXECUTABLE=/usr/bin/python3)")
      string(CONCAT _smf_python_missing ${_smf_python_missing})
      if(SMF_BUILD_PYTHON STREQUAL "AUTO")
        message(STATUS "Not built: ${_smf_python_missing}")
      else()
        message(FATAL_ERROR "SMF_BUILD_PYTHON=ON: ${_smf_python_missing}")
      endif()
    endif()
  endif()
  option(SMF_BUILD_BENCHMARKS "Build the speed and quality benchmarks" OFF)
  if(SMF_BUILD_BENCHMARKS)
    add_subdirectory(benchmark/Surface_mesh_fairing)
  endif()
endif()
