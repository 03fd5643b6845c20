# SPDX-License-Identifier: GPL-3.0-or-later
# Helpers of the command-line tests, which run as `cmake -P` scripts:
# running a program, checks that report every failure, generated meshes.
cmake_policy(VERSION 3.14)  # as the project: IN_LIST, ...

# Runs PROGRAM with the other arguments in ${WORK_DIR}; sets <prefix>_rc,
# <prefix>_out and <prefix>_err. A run is stopped after SMF_RUN_TIMEOUT
# seconds (default 300; its rc then says so), and with SMF_RUN_MEMORY_KB
# set (POSIX sh), it runs with that much virtual memory at most.
function(smf_run prefix program)
  set(timeout 300)
  if(SMF_RUN_TIMEOUT)
    set(timeout ${SMF_RUN_TIMEOUT})
  endif()
  set(command ${program} ${ARGN})
  if(SMF_RUN_MEMORY_KB)
    set(command sh -c "ulimit -v ${SMF_RUN_MEMORY_KB} && exec \"$0\" \"$@\"" ${program} ${ARGN})
  endif()
  execute_process(COMMAND ${command}
                  WORKING_DIRECTORY ${WORK_DIR} TIMEOUT ${timeout}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${prefix}_rc "${rc}" PARENT_SCOPE)
  set(${prefix}_out "${out}" PARENT_SCOPE)
  set(${prefix}_err "${err}" PARENT_SCOPE)
endfunction()

# Checks: each failure is reported, and smf_finish() fails the test.
function(smf_fail what)
  message(SEND_ERROR "FAILED: ${what}")
  set_property(GLOBAL APPEND PROPERTY smf_failures "${what}")
endfunction()

# Checks that `if("${a}" ${op} "${b}")` holds, op one of if()'s comparisons.
function(smf_expect what a op b)
  if(NOT "${a}" ${op} "${b}")
    smf_fail("${what}: '${a}' ${op} '${b}' does not hold")
  endif()
endfunction()

function(smf_expect_equal what actual expected)
  smf_expect("${what}" "${actual}" STREQUAL "${expected}")
endfunction()

function(smf_expect_match what text regex)
  smf_expect("${what}" "${text}" MATCHES "${regex}")
endfunction()

function(smf_expect_no_match what text regex)
  if("${text}" MATCHES "${regex}")
    smf_fail("${what}: '${text}' matches '${regex}'")
  endif()
endfunction()

# As numbers: 0.1 and 0.10000000000000001 are the same double.
function(smf_expect_same_number what a b)
  smf_expect("${what}" "${a}" EQUAL "${b}")
endfunction()

function(smf_expect_less what a b)
  smf_expect("${what}" "${a}" LESS "${b}")
endfunction()

# Ends the script: an error if any check failed.
# The report's value at the JSON path, e.g. `json_get(x "${json}" statistics number_of_iterations)`.
function(json_get var json)
  string(JSON value ERROR_VARIABLE error GET "${json}" ${ARGN})
  if(error)
    smf_fail("report: ${error}")
  endif()
  set(${var} "${value}" PARENT_SCOPE)
endfunction()

function(smf_finish)
  get_property(failures GLOBAL PROPERTY smf_failures)
  list(LENGTH failures n)
  if(n GREATER 0)
    message(FATAL_ERROR "${n} check(s) failed")
  endif()
  message(STATUS "all checks passed")
endfunction()

# The number of lines of `text`.
function(smf_line_count var text)
  string(REGEX REPLACE "[^\n]" "" newlines "${text}")
  string(LENGTH "${newlines}" n)
  set(${var} ${n} PARENT_SCOPE)
endfunction()

