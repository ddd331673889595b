// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Opt-in, for programs: include this header in exactly ONE translation unit
// of an executable (never in a library, unless the library exports none of
// these functions, as the Python module does) to replace the global operator new
// and delete so that every large allocation asks Linux for transparent huge
// pages before its first touch. The pipelines allocate arrays of tens to
// thousands of megabytes, touch them once and free them phase after phase;
// with 4 KiB pages each first touch is a page fault (costly in a virtual
// machine) and random accesses miss the TLB. `topo_simplify` and the
// benchmarks include it; on this package's test machine it saves a quarter
// to a third of the time of a mesh or volume run. It changes nothing where
// the kernel refuses (THP "never") or outside Linux, and it is what glibc's
// `GLIBC_TUNABLES=glibc.malloc.hugetlb=1` does for the whole process.
//
// With glibc it also fixes malloc's mmap threshold at the same 4 MiB: by
// default glibc raises that threshold after the first large free (up to 32
// MiB), and arrays below it then come from the arena of the thread that
// asks, where they stay resident after they are freed. The phases that run
// on two threads allocate such arrays on both, so the peak resident memory
// depended on which thread allocated what (all of Step 2 at 192^3: 1.26 to
// 1.31 GB by default, 1.21 GB with the fixed threshold, in the same time).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_HUGE_PAGE_ALLOCATION_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_HUGE_PAGE_ALLOCATION_H

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Allocations from this size on hold at least one aligned 2 MiB page.
constexpr std::size_t huge_allocation_threshold = std::size_t(4) << 20;

// TOPOSIMP_HUGE_PAGES=0 in the environment switches the advice off.
inline bool huge_pages_wanted() noexcept
{
  static const bool wanted = [] {
    const char* v = std::getenv("TOPOSIMP_HUGE_PAGES");
    return v == nullptr || v[0] != '0';
  }();
  return wanted;
}

inline void* allocate_with_huge_pages(std::size_t n) noexcept
{
  void* p = std::malloc(n == 0 ? 1 : n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if(p != nullptr && n >= huge_allocation_threshold && huge_pages_wanted()) {
    const std::uintptr_t huge = std::uintptr_t(1) << 21;
    const std::uintptr_t a = (std::uintptr_t(p) + huge - 1) & ~(huge - 1);
    const std::uintptr_t b = (std::uintptr_t(p) + n) & ~(huge - 1);
    if(b > a)
      (void)madvise(reinterpret_cast<void*>(a), b - a, MADV_HUGEPAGE);
  }
#endif
  return p;
}

#if defined(__GLIBC__)
// Large arrays from mmap, returned to the system when freed (see the top of
// this header); set before main() runs.
inline const bool large_arrays_mapped = mallopt(M_MMAP_THRESHOLD, int(huge_allocation_threshold)) == 1;
#endif

inline void* allocate_or_throw(std::size_t n)
{
  for(;;) {
    if(void* p = allocate_with_huge_pages(n))
      return p;
    std::new_handler h = std::get_new_handler();
    if(h == nullptr)
      throw std::bad_alloc();
    h();
  }
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

// The replaceable global allocation functions (not the aligned ones, whose
// defaults stay paired with their own deletes).
void* operator new(std::size_t n) { return CGAL::Topological_simplification::internal::allocate_or_throw(n); }
void* operator new[](std::size_t n) { return CGAL::Topological_simplification::internal::allocate_or_throw(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept
{
  try {
    return CGAL::Topological_simplification::internal::allocate_or_throw(n);
  } catch(...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept
{
  try {
    return CGAL::Topological_simplification::internal::allocate_or_throw(n);
  } catch(...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_HUGE_PAGE_ALLOCATION_H
