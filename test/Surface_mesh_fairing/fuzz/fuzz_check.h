// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// FUZZ_CHECK(cond) of the fuzz targets: calls the target's own
// `[[noreturn]] void fail(const std::string&)` when `cond` does not hold
// (assert() is off in the NDEBUG builds that fuzz).

#ifndef SMF_FUZZ_CHECK_H
#define SMF_FUZZ_CHECK_H

#include <string>

#define FUZZ_CHECK(cond)                                                                   \
  do {                                                                                     \
    if(!(cond))                                                                            \
      fail(std::string("check failed: " #cond " (line ") + std::to_string(__LINE__) + ")"); \
  } while(false)

#endif // SMF_FUZZ_CHECK_H
