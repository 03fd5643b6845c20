# SPDX-License-Identifier: GPL-3.0-or-later
# The Python module surface_mesh_fairing (pybind11, numpy arrays in and out)
# and its pytest suite, run from ctest.
pybind11_add_module(surface_mesh_fairing_python MODULE NO_EXTRAS src/module.cpp)
set_target_properties(surface_mesh_fairing_python PROPERTIES OUTPUT_NAME surface_mesh_fairing
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/site)
target_link_libraries(surface_mesh_fairing_python PRIVATE Surface_mesh_fairing)

# Where `cmake --install` puts the module, relative to the prefix: the
# interpreter's layout for a prefix (lib/python3.11/site-packages).
execute_process(COMMAND ${Python3_EXECUTABLE} -c
                        "import os, sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix' if os.name == 'posix' else 'nt', {'platbase': '', 'base': ''}).lstrip('/'))"
                OUTPUT_VARIABLE _smf_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(SMF_PYTHON_INSTALL_DIR "${_smf_site}" CACHE STRING "Where the Python module is installed, relative to the prefix")
if(SMF_INSTALL)
  install(TARGETS surface_mesh_fairing_python LIBRARY DESTINATION ${SMF_PYTHON_INSTALL_DIR})
endif()

if(BUILD_TESTING)
  # The C++ side of the bit-identity test: fair_mesh() on a Surface_mesh.
  add_executable(smf_python_reference tests/reference.cpp)
  target_link_libraries(smf_python_reference PRIVATE Surface_mesh_fairing CGAL::Data)
  add_test(NAME python_module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_module PROPERTIES LABELS python TIMEOUT 900
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}/site;SMF_PYTHON_REFERENCE=$<TARGET_FILE:smf_python_reference>;CGAL_DATA_DIR=${CGAL_DATA_DIR};SMF_FAIR_MESH_TOOL=$<TARGET_FILE:fair-mesh>;SMF_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples/Surface_mesh_fairing")
endif()
