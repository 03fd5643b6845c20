# SPDX-License-Identifier: GPL-3.0-or-later
# Each harness lives in its own folder.
foreach(dir speed quality robustness)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(figures)
