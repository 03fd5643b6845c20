# SPDX-License-Identifier: GPL-3.0-or-later
# The examples, each a single file that needs CGAL alone, and the fair-mesh
# tool (tool/).
include(GNUInstallDirs)
add_subdirectory(tool)

# fair_mesh_example and fair_polyhedron_example take INPUT [OUTPUT [ITERATIONS]]
# (test/Surface_mesh_fairing/cli checks them); the others are the user manual's
# snippets (doc/Surface_mesh_fairing), each built and run as a test.
foreach(example fair_mesh_example fair_polyhedron_example)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE Surface_mesh_fairing CGAL::Data)
endforeach()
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
