# SPDX-License-Identifier: GPL-3.0-or-later
# fair-mesh on the files of make_hostile_files: each is refused (exit code
# 1) within 20 s, with one line that names the file, the line or byte, and
# what is wrong there, and nothing is written. With MEMORY_KB (builds
# without sanitizers) each runs in that much virtual memory: a count in a
# header that is believed ends as "out of memory", not as its message.
#   cmake -DFAIR_MESH=... -DMAKE_HOSTILE_FILES=... -DWORK_DIR=... [-DMEMORY_KB=...] -P fair_mesh_hostile.cmake
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)
smf_generate(${MAKE_HOSTILE_FILES})
set(SMF_RUN_TIMEOUT 20)
set(SMF_RUN_MEMORY_KB ${MEMORY_KB})

function(refused file regex)
  get_filename_component(ext ${file} EXT)
  smf_expect_failure(${FAIR_MESH} fair-mesh 1 "cannot read ${file}: ${regex}" --quiet ${file} out${ext})
endfunction()

# Crashes (a heap overflow, an invalid free, a segfault in Euler::add_face).
refused(negative_count.ply "line 13: the item count '-1' of its list vertex_indices is not a whole number")
refused(huge_count.ply "line 13: the item count '3999999999999999999996' of its list vertex_indices")
refused(negative_char_count.ply "face 0 \\(counted from 0\\) at byte [0-9]+: the item count of its list vertex_indices is negative \\(-1\\)")
refused(negative_int_count.ply "face 0 \\(counted from 0\\) at byte [0-9]+: the item count of its list vertex_indices is negative \\(-5\\)")
refused(index_99.ts "face 1 refers to a vertex that the file does not have")
refused(index_0.ts "face 1 refers to a vertex that the file does not have")
# Hangs and gigabytes from a count.
refused(huge_element.ply "its header declares 18446744073709551615 junk records, more than the [0-9]+ bytes after it can hold")
refused(huge_vertex_count.ply "its header declares 4000000000 vertex records, more than the [0-9]+ bytes")
refused(huge_face.off "line 6: the vertex count '1000000000' of the face is not a whole number of the values it lists")
refused(huge_counts.off "line 2: the header declares 1000000000 vertices and 1000000000 faces, more than the 4 lines after it")
smf_expect_failure(${FAIR_MESH} fair-mesh 1 "cannot triangulate the polygons of crossing_polygon.off: the sides of a \
polygon of 5 corners cross, or two of its corners coincide, in its plane" --quiet crossing_polygon.off out.off)
refused(binary.off "face 0 \\(counted from 0\\) at byte 59: its vertex count 2147483647 is negative or more than the 8 bytes left hold")
refused(binary_huge_vertices.off "the binary OFF header declares 2147483647 vertices of 12 bytes, more than the 56 bytes after it")
refused(binary_huge_faces.off "the binary OFF header declares 2147483647 faces, more than the 20 bytes after the vertices hold")
# Binary OFF cut short, out of range, negative, refused.
refused(binary_cut_counts.off "the file ends before the counts of its binary OFF header")
refused(binary_cut_face.off "face 0 \\(counted from 0\\) at byte 59: its vertex count 3 is negative or more than the 12 bytes left hold")
refused(binary_cut_colour.off "face 0 \\(counted from 0\\) at byte 75: its colour count 3 is not from 0 to 4, or more than the 4 bytes after it hold")
refused(binary_index.off "face 0 \\(counted from 0\\) at byte 59: its vertex 3 is not a vertex number from 0 to 2")
refused(binary_negative_index.off "face 0 \\(counted from 0\\) at byte 59: its vertex -1 is not a vertex number from 0 to 2")
refused(binary_negative_count.off "the binary OFF header declares 3 vertices and -1 faces: a count is negative")
refused(binary_negative_face.off "face 0 \\(counted from 0\\) at byte 59: its vertex count -3 is negative")
refused(binary_colour_5.off "face 0 \\(counted from 0\\) at byte 75: its colour count 5 is not from 0 to 4")
refused(binary_coff.off "binary COFF is not read by fair-mesh: its vertex colours have no agreed layout")
# Not numbers, or not whole ones.
refused(coordinate_abc.ply "line 10: its x 'abc' is not a finite number of the type float")
refused(fractional_index.ply "line 13: its vertex_indices '1.5' is not a whole number of the type int")
refused(fractional_count.ply "line 13: the item count '2.5' of its list vertex_indices is not a whole number")
refused(fractional_element.ply "line 3: 'element vertex 3.5' is not 'element NAME COUNT' with a whole number COUNT")
refused(count_inf.off "line 2: the count 'inf' of the OFF header is not a whole number")
refused(fractional_index.off "line 6: the face's vertex '1.5' is not a vertex number from 0 to 2")
refused(coordinate_abc.off "line 3: the vertex value 'abc' is not a finite number")
refused(fractional_index.obj "line 4: the vertex reference '2.5' is not a vertex number")
refused(coordinate_nan.obj "line 1: the vertex coordinate 'nan' is not a finite number")
# Found by the fuzz targets.
refused(edge_abc.ply "line 17: its vertex2 'abc' is not a whole number of the type int")
refused(texture_back.obj "line 5: the texture reference '-2' goes back past the first of the 1 vt lines before it")
refused(texture_past.obj "line 5: the texture reference 2 is past the 1 vt lines of the file")
refused(stray_bom.obj "line 3: a byte order mark starts this line; one may only start the file")
smf_finish()
