// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Transparent huge pages for the large cell-indexed arrays of the
// persistence computation. Their accesses follow the filtration order, which
// is random in space: with 4 KiB pages nearly every access misses the TLB
// (and in a virtual machine a page walk is itself several memory accesses).
// Only a hint to the kernel: without Linux, or when refused, nothing changes.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_HUGE_PAGES_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_HUGE_PAGES_H

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Arrays below this size fit the TLB reach anyway.
constexpr std::size_t huge_page_threshold = std::size_t(32) << 20;

// Advises huge pages on the 2 MiB-aligned interior of [p, p + bytes): pages
// faulted later come as huge pages; with `collapse`, pages already present
// are collapsed now (Linux 6.1+).
inline void advise_huge_pages(const void* p, std::size_t bytes, bool collapse)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if(bytes < huge_page_threshold)
    return;
  const std::uintptr_t huge = std::uintptr_t(1) << 21;
  const std::uintptr_t a = (std::uintptr_t(p) + huge - 1) & ~(huge - 1);
  const std::uintptr_t b = (std::uintptr_t(p) + bytes) & ~(huge - 1);
  if(b <= a)
    return;
  (void)madvise(reinterpret_cast<void*>(a), b - a, MADV_HUGEPAGE);
  // MADV_COLLAPSE (Linux 6.1) is not in every libc's headers; older
  // kernels refuse it with EINVAL.
  constexpr int madv_collapse = 25;
  if(collapse)
    (void)madvise(reinterpret_cast<void*>(a), b - a, madv_collapse);
#else
  (void)p;
  (void)bytes;
  (void)collapse;
#endif
}

// v = n copies of `value`. New storage is advised for huge pages before its
// first touch; storage that `v` already has (a workspace kept from an
// earlier computation) is reused, already faulted in.
template <class T>
void assign_with_huge_pages(std::vector<T>& v, std::size_t n, const T& value)
{
  if(v.capacity() < n) {
    std::vector<T>().swap(v);
    v.reserve(n);
    advise_huge_pages(v.data(), n * sizeof(T), false);
  }
  v.assign(n, value);
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_HUGE_PAGES_H
