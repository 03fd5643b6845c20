# SPDX-License-Identifier: GPL-3.0-or-later
# fair-mesh and the examples run as a user runs them, from cmake -P scripts.
set(cli_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(cli_common -DFAIR_MESH=$<TARGET_FILE:fair-mesh> -DDATA_DIR=${cli_dir}/data)

add_test(NAME cli_fair_mesh_help
         COMMAND ${CMAKE_COMMAND} ${cli_common} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/help
                 -DVERSION_HEADER=${PROJECT_SOURCE_DIR}/include/CGAL/Surface_mesh_fairing/version.h
                 -P ${cli_dir}/fair_mesh_help.cmake)
add_test(NAME cli_fair_mesh_errors
         COMMAND ${CMAKE_COMMAND} ${cli_common} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/errors
                 -P ${cli_dir}/fair_mesh_errors.cmake)
add_test(NAME cli_fair_mesh_files
         COMMAND ${CMAKE_COMMAND} ${cli_common} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/files
                 -P ${cli_dir}/fair_mesh_files.cmake)
find_program(SMF_SCRIPT_PROGRAM script DOC "util-linux script(1), to run fair-mesh on a terminal")
mark_as_advanced(SMF_SCRIPT_PROGRAM)
set(script_arg "")
if(SMF_SCRIPT_PROGRAM)
  set(script_arg -DSCRIPT=${SMF_SCRIPT_PROGRAM})
endif()
add_test(NAME cli_fair_mesh_run
         COMMAND ${CMAKE_COMMAND} ${cli_common} ${script_arg} -DCGAL_DATA=${CGAL_DATA_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/run
                 -P ${cli_dir}/fair_mesh_run.cmake)
foreach(example fair_mesh_example fair_polyhedron_example)
  add_test(NAME cli_${example}_arguments
           COMMAND ${CMAKE_COMMAND} ${cli_common} -DEXAMPLE=$<TARGET_FILE:${example}> -DNAME=${example}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${example} -P ${cli_dir}/examples_arguments.cmake)
endforeach()
set_tests_properties(cli_fair_mesh_help cli_fair_mesh_errors cli_fair_mesh_files cli_fair_mesh_run cli_fair_mesh_example_arguments
                     cli_fair_polyhedron_example_arguments PROPERTIES LABELS "cli")

# Ctrl-C, as a real SIGINT from timeout(1) (coreutils).
find_program(SMF_TIMEOUT_PROGRAM timeout DOC "coreutils timeout(1), to send fair-mesh a SIGINT")
mark_as_advanced(SMF_TIMEOUT_PROGRAM)
if(SMF_TIMEOUT_PROGRAM)
  add_test(NAME cli_fair_mesh_interrupt
           COMMAND ${CMAKE_COMMAND} ${cli_common} -DTIMEOUT=${SMF_TIMEOUT_PROGRAM}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/interrupt -P ${cli_dir}/fair_mesh_interrupt.cmake)
  set_tests_properties(cli_fair_mesh_interrupt PROPERTIES LABELS "cli")
endif()

# Hostile files (make_hostile_files): refused in time, in little memory, with a message each.
add_executable(make_hostile_files make_hostile_files.cpp)
set(memory_arg "")
if(UNIX AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")  # sanitizers reserve terabytes of address space
  set(memory_arg -DMEMORY_KB=500000)
endif()
add_test(NAME cli_fair_mesh_hostile
         COMMAND ${CMAKE_COMMAND} ${cli_common} -DMAKE_HOSTILE_FILES=$<TARGET_FILE:make_hostile_files> ${memory_arg}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/hostile -P ${cli_dir}/fair_mesh_hostile.cmake)
set_tests_properties(cli_fair_mesh_hostile PROPERTIES LABELS "cli")

# Outputs once unreadable or wrong (make_round_trip_files): they read back, with their attributes.
add_executable(make_round_trip_files make_round_trip_files.cpp)
add_test(NAME cli_fair_mesh_round_trip
         COMMAND ${CMAKE_COMMAND} ${cli_common} -DMAKE_ROUND_TRIP_FILES=$<TARGET_FILE:make_round_trip_files>
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/round_trip -P ${cli_dir}/fair_mesh_round_trip.cmake)
set_tests_properties(cli_fair_mesh_round_trip PROPERTIES LABELS "cli")

# Scanner-like files (make_scan_files): attributes kept, messy input repaired, --rigidity.
add_executable(make_scan_files make_scan_files.cpp)
foreach(script attributes repair rigidity)
  add_test(NAME cli_fair_mesh_${script}
           COMMAND ${CMAKE_COMMAND} ${cli_common} -DMAKE_SCAN_FILES=$<TARGET_FILE:make_scan_files>
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${script} -P ${cli_dir}/fair_mesh_${script}.cmake)
  set_tests_properties(cli_fair_mesh_${script} PROPERTIES LABELS "cli")
endforeach()
