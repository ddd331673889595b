// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Betti numbers of a set of voxels straight from the voxels, without a cell
// complex or a filtration: what the tool counts on every volume it writes.
// Voxels beyond the grid's border are background.
//  - b_0: components of the foreground under its connectivity;
//  - b_2: components of the background under the other connectivity, with
//    everything beyond the border as one more component, minus that one;
//  - b_1 = b_0 + b_2 - chi, where chi, the Euler characteristic of the
//    foreground's complex, sums a table over the 2x2x2 windows of voxels.
// With 6-connectivity that complex is the full subcomplex of the grid whose
// vertices are the foreground voxels (what the lower-star filtration
// builds); with 26-connectivity it is the union of the voxels as closed
// cubes. Either way the background takes the other connectivity, so the
// counts are those of that complex by Alexander duality.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_VOXEL_TOPOLOGY_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_VOXEL_TOPOLOGY_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>
#include <CGAL/Topological_simplification/persistence/internal/union_find.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {

// Reads a voxel mask with everything beyond the border outside.
class Voxel_grid_view
{
public:
  Voxel_grid_view(const std::vector<std::uint8_t>& inside, const std::array<std::uint64_t, 3>& size)
    : inside_(inside), n_(size)
  {}
  bool at(std::int64_t i, std::int64_t j, std::int64_t k) const
  {
    if(i < 0 || j < 0 || k < 0 || i >= std::int64_t(n_[0]) || j >= std::int64_t(n_[1]) || k >= std::int64_t(n_[2]))
      return false;
    return inside_[std::size_t(i + std::int64_t(n_[0]) * (j + std::int64_t(n_[1]) * k))] != 0;
  }
  // The 8 voxels (i-1..i) x (j-1..j) x (k-1..k) as bits dx + 2 dy + 4 dz.
  unsigned window(std::int64_t i, std::int64_t j, std::int64_t k) const
  {
    unsigned bits = 0;
    for(unsigned b = 0; b < 8; ++b)
      if(at(i - 1 + (b & 1), j - 1 + ((b >> 1) & 1), k - 1 + ((b >> 2) & 1)))
        bits |= 1u << b;
    return bits;
  }
  const std::array<std::uint64_t, 3>& size() const { return n_; }
  bool operator[](std::size_t v) const { return inside_[v] != 0; }

private:
  const std::vector<std::uint8_t>& inside_;
  std::array<std::uint64_t, 3> n_;
};

// The contribution to chi of the cells that a window of voxels owns: in the
// closed-cube complex, the corner at the window's centre and the edges,
// squares and cube that leave it towards +x, +y, +z; in the full
// subcomplex, the voxel at the window's (0,0,0) as a vertex and the edges,
// squares and cube that leave it towards the window's other voxels. Every
// cell is owned by exactly one window, so chi is the sum over all windows.
inline std::array<int, 256> euler_window_table(bool closed_cubes)
{
  std::array<int, 256> t{};
  for(unsigned w = 0; w < 256; ++w) {
    auto all = [w](unsigned set) { return (w & set) == set; };
    auto any = [w](unsigned set) { return (w & set) != 0; };
    const unsigned plus[3] = {0xAAu, 0xCCu, 0xF0u}; // voxels with d_a = 1
    int chi = 0;
    if(closed_cubes) {
      chi += any(0xFFu) ? 1 : 0;
      for(int a = 0; a < 3; ++a) {
        chi -= any(plus[a]) ? 1 : 0;                                         // edge along a
        chi += any(plus[(a + 1) % 3] & plus[(a + 2) % 3]) ? 1 : 0;           // square across a
      }
      chi -= any(0x80u) ? 1 : 0;                                             // the cube
    } else {
      chi += all(0x01u) ? 1 : 0;
      chi -= (all(0x03u) ? 1 : 0) + (all(0x05u) ? 1 : 0) + (all(0x11u) ? 1 : 0);
      chi += (all(0x0Fu) ? 1 : 0) + (all(0x33u) ? 1 : 0) + (all(0x55u) ? 1 : 0);
      chi -= all(0xFFu) ? 1 : 0;
    }
    t[w] = chi;
  }
  return t;
}

inline std::int64_t voxel_euler_characteristic(const Voxel_grid_view& g, bool closed_cubes)
{
  const std::array<int, 256> table = euler_window_table(closed_cubes);
  const auto& n = g.size();
  std::int64_t chi = 0;
  // Every window centred at a corner 0..n: those of the full subcomplex have
  // their (0,0,0) voxel at -1..n-1, and the ones at -1 own nothing.
  for(std::int64_t k = 0; k <= std::int64_t(n[2]); ++k)
    for(std::int64_t j = 0; j <= std::int64_t(n[1]); ++j)
      for(std::int64_t i = 0; i <= std::int64_t(n[0]); ++i)
        chi += table[g.window(i, j, k)];
  return chi;
}

