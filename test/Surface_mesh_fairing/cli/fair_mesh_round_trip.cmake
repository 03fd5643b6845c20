# SPDX-License-Identifier: GPL-3.0-or-later
# fair-mesh on the files of make_round_trip_files: what it writes, it reads
# back (strictly, and without repairs), and the attributes are where they
# belong: records whole after a repair whatever the line ends, index types
# widened when the repair outgrows them, integer positions clamped to their
# type, integer normals over their type's range, texture references, edges
# and polylines through the repair's merge, the bytes after the last element,
# the OFF keyword, a byte order mark; and the displacement at 1e300 and 1e-300.
#   cmake -DFAIR_MESH=... -DMAKE_ROUND_TRIP_FILES=... -DWORK_DIR=... -P fair_mesh_round_trip.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)
smf_generate(${MAKE_ROUND_TRIP_FILES})
set(SMF_RUN_TIMEOUT 60)

# Fairs `input` into out_<input> (more arguments go to fair-mesh), which must
# succeed silently on stderr; sets <prefix>_out and <prefix>_json.
function(fair prefix input)
  smf_run(r ${FAIR_MESH} --report ${prefix}.json ${ARGN} ${input} out_${input})
  smf_expect_equal("fair-mesh ${input} ${ARGN}: exit code" "${r_rc}" 0)
  smf_expect_equal("fair-mesh ${input} ${ARGN}: stderr" "${r_err}" "")
  set(json "{}")
  if(EXISTS ${WORK_DIR}/${prefix}.json)
    file(READ ${WORK_DIR}/${prefix}.json json)
  endif()
  if(NOT EXISTS ${WORK_DIR}/out_${input})  # the checks that follow fail, and go on
    file(WRITE ${WORK_DIR}/out_${input} "")
  endif()
  set(${prefix}_out "${r_out}" PARENT_SCOPE)
  set(${prefix}_json "${json}" PARENT_SCOPE)
endfunction()

# fair-mesh reads `file` back as the mesh it is, without repairs.
function(reads_back file)
  get_filename_component(ext ${file} EXT)
  smf_run(r ${FAIR_MESH} --quiet --no-repair --iterations 0 ${file} back${ext})
  smf_expect_equal("${file} reads back: exit code" "${r_rc}" 0)
  smf_expect_equal("${file} reads back: stderr" "${r_err}" "")
endfunction()

# The lines of `file` (file(STRINGS) drops empty ones), each with its line end.
function(lines_of var file)
  file(READ ${WORK_DIR}/${file} text)
  string(REPLACE ";" "\\;" text "${text}")
  string(REGEX REPLACE "\n" "\n;" text "${text}")
  set(${var} "${text}" PARENT_SCOPE)
endfunction()

# --- ASCII records after a repair: whole, one per line --------------------------
# Quads triangulated, the last without a line end, or every line with CRLF;
# fins separated (copied vertices) with the vertices last and no final line end.
foreach(input quads_noeol.ply quads_crlf.ply vertices_last.ply)
  fair(run ${input} --iterations 3)
  reads_back(out_${input})
  json_get(vertices "${run_json}" input vertices)
  json_get(faces "${run_json}" input faces)
  lines_of(lines out_${input})
  list(FIND lines "end_header\n" header_end)
  if(input STREQUAL "quads_crlf.ply")
    list(FIND lines "end_header\r\n" header_end)
  endif()
  list(FILTER lines INCLUDE REGEX "^[^a-z]")
  list(LENGTH lines records)
  math(EXPR expected "${vertices} + ${faces}")
  smf_expect_equal("${input}: one line per record" "${records}" "${expected}")
  foreach(line IN LISTS lines)
    smf_expect_no_match("${input}: no empty record" "${line}" "^\r?\n$")
  endforeach()
endforeach()

# --- Index types a repair outgrows are widened, and the summary says so --------
foreach(input fins_uchar.ply fins_char.ply)
  fair(run ${input} --iterations 3)
  reads_back(out_${input})
  file(STRINGS ${WORK_DIR}/out_${input} list REGEX "^property list .* vertex_indices$")
  smf_expect_equal("${input}: widened index type" "${list}" "property list uchar int vertex_indices")
  smf_expect_match("${input}: summary" "${run_out}" "changed the type of the face vertex_indices from u?char to int")
endforeach()

