# SPDX-License-Identifier: GPL-3.0-or-later
# --rigidity PROPERTY[:invert]: the vertices at the property's maximum (the
# minimum with :invert) stay exactly in place, the others move.
#   cmake -DFAIR_MESH=... -DMAKE_SCAN_FILES=... -DWORK_DIR=... -P fair_mesh_rigidity.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)
smf_generate(${MAKE_SCAN_FILES})

# Fairs scan_ascii.ply with `option`; checks that the vertex lines whose
# confidence matches `rigid` are unchanged and that more than `moved` others moved.
function(check option rigid moved)
  smf_run(r ${FAIR_MESH} --iterations 10 --rigidity ${option} scan_ascii.ply out.ply)
  smf_expect_equal("--rigidity ${option}: exit code" "${r_rc}" 0)
  smf_expect_match("--rigidity ${option}: summary" "${r_out}" "Rigidity: vertex property confidence from ")
  file(STRINGS ${WORK_DIR}/scan_ascii.ply in REGEX "^[-0-9.e]+ [-0-9.e]+ [-0-9.e]+ [0-9]+ [0-9]+ [0-9]+ ")
  file(STRINGS ${WORK_DIR}/out.ply out REGEX "^[-0-9.e]+ [-0-9.e]+ [-0-9.e]+ [0-9]+ [0-9]+ [0-9]+ ")
  list(LENGTH in n)
  smf_expect_equal("--rigidity ${option}: vertices" "${n}" 169)
  math(EXPR last "${n} - 1")
  set(kept 0)
  set(others 0)
  foreach(k RANGE ${last})
    list(GET in ${k} a)
    list(GET out ${k} b)
    if(a MATCHES " ${rigid}$")
      smf_expect_equal("--rigidity ${option}: rigid vertex ${k}" "${b}" "${a}")
      math(EXPR kept "${kept} + 1")
    elseif(NOT a STREQUAL b)
      math(EXPR others "${others} + 1")
    endif()
  endforeach()
  smf_expect_less("--rigidity ${option}: rigid vertices" 0 ${kept})
  smf_expect_match("--rigidity ${option}: count" "${r_out}" "; ${kept} vertices stay in place\\.")
  smf_expect_less("--rigidity ${option}: other vertices moved" ${moved} ${others})
endfunction()
check(confidence 1 60)          # the band i < 3 (39 vertices) at confidence 1
check(confidence:invert 0.25 60)

file(REMOVE ${WORK_DIR}/out.ply)
smf_expect_failure(${FAIR_MESH} fair-mesh 1
                   "--rigidity quality: the vertices of scan_ascii.ply have no scalar property quality"
                   --rigidity quality scan_ascii.ply out.ply)
smf_expect_failure(${FAIR_MESH} fair-mesh 2 "--rigidity needs a .ply INPUT" --rigidity confidence quads.off out.off)
smf_expect_failure(${FAIR_MESH} fair-mesh 2 "--rigidity takes PROPERTY or PROPERTY:invert"
                   --rigidity confidence:inverse scan_ascii.ply out.ply)
smf_finish()
