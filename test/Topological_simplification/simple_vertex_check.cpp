// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The link test of simple_vertex.h against Bertrand and Malandain's 3D test
// (simple_voxel.h) on every one of the 2^26 neighbourhoods of a voxel.

#include <CGAL/Topological_simplification/shapes/internal/simple_vertex.h>
#include <CGAL/Topological_simplification/shapes/internal/simple_voxel.h>

#include <cstdio>

namespace TS = CGAL::Topological_simplification;

int main()
{
  std::uint64_t mismatches = 0, simple = 0;
  constexpr std::uint32_t centre = 1u << TS::internal::neighbour_bit(0, 0, 0);
  for(std::uint32_t low = 0; low < (1u << 26); ++low) {
    // The 26 neighbours' bits around the centre's (bit 13).
    const std::uint32_t bits = (low & (centre - 1)) | ((low & ~(centre - 1)) << 1);
    const bool table = TS::internal::is_simple_voxel(bits);
    const bool link = TS::internal::vertex_link_is_acyclic<3>([&](const std::array<int, 3>& o) {
      return (bits >> TS::internal::neighbour_bit(o[0], o[1], o[2])) & 1u;
    });
    simple += table;
    if(table != link && mismatches++ < 5)
      std::printf("mismatch at %07x: table %d, link %d\n", bits, int(table), int(link));
  }
  std::printf("%llu neighbourhoods, %llu simple, %llu mismatches\n", 1ull << 26, (unsigned long long)simple,
              (unsigned long long)mismatches);
  return mismatches == 0 ? 0 : 1;
}
