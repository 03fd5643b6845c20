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
if(SMF_INSTALL)
  install(TARGETS fair-mesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# The user manual's snippets (doc/Surface_mesh_fairing), each built and run as a test.
function(smf_manual_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE Surface_mesh_fairing CGAL::Data)
  add_test(NAME example_${name} COMMAND ${name})
endfunction()
smf_manual_example(fair_constrained_example)
smf_manual_example(fair_custom_traits_example)
smf_manual_example(fair_visitor_example)
smf_manual_example(fair_triangle_soup_example)
smf_manual_example(fair_parameters_example)
smf_manual_example(fair_features_example)
smf_manual_example(fair_region_example)
smf_manual_example(fair_polyline_example)
smf_manual_example(fair_rigidity_example)
