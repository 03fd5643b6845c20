#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (clang,
# build-asan/), then a bounded libFuzzer run of fair_mesh() and
# fair_triangle_soup() on the seed corpus. Fails on any test failure,
# sanitizer report or fuzzer crash.
#   SMF_ASAN_BUILD_DIR  build directory (default build-asan)
#   SMF_FUZZ_SECONDS    fuzzing time in seconds (default 60; 0 skips fuzzing)
set -euo pipefail
cd "$(dirname "$0")/.."

# clang and its sanitizer/fuzzer runtimes, besides the base set.
bash .ci/install_dependencies.sh clang libclang-rt-14-dev

build="${SMF_ASAN_BUILD_DIR:-build-asan}"
fuzz_seconds="${SMF_FUZZ_SECONDS:-60}"
jobs="$(nproc)"
san="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"

# -O1 with line tables: fast to build, readable stack traces. NDEBUG as in
# Release; the tests' checks stay on without assert().
cmake -S . -B "$build" \
  -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
  -DCMAKE_CXX_FLAGS="$san" \
  -DCMAKE_EXE_LINKER_FLAGS="$san" \
  -DSMF_BUILD_FUZZER=ON \
  -DSMF_BUILD_PYTHON=OFF  # an ASan module would need the runtime preloaded into python; Release tests it
cmake --build "$build" -j"$jobs"

export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Not the package tests: they install the package and build a consumer of
# their own, without the sanitizers, which the Release stages already do.
ctest --test-dir "$build" --output-on-failure -j"$jobs" -LE package

if [ "$fuzz_seconds" -gt 0 ]; then
  fuzzer="$build/test/Surface_mesh_fairing/fuzz/fuzz_fair_mesh"
  seeds="test/Surface_mesh_fairing/fuzz/corpus"
  work="$build/fuzz-work"
  rm -rf "$work"
  mkdir -p "$work/corpus" "$work/artifacts"
  # New inputs go to $work/corpus; the checked-in seeds are only read.
  # -timeout: one input (<= 16 KiB, <= 8 iterations) takes milliseconds.
  if ! "$fuzzer" -max_total_time="$fuzz_seconds" -rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=20 \
       -max_len=16384 -dict=test/Surface_mesh_fairing/fuzz/off.dict -print_final_stats=1 \
       -artifact_prefix="$work/artifacts/" "$work/corpus" "$seeds" > "$work/fuzz.log" 2>&1; then
    tail -n 80 "$work/fuzz.log"
    echo "fuzz_fair_mesh found a crash: $(ls "$work"/artifacts/)" >&2
    exit 1
  fi
  grep -E "DONE|^Done|^stat::" "$work/fuzz.log" || true
  echo "fuzz_fair_mesh: no crash in ${fuzz_seconds} s"
fi
