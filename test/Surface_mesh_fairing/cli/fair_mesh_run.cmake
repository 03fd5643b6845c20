# SPDX-License-Identifier: GPL-3.0-or-later
# fair-mesh on a generated noisy patch and on CGAL's data: the summary and
# the JSON report agree, the output reads back as the faired mesh, the
# options reach the fairing, and the progress shows.
#   cmake -DFAIR_MESH=... -DWORK_DIR=... -DCGAL_DATA=... [-DSCRIPT=/usr/bin/script] -P fair_mesh_run.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(n 30)
# Noise of up to 3 edge lengths: moves are shortened and undone.
smf_write_noisy_patch(${WORK_DIR}/patch.off ${n} 3000)
math(EXPR patch_vertices "(${n} + 1) * (${n} + 1)")
math(EXPR patch_faces "2 * ${n} * ${n}")

# Runs fair-mesh, which must succeed silently on stderr, with a report;
# sets <prefix>_out and <prefix>_json.
function(fair prefix report)
  smf_run(r ${FAIR_MESH} --report ${report} ${ARGN})
  smf_expect_equal("fair-mesh ${ARGN}: exit code" "${r_rc}" 0)
  smf_expect_equal("fair-mesh ${ARGN}: stderr" "${r_err}" "")
  file(READ ${WORK_DIR}/${report} json)
  set(${prefix}_out "${r_out}" PARENT_SCOPE)
  set(${prefix}_json "${json}" PARENT_SCOPE)
endfunction()

# The summary's number captured by the first group of `regex`.
function(summary_number var summary regex)
  if("${summary}" MATCHES "${regex}")
    set(${var} "${CMAKE_MATCH_1}" PARENT_SCOPE)
  else()
    smf_fail("summary: no '${regex}' in '${summary}'")
    set(${var} "" PARENT_SCOPE)
  endif()
endfunction()

# --- A run: the summary, the report and the mesh agree ----------------------
fair(run run.json --preset noise --schedule 2:1 --iterations 12 patch.off faired.off)
smf_listing(files ${WORK_DIR})
smf_expect_equal("files after the run (no temporary left)" "${files}" "faired.off;patch.off;run.json")

json_get(vertices "${run_json}" input vertices)
json_get(faces "${run_json}" input faces)
json_get(loops "${run_json}" input boundary_loops)
smf_expect_equal("report: input vertices" "${vertices}" "${patch_vertices}")
smf_expect_equal("report: input faces" "${faces}" "${patch_faces}")
smf_expect_equal("report: boundary loops of a patch" "${loops}" 1)
smf_expect_match("summary: input size" "${run_out}"
                 "Read patch.off in [^:]*: ${vertices} vertices, ${faces} faces, ${loops} boundary loops?,")

json_get(iterations "${run_json}" statistics number_of_iterations)
string(JSON records LENGTH "${run_json}" iterations)
smf_expect_equal("report: one record per iteration" "${records}" "${iterations}")
summary_number(ran "${run_out}" "Ran ([0-9]+) iterations? in")
smf_expect_equal("summary: iterations" "${ran}" "${iterations}")
json_get(stop "${run_json}" stop_reason)
smf_expect_equal("report: stop reason" "${stop}" "maximum_number_of_iterations")
smf_expect_equal("report: iterations run" "${iterations}" 12)
smf_expect_match("summary: stop reason" "${run_out}" "stopped because it reached the iteration limit \\(12\\)")
smf_expect_no_match("summary: no paper jargon" "${run_out}" "theta|admissible|lambda")

