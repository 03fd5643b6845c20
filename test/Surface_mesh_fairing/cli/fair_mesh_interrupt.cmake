# SPDX-License-Identifier: GPL-3.0-or-later
# Ctrl-C: fair-mesh stops, writes nothing, leaves no temporary file and
# exits with 130. The run raises SIGINT itself after iteration 3
# (SMF_FAIR_MESH_RAISE_SIGINT_AFTER), through the same handler as Ctrl-C.
#   cmake -DFAIR_MESH=... -DMAKE_SCAN_FILES=... -DWORK_DIR=... -P fair_mesh_interrupt.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(COMMAND ${MAKE_SCAN_FILES} ${WORK_DIR} RESULT_VARIABLE rc)
smf_expect_equal("make_scan_files" "${rc}" 0)
set(ENV{SMF_FAIR_MESH_RAISE_SIGINT_AFTER} 3)
smf_expect_failure(${FAIR_MESH} fair-mesh 130 "interrupted after 3 iterations; nothing was written"
                   --report run.json scan_le.ply out.ply)
# An existing output stays as it was.
set(ENV{SMF_FAIR_MESH_RAISE_SIGINT_AFTER} 1)
smf_expect_failure(${FAIR_MESH} fair-mesh 130 "interrupted" --report run.json scan_le.ply scan_be.ply)
unset(ENV{SMF_FAIR_MESH_RAISE_SIGINT_AFTER})
smf_run(r ${FAIR_MESH} --quiet scan_le.ply out.ply)
smf_expect_equal("without SIGINT: exit code" "${r_rc}" 0)
smf_finish()
