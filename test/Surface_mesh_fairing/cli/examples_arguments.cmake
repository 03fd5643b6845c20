# SPDX-License-Identifier: GPL-3.0-or-later
# The examples check INPUT [OUTPUT [ITERATIONS]] as fair-mesh checks its
# arguments: exit codes 0, 1, 2, one line on stderr, nothing written on failure.
#   cmake -DEXAMPLE=... -DNAME=... -DFAIR_MESH=... -DWORK_DIR=... -DDATA_DIR=... -P examples_arguments.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)
smf_make_inputs(${DATA_DIR})

function(usage regex)
  smf_expect_failure(${EXAMPLE} ${NAME} 2 "${regex}.*see ${NAME} --help" ${ARGN})
endfunction()
function(file_error regex)
  smf_expect_failure(${EXAMPLE} ${NAME} 1 "${regex}" ${ARGN})
endfunction()

foreach(bad abc 10x -5 100001)
  usage("ITERATIONS must be a whole number from 0 to 100000, not '${bad}'" good.off out.off ${bad})
endforeach()
usage("unknown option '--iterations'" good.off out.off --iterations 3)
usage("too many arguments: '4'" good.off out.off 3 4)
file_error("cannot find the input missing.off" missing.off out.off)
file_error("the input quad.off is not a triangle mesh" quad.off out.off)
file_error("cannot read malformed.off: it is not a valid .off file" malformed.off out.off)
file_error("the output directory nodir of nodir/out.off does not exist" malformed.off nodir/out.off)
# The examples print the size of the mesh they read before they fair it.
set(smf_failure_may_print ON)
file_error("the input was rejected: the input has a NaN or infinite coordinate" nan.stl out.off)
set(smf_failure_may_print OFF)

smf_run(help ${EXAMPLE} --help)
smf_expect_equal("--help: exit code" "${help_rc}" 0)
smf_expect_match("--help: usage" "${help_out}" "^Usage: ${NAME} \\[INPUT \\[OUTPUT \\[ITERATIONS\\]\\]\\]\n.*Exit codes")

# A run: the output is a mesh fair-mesh reads back.
smf_run(run ${EXAMPLE} good.off out.off 3)
smf_expect_equal("run: exit code" "${run_rc}" 0)
smf_expect_match("run: statistics" "${run_out}" "iterations: [0-3]\n.*written to out.off")
smf_run(back ${FAIR_MESH} --iterations 0 --quiet out.off back.off)
smf_expect_equal("the example's output reads back" "${back_rc}" 0)

smf_finish()