# Each counter of the summary is the report's, and some run makes it non-zero.
function(check_counters summary json)
  foreach(counter IN ITEMS "no_admissible_root_moves:([0-9]+) because the target curvature was out of reach"
                           "degenerate_moves:([0-9]+) because their neighbourhood was degenerate"
                           "shortened_moves:([0-9]+) shortened" "reverted_moves:([0-9]+) undone"
                           "moving_inner_vertices:([0-9]+) inside the surface"
                           "moving_curve_vertices:([0-9]+) on [0-9]+ curves? "
                           "curves:([0-9]+) curves? \\(boundaries"
                           "corners:([0-9]+) fixed corners?")
    string(REGEX REPLACE ":.*" "" name "${counter}")
    string(REGEX REPLACE "^[^:]*:" "" regex "${counter}")
    summary_number(said "${summary}" "${regex}")
    json_get(value "${json}" statistics number_of_${name})
    smf_expect_equal("summary and report: ${name}" "${said}" "${value}")
    if(value GREATER 0)
      set_property(GLOBAL APPEND PROPERTY nonzero_counters ${name})
    endif()
  endforeach()
endfunction()
check_counters("${run_out}" "${run_json}")
json_get(boundary "${run_json}" statistics number_of_moving_curve_vertices)
smf_expect_less("report: the boundary moves" 0 "${boundary}")

# The schedule 2:1: curvature, curvature, irregularity, and again.
math(EXPR last "${records} - 1")
foreach(k RANGE ${last})
  json_get(criterion "${run_json}" iterations ${k} criterion)
  json_get(number "${run_json}" iterations ${k} iteration)
  math(EXPR expected_number "${k} + 1")
  math(EXPR phase "${k} % 3")
  set(expected curvature)
  if(phase EQUAL 2)
    set(expected irregularity)
  endif()
  smf_expect_equal("report: criterion of iteration ${number}" "${criterion}" "${expected}")
  smf_expect_equal("report: numbering" "${number}" "${expected_number}")
  json_get(seconds "${run_json}" iterations ${k} seconds)
  smf_expect_less("report: time of iteration ${number}" -1e-300 "${seconds}")
endforeach()

# The fairing lowers both criteria of a noisy patch; the first iteration
# starts from the measure of the input.
json_get(H0 "${run_json}" criteria_at_start H_avg)
json_get(H1 "${run_json}" criteria_at_end H_avg)
json_get(U0 "${run_json}" criteria_at_start U_avg)
json_get(U1 "${run_json}" criteria_at_end U_avg)
json_get(H_first "${run_json}" iterations 0 H_avg)
smf_expect_less("report: H_avg decreases" "${H1}" "${H0}")
smf_expect_less("report: U_avg decreases" "${U1}" "${U0}")
smf_expect_equal("report: iteration 1 starts at the input's H_avg" "${H_first}" "${H0}")
json_get(mean "${run_json}" displacement mean)
json_get(max "${run_json}" displacement max)
smf_expect_less("report: vertices moved" 0 "${mean}")
smf_expect_less("report: mean move below the largest" "${mean}" "${max}")
json_get(fair_time "${run_json}" timings fair)
json_get(total_time "${run_json}" timings total)
smf_expect_less("report: the fairing is part of the total time" "${fair_time}" "${total_time}")
json_get(no_detect_time "${run_json}" timings detect)
smf_expect_same_number("report: no detection without --features" "${no_detect_time}" 0)

# --- A scan of CGAL's data set, whose targets are at times out of reach ------
fair(scan scan.json --preset noise --iterations 6 ${CGAL_DATA}/meshes/mannequin-devil.off scan.off)
check_counters("${scan_out}" "${scan_json}")
get_property(nonzero GLOBAL PROPERTY nonzero_counters)
foreach(name no_admissible_root_moves degenerate_moves shortened_moves reverted_moves)
  if(NOT name IN_LIST nonzero)
    smf_fail("no run makes ${name} non-zero: the summary's number is not tested")
  endif()
endforeach()

# --- Without INPUT: CGAL's bunny00, written to the working directory ----------
smf_run(default ${FAIR_MESH} --iterations 1 --quiet)
smf_expect_equal("default input: exit code" "${default_rc}" 0)
if(NOT EXISTS ${WORK_DIR}/faired_bunny00.off)
  smf_fail("default input: no faired_bunny00.off in the working directory")
endif()

