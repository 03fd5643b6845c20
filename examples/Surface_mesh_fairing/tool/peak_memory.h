// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The peak resident memory of the process, where the system tells it.

#ifndef SMF_CLI_PEAK_MEMORY_H
#define SMF_CLI_PEAK_MEMORY_H

#include <cstddef>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#elif defined(_WIN32)
#define NOMINMAX
#include <windows.h>
#include <psapi.h>
#ifdef _MSC_VER
#pragma comment(lib, "psapi.lib")
#endif
#endif

namespace smf_cli {

/// The peak resident set size in bytes so far; 0 where unknown.
inline std::size_t peak_memory_bytes()
{
#if defined(__unix__) || defined(__APPLE__)
  rusage usage;
  if(getrusage(RUSAGE_SELF, &usage) != 0)
    return 0;
#ifdef __APPLE__
  return std::size_t(usage.ru_maxrss);  // bytes on macOS
#else
  return std::size_t(usage.ru_maxrss) * 1024;  // kilobytes elsewhere
#endif
#elif defined(_WIN32)
  PROCESS_MEMORY_COUNTERS counters;
  return GetProcessMemoryInfo(GetCurrentProcess(), &counters, sizeof(counters)) ? counters.PeakWorkingSetSize : 0;
#else
  return 0;
#endif
}

} // namespace smf_cli

#endif // SMF_CLI_PEAK_MEMORY_H
