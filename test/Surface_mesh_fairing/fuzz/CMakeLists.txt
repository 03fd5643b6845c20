# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer target for fair_mesh() and fair_triangle_soup(); built only with
# -DSMF_BUILD_FUZZER=ON and clang (Debian: clang libclang-rt-14-dev).
# Run it with .ci/sanitizers.sh, or by hand:
#   fuzz_fair_mesh -max_total_time=600 WORK_DIR test/Surface_mesh_fairing/fuzz/corpus
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "SMF_BUILD_FUZZER needs clang (CMAKE_CXX_COMPILER=clang++); fuzz_fair_mesh is not built")
  return()
endif()

set(SMF_FUZZ_SANITIZERS "-fsanitize=fuzzer,address,undefined" CACHE STRING
    "Sanitizer flags of the fuzz target")
add_executable(fuzz_fair_mesh fuzz_fair_mesh.cpp)
target_link_libraries(fuzz_fair_mesh PRIVATE Surface_mesh_fairing)
target_compile_options(fuzz_fair_mesh PRIVATE ${SMF_FUZZ_SANITIZERS} -fno-sanitize-recover=all
                       -fno-omit-frame-pointer -g)
target_link_options(fuzz_fair_mesh PRIVATE ${SMF_FUZZ_SANITIZERS})

# Regression: every seed once (libFuzzer runs the files given and exits).
file(GLOB _smf_fuzz_seeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus/*")
add_test(NAME fuzz_fair_mesh_corpus COMMAND fuzz_fair_mesh ${_smf_fuzz_seeds})
