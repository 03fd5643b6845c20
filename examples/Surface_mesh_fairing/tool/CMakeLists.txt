# SPDX-License-Identifier: GPL-3.0-or-later
# The fair-mesh tool: its command line is CLI11's and its report nlohmann::json's;
# CGAL::Data gives it CGAL's bunny00 as its default input. Its readers and
# writers are headers, which the fuzz targets of test/Surface_mesh_fairing/fuzz include.
find_package(CLI11 2.1 CONFIG REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

add_executable(fair-mesh fair_mesh_tool.cpp mesh_io.cpp huge_pages.cpp)
target_link_libraries(fair-mesh PRIVATE Surface_mesh_fairing CGAL::Data CLI11::CLI11 nlohmann_json::nlohmann_json)
if(SMF_INSTALL)
  install(TARGETS fair-mesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