# --- Integer positions: rounded, clamped to their type, and said ------------------
fair(run square_uchar.ply --iterations 20)
reads_back(out_square_uchar.ply)
file(STRINGS ${WORK_DIR}/out_square_uchar.ply vertices REGEX "^[-0-9]+ [-0-9]+ [-0-9]+$")
list(LENGTH vertices n)
smf_expect_equal("square_uchar: vertices" "${n}" 121)
foreach(v IN LISTS vertices)
  smf_expect_match("square_uchar: coordinates in 0..255" "${v}"
                   "^(25[0-5]|2[0-4][0-9]|1?[0-9]?[0-9]) (25[0-5]|2[0-4][0-9]|1?[0-9]?[0-9]) (25[0-5]|2[0-4][0-9]|1?[0-9]?[0-9])$")
endforeach()
smf_expect_match("square_uchar: summary" "${run_out}" "changed [0-9]+ value\\(s\\) clamped to the range of their type")

# --- Integer normals: over their type's range (up is 0 0 127 in char) ------------
fair(run normals_char.ply --iterations 5)
reads_back(out_normals_char.ply)
file(STRINGS ${WORK_DIR}/out_normals_char.ply vertices REGEX "^[-0-9.e]+ [-0-9.e]+ [-0-9.e]+ [-0-9]+ [-0-9]+ [-0-9]+$")
list(LENGTH vertices n)
smf_expect_equal("normals_char: vertices" "${n}" 49)
foreach(v IN LISTS vertices)
  smf_expect_match("normals_char: a normal close to up" "${v}" " -?[0-9]?[0-9] -?[0-9]?[0-9] 1[0-2][0-9]$")
endforeach()

# --- A soup through the repair's merge: texture references, l and p lines ----------
fair(run soup.obj --iterations 0)
reads_back(out_soup.obj)
smf_expect_match("soup.obj: merged" "${run_out}" "38 duplicate points merged")
file(STRINGS ${WORK_DIR}/out_soup.obj faces REGEX "^f ")
list(LENGTH faces n)
smf_expect_equal("soup.obj: faces" "${n}" 18)
foreach(f IN LISTS faces)
  smf_expect_match("soup.obj: every corner keeps its texture reference" "${f}" "^f [0-9]+/[0-9]+ [0-9]+/[0-9]+ [0-9]+/[0-9]+$")
endforeach()
# The positions of the vertices of `file` that the `keyword` line refers to.
function(line_points var file keyword)
  file(STRINGS ${WORK_DIR}/${file} v REGEX "^v ")
  file(STRINGS ${WORK_DIR}/${file} line REGEX "^${keyword} ")
  string(REGEX MATCHALL "[0-9]+" numbers "${line}")
  set(points "")
  foreach(k IN LISTS numbers)
    math(EXPR k "${k} - 1")
    list(GET v ${k} p)
    string(REGEX REPLACE "^v ([^ ]+ [^ ]+) .*" "\\1" p "${p}")  # x y, which are whole numbers
    list(APPEND points "${p}")
  endforeach()
  set(${var} "${points}" PARENT_SCOPE)
endfunction()
foreach(keyword l p)
  line_points(before soup.obj ${keyword})
  line_points(after out_soup.obj ${keyword})
  smf_expect_equal("soup.obj: the ${keyword} line on the same points" "${after}" "${before}")
endforeach()

# An edge element through the same merge.
fair(run soup_edges.ply --iterations 0)
reads_back(out_soup_edges.ply)
# The points (x y) of the edges of the PLY `file`, whose vertex records are
# lines "x y z" and whose edges are its last two lines.
function(edge_points var file)
  file(STRINGS ${WORK_DIR}/${file} v REGEX "^[0-9]+ [0-9]+ [-0-9.e]+$")
  file(STRINGS ${WORK_DIR}/${file} edges REGEX "^[0-9]+ [0-9]+ [0-9]+$")
  set(points "")
  foreach(e IN LISTS edges)
    string(REGEX MATCHALL "[0-9]+" ends "${e}")
    list(GET ends 2 red)
    foreach(k 0 1)
      list(GET ends ${k} i)
      list(GET v ${i} p)
      string(REGEX REPLACE "^([0-9]+ [0-9]+) .*" "\\1" p "${p}")
      list(APPEND points "${p}")
    endforeach()
    list(APPEND points "red ${red}")
  endforeach()
  set(${var} "${points}" PARENT_SCOPE)
