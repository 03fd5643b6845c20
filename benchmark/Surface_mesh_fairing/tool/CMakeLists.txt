# SPDX-License-Identifier: GPL-3.0-or-later
# The whole fair-mesh tool on large scans: reading, measuring, fairing and
# writing, and its peak memory. Full run: run_tool_benchmark.sh
add_executable(make_large_mesh make_large_mesh.cpp)
target_link_libraries(make_large_mesh PRIVATE smf_bench)
