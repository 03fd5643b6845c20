# SPDX-License-Identifier: GPL-3.0-or-later
# Ctrl-C: fair-mesh stops, writes nothing, leaves no temporary file and
# exits with 130. A real SIGINT, sent by timeout(1) two seconds into a run
# of 100000 iterations, reaches it while it reads or fairs.
#   cmake -DFAIR_MESH=... -DTIMEOUT=/usr/bin/timeout -DWORK_DIR=... -P fair_mesh_interrupt.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
smf_write_noisy_patch(${WORK_DIR}/patch.off 60 300)
file(WRITE ${WORK_DIR}/existing.off "keep\n")
set(forever --threads 1 --iterations 100000 --min-move 0 --min-decrease 0)
set(interrupted "interrupted (after [0-9]+ iterations?|while reading patch.off); nothing was written")
smf_expect_failure(${TIMEOUT} fair-mesh 130 "${interrupted}"
                   --preserve-status -s INT 2 ${FAIR_MESH} ${forever} --report run.json patch.off out.off)
# An existing output stays as it was.
smf_expect_failure(${TIMEOUT} fair-mesh 130 "${interrupted}"
                   --preserve-status -s INT 2 ${FAIR_MESH} ${forever} --report run.json patch.off existing.off)
smf_run(r ${FAIR_MESH} --quiet --iterations 2 patch.off out.off)
smf_expect_equal("without SIGINT: exit code" "${r_rc}" 0)
smf_finish()