endfunction()
edge_points(before soup_edges.ply)
edge_points(after out_soup_edges.ply)
smf_expect_equal("soup_edges.ply: the edges on the same points, with their colour" "${after}" "${before}")

# --- The bytes after the last element: kept, and said -------------------------------
fair(run trailing.ply --iterations 2)
file(READ ${WORK_DIR}/out_trailing.ply text)
smf_expect_match("trailing.ply: kept" "${text}" "\nbytes after the last element\n$")
smf_expect_match("trailing.ply: summary" "${run_out}" "kept ASCII encoding and 29 bytes after the last element")

# --- The OFF keyword on the counts' line stays after a repair ----------------------
fair(run keyword_counts.off --iterations 2)
file(STRINGS ${WORK_DIR}/out_keyword_counts.off first LIMIT_COUNT 1)
smf_expect_equal("keyword_counts.off: first line" "${first}" "OFF 25 32 0")
reads_back(out_keyword_counts.off)

# --- A byte order mark before the first OBJ vertex: read, and written back --------
fair(run bom.obj --iterations 2)
json_get(vertices "${run_json}" input vertices)
smf_expect_equal("bom.obj: vertices" "${vertices}" 25)
file(READ ${WORK_DIR}/out_bom.obj head LIMIT 5 HEX)
smf_expect_equal("bom.obj: the mark written back" "${head}" "efbbbf7620")

# --- An element of no properties and a count of 2^64 - 1: no loop over it ------------
fair(run empty_element.ply --iterations 2)
file(STRINGS ${WORK_DIR}/out_empty_element.ply junk REGEX "^element junk")
smf_expect_equal("empty_element.ply: kept" "${junk}" "element junk 18446744073709551615")
reads_back(out_empty_element.ply)

# --- Homogeneous coordinates: read as x/w, written with w = 1 --------------------------
fair(run homogeneous.off --iterations 0)
file(STRINGS ${WORK_DIR}/out_homogeneous.off second REGEX "^1 0 ")
smf_expect_match("homogeneous.off: x/w and w = 1" "${second}" "^1 0 [-0-9.e]+ 1$")

# --- A header's own line ends --------------------------------------------------------
fair(run header_line_ends.ply --iterations 2)
file(READ ${WORK_DIR}/header_line_ends.ply in LIMIT 60 HEX)
file(READ ${WORK_DIR}/out_header_line_ends.ply out LIMIT 60 HEX)
smf_expect_equal("header_line_ends.ply: the header's first lines as they came" "${out}" "${in}")
reads_back(out_header_line_ends.ply)

# --- A face's values after a repair, as they came; a polygon on one place twice -----
fair(run coloured_fin.off --iterations 0)
reads_back(out_coloured_fin.off)
file(STRINGS ${WORK_DIR}/out_coloured_fin.off faces REGEX "^3 ")
foreach(colour "255 0 0" "0 255 0" "0 0 255")
  set(found "")
  foreach(f IN LISTS faces)
    if(f MATCHES "^3 [0-9]+ [0-9]+ [0-9]+ ${colour}$")
      set(found "${f}")
    endif()
  endforeach()
  smf_expect(".off: the face of colour ${colour}" "${found}" MATCHES "${colour}$")
endforeach()
# Its corners 1 and 5 coincide: the soup's repair merges them (CGAL's
# triangulation of it is undefined behaviour), which leaves a quad.
fair(run pinched_pentagon.obj --iterations 0)
reads_back(out_pinched_pentagon.obj)
smf_expect_match("pinched_pentagon.obj: repaired" "${run_out}" "1 duplicate point merged")

# --- The displacement at the ends of the doubles -------------------------------------
foreach(input huge.off tiny.off)
  fair(run ${input} --iterations 5)
  json_get(mean "${run_json}" displacement mean_in_edge_lengths)
  json_get(max "${run_json}" displacement max_in_edge_lengths)
  smf_expect_less("${input}: the mean move, in edge lengths" 0.01 "${mean}")
  smf_expect_less("${input}: at most an edge length" "${max}" 1)
  smf_expect_no_match("${input}: summary" "${run_out}" "moved from the input by (inf|0 )")
endforeach()

