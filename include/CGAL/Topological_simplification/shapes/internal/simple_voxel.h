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

// The positions of the 3x3x3 neighbourhood within squared distance `reach`
// of each position (itself excluded), as bit masks.
struct Neighbour_masks
{
  std::array<std::uint32_t, 27> within[4]; // reach 0 (unused), 1, 2, 3

  Neighbour_masks()
  {
    for(int reach = 0; reach <= 3; ++reach)
      for(int q = 0; q < 27; ++q) {
        std::uint32_t m = 0;
        for(int r = 0; r < 27; ++r) {
          const int dx = r % 3 - q % 3, dy = (r / 3) % 3 - (q / 3) % 3, dz = r / 9 - q / 9;
          const int d = dx * dx + dy * dy + dz * dz;
          if(d >= 1 && d <= reach)
            m |= 1u << r;
        }
        within[reach][std::size_t(q)] = m;
      }
  }
};

inline const Neighbour_masks& neighbour_masks()
{
  static const Neighbour_masks masks;
  return masks;
}

// Components of the positions in `set` (27 bits) under the adjacency of
// squared offset length at most `reach` (1, 2 or 3), counting only those
// that contain a position of `seeds`.
inline int count_components(std::uint32_t set, std::uint32_t seeds, int reach)
{
  const std::array<std::uint32_t, 27>& near = neighbour_masks().within[reach];
  int components = 0;
  std::uint32_t left = set;
  while(left & seeds) {
    std::uint32_t stack = 1u << __builtin_ctz(left & seeds);
    left &= ~stack;
    while(stack) {
      const int q = __builtin_ctz(stack);
      stack &= stack - 1;
      const std::uint32_t next = near[std::size_t(q)] & left;
      left &= ~next;
      stack |= next;
    }
    ++components;
  }
  return components;
}

// `foreground`: the 27 bits of the neighbourhood (the centre's is ignored).
inline bool is_simple_voxel(std::uint32_t foreground)
{
  constexpr std::uint32_t centre = 1u << neighbour_bit(0, 0, 0);
  constexpr std::uint32_t all = (1u << 27) - 1;
  const std::uint32_t n18 = neighbour_masks().within[2][std::size_t(neighbour_bit(0, 0, 0))];
  const std::uint32_t n6 = neighbour_masks().within[1][std::size_t(neighbour_bit(0, 0, 0))];
  const std::uint32_t fg = foreground & ~centre & all;
  const std::uint32_t bg = ~foreground & ~centre & all;
  return count_components(fg & n18, n6, 1) == 1 && count_components(bg, all, 3) == 1;
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SIMPLE_VOXEL_H