# --- The output reads back as the faired mesh -------------------------------
fair(back back.json --iterations 0 faired.off again.off)
json_get(back_vertices "${back_json}" input vertices)
json_get(back_faces "${back_json}" input faces)
json_get(back_H "${back_json}" criteria_at_start H_avg)
json_get(back_U "${back_json}" criteria_at_start U_avg)
json_get(back_iterations "${back_json}" statistics number_of_iterations)
smf_expect_equal("read back: vertices" "${back_vertices}" "${vertices}")
smf_expect_equal("read back: faces" "${back_faces}" "${faces}")
smf_expect_equal("read back: H_avg of the written mesh" "${back_H}" "${H1}")
smf_expect_equal("read back: U_avg of the written mesh" "${back_U}" "${U1}")
smf_expect_equal("read back: --iterations 0" "${back_iterations}" 0)

# --- A file name that JSON must escape ---------------------------------------------
set(odd "odd \"name\"\\.off")
file(COPY_FILE ${WORK_DIR}/patch.off "${WORK_DIR}/${odd}")
fair(odd odd.json --iterations 1 --quiet "${odd}" odd.off)
json_get(odd_file "${odd_json}" input file)
smf_expect_equal("report: escaped file name" "${odd_file}" "${odd}")

# --- Every format round-trips --------------------------------------------------
foreach(ext obj ply stl ts)
  fair(format format.json --iterations 1 --quiet patch.off faired.${ext})
  fair(format format.json --iterations 0 --quiet faired.${ext} back.off)
  json_get(format_vertices "${format_json}" input vertices)
  smf_expect_equal("${ext}: vertices read back" "${format_vertices}" "${vertices}")
endforeach()

# --- Threads give the same mesh (with TBB) ------------------------------------
smf_run(version ${FAIR_MESH} --version)
if(version_out MATCHES "TBB")
  fair(one one.json --threads 1 --quiet patch.off one.off)
  fair(two two.json --threads 2 --quiet patch.off two.off)
  file(SHA1 ${WORK_DIR}/one.off one_hash)
  file(SHA1 ${WORK_DIR}/two.off two_hash)
  smf_expect_equal("1 and 2 threads" "${one_hash}" "${two_hash}")
  json_get(threads "${two_json}" parameters threads)
  smf_expect_equal("report: threads" "${threads}" 2)
  smf_expect_equal("--quiet: no summary" "${two_out}" "")
  json_get(preset "${two_json}" parameters preset)
  smf_expect_equal("report: default preset" "${preset}" paper)
endif()

# --- --memory: the estimates stored (fast) or computed again (low) give the same mesh
fair(fast fast.json --memory fast --iterations 6 patch.off fast.off)
fair(low low.json --iterations 6 patch.off low.off)
file(SHA1 ${WORK_DIR}/fast.off fast_hash)
file(SHA1 ${WORK_DIR}/low.off low_hash)
smf_expect_equal("--memory fast and low: the same mesh" "${fast_hash}" "${low_hash}")
json_get(fast_memory "${fast_json}" parameters memory)
json_get(low_memory "${low_json}" parameters memory)
smf_expect_equal("report: --memory fast" "${fast_memory}" fast)
smf_expect_equal("report: memory low by default" "${low_memory}" low)

# --- A preset, and options that override it ------------------------------------
smf_run(help ${FAIR_MESH} --help)
summary_number(noise_rate "${help_out}" "noise +lambda [^,]+, lambda_u ([^,]+),")
fair(preset preset.json --preset noise --curvature-rate 0.2 --iterations 2 patch.off preset.off)
json_get(preset "${preset_json}" parameters preset)
json_get(rate "${preset_json}" parameters curvature_rate)
json_get(irregularity "${preset_json}" parameters irregularity_rate)
smf_expect_equal("--preset noise" "${preset}" noise)
smf_expect_same_number("--curvature-rate overrides the preset" "${rate}" 0.2)
smf_expect_same_number("the preset's irregularity rate, as --help states it" "${irregularity}" "${noise_rate}")
# presets::accurate() carries its model and its iteration count through the tool.
fair(accurate accurate.json --preset accurate patch.off accurate.off)
json_get(preset "${accurate_json}" parameters preset)
json_get(iterations "${accurate_json}" parameters iterations)
json_get(rate "${accurate_json}" parameters curvature_rate)
smf_expect_equal("--preset accurate" "${preset}" accurate)
smf_expect_equal("--preset accurate: its 40 iterations" "${iterations}" 40)
smf_expect_same_number("--preset accurate: lambda" "${rate}" 0.5)
file(SHA256 ${WORK_DIR}/accurate.off accurate_hash)
fair(accurate_paper accurate_paper.json --preset paper --curvature-rate 0.5 --irregularity-rate 0.1 --iterations 40
     patch.off accurate_paper.off)
