# SPDX-License-Identifier: GPL-3.0-or-later
# smf_read_version(HEADER OUT): sets OUT to "MAJOR.MINOR.PATCH" as version.h
# states it, so that CMake never repeats the version.
function(smf_read_version header out)
  file(STRINGS "${header}" lines
       REGEX "^#define CGAL_SURFACE_MESH_FAIRING_VERSION_(MAJOR|MINOR|PATCH) +[0-9]+ *$")
  set(version)
  foreach(part MAJOR MINOR PATCH)
    if(NOT lines MATCHES "_${part} +([0-9]+)")
      message(FATAL_ERROR "${header} defines no CGAL_SURFACE_MESH_FAIRING_VERSION_${part}")
    endif()
    list(APPEND version ${CMAKE_MATCH_1})
  endforeach()
  string(REPLACE ";" "." version "${version}")
  set(${out} "${version}" PARENT_SCOPE)
endfunction()
