# SPDX-License-Identifier: GPL-3.0-or-later
# The seeds of a fuzz_tool_EXT target: the files of the tests' generators
# (a small grid from make_scan_files) with that extension, into SEEDS; with
# FUZZER, runs it once on each of them.
#   cmake -DGENERATORS="make_scan_files;..." -DEXTENSION=ply -DSEEDS=DIR [-DFUZZER=...] -P tool_seeds.cmake
cmake_policy(VERSION 3.14)
set(all ${SEEDS}/all)
file(REMOVE_RECURSE ${SEEDS})
file(MAKE_DIRECTORY ${all})
foreach(generator IN LISTS GENERATORS)
  set(size "")
  if(generator MATCHES "make_scan_files")
    set(size 3)  # a 3 x 3 grid: seeds of a few hundred bytes
  endif()
  execute_process(COMMAND ${generator} ${all} ${size} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${generator}: ${rc}")
  endif()
endforeach()
file(GLOB seeds ${all}/*.${EXTENSION})
file(COPY ${seeds} DESTINATION ${SEEDS})
file(REMOVE_RECURSE ${all})
file(GLOB seeds ${SEEDS}/*.${EXTENSION})
list(LENGTH seeds n)
message(STATUS "${n} seeds of .${EXTENSION} in ${SEEDS}")
if(FUZZER)
  execute_process(COMMAND ${FUZZER} ${seeds} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${FUZZER}: ${rc}")
  endif()
endif()
