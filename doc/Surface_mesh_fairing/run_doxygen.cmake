# SPDX-License-Identifier: GPL-3.0-or-later
# Runs doxygen on the package's Doxyfile and fails on any warning.
# cmake -DDOXYGEN_EXECUTABLE=... -DDOXYFILE=... -DSMF_SOURCE_DIR=...
#       -DSMF_DOC_OUTPUT_DIR=... -DSMF_DOC_WARN_LOGFILE=... -P run_doxygen.cmake
foreach(var DOXYGEN_EXECUTABLE DOXYFILE SMF_SOURCE_DIR SMF_DOC_OUTPUT_DIR SMF_DOC_WARN_LOGFILE)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_doxygen.cmake: ${var} is not set")
  endif()
endforeach()

file(MAKE_DIRECTORY "${SMF_DOC_OUTPUT_DIR}")
file(REMOVE "${SMF_DOC_WARN_LOGFILE}")

# The Doxyfile reads its paths from the environment.
set(ENV{SMF_SOURCE_DIR} "${SMF_SOURCE_DIR}")
set(ENV{SMF_DOC_OUTPUT_DIR} "${SMF_DOC_OUTPUT_DIR}")
set(ENV{SMF_DOC_WARN_LOGFILE} "${SMF_DOC_WARN_LOGFILE}")

execute_process(COMMAND "${DOXYGEN_EXECUTABLE}" "${DOXYFILE}"
                WORKING_DIRECTORY "${SMF_DOC_OUTPUT_DIR}"
                RESULT_VARIABLE rc
                OUTPUT_VARIABLE out
                ERROR_VARIABLE err)

set(warnings "")
if(EXISTS "${SMF_DOC_WARN_LOGFILE}")
  file(READ "${SMF_DOC_WARN_LOGFILE}" warnings)
endif()
string(STRIP "${warnings}" warnings)
string(STRIP "${err}" err)

if(NOT rc EQUAL 0 OR NOT warnings STREQUAL "" OR NOT err STREQUAL "")
  message("${out}")
  message("doxygen exit code: ${rc}")
  message("doxygen stderr:\n${err}")
  message("doxygen warnings (${SMF_DOC_WARN_LOGFILE}):\n${warnings}")
  message(FATAL_ERROR "doxygen reported warnings or failed")
endif()
message(STATUS "doxygen: no warnings; HTML in ${SMF_DOC_OUTPUT_DIR}/html/index.html")
