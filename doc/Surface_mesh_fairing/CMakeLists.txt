# SPDX-License-Identifier: GPL-3.0-or-later
# Documentation of Surface_mesh_fairing: `cmake --build . --target
# doc_Surface_mesh_fairing` writes ${CMAKE_CURRENT_BINARY_DIR}/html, and the
# tests check that doxygen reports no warning and that the pages load the
# local MathJax, in this build (doc_doxygen_no_warnings) and in a plain
# `doxygen` run on a copy of the sources (doc_doxygen_plain_run).
find_package(Doxygen QUIET)

if(NOT DOXYGEN_EXECUTABLE)
  message(STATUS "Doxygen not found: no documentation target")
  return()
endif()

set(SMF_DOC_ARGS
    -DDOXYGEN_EXECUTABLE=${DOXYGEN_EXECUTABLE}
    -DSMF_DOC_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_doxygen.cmake)

add_custom_target(doc_Surface_mesh_fairing
                  COMMAND ${CMAKE_COMMAND} -DSMF_DOC_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR} ${SMF_DOC_ARGS}
                  COMMENT "Running doxygen on Surface_mesh_fairing"
                  VERBATIM)

if(BUILD_TESTING)
  add_test(NAME doc_doxygen_no_warnings
           COMMAND ${CMAKE_COMMAND} -DSMF_DOC_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR} ${SMF_DOC_ARGS})
  add_test(NAME doc_doxygen_plain_run
           COMMAND ${CMAKE_COMMAND} -DSMF_DOC_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/plain_run
                   -DSMF_DOC_MODE=plain ${SMF_DOC_ARGS})
  set_tests_properties(doc_doxygen_no_warnings doc_doxygen_plain_run PROPERTIES LABELS "doc")
endif()
