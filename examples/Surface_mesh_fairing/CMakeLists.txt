# SPDX-License-Identifier: GPL-3.0-or-later
# The examples, each a single file that needs CGAL alone, and the fair-mesh
# tool (cli/ holds its parts), whose command line is CLI11's and report
# nlohmann::json's. CGAL::Data gives them CGAL's bunny00 as their default input.
include(GNUInstallDirs)
find_package(CLI11 2.1 CONFIG REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

add_executable(fair-mesh fair_mesh_tool.cpp fair_mesh_tool_io.cpp fair_mesh_tool_memory.cpp)
target_link_libraries(fair-mesh PRIVATE Surface_mesh_fairing CGAL::Data CLI11::CLI11 nlohmann_json::nlohmann_json)
if(SMF_INSTALL)
  install(TARGETS fair-mesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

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
