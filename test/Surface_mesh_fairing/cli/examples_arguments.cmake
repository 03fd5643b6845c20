# SPDX-License-Identifier: GPL-3.0-or-later
# The examples take INPUT [OUTPUT [ITERATIONS]] and exit with 0 (done), 1 (input or output
# error) or 2 (bad command line), with one line on stderr (but for CGAL's own words on a file
# it cannot write) and no file written on failure.
#   cmake -DEXAMPLE=... -DNAME=... -DFAIR_MESH=... -DWORK_DIR=... -DDATA_DIR=... -P examples_arguments.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)
smf_make_inputs(${DATA_DIR})

function(usage)
  smf_expect_failure(${EXAMPLE} Usage 2 "\\[INPUT \\[OUTPUT \\[ITERATIONS\\]\\]\\], ITERATIONS from 0 to 100000" ${ARGN})
endfunction()
foreach(bad abc 10x -5 " 3" 100001)
  usage(good.off out.off "${bad}")
endforeach()
usage(good.off out.off 3 4)
smf_expect_failure(${EXAMPLE} Error 1 "cannot read missing.off as a triangle mesh" missing.off out.off)
smf_expect_failure(${EXAMPLE} Error 1 "cannot read quad.off as a triangle mesh" quad.off out.off)
smf_expect_failure(${EXAMPLE} Error 1 "cannot read malformed.off as a triangle mesh" malformed.off out.off)
# The examples print the size of the mesh they read before they fair it or write it.
set(smf_failure_may_print ON)
smf_expect_failure(${EXAMPLE} Error 1 "cannot fair nan.stl: the input has a NaN or infinite coordinate" nan.stl out.off)
set(smf_failure_may_print OFF)
# CGAL's writer says why on stderr too.
smf_run(write ${EXAMPLE} good.off nodir/out.off)
smf_expect_equal("nodir/out.off: exit code" "${write_rc}" 1)
smf_expect_match("nodir/out.off: stderr" "${write_err}" "Error: cannot write nodir/out.off\n$")

smf_run(help ${EXAMPLE} --help)
smf_expect_equal("--help: exit code" "${help_rc}" 0)
smf_expect_match("--help: usage" "${help_out}" "^Usage: [^\n]*${NAME} \\[INPUT \\[OUTPUT \\[ITERATIONS\\]\\]\\]")

# A run: the output is a mesh fair-mesh reads back.
smf_run(run ${EXAMPLE} good.off out.off 3)
smf_expect_equal("run: exit code" "${run_rc}" 0)
smf_expect_match("run: statistics" "${run_out}" "iterations: [0-3]\n.*written to out.off")
smf_run(back ${FAIR_MESH} --iterations 0 --quiet out.off back.off)
smf_expect_equal("the example's output reads back" "${back_rc}" 0)

smf_finish()
