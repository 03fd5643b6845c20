# SPDX-License-Identifier: GPL-3.0-or-later
# A user's project against an installed Surface_mesh_fairing: it finds the
# package and links CGAL::Surface_mesh_fairing, nothing else. run_consumer.cmake
# configures it with
#   SMF_EXPECTED_PREFIX   the prefix the package must be found in
#   SMF_EXPECTED_VERSION  the version of the build that installed it
#   SMF_EXPECT_TBB        whether TBB is on this machine
#   SMF_EXPECTED_CGAL_VERSION  the CGAL the package was built with (found through CGAL_DIR)
#   SMF_TEST_INCLUDE_DIR  the tests' mesh generators (smf_test/meshes.h)
cmake_minimum_required(VERSION 3.14)
project(Surface_mesh_fairing_consumer CXX)

# SameMajorVersion: the next and the previous major versions are refused.
string(REGEX MATCH "^[0-9]+" major "${SMF_EXPECTED_VERSION}")
math(EXPR next_major "${major} + 1")
math(EXPR previous_major "${major} - 1")
foreach(refused ${next_major}.0 ${previous_major}.0)
  find_package(Surface_mesh_fairing ${refused} CONFIG QUIET)
  if(Surface_mesh_fairing_FOUND)
    message(FATAL_ERROR "find_package(Surface_mesh_fairing ${refused}) accepted ${Surface_mesh_fairing_VERSION}")
  endif()
  message(STATUS "find_package(Surface_mesh_fairing ${refused}): refused, as it must be")
endforeach()

find_package(Surface_mesh_fairing ${major}.0 CONFIG REQUIRED)
message(STATUS "Found Surface_mesh_fairing ${Surface_mesh_fairing_VERSION} in ${Surface_mesh_fairing_DIR}")
if(NOT Surface_mesh_fairing_VERSION VERSION_EQUAL SMF_EXPECTED_VERSION)
  message(FATAL_ERROR "found version ${Surface_mesh_fairing_VERSION}, installed ${SMF_EXPECTED_VERSION}")
endif()

# The package and its headers come from the expected prefix, not from the
# source tree or from where it was installed first.
get_target_property(include_dirs CGAL::Surface_mesh_fairing INTERFACE_INCLUDE_DIRECTORIES)
foreach(path ${Surface_mesh_fairing_DIR} ${include_dirs})
  string(FIND "${path}" "${SMF_EXPECTED_PREFIX}/" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "${path} is not in ${SMF_EXPECTED_PREFIX}")
  endif()
endforeach()

add_executable(consumer consumer.cpp)
target_include_directories(consumer PRIVATE ${SMF_TEST_INCLUDE_DIR})
target_link_libraries(consumer PRIVATE CGAL::Surface_mesh_fairing)
if(SMF_EXPECT_TBB)
  target_compile_definitions(consumer PRIVATE SMF_EXPECT_TBB)
endif()
target_compile_definitions(consumer PRIVATE SMF_EXPECTED_VERSION="${SMF_EXPECTED_VERSION}")
# The package's config found CGAL itself; it must be the CGAL asked for.
if(NOT CGAL_VERSION VERSION_EQUAL SMF_EXPECTED_CGAL_VERSION)
  message(FATAL_ERROR "the package found CGAL ${CGAL_VERSION} in ${CGAL_DIR}, not ${SMF_EXPECTED_CGAL_VERSION}")
endif()
target_compile_definitions(consumer PRIVATE SMF_EXPECTED_CGAL_VERSION="${SMF_EXPECTED_CGAL_VERSION}")

enable_testing()
add_test(NAME consumer COMMAND consumer)
