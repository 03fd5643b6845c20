// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// fair-mesh's operator new: on Linux, large blocks (the mesh's arrays, the
// fairing's, the file's bytes) may be backed by transparent huge pages. Where
// the system leaves that to each program (`madvise` mode, Debian's default),
// a large mesh otherwise spends much of its reading and writing in page
// faults, one per 4 KiB page touched for the first time (on 2.1M vertices,
// 16 times as many: benchmark/Surface_mesh_fairing/tool/results/huge_pages.md).
// Elsewhere the standard operator is kept.

#if defined(__linux__)

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#ifdef MADV_HUGEPAGE

namespace {

constexpr std::size_t huge_page = std::size_t(2) << 20;

/// Asks for huge pages over the whole huge pages that [p, p + size) holds.
void advise_huge_pages(void* p, std::size_t size)
{
  const std::uintptr_t begin = (std::uintptr_t(p) + huge_page - 1) & ~std::uintptr_t(huge_page - 1);
  const std::uintptr_t end = (std::uintptr_t(p) + size) & ~std::uintptr_t(huge_page - 1);
  if(end > begin)
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // advice only: failure is harmless
}

} // namespace

void* operator new(std::size_t size)
{
  void* p = std::malloc(size == 0 ? 1 : size);
  if(p == nullptr)
    throw std::bad_alloc();
  if(size >= 2 * huge_page)
    advise_huge_pages(p, size);
  return p;
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

#endif // MADV_HUGEPAGE
#endif // __linux__
