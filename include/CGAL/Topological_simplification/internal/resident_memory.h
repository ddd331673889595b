// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The process's peak resident memory so far, for the phases' reports: the
// phase whose end shows it higher than the phase before set a new peak.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_RESIDENT_MEMORY_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_RESIDENT_MEMORY_H

#include <cstdint>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#endif

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// In bytes; 0 where the system does not say.
inline std::uint64_t peak_resident_bytes()
{
#if defined(__unix__) || defined(__APPLE__)
  rusage u{};
  if(getrusage(RUSAGE_SELF, &u) != 0)
    return 0;
#if defined(__APPLE__)
  return std::uint64_t(u.ru_maxrss); // bytes there, kilobytes elsewhere
#else
  return std::uint64_t(u.ru_maxrss) * 1024;
#endif
#else
  return 0;
#endif
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_RESIDENT_MEMORY_H
