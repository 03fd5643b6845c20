# SPDX-License-Identifier: GPL-3.0-or-later
# fair-mesh repairs what CGAL can repair and says so, in the summary and the
# report: quads are triangulated, a non-manifold edge separated; holes that
# touch at a vertex need no repair; --no-repair refuses as before.
#   cmake -DFAIR_MESH=... -DMAKE_SCAN_FILES=... -DWORK_DIR=... -P fair_mesh_repair.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)
smf_generate(${MAKE_SCAN_FILES})

# Runs fair-mesh with a report, which must succeed silently on stderr; sets <prefix>_out and <prefix>_json.
function(fair prefix)
  smf_run(r ${FAIR_MESH} --iterations 5 --report ${prefix}.json ${ARGN})
  smf_expect_equal("fair-mesh ${ARGN}: exit code" "${r_rc}" 0)
  smf_expect_equal("fair-mesh ${ARGN}: stderr" "${r_err}" "")
  file(READ ${WORK_DIR}/${prefix}.json json)
  set(${prefix}_out "${r_out}" PARENT_SCOPE)
  set(${prefix}_json "${json}" PARENT_SCOPE)
endfunction()

# Quads: 144 polygons, each triangulated; the vertices stay.
fair(quads quads.off out_quads.off)
json_get(n "${quads_json}" repairs triangulated_polygons)
smf_expect_equal("quads: report" "${n}" 144)
json_get(n "${quads_json}" input faces)
smf_expect_equal("quads: faces faired" "${n}" 288)
smf_expect_match("quads: summary" "${quads_out}"
                 "Repaired the input with CGAL \\(--no-repair refuses such input\\): 144 polygons of more than 3 sides\
 triangulated\\.")
smf_expect_match("quads: counts" "${quads_out}" "It had 169 vertices and 144 faces; the faired mesh has 169 and 288\\.")
file(STRINGS ${WORK_DIR}/out_quads.off lines)
list(GET lines 1 counts)
smf_expect_equal("quads: output counts" "${counts}" "169 288 0")

# A third face on an edge: separated, which copies the vertices of that edge.
fair(fin nonmanifold.off out_nonmanifold.off)
json_get(n "${fin_json}" repairs non_manifold_edges)
smf_expect_equal("non-manifold edge: report" "${n}" 1)
json_get(n "${fin_json}" repairs duplicated_vertices)
smf_expect_less("non-manifold edge: vertices copied" 0 ${n})
json_get(vertices "${fin_json}" input vertices)
smf_expect_match("non-manifold edge: summary" "${fin_out}" "1 non-manifold edge separated")
smf_expect_match("non-manifold edge: vertex count" "${fin_out}"
                 "It had 169 vertices and 289 faces; the faired mesh has ${vertices} and 289\\.")
file(STRINGS ${WORK_DIR}/out_nonmanifold.off lines)
list(GET lines 1 counts)
smf_expect_equal("non-manifold edge: output counts" "${counts}" "${vertices} 289 0")

# Holes touching at a vertex: a surface CGAL's halfedge structure holds as it is.
fair(pinched pinched.off out_pinched.off)
smf_expect_no_match("pinched: no repair" "${pinched_out}" "Repaired")
json_get(n "${pinched_json}" input vertices)
smf_expect_equal("pinched: vertices" "${n}" 169)
json_get(n "${pinched_json}" repairs duplicated_vertices)
smf_expect_equal("pinched: nothing duplicated" "${n}" 0)

# --no-repair refuses each of them, as fair-mesh did before repairs.
file(REMOVE ${WORK_DIR}/quads.json ${WORK_DIR}/fin.json ${WORK_DIR}/pinched.json)
file(GLOB outputs ${WORK_DIR}/out_*)
file(REMOVE ${outputs})
smf_expect_failure(${FAIR_MESH} fair-mesh 1 "the input quads.off is not a triangle mesh: 144 of its 144 faces"
                   --no-repair quads.off out.off)
smf_expect_failure(${FAIR_MESH} fair-mesh 1 "cannot read nonmanifold.off as a surface: its 289 faces do not form"
                   --no-repair nonmanifold.off out.off)
smf_expect_failure(${FAIR_MESH} fair-mesh 1 "the input textured.obj is not a triangle mesh"
                   --no-repair textured.obj out.obj)
smf_finish()
