// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Heap accounting, two independent measures:
//  (a) mallinfo_in_use(): glibc's bytes in use (all arenas + mmapped chunks);
//  (b) a window over the live bytes allocated through operator new: this file
//      replaces the global operator new/delete, which count (malloc_usable_size)
//      only while a window is open, so the peak also sees short-lived transients.
// Replacement allocation functions are not inline: include this header from
// exactly one translation unit (a driver's main file).
#ifndef SMF_BENCH_HEAP_H
#define SMF_BENCH_HEAP_H

#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>

namespace smf_bench {
namespace heap {

inline std::atomic<bool> tracking{false};
inline std::atomic<long long> live{0};
inline std::atomic<long long> peak{0};

inline void on_alloc(void* p)
{
  if(p == nullptr || !tracking.load(std::memory_order_relaxed)) return;
  const long long size = static_cast<long long>(malloc_usable_size(p));
  const long long now = live.fetch_add(size, std::memory_order_relaxed) + size;
  long long pk = peak.load(std::memory_order_relaxed);
  while(now > pk && !peak.compare_exchange_weak(pk, now, std::memory_order_relaxed)) {}
}

inline void on_free(void* p)
{
  if(p != nullptr && tracking.load(std::memory_order_relaxed))
    live.fetch_sub(static_cast<long long>(malloc_usable_size(p)), std::memory_order_relaxed);
}

/// Opens a window: the peak is measured relative to the live bytes now.
inline void start_window()
{
  live.store(0);
  peak.store(0);
  tracking.store(true);
}

/// Closes the window and returns the peak of the bytes allocated within it.
inline long long stop_window()
{
  tracking.store(false);
  return peak.load();
}

/// Bytes in use according to glibc (all arenas, plus mmapped chunks).
inline std::size_t mallinfo_in_use()
{
  const struct mallinfo2 mi = mallinfo2();
  return mi.uordblks + mi.hblkhd;
}

inline void* allocate(std::size_t n)
{
  void* p = std::malloc(n == 0 ? 1 : n);
  if(p == nullptr) throw std::bad_alloc();
  on_alloc(p);
  return p;
}

inline void* allocate_aligned(std::size_t n, std::size_t a)
{
  void* p = nullptr;
  if(posix_memalign(&p, std::max(a, sizeof(void*)), n == 0 ? 1 : n) != 0) throw std::bad_alloc();
  on_alloc(p);
  return p;
}

inline void release(void* p) noexcept
{
  on_free(p);
  std::free(p);
}

} // namespace heap
} // namespace smf_bench

void* operator new(std::size_t n) { return smf_bench::heap::allocate(n); }
void* operator new[](std::size_t n) { return smf_bench::heap::allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept
{
  try { return smf_bench::heap::allocate(n); } catch(...) { return nullptr; }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept
{
  try { return smf_bench::heap::allocate(n); } catch(...) { return nullptr; }
}
void* operator new(std::size_t n, std::align_val_t a) { return smf_bench::heap::allocate_aligned(n, std::size_t(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return smf_bench::heap::allocate_aligned(n, std::size_t(a)); }
void operator delete(void* p) noexcept { smf_bench::heap::release(p); }
void operator delete[](void* p) noexcept { smf_bench::heap::release(p); }
void operator delete(void* p, std::size_t) noexcept { smf_bench::heap::release(p); }
void operator delete[](void* p, std::size_t) noexcept { smf_bench::heap::release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { smf_bench::heap::release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { smf_bench::heap::release(p); }
void operator delete(void* p, std::align_val_t) noexcept { smf_bench::heap::release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { smf_bench::heap::release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { smf_bench::heap::release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { smf_bench::heap::release(p); }

#endif // SMF_BENCH_HEAP_H