# The names in `dir`, hidden ones included, sorted.
function(smf_listing var dir)
  file(GLOB names RELATIVE ${dir} ${dir}/* ${dir}/.*)
  list(SORT names)
  set(${var} "${names}" PARENT_SCOPE)
endfunction()

# A noisy height field over an n x n grid of unit squares, as an OFF file:
# (n+1)^2 vertices, 2 n^2 triangles, one boundary loop. The heights are a
# fixed pseudo-random pattern of up to `amplitude` thousandths of an edge.
function(smf_write_noisy_patch file n amplitude)
  math(EXPR rows "${n} + 1")
  math(EXPR nv "${rows} * ${rows}")
  math(EXPR nf "2 * ${n} * ${n}")
  set(text "OFF\n${nv} ${nf} 0\n")
  math(EXPR last "${n}")
  foreach(j RANGE ${last})
    foreach(i RANGE ${last})
      math(EXPR z "((${i} * 73856093) ^ (${j} * 19349663)) % 1000 * ${amplitude}")
      set(text "${text}${i} ${j} ${z}e-6\n")
    endforeach()
  endforeach()
  math(EXPR last_cell "${n} - 1")
  foreach(j RANGE ${last_cell})
    foreach(i RANGE ${last_cell})
      math(EXPR a "${j} * ${rows} + ${i}")
      math(EXPR b "${a} + 1")
      math(EXPR c "${a} + ${rows}")
      math(EXPR d "${c} + 1")
      set(text "${text}3 ${a} ${b} ${d}\n3 ${a} ${d} ${c}\n")
    endforeach()
  endforeach()
  file(WRITE ${file} "${text}")
endfunction()

# Runs `program` (whose messages start with `name: `) and checks that it
# fails with exit code `rc`, one line on stderr matching `regex`, nothing on
# stdout (unless smf_failure_may_print is set), and no file of ${WORK_DIR}
# created, removed or changed.
function(smf_expect_failure program name rc regex)
  smf_listing(before ${WORK_DIR})
  file(GLOB_RECURSE files ${WORK_DIR}/*)
  set(hashes_before "")
  foreach(f IN LISTS files)
    file(SHA1 ${f} h)
    list(APPEND hashes_before "${h}")
  endforeach()
  smf_run(r ${program} ${ARGN})
  set(what "${name} ${ARGN}")
  smf_expect_equal("${what}: exit code" "${r_rc}" "${rc}")
  smf_line_count(lines "${r_err}")
  smf_expect_equal("${what}: lines on stderr" "${lines}" 1)
  smf_expect_match("${what}: stderr" "${r_err}" "^${name}: [^\n]*${regex}")
  if(NOT smf_failure_may_print)
    smf_expect_equal("${what}: stdout" "${r_out}" "")
  endif()
  smf_listing(after ${WORK_DIR})
  smf_expect_equal("${what}: files" "${after}" "${before}")
  set(hashes_after "")
  foreach(f IN LISTS files)
    file(SHA1 ${f} h)
    list(APPEND hashes_after "${h}")
  endforeach()
  smf_expect_equal("${what}: file contents" "${hashes_after}" "${hashes_before}")
endfunction()

# A fresh ${WORK_DIR} with the files that `generator` (make_scan_files, ...) writes into it.
function(smf_generate generator)
  file(REMOVE_RECURSE ${WORK_DIR})
  file(MAKE_DIRECTORY ${WORK_DIR})
  execute_process(COMMAND ${generator} ${WORK_DIR} RESULT_VARIABLE rc)
  smf_expect_equal("${generator}" "${rc}" 0)
endfunction()

# A fresh ${WORK_DIR} holding good.off (a small noisy patch) and one file
# for each way an input can be bad.
function(smf_make_inputs data_dir)
  file(REMOVE_RECURSE ${WORK_DIR})
  file(MAKE_DIRECTORY ${WORK_DIR} ${WORK_DIR}/dir.off)
  smf_write_noisy_patch(${WORK_DIR}/good.off 4 300)
  file(COPY_FILE ${WORK_DIR}/good.off ${WORK_DIR}/points.xyz)
  file(WRITE ${WORK_DIR}/malformed.off "OFF\n3 1 0\n0 0 0\n1 0\n")
  file(WRITE ${WORK_DIR}/quad.off "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")
  # Three triangles on the edge 0-1.
  file(WRITE ${WORK_DIR}/nonmanifold.off
       "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n")
  file(WRITE ${WORK_DIR}/empty.off "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
  # Binary STL, which stores raw floats: one triangle with a NaN coordinate,
  # which CGAL's reader takes and fair-mesh refuses.
  file(COPY_FILE ${data_dir}/nan_coordinate.stl ${WORK_DIR}/nan.stl)
  file(WRITE ${WORK_DIR}/existing.off "keep\n")
endfunction()
