// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Whether a grid vertex is simple in any dimension D (the 4D voxel settling
// needs it; simple_voxel.h is the faster 3D test, used in 3D). The voxels X stand
// for their full subcomplex of the grid (a cell is in it when all its
// vertices are). Adding or removing a vertex v changes no Z/2 homology iff
// the link of v in the full subcomplex of X + {v} is acyclic: that complex
// is the part without v glued to the closed star of v (a cone, acyclic)
// along the link, and Mayer-Vietoris gives the rest. The link is a
// subcomplex of the boundary of the D-dimensional cross-polytope: its
// vertices are the 2D signed axis directions, and a set of directions on
// distinct axes is a simplex when the cube they span from v has all its
// other vertices in X. Its homology is a few ranks over Z/2 of matrices of
// at most 2^D * C(D, k) columns, held as bit sets.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SIMPLE_VERTEX_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SIMPLE_VERTEX_H

#include <CGAL/Topological_simplification/shapes/internal/simple_voxel.h>
#include <CGAL/Topological_simplification/shapes/internal/volume_grid.h>

#include <array>
#include <bitset>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Rank over Z/2 of the vectors `rows` (bit sets of up to 64 entries).
inline int z2_rank(std::vector<std::uint64_t> rows)
{
  int rank = 0;
  for(std::size_t i = 0; i < rows.size(); ++i) {
    if(rows[i] == 0)
      continue;
    ++rank;
    const std::uint64_t pivot = rows[i] & (~rows[i] + 1); // lowest set bit
    for(std::size_t j = i + 1; j < rows.size(); ++j)
      if(rows[j] & pivot)
        rows[j] ^= rows[i];
  }
  return rank;
}

// Whether the link of a vertex is acyclic, `in(offset)` telling whether the
// vertex at `offset` (in {-1, 0, 1}^D, never all 0) is in X. D <= 4 (the
// link's simplices of each dimension fit 64 bits: at most 32).
template <int D, class In>
bool vertex_link_is_acyclic(const In& in)
{
  static_assert(D >= 1 && D <= 4, "D from 1 to 4");
  // A simplex: a mask of axes and a mask of signs (bit set: +1) on them.
  // Its index among the simplices of its dimension, for the bit sets.
  struct Simplex
  {
    unsigned axes, signs;
  };
  std::array<std::vector<Simplex>, D> simplices; // by dimension (|axes| - 1)
  std::array<std::array<int, 1 << (2 * D)>, D> index_of{};
  for(auto& row : index_of)
    row.fill(-1);
  for(unsigned axes = 1; axes < (1u << D); ++axes)
    for(unsigned signs = 0; signs < (1u << D); ++signs) {
      if(signs & ~axes)
        continue;
      // The cube from v along these signed axes: all its vertices but v in X.
      bool all = true;
      for(unsigned sub = axes; sub != 0 && all; sub = (sub - 1) & axes) {
        std::array<int, D> offset{};
        for(int a = 0; a < D; ++a)
          if(sub & (1u << a))
            offset[std::size_t(a)] = (signs & (1u << a)) ? 1 : -1;
        all = in(offset);
      }
      if(!all)
        continue;
      const int k = __builtin_popcount(axes) - 1;
      index_of[std::size_t(k)][axes | (signs << D)] = int(simplices[std::size_t(k)].size());
      simplices[std::size_t(k)].push_back({axes, signs});
    }
  if(simplices[0].empty())
    return false; // an empty link: v would be an isolated component
  // Boundary ranks: r[k] = rank of the boundary from dimension k to k - 1.
  std::array<int, D + 1> rank{};
  for(int k = 1; k < D; ++k) {
    std::vector<std::uint64_t> rows;
    for(const Simplex& s : simplices[std::size_t(k)]) {
      std::uint64_t faces = 0;
      for(int a = 0; a < D; ++a)
        if(s.axes & (1u << a)) {
          const unsigned axes = s.axes & ~(1u << a), signs = s.signs & ~(1u << a);
          faces |= std::uint64_t(1) << index_of[std::size_t(k - 1)][axes | (signs << D)];
        }
      rows.push_back(faces);
    }
    rank[std::size_t(k)] = z2_rank(std::move(rows));
  }
  // Reduced Betti numbers: b~0 = n0 - 1 - r1, bk = nk - rk - r(k+1).
  for(int k = 0; k < D; ++k) {
    const int n = int(simplices[std::size_t(k)].size());
    const int b = n - rank[std::size_t(k)] - (k + 1 < D ? rank[std::size_t(k + 1)] : 0) - (k == 0 ? 1 : 0);
    if(b != 0)
      return false;
  }
  return true;
}

// The 3^D voxels around a voxel as bits: offset (d_0, ..., d_{D-1}) in
// {-1, 0, 1}^D at bit sum (d_a + 1) 3^a (neighbour_bit() in 3D).
template <int D>
struct Neighbourhood_bits
{
  using type = std::bitset<power_of_3(D)>;
  static void set(type& bits, std::size_t k) { bits.set(k); }
};
template <>
struct Neighbourhood_bits<3>
{
  using type = std::uint32_t;
  static void set(type& bits, std::size_t k) { bits |= 1u << k; }
};

// Whether the centre of `bits` is simple (its own bit is ignored): in 3D
// Bertrand and Malandain's test, elsewhere the link test above (the two
// agree on all 2^26 neighbourhoods in 3D: simple_vertex_check.cpp).
template <int D>
bool is_simple_neighbourhood(const typename Neighbourhood_bits<D>::type& bits)
{
  if constexpr(D == 3) {
    return is_simple_voxel(bits);
  } else {
    return vertex_link_is_acyclic<D>([&](const std::array<int, D>& o) {
      std::size_t k = 0;
      for(int a = D - 1; a >= 0; --a)
        k = 3 * k + std::size_t(o[std::size_t(a)] + 1);
      return bool(bits[k]);
    });
  }
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SIMPLE_VERTEX_H