file(SHA256 ${WORK_DIR}/accurate_paper.off accurate_paper_hash)
if(accurate_hash STREQUAL accurate_paper_hash)
  smf_fail("--preset accurate: same mesh as the paper's curvature model at its rates")
endif()

# --- Stopping on a small move, and the options of the moves ------------------------
fair(stop stop.json --min-move 1e6 patch.off stop.off)
json_get(stop "${stop_json}" stop_reason)
json_get(stop_iterations "${stop_json}" statistics number_of_iterations)
smf_expect_equal("--min-move: stop reason" "${stop}" "minimal_average_move")
smf_expect_equal("--min-move: one cycle of the schedule" "${stop_iterations}" 2)
smf_expect_match("--min-move: summary" "${stop_out}" "stopped because the vertices moved less than [^ ]+ \\(1e\\+06 mean edge lengths\\) on average over the last cycle")

# --min-decrease: a long run stops once its moves have settled; 0 runs them all.
fair(settle settle.json --iterations 2000 patch.off settle.off)
json_get(settle_reason "${settle_json}" stop_reason)
json_get(settle_iterations "${settle_json}" statistics number_of_iterations)
smf_expect_equal("default: a long run converges" "${settle_reason}" "converged")
smf_expect_less("default: it stops early" "${settle_iterations}" 2000)
smf_expect_match("converged: summary" "${settle_out}" "stopped because the moves had settled")
fair(all all.json --iterations 60 --min-decrease 0 patch.off all.off)
json_get(all_iterations "${all_json}" statistics number_of_iterations)
smf_expect_equal("--min-decrease 0: every iteration" "${all_iterations}" 60)

fair(fixed fixed.json --constrain-boundary --iterations 2 patch.off fixed.off)
json_get(boundary "${fixed_json}" statistics number_of_moving_curve_vertices)
json_get(constrained "${fixed_json}" parameters constrain_boundary)
smf_expect_equal("--constrain-boundary: no boundary vertex moves" "${boundary}" 0)
smf_expect_equal("--constrain-boundary: report" "${constrained}" ON)
smf_expect_match("--constrain-boundary: summary" "${fixed_out}" "boundary kept in place")

# --features auto: CGAL's fandisk, its feature curves detected, faired as curves.
fair(sharp sharp.json --features auto --iterations 4 ${CGAL_DATA}/meshes/fandisk.off sharp.off)
json_get(sharp_edges "${sharp_json}" input sharp_edges)
json_get(curves "${sharp_json}" statistics number_of_curves)
json_get(curve_vertices "${sharp_json}" statistics number_of_moving_curve_vertices)
json_get(angle "${sharp_json}" parameters feature_angle)
smf_expect_less("--features auto: edges found" 100 "${sharp_edges}")
smf_expect_less("--features auto: feature curves" 10 "${curves}")
smf_expect_less("--features auto: vertices on them" 100 "${curve_vertices}")
smf_expect_same_number("--features auto: the default angle" "${angle}" 60)
smf_expect_match("--features auto: summary" "${sharp_out}"
                 "Features: ${sharp_edges} edges on feature curves detected at 60 degrees in ")
