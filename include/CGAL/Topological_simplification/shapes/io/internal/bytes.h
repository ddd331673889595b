// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The byte helpers of every reader and writer: the host's byte order, and
// loading and storing a number in either order.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_BYTES_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_BYTES_H

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

inline bool host_is_little_endian()
{
  const std::uint16_t one = 1;
  unsigned char b = 0;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

// The T stored at `p`, its bytes reversed when `swap`.
template <class T>
inline T load_sample(const unsigned char* p, bool swap)
{
  unsigned char b[sizeof(T)];
  if(swap)
    for(std::size_t i = 0; i < sizeof(T); ++i)
      b[i] = p[sizeof(T) - 1 - i];
  else
    std::memcpy(b, p, sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

// The T stored at `p` in big-endian order when `big`, else little-endian.
template <class T>
inline T load_in_order(const unsigned char* p, bool big)
{
  return load_sample<T>(p, big == host_is_little_endian());
}

// Stores `value` at `p` in big-endian order when `big`, else little-endian.
template <class T>
inline void store_in_order(unsigned char* p, T value, bool big)
{
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  for(std::size_t i = 0; i < sizeof(T); ++i)
    p[i] = b[big == host_is_little_endian() ? sizeof(T) - 1 - i : i];
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_BYTES_H
