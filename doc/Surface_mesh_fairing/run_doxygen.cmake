# SPDX-License-Identifier: GPL-3.0-or-later
# Runs doxygen on the package's Doxyfile and fails on any warning, or if the
# pages do not load the local MathJax.
#   cmake -DDOXYGEN_EXECUTABLE=... -DSMF_DOC_SOURCE_DIR=<doc/Surface_mesh_fairing>
#         -DSMF_DOC_OUTPUT_DIR=... [-DSMF_DOC_MODE=plain] -P run_doxygen.cmake
# Default mode: the HTML goes to SMF_DOC_OUTPUT_DIR/html (the Doxyfile is
# included and its output directory overridden). Mode `plain`: copies the
# inputs, with the repository's layout, into SMF_DOC_OUTPUT_DIR, runs a plain
# `doxygen` in the copy of doc/Surface_mesh_fairing and checks it writes
# build-doc/html, then checks that a run from another folder fails and
# writes nothing.
foreach(var DOXYGEN_EXECUTABLE SMF_DOC_SOURCE_DIR SMF_DOC_OUTPUT_DIR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_doxygen.cmake: ${var} is not set")
  endif()
endforeach()

# Runs doxygen with `args` in `dir`; fails on a non-zero exit code or any
# output on stderr (where warnings go without WARN_LOGFILE) or in `log`.
function(smf_run_doxygen dir log)
  if(log)
    file(REMOVE "${log}")
  endif()
  execute_process(COMMAND "${DOXYGEN_EXECUTABLE}" ${ARGN}
                  WORKING_DIRECTORY "${dir}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(warnings "")
  if(log AND EXISTS "${log}")
    file(READ "${log}" warnings)
  endif()
  string(STRIP "${warnings}${err}" problems)
  if(NOT rc EQUAL 0 OR NOT problems STREQUAL "")
    message("${out}")
    message("doxygen exit code: ${rc}")
    message("doxygen warnings and stderr:\n${problems}")
    message(FATAL_ERROR "doxygen reported warnings or failed (in ${dir})")
  endif()
endfunction()

# The manual's page must load MathJax from a file that exists, not from a URL.
function(smf_check_html html)
  set(page "${html}/Chapter_Surface_Mesh_Fairing.html")
  if(NOT EXISTS "${page}")
    message(FATAL_ERROR "no user manual page ${page}")
  endif()
  file(READ "${page}" text)
  string(REGEX MATCH "src=\"([^\"]*)MathJax\\.js" found "${text}")
  if(NOT found)
    message(FATAL_ERROR "${page} does not load MathJax")
  endif()
  set(mathjax "${CMAKE_MATCH_1}MathJax.js")
  if(mathjax MATCHES "^[a-z]+:")
    message(FATAL_ERROR "${page} loads MathJax from ${mathjax}, not from the disk")
  endif()
  get_filename_component(mathjax "${mathjax}" ABSOLUTE BASE_DIR "${html}")
  if(NOT EXISTS "${mathjax}")
    message(FATAL_ERROR "${page} loads ${mathjax}, which does not exist (Debian package libjs-mathjax)")
  endif()
endfunction()

if(NOT SMF_DOC_MODE STREQUAL "plain")
  file(MAKE_DIRECTORY "${SMF_DOC_OUTPUT_DIR}")
  set(log "${SMF_DOC_OUTPUT_DIR}/doxygen_warnings.log")
  set(config "${SMF_DOC_OUTPUT_DIR}/Doxyfile.build")
  file(WRITE "${config}" "@INCLUDE = ${SMF_DOC_SOURCE_DIR}/Doxyfile\n"
                         "OUTPUT_DIRECTORY = ${SMF_DOC_OUTPUT_DIR}\n"
                         "WARN_LOGFILE = ${log}\n")
  smf_run_doxygen("${SMF_DOC_SOURCE_DIR}" "${log}" "${config}")
  smf_check_html("${SMF_DOC_OUTPUT_DIR}/html")
  message(STATUS "doxygen: no warnings; open ${SMF_DOC_OUTPUT_DIR}/html/index.html")
  return()
endif()

get_filename_component(repo "${SMF_DOC_SOURCE_DIR}/../.." ABSOLUTE)
set(copy "${SMF_DOC_OUTPUT_DIR}/repository")
file(REMOVE_RECURSE "${copy}" "${SMF_DOC_OUTPUT_DIR}/elsewhere")
foreach(dir doc/Surface_mesh_fairing include/CGAL/Surface_mesh_fairing examples)
  get_filename_component(parent "${copy}/${dir}" DIRECTORY)
  file(COPY "${repo}/${dir}" DESTINATION "${parent}")
endforeach()
smf_run_doxygen("${copy}/doc/Surface_mesh_fairing" "")
if(NOT EXISTS "${copy}/build-doc/html/index.html")
  message(FATAL_ERROR "a plain doxygen run did not write ${copy}/build-doc/html/index.html")
endif()
smf_check_html("${copy}/build-doc/html")

# From another folder the relative paths lead nowhere: doxygen must fail and
# write nothing, neither where it runs nor two levels up (../../build-doc).
set(elsewhere "${SMF_DOC_OUTPUT_DIR}/elsewhere")
file(MAKE_DIRECTORY "${elsewhere}/a/b")
execute_process(COMMAND "${DOXYGEN_EXECUTABLE}" "${copy}/doc/Surface_mesh_fairing/Doxyfile"
                WORKING_DIRECTORY "${elsewhere}/a/b" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
file(GLOB written "${elsewhere}/a/b/*" "${elsewhere}/build-doc")
if(rc EQUAL 0 OR written)
  message(FATAL_ERROR "doxygen run from another folder did not fail, or wrote ${written} (exit code ${rc}):\n${err}")
endif()
message(STATUS "plain doxygen run: ${copy}/build-doc/html/index.html; a run elsewhere fails")
