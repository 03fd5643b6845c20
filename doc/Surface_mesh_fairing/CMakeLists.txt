# SPDX-License-Identifier: GPL-3.0-or-later
# Documentation of Surface_mesh_fairing: a ctest that runs doxygen on the
# Doxyfile beside this file and fails on any warning. Nothing is built by
# default; the HTML goes to ${CMAKE_CURRENT_BINARY_DIR}/html.
find_package(Doxygen QUIET)

if(NOT DOXYGEN_EXECUTABLE)
  message(STATUS "Doxygen not found: no documentation test")
  return()
endif()

get_filename_component(SMF_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(SMF_DOC_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}")
set(SMF_DOC_WARN_LOGFILE "${CMAKE_CURRENT_BINARY_DIR}/doxygen_warnings.log")
set(SMF_DOC_ARGS
    -DDOXYGEN_EXECUTABLE=${DOXYGEN_EXECUTABLE}
    -DDOXYFILE=${CMAKE_CURRENT_SOURCE_DIR}/Doxyfile
    -DSMF_SOURCE_DIR=${SMF_SOURCE_DIR}
    -DSMF_DOC_OUTPUT_DIR=${SMF_DOC_OUTPUT_DIR}
    -DSMF_DOC_WARN_LOGFILE=${SMF_DOC_WARN_LOGFILE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_doxygen.cmake)

if(BUILD_TESTING)
  add_test(NAME doc_doxygen_no_warnings COMMAND ${CMAKE_COMMAND} ${SMF_DOC_ARGS})
  set_tests_properties(doc_doxygen_no_warnings PROPERTIES LABELS "doc")
endif()

# `cmake --build . --target doc_Surface_mesh_fairing` builds the same HTML.
add_custom_target(doc_Surface_mesh_fairing
                  COMMAND ${CMAKE_COMMAND} ${SMF_DOC_ARGS}
                  COMMENT "Running doxygen on Surface_mesh_fairing"
                  VERBATIM)