# --- Every PLY type and list, through a triangulation: bit for bit -------------------
foreach(format ascii binary_little_endian binary_big_endian)
  set(input all_types_${format}.ply)
  fair(run ${input} --iterations 0)
  reads_back(out_${input})
  file(READ ${WORK_DIR}/${input} in HEX)
  file(READ ${WORK_DIR}/out_${input} out HEX)
  string(HEX "element face 9\n" nine)
  string(HEX "element face 18\n" eighteen)
  string(REPLACE "${nine}" "${eighteen}" expected_header "${in}")
  string(HEX "end_header\n" end_header)
  string(FIND "${in}" "${end_header}" end)
  math(EXPR end "${end} + 22")
  math(EXPR out_end "${end} + 2")
  string(SUBSTRING "${expected_header}" 0 ${out_end} expected_header)
  string(SUBSTRING "${out}" 0 ${out_end} out_header)
  smf_expect_equal("${input}: the header, but the face count" "${out_header}" "${expected_header}")
  # The vertices (--iterations 0) and the material element, bit for bit; each
  # face record whole but for its indices, a quad's for each of its triangles.
  if(format STREQUAL "ascii")
    file(STRINGS ${WORK_DIR}/${input} in_lines)
    file(STRINGS ${WORK_DIR}/out_${input} out_lines)
    list(FIND in_lines end_header first)
    math(EXPR first "${first} + 1")
    list(SUBLIST in_lines ${first} 16 in_vertices)
    list(SUBLIST out_lines ${first} 16 out_vertices)
    smf_expect_equal("${input}: vertices" "${out_vertices}" "${in_vertices}")
    math(EXPR in_material "${first} + 16 + 9")
    math(EXPR out_material "${first} + 16 + 18")
    list(SUBLIST in_lines ${in_material} 2 in_m)
    list(SUBLIST out_lines ${out_material} 2 out_m)
    smf_expect_equal("${input}: material" "${out_m}" "${in_m}")
    math(EXPR face "${first} + 16")
    list(SUBLIST in_lines ${face} 9 in_faces)
    list(SUBLIST out_lines ${face} 18 out_faces)
    list(TRANSFORM in_faces REPLACE "^4 [0-9]+ [0-9]+ [0-9]+ [0-9]+ " "")
    list(TRANSFORM out_faces REPLACE "^3 [0-9]+ [0-9]+ [0-9]+ " "")
  else()
    string(SUBSTRING "${in}" ${end} -1 in_body)
    string(SUBSTRING "${out}" ${out_end} -1 out_body)
    string(LENGTH "${in_body}" in_length)
    string(LENGTH "${out_body}" out_length)
    # Faces: ushort count, 4 or 3 uint indices, uchar 8 floats, int: 110 or 102
    # hex digits; materials: uchar, uchar 2 chars: 8.
    math(EXPR vertices "${in_length} - 9 * 110 - 2 * 8")
    string(SUBSTRING "${in_body}" 0 ${vertices} in_v)
    string(SUBSTRING "${out_body}" 0 ${vertices} out_v)
    smf_expect_equal("${input}: vertices" "${out_v}" "${in_v}")
    math(EXPR in_m "${in_length} - 16")
    math(EXPR out_m "${out_length} - 16")
    string(SUBSTRING "${in_body}" ${in_m} 16 in_material)
    string(SUBSTRING "${out_body}" ${out_m} 16 out_material)
    smf_expect_equal("${input}: material" "${out_material}" "${in_material}")
    set(in_faces "")
    set(out_faces "")
    foreach(k RANGE 8)
      math(EXPR at "${vertices} + 110 * ${k} + 36")
      string(SUBSTRING "${in_body}" ${at} 74 tail)
      list(APPEND in_faces "${tail}")
    endforeach()
    foreach(k RANGE 17)
      math(EXPR at "${vertices} + 102 * ${k} + 28")
      string(SUBSTRING "${out_body}" ${at} 74 tail)
      list(APPEND out_faces "${tail}")
    endforeach()
  endif()
  foreach(tail IN LISTS in_faces)
    set(n 0)
    foreach(copy IN LISTS out_faces)
      if(copy STREQUAL tail)
        math(EXPR n "${n} + 1")
      endif()
    endforeach()
    smf_expect_equal("${input}: a quad's texcoord and flag on both its triangles" "${n}" 2)
  endforeach()
endforeach()
smf_finish()
