# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets, built only with -DSMF_BUILD_FUZZER=ON and clang (Debian:
# clang libclang-rt-14-dev): fuzz_fair_mesh for fair_mesh() and
# fair_triangle_soup(), and fuzz_tool_ply, fuzz_tool_obj, fuzz_tool_off for
# fair-mesh's readers and writers. Run them with .ci/sanitizers.sh, or by hand:
#   fuzz_fair_mesh -max_total_time=600 WORK_DIR test/Surface_mesh_fairing/fuzz/corpus
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "SMF_BUILD_FUZZER needs clang (CMAKE_CXX_COMPILER=clang++); the fuzz targets are not built")
  return()
endif()

set(SMF_FUZZ_SANITIZERS "-fsanitize=fuzzer,address,undefined" CACHE STRING
    "Sanitizer flags of the fuzz targets")
function(smf_fuzz_flags target)
  target_compile_options(${target} PRIVATE ${SMF_FUZZ_SANITIZERS} -fno-sanitize-recover=all
                         -fno-omit-frame-pointer -g)
  target_link_options(${target} PRIVATE ${SMF_FUZZ_SANITIZERS})
endfunction()

add_executable(fuzz_fair_mesh fuzz_fair_mesh.cpp)
target_link_libraries(fuzz_fair_mesh PRIVATE Surface_mesh_fairing)
smf_fuzz_flags(fuzz_fair_mesh)

# Regression: every seed once (libFuzzer runs the files given and exits).
file(GLOB _smf_fuzz_seeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus/*")
add_test(NAME fuzz_fair_mesh_corpus COMMAND fuzz_fair_mesh ${_smf_fuzz_seeds})

# The tool's readers and writers: the two heavy translation units are built
# once; each target adds the extension it reads.
set(tool_dir ${PROJECT_SOURCE_DIR}/examples/Surface_mesh_fairing/tool)
add_library(smf_fuzz_tool_io OBJECT fuzz_tool_io.cpp ${tool_dir}/mesh_io.cpp)
target_include_directories(smf_fuzz_tool_io PRIVATE ${tool_dir})
target_link_libraries(smf_fuzz_tool_io PRIVATE Surface_mesh_fairing)
target_compile_options(smf_fuzz_tool_io PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                       -fno-omit-frame-pointer -g)
set(cli ${PROJECT_BINARY_DIR}/test/Surface_mesh_fairing/cli)
foreach(ext ply obj off)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_tool_${ext}.cpp
       "extern const char* const smf_fuzz_extension;\nconst char* const smf_fuzz_extension = \"${ext}\";\n")
  add_executable(fuzz_tool_${ext} ${CMAKE_CURRENT_BINARY_DIR}/fuzz_tool_${ext}.cpp $<TARGET_OBJECTS:smf_fuzz_tool_io>)
  target_link_libraries(fuzz_tool_${ext} PRIVATE Surface_mesh_fairing)
  smf_fuzz_flags(fuzz_tool_${ext})
  # Regression: every seed of its format once, from the tests' generators.
  add_test(NAME fuzz_tool_${ext}_seeds
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_tool_${ext}> -DEXTENSION=${ext}
                   -DGENERATORS=$<TARGET_FILE:make_scan_files>$<SEMICOLON>$<TARGET_FILE:make_round_trip_files>$<SEMICOLON>$<TARGET_FILE:make_hostile_files>
                   -DSEEDS=${CMAKE_CURRENT_BINARY_DIR}/seeds_${ext}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tool_seeds.cmake)
endforeach()
