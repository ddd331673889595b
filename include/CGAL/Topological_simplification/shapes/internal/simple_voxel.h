// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Whether a voxel is simple for (6, 26) digital topology: adding it to the
// foreground or removing it changes no homotopy type, that of the
// foreground taken with 6-connectivity nor that of the background taken
// with 26. Bertrand and Malandain's local characterisation: in the 3x3x3
// neighbourhood without the voxel p, the foreground within the 18 nearest
// has exactly one 6-component 6-adjacent to p, and the background has
// exactly one 26-component.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SIMPLE_VOXEL_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SIMPLE_VOXEL_H

#include <array>
#include <cstdint>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Neighbourhood bit of offset (dx, dy, dz) in {-1, 0, 1}^3.
constexpr int neighbour_bit(int dx, int dy, int dz) { return (dx + 1) + 3 * (dy + 1) + 9 * (dz + 1); }

// Components of the positions in `set` (27 bits) under the adjacency of
// squared offset length at most `reach`, counting only those that contain a
// position of `seeds`.
inline int count_components(std::uint32_t set, std::uint32_t seeds, int reach)
{
  int components = 0;
  std::uint32_t left = set;
  while(left & seeds) {
    const int start = __builtin_ctz(left & seeds);
    std::uint32_t stack = 1u << start;
    left &= ~stack;
    while(stack) {
      const int q = __builtin_ctz(stack);
      stack &= stack - 1;
      const int qx = q % 3, qy = (q / 3) % 3, qz = q / 9;
      for(int r = 0; r < 27; ++r) {
        if(!(left & (1u << r)))
          continue;
        const int dx = r % 3 - qx, dy = (r / 3) % 3 - qy, dz = r / 9 - qz;
        if(dx * dx + dy * dy + dz * dz <= reach && dx >= -1 && dx <= 1 && dy >= -1 && dy <= 1 && dz >= -1 && dz <= 1) {
          left &= ~(1u << r);
          stack |= 1u << r;
        }
      }
    }
    ++components;
  }
  return components;
}

// `foreground`: the 27 bits of the neighbourhood (the centre's is ignored).
inline bool is_simple_voxel(std::uint32_t foreground)
{
  std::uint32_t n18 = 0, n6 = 0;
  for(int b = 0; b < 27; ++b) {
    const int dx = b % 3 - 1, dy = (b / 3) % 3 - 1, dz = b / 9 - 1;
    const int d = dx * dx + dy * dy + dz * dz;
    if(d >= 1 && d <= 2)
      n18 |= 1u << b;
    if(d == 1)
      n6 |= 1u << b;
  }
  const std::uint32_t centre = 1u << neighbour_bit(0, 0, 0);
  const std::uint32_t all = (1u << 27) - 1;
  const std::uint32_t fg = foreground & ~centre & all;
  const std::uint32_t bg = ~foreground & ~centre & all;
  return count_components(fg & n18, n6, 1) == 1 && count_components(bg, all, 3) == 1;
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SIMPLE_VOXEL_H
