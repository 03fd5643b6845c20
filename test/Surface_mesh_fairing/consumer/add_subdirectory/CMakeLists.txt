# SPDX-License-Identifier: GPL-3.0-or-later
# A user's project that adds the package with add_subdirectory() and has tests
# of its own. Only configured, never built (run_consumer.cmake): configuring
# fails if the package brings anything but its library, and generating fails
# if CGAL::Surface_mesh_fairing names a target this project cannot see.
cmake_minimum_required(VERSION 3.14)
project(Surface_mesh_fairing_parent CXX)
include(CTest)

add_subdirectory(${SMF_SOURCE_DIR} Surface_mesh_fairing)
set(smf_binary_dir ${CMAKE_BINARY_DIR}/Surface_mesh_fairing)

# The targets and tests defined in the package's directory and below.
function(smf_collect dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(tests DIRECTORY ${dir} PROPERTY TESTS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  set_property(GLOBAL APPEND PROPERTY smf_targets ${targets})
  set_property(GLOBAL APPEND PROPERTY smf_tests ${tests})
  foreach(subdir ${subdirs})
    smf_collect(${subdir})
  endforeach()
endfunction()
smf_collect(${SMF_SOURCE_DIR})
get_property(targets GLOBAL PROPERTY smf_targets)
get_property(tests GLOBAL PROPERTY smf_tests)

if(NOT targets STREQUAL "Surface_mesh_fairing")
  message(FATAL_ERROR "add_subdirectory added the targets: ${targets}")
endif()
if(tests)
  message(FATAL_ERROR "add_subdirectory added the tests: ${tests}")
endif()
if(EXISTS ${CMAKE_BINARY_DIR}/cgal_data OR EXISTS ${smf_binary_dir}/cgal_data)
  message(FATAL_ERROR "add_subdirectory unpacked CGAL's data set")
endif()
get_target_property(aliased CGAL::Surface_mesh_fairing ALIASED_TARGET)
if(NOT aliased STREQUAL "Surface_mesh_fairing")
  message(FATAL_ERROR "CGAL::Surface_mesh_fairing is not the package's alias: ${aliased}")
endif()
# CGAL_DATA_DIR is the examples' business, not a user's.
get_target_property(libraries Surface_mesh_fairing INTERFACE_LINK_LIBRARIES)
if("CGAL::Data" IN_LIST libraries)
  message(FATAL_ERROR "CGAL::Surface_mesh_fairing links CGAL::Data")
endif()
message(STATUS "add_subdirectory added the target Surface_mesh_fairing only")

add_executable(parent_program ${CMAKE_CURRENT_LIST_DIR}/../consumer.cpp)
target_link_libraries(parent_program PRIVATE CGAL::Surface_mesh_fairing)
