# SPDX-License-Identifier: GPL-3.0-or-later
# The oldest Eigen the CGAL found by find_package(CGAL) works with: CGAL 6.2
# makes CGAL::Eigen3_support only for Eigen 3.3.7 or newer (and finds Eigen
# through its Eigen3Config, having dropped FindEigen3); earlier versions take
# 3.3. Used by the build and by the installed package config, so that both ask
# for what the CGAL in use expects.
function(smf_eigen3_version package_minimum out)
  if(CGAL_VERSION VERSION_GREATER_EQUAL 6.2 AND package_minimum VERSION_LESS 3.3.7)
    set(${out} 3.3.7 PARENT_SCOPE)
  else()
    set(${out} ${package_minimum} PARENT_SCOPE)
  endif()
endfunction()

