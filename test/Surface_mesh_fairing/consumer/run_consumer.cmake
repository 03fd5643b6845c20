# SPDX-License-Identifier: GPL-3.0-or-later
# ctest driver: the package as another project takes it. Run with cmake -P and
#   MODE=find_package      installs the build SMF_BUILD_DIR into a prefix, moves
#                          the prefix elsewhere (it must be relocatable), then
#                          configures, builds and runs ./CMakeLists.txt against it;
#   MODE=add_subdirectory  configures ./add_subdirectory, whose checks fail the
#                          configuration if the package adds more than its library.
# Other inputs: SMF_SOURCE_DIR, SMF_VERSION, SMF_EXPECT_TBB, WORK_DIR (emptied
# first), GENERATOR, CXX_COMPILER, CTEST, and CGAL_DIR and CGAL_VERSION of the
# CGAL the package was built with, which the consumer must find too.
cmake_minimum_required(VERSION 3.14)

# Runs a command in DIR, with its output in the test's log, and stops on failure.
function(smf_run dir)
  string(REPLACE ";" " " line "${ARGN}")
  message(STATUS "${dir}$ ${line}")
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${dir} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "exit ${rc}: ${line}")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(configure ${CMAKE_COMMAND} -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release
    -DCGAL_DIR=${CGAL_DIR})

if(MODE STREQUAL "add_subdirectory")
  smf_run(${WORK_DIR} ${configure} -S ${CMAKE_CURRENT_LIST_DIR}/add_subdirectory -B ${WORK_DIR}
          -DSMF_SOURCE_DIR=${SMF_SOURCE_DIR})
  return()
endif()

set(staged ${WORK_DIR}/staged)
set(prefix ${WORK_DIR}/moved)
smf_run(${WORK_DIR} ${CMAKE_COMMAND} --install ${SMF_BUILD_DIR} --prefix ${staged})
file(RENAME ${staged} ${prefix})

file(GLOB_RECURSE headers RELATIVE ${SMF_SOURCE_DIR}/include ${SMF_SOURCE_DIR}/include/*.h)
file(GLOB_RECURSE installed_headers RELATIVE ${prefix}/include ${prefix}/include/*.h)
if(NOT installed_headers STREQUAL headers)
  message(FATAL_ERROR "installed headers: ${installed_headers}\nheaders: ${headers}")
endif()
file(GLOB_RECURSE cmake_files ${prefix}/*.cmake)
if(NOT cmake_files)
  message(FATAL_ERROR "no CMake file installed")
endif()
foreach(file ${cmake_files})
  file(READ ${file} text)
  foreach(path ${staged} ${SMF_SOURCE_DIR} ${SMF_BUILD_DIR})
    string(FIND "${text}" "${path}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${file} holds the path ${path}: the prefix is not relocatable")
    endif()
  endforeach()
endforeach()

set(build ${WORK_DIR}/consumer-build)
smf_run(${WORK_DIR} ${configure} -S ${CMAKE_CURRENT_LIST_DIR} -B ${build}
        -DCMAKE_PREFIX_PATH=${prefix} -DSMF_EXPECTED_PREFIX=${prefix} -DSMF_EXPECTED_VERSION=${SMF_VERSION}
        -DSMF_EXPECT_TBB=${SMF_EXPECT_TBB} -DSMF_EXPECTED_CGAL_VERSION=${CGAL_VERSION} -DSMF_TEST_INCLUDE_DIR=${SMF_SOURCE_DIR}/test/Surface_mesh_fairing/include)
smf_run(${WORK_DIR} ${CMAKE_COMMAND} --build ${build} --config Release)
smf_run(${build} ${CTEST} -C Release -V)