// Components of the voxels with `inside == side`, joined through the
// neighbours at offsets of squared length at most `reach` (1: 6-adjacency,
// 3: 26-adjacency); background voxels on the border join one more node,
// the outside. Returns the number of components (the outside's included).
inline std::size_t voxel_components(const Voxel_grid_view& g, bool side, int reach)
{
  const auto& n = g.size();
  const std::uint64_t N = n[0] * n[1] * n[2];
  if(N >= std::uint64_t(std::numeric_limits<std::uint32_t>::max()))
    throw Invalid_input("voxel_betti_numbers: " + std::to_string(N) + " voxels are more than 2^32 - 2");
  const std::uint32_t outside = std::uint32_t(N);
  Union_find<std::uint32_t> uf(std::size_t(N) + 1);
  auto unite = [&uf](std::uint32_t a, std::uint32_t b) {
    a = uf.find(a);
    b = uf.find(b);
    if(a != b)
      uf.link(a < b ? b : a, a < b ? a : b);
  };
  const std::int64_t nx = std::int64_t(n[0]), ny = std::int64_t(n[1]), nz = std::int64_t(n[2]);
  for(std::int64_t k = 0; k < nz; ++k)
    for(std::int64_t j = 0; j < ny; ++j)
      for(std::int64_t i = 0; i < nx; ++i) {
        const std::uint32_t v = std::uint32_t(i + nx * (j + ny * k));
        if(g[v] != side)
          continue;
        if(!side && (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1))
          unite(v, outside);
        // The neighbours before v in id order: 3 or 13 of them.
        for(int dz = -1; dz <= 0; ++dz)
          for(int dy = -1; dy <= 1; ++dy)
            for(int dx = -1; dx <= 1; ++dx) {
              if(dz == 0 && (dy > 0 || (dy == 0 && dx >= 0)))
                continue;
              // Beyond the border is the outside, joined above.
              if(dx * dx + dy * dy + dz * dz > reach || i + dx < 0 || i + dx >= nx || j + dy < 0 || j + dy >= ny ||
                 k + dz < 0)
                continue;
              if(g.at(i + dx, j + dy, k + dz) == side)
                unite(v, std::uint32_t((i + dx) + nx * ((j + dy) + ny * (k + dz))));
            }
      }
  std::size_t components = side ? 0 : 1; // the outside is a root
  for(std::uint32_t v = 0; v < outside; ++v)
    if(g[v] == side && uf.find(v) == v)
      ++components;
  if(!side && uf.find(outside) != outside)
    --components; // the outside joined a voxel's root, counted already
  return components;
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// The Betti numbers (b0, b1, b2) of the voxels `inside[v] != 0` of a 3D grid
/// of `size` voxels (x fastest), counted from the voxels alone: components,
/// components of the background, and the Euler characteristic. With
/// `connectivity` 6, voxels touching by a face are connected, the
/// background takes 26-connectivity and the numbers are those of the cell
/// complex that the lower-star filtration makes of the voxels; with 26,
/// voxels touching by a corner are connected (the voxels are closed cubes),
/// the background takes 6-connectivity. Voxels beyond the border are
/// background. O(voxels), on two threads for large grids.
///
/// \throws Invalid_input when `inside` does not have one value per voxel,
///         `connectivity` is neither 6 nor 26, or the grid has 2^32 - 1
///         voxels or more.
inline std::array<std::size_t, 3> voxel_betti_numbers(const std::vector<std::uint8_t>& inside,
                                                      const std::array<std::uint64_t, 3>& size, int connectivity = 6)
{
  if(connectivity != 6 && connectivity != 26)
    throw Invalid_input("voxel_betti_numbers: connectivity " + std::to_string(connectivity) + " is neither 6 nor 26");
  if(std::uint64_t(inside.size()) != size[0] * size[1] * size[2])
    throw Invalid_input("voxel_betti_numbers: " + std::to_string(inside.size()) + " voxels given for a grid of " +
                        std::to_string(size[0]) + " x " + std::to_string(size[1]) + " x " + std::to_string(size[2]));
  const internal::Voxel_grid_view g(inside, size);
  const bool cubes = connectivity == 26;
  std::size_t b0 = 0, background = 0;
  std::int64_t chi = 0;
  internal::run_side_by_side(
    internal::use_second_thread(inside.size()),
    [&] {
      b0 = internal::voxel_components(g, true, cubes ? 3 : 1);
      chi = internal::voxel_euler_characteristic(g, cubes);
    },
    [&] { background = internal::voxel_components(g, false, cubes ? 1 : 3); });
  const std::size_t b2 = background - 1;
  const std::int64_t b1 = std::int64_t(b0) + std::int64_t(b2) - chi;
  if(b1 < 0)
    throw Invalid_input("voxel_betti_numbers: inconsistent counts (b1 < 0); this is a bug");
  return {{b0, std::size_t(b1), b2}};
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_VOXEL_TOPOLOGY_H
