# SPDX-License-Identifier: GPL-3.0-or-later
# The driver behind the user manual's figures (doc/Surface_mesh_fairing/fig/
# make_figures.sh). Its peers come from the benchmarks' library, OpenMesh's
# Jacobi C1 smoother among them when OpenMesh is installed.
add_executable(manual_figures manual_figures.cpp)
target_link_libraries(manual_figures PRIVATE smf_bench)