json_get(detect_time "${sharp_json}" timings detect)
json_get(sharp_total "${sharp_json}" timings total)
smf_expect_less("--features auto: the detection takes time" 0 "${detect_time}")
smf_expect_less("--features auto: the detection is part of the total time" "${detect_time}" "${sharp_total}")
# --features DEG sets the angle; --sharp-angle DEG is the same.
fair(sharp40 sharp40.json --features 40 --iterations 4 ${CGAL_DATA}/meshes/fandisk.off sharp40.off)
json_get(angle40 "${sharp40_json}" parameters feature_angle)
json_get(sharp_edges40 "${sharp40_json}" input sharp_edges)
smf_expect_same_number("--features 40: its angle" "${angle40}" 40)
fair(alias alias.json --sharp-angle 40 --iterations 4 ${CGAL_DATA}/meshes/fandisk.off alias.off)
json_get(alias_edges "${alias_json}" input sharp_edges)
smf_expect_equal("--sharp-angle 40 is --features 40" "${alias_edges}" "${sharp_edges40}")
fair(unsharp unsharp.json --iterations 4 ${CGAL_DATA}/meshes/fandisk.off unsharp.off)
json_get(no_curves "${unsharp_json}" statistics number_of_curves)
smf_expect_equal("no --features: no feature curve" "${no_curves}" 0)
# --preset cad keeps the features by the normal guidance, with no curve and its own iteration count.
fair(cad cad.json --preset cad ${CGAL_DATA}/meshes/fandisk.off cad.off)
json_get(cad_angle "${cad_json}" parameters feature_angle)
json_get(cad_iterations "${cad_json}" parameters iterations)
json_get(cad_guidance "${cad_json}" parameters normal_guidance)
json_get(cad_curves "${cad_json}" statistics number_of_curves)
json_get(cad_field "${cad_json}" statistics number_of_normal_field_iterations)
smf_expect_same_number("--preset cad: no features" "${cad_angle}" 0)
smf_expect_equal("--preset cad: at most 200 iterations" "${cad_iterations}" 200)
smf_expect_equal("--preset cad: normal guidance" "${cad_guidance}" ON)
smf_expect_equal("--preset cad: no feature curve" "${cad_curves}" 0)
smf_expect_less("--preset cad: the field filtered" 0 "${cad_field}")
smf_expect_match("--preset cad: summary" "${cad_out}" "normal guidance on")
fair(cad_none cad_none.json --preset cad --features 170 --iterations 2 ${CGAL_DATA}/meshes/fandisk.off cad_none.off)
json_get(cad_none_angle "${cad_none_json}" parameters feature_angle)
json_get(cad_none_guidance "${cad_none_json}" parameters normal_guidance)
smf_expect_same_number("--preset cad --features 170: the given angle" "${cad_none_angle}" 170)
smf_expect_equal("--preset cad --features: no normal guidance beside the curves" "${cad_none_guidance}" OFF)

fair(unsafe unsafe.json --no-safety --iterations 2 patch.off unsafe.off)
json_get(safety "${unsafe_json}" parameters safety)
smf_expect_equal("--no-safety: report" "${safety}" OFF)
smf_expect_match("--no-safety: summary" "${unsafe_out}" "fold safety off.*0 shortened, 0 undone")

# --- Progress --------------------------------------------------------------------
smf_run(progress ${FAIR_MESH} --progress --quiet --iterations 20 patch.off progress.off)
smf_expect_equal("--progress: exit code" "${progress_rc}" 0)
smf_expect_match("--progress: a line per 5 %" "${progress_err}"
                 "fair-mesh: 5 %, 1/20 iterations.*left\nfair-mesh: 10 %, 2/20.*fair-mesh: 100 %, 20/20")
smf_expect_match("--progress: the end" "${progress_err}" "fairing done, 20 iterations in [^\n]*\nfair-mesh: writing progress.off\n$")
if(SCRIPT)
  # On a terminal, a bar redrawn in place.
  smf_run(tty ${SCRIPT} -qec "${FAIR_MESH} --progress --quiet --iterations 20 patch.off tty.off" /dev/null)
  smf_expect_equal("--progress on a terminal: exit code" "${tty_rc}" 0)
  smf_expect_match("--progress on a terminal: bar" "${tty_out}" "\r\\[###.*\\] +100 %  20/20 iterations")
endif()

smf_finish()
