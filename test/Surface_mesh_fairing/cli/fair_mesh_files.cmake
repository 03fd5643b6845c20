# SPDX-License-Identifier: GPL-3.0-or-later
# fair-mesh and the files around it: the input is never touched, whatever the
# names; OUTPUT and --report may be neither the INPUT nor each other (the same
# file, also through links: exit code 2); the temporary file is a new one of
# its own, never an existing file; a FIFO as OUTPUT is refused without
# waiting on it; a write that fails names OUTPUT; a TS output is named after
# OUTPUT.
#   cmake -DFAIR_MESH=... -DWORK_DIR=... -P fair_mesh_files.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(SMF_RUN_TIMEOUT 60)
smf_write_noisy_patch(${WORK_DIR}/in.off 20 300)
file(SHA1 ${WORK_DIR}/in.off input_hash)
file(COPY_FILE ${WORK_DIR}/in.off ${WORK_DIR}_input.off)  # outside ${WORK_DIR}, whose listing is checked

# The input as it was, so that a run that destroyed it (a failure reported
# already) does not fail the checks after it.
function(restore_input)
  file(COPY_FILE ${WORK_DIR}_input.off ${WORK_DIR}/in.off)
endfunction()

function(usage regex)
  smf_expect_failure(${FAIR_MESH} fair-mesh 2 "${regex}.*see fair-mesh --help" --quiet ${ARGN})
  restore_input()
endfunction()

# --- The input is never an output --------------------------------------------
usage("OUTPUT in.off is the INPUT in.off \\(the same file\\): fair-mesh does not replace its input" in.off in.off)
usage("OUTPUT ./in.off is the INPUT in.off" in.off ./in.off)
usage("--report in.off is the INPUT in.off \\(the same file\\)" --report in.off in.off out.off)
if(UNIX)  # links on Windows need privileges
  file(CREATE_LINK ${WORK_DIR}/in.off ${WORK_DIR}/hard.off)
  usage("OUTPUT hard.off is the INPUT in.off" in.off hard.off)
  file(CREATE_LINK in.off ${WORK_DIR}/soft.off SYMBOLIC)
  usage("OUTPUT soft.off is the INPUT in.off" in.off soft.off)
  usage("--report soft.off is the INPUT in.off" --report soft.off in.off out.off)
  file(WRITE ${WORK_DIR}/out.off "keep\n")
  file(CREATE_LINK out.off ${WORK_DIR}/out_link.off SYMBOLIC)
  usage("--report out_link.off is the OUTPUT too" --report out_link.off in.off out.off)
  file(REMOVE ${WORK_DIR}/hard.off ${WORK_DIR}/soft.off ${WORK_DIR}/out_link.off ${WORK_DIR}/out.off)
endif()

# --- The temporary file: a new one, whatever exists --------------------------
# An input, and another file, named as the temporary files once were.
file(COPY_FILE ${WORK_DIR}/in.off ${WORK_DIR}/.out.partial.off)
file(WRITE ${WORK_DIR}/.report.partial.json "keep\n")
smf_run(r ${FAIR_MESH} --quiet --iterations 2 --report report.json .out.partial.off out.off)
smf_expect_equal("input named .out.partial.off: exit code" "${r_rc}" 0)
set(h "gone")
if(EXISTS ${WORK_DIR}/.out.partial.off)
  file(SHA1 ${WORK_DIR}/.out.partial.off h)
endif()
smf_expect_equal("input named .out.partial.off: untouched" "${h}" "${input_hash}")
set(kept "gone")
if(EXISTS ${WORK_DIR}/.report.partial.json)
  file(READ ${WORK_DIR}/.report.partial.json kept)
endif()
smf_expect_equal("a file named .report.partial.json: untouched" "${kept}" "keep\n")
smf_listing(files ${WORK_DIR})
smf_expect_equal("files: the outputs, and no temporary file left" "${files}"
                 ".out.partial.off;.report.partial.json;in.off;out.off;report.json")
file(REMOVE ${WORK_DIR}/.out.partial.off ${WORK_DIR}/.report.partial.json ${WORK_DIR}/out.off ${WORK_DIR}/report.json)

# --- A TS output is named after OUTPUT, not after its temporary file --------
restore_input()
smf_run(r ${FAIR_MESH} --quiet --iterations 1 in.off out.ts)
smf_expect_equal("ts: exit code" "${r_rc}" 0)
set(name "")
if(EXISTS ${WORK_DIR}/out.ts)
  file(STRINGS ${WORK_DIR}/out.ts name REGEX "^name:")
endif()
smf_expect_equal("ts: its name" "${name}" "name:out.ts")
file(REMOVE ${WORK_DIR}/out.ts)

if(UNIX)
  # --- A FIFO as OUTPUT or report: refused, without waiting for a reader ------
  # (outside ${WORK_DIR}, whose files smf_expect_failure() reads)
  set(fifos ${WORK_DIR}_fifo)
  file(REMOVE_RECURSE ${fifos})
  file(MAKE_DIRECTORY ${fifos})
  execute_process(COMMAND mkfifo ${fifos}/fifo.off ${fifos}/fifo.json RESULT_VARIABLE rc)
  smf_expect_equal("mkfifo" "${rc}" 0)
  set(SMF_RUN_TIMEOUT 20)
  smf_expect_failure(${FAIR_MESH} fair-mesh 1 "the output ${fifos}/fifo.off is not a regular file \\(a FIFO, a device or"
                     --quiet in.off ${fifos}/fifo.off)
  smf_expect_failure(${FAIR_MESH} fair-mesh 1 "the output ${fifos}/fifo.json is not a regular file"
                     --quiet --report ${fifos}/fifo.json in.off out.off)
  file(REMOVE_RECURSE ${fifos})

  # --- A write that fails (a full disk; here, a limit on file sizes) names OUTPUT
  set(SMF_RUN_TIMEOUT 60)
  smf_expect_failure(sh fair-mesh 1 "cannot write the output out.off: File too large"
                     -c "ulimit -f 8 && trap '' XFSZ && exec \"$0\" \"$@\"" ${FAIR_MESH} --quiet --iterations 1
                     in.off out.off)
endif()

file(SHA1 ${WORK_DIR}/in.off h)
smf_expect_equal("the input, after the last runs" "${h}" "${input_hash}")
file(REMOVE ${WORK_DIR}_input.off)
smf_finish()
