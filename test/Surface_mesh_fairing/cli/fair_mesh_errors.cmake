# SPDX-License-Identifier: GPL-3.0-or-later
# fair-mesh refuses every bad command line (exit code 2) and every bad file
# (exit code 1) with one line of its own on stderr, before any work, and
# writes nothing.
#   cmake -DFAIR_MESH=... -DWORK_DIR=... -DDATA_DIR=... -P fair_mesh_errors.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)
smf_make_inputs(${DATA_DIR})

function(usage regex)
  smf_expect_failure(${FAIR_MESH} fair-mesh 2 "${regex}.*see fair-mesh --help" ${ARGN})
endfunction()
function(file_error regex)
  smf_expect_failure(${FAIR_MESH} fair-mesh 1 "${regex}" ${ARGN})
endfunction()

# Numbers: the whole argument, in range.
foreach(bad abc 10x -5 100001 1.5 " 3")
  usage("--iterations must be a whole number from 0 to 100000, not '${bad}'" good.off out.off --iterations ${bad})
endforeach()
foreach(bad 0 1 1.5 -0.1)
  usage("--curvature-rate must lie strictly between 0 and 1, not '${bad}'" good.off out.off --curvature-rate ${bad})
endforeach()
foreach(bad nan inf abc 0.1x)
  usage("--curvature-rate must be a number, not '${bad}'" good.off out.off --curvature-rate ${bad})
endforeach()
usage("--irregularity-rate must lie strictly between 0 and 1" good.off out.off --irregularity-rate 2)
usage("--schedule must run at least one iteration a cycle" good.off out.off --schedule 0:0)
usage("--schedule must be C:I" good.off out.off --schedule 3)
usage("--schedule C must be a whole number" good.off out.off --schedule a:1)
usage("--schedule I must be a whole number" good.off out.off --schedule 1:-1)
usage("--schedule I must be a whole number" good.off out.off --schedule 1:2:3)
usage("--min-move must not be negative" good.off out.off --min-move -1)
usage("--min-move must be a number" good.off out.off --min-move x)
usage("--min-decrease must lie in \\[0, 1\\), not '1'" good.off out.off --min-decrease 1)
usage("--min-decrease must lie in \\[0, 1\\), not '-0.1'" good.off out.off --min-decrease -0.1)
usage("--threads must be a whole number from 1 to" good.off out.off --threads 0)
usage("--threads must be a whole number from 1 to" good.off out.off --threads two)
usage("--memory takes low or fast, not 'high'" good.off out.off --memory high)
foreach(bad 0 180 -3 abc)
  usage("--features must (lie strictly between 0 and 180 degrees|be a number), not '${bad}'" good.off out.off --features ${bad})
  usage("--sharp-angle must (lie strictly between 0 and 180 degrees|be a number), not '${bad}'" good.off out.off --sharp-angle ${bad})
endforeach()
usage("--features must be a number, not 'Auto'" good.off out.off --features Auto)
usage("unknown option '--sharp-prefair'" good.off out.off --sharp-angle 40 --sharp-prefair 3)
usage("unknown preset 'foo' \\(choose from paper, noise, regularity" good.off out.off --preset foo)
# The command line itself.
usage("unknown option '--foo'" good.off out.off --foo)
usage("unknown option '-x'" good.off out.off -x)
usage("--iterations needs a value N" good.off out.off --iterations)
usage("--iterations needs a value N" good.off out.off --iterations=)  # CLI11 reads --name= as --name
usage("--report needs a value FILE.json" good.off out.off --report --quiet)
usage("--quiet takes no value" good.off out.off --quiet=yes)
usage("--iterations is given more than once" good.off out.off --iterations 1 --iterations 2)
usage("too many arguments: 'third.off'" good.off out.off third.off)
file_error("cannot find the input -x.off" -- -x.off)  # after --, file names only
usage("--report ./out.off is the OUTPUT too" good.off out.off --report ./out.off)
# The command line is checked before the files.
usage("--iterations must be a whole number" missing.off out.off --iterations abc)

# Inputs, one message each.
file_error("cannot find the input missing.off" missing.off out.off)
file_error("the input dir.off is not a regular file" dir.off out.off)
file_error("unknown mesh format '.xyz' of points.xyz \\(known: off, obj, ply, stl, ts" points.xyz out.off)
file_error("cannot read malformed.off: line 2: the header declares 3 vertices and 1 faces, more than the 2 lines"
           malformed.off out.off)
# By default these two are repaired (fair_mesh_repair.cmake); --no-repair refuses them.
file_error("cannot read nonmanifold.off as a surface: its 3 faces do not form a manifold" --no-repair nonmanifold.off
           out.off)
file_error("the input quad.off is not a triangle mesh: 1 of its 1 faces have more than 3 sides" --no-repair quad.off
           out.off)
file_error("the input empty.off has no face" empty.off out.off)
file_error("cannot read nan.stl: vertex 3 has a coordinate that is not a finite number" nan.stl out.off)
# An existing output stays as it was when the input is refused.
file_error("cannot read nan.stl" nan.stl existing.off)
# Outputs, checked before the input is read (malformed.off would fail later).
file_error("the output directory nodir of nodir/out.off does not exist" malformed.off nodir/out.off)
file_error("the output directory good.off of good.off/out.off is not a directory" good.off good.off/out.off)
file_error("the output dir.off is a directory" good.off dir.off)
file_error("unknown mesh format '.xyz' of out.xyz" good.off out.xyz)
file_error("unknown mesh format 'out' of out" good.off out)
file_error("the output directory nodir of nodir/report.json does not exist" malformed.off out.off --report nodir/report.json)
file_error("the output dir.off is a directory" good.off out.off --report dir.off)

smf_finish()
