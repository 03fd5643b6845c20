# SPDX-License-Identifier: GPL-3.0-or-later
# CGAL's data set ships with Debian's libcgal-demo as an archive: unpack it
# once into the build tree so that CGAL::data_file_path() in the examples and
# benchmarks finds bunny00 and co. Must run before find_package(CGAL), which
# fixes CGAL_DATA_DIR in the target CGAL::Data.
set(CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
    "CGAL's data set archive (Debian package libcgal-demo)")
if(NOT DEFINED CGAL_DATA_DIR AND EXISTS "${CGAL_DATA_ARCHIVE}")
  set(_unpacked "${CMAKE_BINARY_DIR}/cgal_data")
  if(NOT EXISTS "${_unpacked}/data/meshes")
    message(STATUS "Unpacking ${CGAL_DATA_ARCHIVE}")
    # cmake -E tar, not file(ARCHIVE_EXTRACT), which needs CMake 3.18.
    file(MAKE_DIRECTORY "${_unpacked}")
    execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf "${CGAL_DATA_ARCHIVE}"
                    WORKING_DIRECTORY "${_unpacked}" RESULT_VARIABLE _rc)
    if(NOT _rc EQUAL 0)
      message(FATAL_ERROR "Cannot unpack ${CGAL_DATA_ARCHIVE}")
    endif()
  endif()
  set(CGAL_DATA_DIR "${_unpacked}/data" CACHE PATH "CGAL's data directory")
endif()
