# SPDX-License-Identifier: GPL-3.0-or-later
# The two examples and the fair-mesh tool; cli/ holds their command-line
# helpers. CGAL::Data gives them CGAL's bunny00 as their default input.
include(GNUInstallDirs)

foreach(example fair_mesh_example fair_polyhedron_example)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE Surface_mesh_fairing CGAL::Data)
endforeach()

add_executable(fair-mesh fair_mesh_tool.cpp fair_mesh_tool_io.cpp)
target_link_libraries(fair-mesh PRIVATE Surface_mesh_fairing CGAL::Data)
install(TARGETS fair-mesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
