# SPDX-License-Identifier: GPL-3.0-or-later
# fair-mesh --help lists the usage, every option with its default, the
# formats, the presets and the exit codes; --version states version.h.
#   cmake -DFAIR_MESH=... -DWORK_DIR=... -DVERSION_HEADER=.../version.h -P fair_mesh_help.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)
file(MAKE_DIRECTORY ${WORK_DIR})

foreach(flag --help -h)
  smf_run(help ${FAIR_MESH} ${flag})
  smf_expect_equal("${flag}: exit code" "${help_rc}" 0)
  smf_expect_equal("${flag}: stderr" "${help_err}" "")
  smf_expect_match("${flag}: usage" "${help_out}" "^Usage: fair-mesh \\[OPTIONS\\] \\[INPUT \\[OUTPUT\\]\\]\n")
endforeach()

# Each option that takes a value, and each behaviour switch, states its default.
foreach(option "--iterations N" "--curvature-rate L" "--irregularity-rate LU" "--schedule C:I" "--min-move X"
               "--min-decrease R" "--features auto\\|DEG" "--memory low\\|fast"
               "--preset NAME" "--threads N" "--report FILE.json" "--no-safety" "--constrain-boundary")
  smf_expect_match("--help: ${option} and its default" "${help_out}" "\n  ${option} [^-]*default")
endforeach()
smf_expect_match("--help: --sharp-angle, the older name" "${help_out}" "\n  --sharp-angle DEG +the same as --features DEG")
foreach(option --progress --quiet --help --version)
  smf_expect_match("--help: ${option}" "${help_out}" "\n  ${option} ")
endforeach()
smf_expect_match("--help: formats" "${help_out}" "Formats [^\n]*: off, obj, ply, stl, ts")
# The limits of the readers, and what happens to INPUT, OUTPUT and --report.
smf_expect_match("--help: files read" "${help_out}" "\nFiles: PLY \\(ASCII, binary of either byte order[^\n]*\n")
smf_expect_match("--help: list types" "${help_out}" "lists with any integer count[ \n]type")
smf_expect_match("--help: binary OFF read" "${help_out}" "binary \\[ST\\]\\[N\\]\\[4\\]OFF BINARY\\) are read")
smf_expect_match("--help: what is refused" "${help_out}" "Refused: binary COFF")
smf_expect_match("--help: OUTPUT is never INPUT" "${help_out}" "OUTPUT and --report may be neither INPUT nor each other")
smf_expect_match("--help: no in-place mode" "${help_out}" "exit[ \n]code[ \n]2; there is no in-place mode")
smf_expect_match("--help: presets" "${help_out}" "Presets:\n  paper .*\n  noise .*\n  regularity .*\n  accurate .*\n  cad ")
smf_expect_match("--help: exit codes" "${help_out}"
                 "Exit codes: 0 done, 1 input or output error \\(nothing written\\), 2 bad command line")

file(STRINGS ${VERSION_HEADER} line REGEX "#define CGAL_SURFACE_MESH_FAIRING_VERSION \"")
string(REGEX REPLACE ".*\"(.*)\".*" "\\1" version "${line}")
smf_run(version ${FAIR_MESH} --version)
smf_expect_equal("--version: exit code" "${version_rc}" 0)
smf_expect_match("--version" "${version_out}" "^fair-mesh ${version} \\(Surface_mesh_fairing, CGAL [0-9.]+")

smf_finish()
