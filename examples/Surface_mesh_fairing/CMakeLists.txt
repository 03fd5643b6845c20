# SPDX-License-Identifier: GPL-3.0-or-later
# The examples; cli/ holds their command-line helpers. CGAL::Data gives
# them CGAL's bunny00 as their default input.
foreach(example fair_mesh_example fair_polyhedron_example)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE Surface_mesh_fairing CGAL::Data)
endforeach()
