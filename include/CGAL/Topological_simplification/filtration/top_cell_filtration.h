// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The top-cell filtration of a cubical grid (the T-construction, or closed
// cubes): one value per top cell (a voxel, in 3D), f = value - iso (inside
// below) or iso - value (inside above); a lower cell's time is the smallest
// f over the top cells that contain it, so the shape {f < 0} is the union of
// the closed top cells of the inside voxels, whose topology is that of the
// voxels with 3^D - 1 connectivity (26 in 3D, 8 in 2D). Cells are ordered
// by (time, dimension, cell id), exactly as the lower-star filtration.
//
// Construction, O(cells + top cells): the top cells are sorted into groups
// of equal value; the smallest group over the top cofaces of every cell is
// a minimum over a box of top cells, separable, so it is found by one pass
// per axis over the Khalimsky grid (each pass takes the minimum of the two
// neighbours along its axis); then the counting sort of the lower-star
// filtration (internal/grouped_counting_sort.h). The passes split their
// lines between two threads on large grids.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_TOP_CELL_FILTRATION_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_TOP_CELL_FILTRATION_H

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/filtration/internal/grouped_counting_sort.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {

// Writes to g[c], for every cell c of K, the smallest top_group over the top
// cells containing c. Pass a fills the cells whose coordinates above a are
// odd (inside a row of top cells) from those of pass a - 1: an even
// coordinate a takes the smaller of its two neighbours on axis a; pass 0
// reads the top cells themselves.
template <int D, class Index>
void smallest_top_groups(const Cubical_complex<D>& K, const std::vector<Index>& top_group, std::vector<Index>& g)
{
  const auto& m = K.khalimsky_sizes();
  const auto& stride = K.strides();
  for(int a = 0; a < D; ++a) {
    // The lines along axis a: every coordinate of the other axes below a,
    // the odd ones above a.
    std::array<std::uint64_t, D> count;
    std::uint64_t lines = 1;
    for(int b = 0; b < D; ++b) {
      count[b] = b == a ? 1 : (b < a ? m[b] : (m[b] - 1) / 2);
      lines *= count[b];
    }
    auto pass = [&, a](std::uint64_t from, std::uint64_t to) {
      for(std::uint64_t line = from; line < to; ++line) {
        std::uint64_t rest = line, base = 0, top = 0, top_stride = 1;
        for(int b = 0; b < D; ++b) {
          const std::uint64_t x = rest % count[b];
          rest /= count[b];
          if(b != a)
            base += (b < a ? x : 2 * x + 1) * stride[b];
          if(b > a)
            top += x * top_stride;
          top_stride *= (m[b] - 1) / 2;
        }
        const std::uint64_t s = stride[a];
        if(a == 0)
          for(std::uint64_t x = 1; x < m[0]; x += 2)
            g[base + x * s] = top_group[top + (x - 1) / 2];
        for(std::uint64_t x = 0; x < m[a]; x += 2) {
          const std::uint64_t c = base + x * s;
          if(x == 0)
            g[c] = g[c + s];
          else if(x + 1 == m[a])
            g[c] = g[c - s];
          else
            g[c] = std::min(g[c - s], g[c + s]);
        }
      }
    };
    const bool two = use_second_thread(lines * m[a]);
    run_side_by_side(two, [&]() { pass(0, two ? lines / 2 : lines); }, [&]() {
      if(two)
        pass(lines / 2, lines);
    });
  }
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationFiltration
/// The top-cell filtration of `top_values` (one per top cell of `complex`,
/// indexed in the grid of top cells, `(n_1 - 1) x ... x (n_D - 1)`, first axis
/// fastest: voxel `(i_1, ..., i_D)` is the cube with lowest vertex
/// `(i_1, ..., i_D)`): a top cell's time is `value - iso` (`Inside::below`) or
/// `iso - value` (`Inside::above`), a lower cell's time is the smallest time
/// of the top cells containing it. The shape {f < 0} is the union of the
/// closed top cells of the inside voxels (the T-construction): in 3D, the
/// topology of those voxels with 26-connectivity (the background with 6).
/// A value exactly at `iso` is outside. Cells are ordered by time, then
/// dimension, then cell id, so the result is reproducible bit for bit.
///
/// \tparam Index `std::uint32_t` up to 2^32 - 2 cells, `std::uint64_t` beyond.
/// \tparam Values a random-access range of arithmetic values with `std::size()`.
/// \throws Invalid_input when an axis has fewer than 2 vertices (no top
///         cell), the number of values differs from the number of top cells, a
///         value or `iso` is NaN or infinite, or the cells do not fit in `Index`.
template <class Index = std::uint32_t, int D, class Values>
Filtration<Index> make_top_cell_filtration(const Cubical_complex<D>& complex, const Values& top_values,
                                           double iso = 0.0, Inside inside = Inside::below)
{
  const std::string name = "top-cell filtration";
  std::uint64_t tops = 1;
  for(int a = 0; a < D; ++a) {
    if(complex.vertex_counts()[a] < 2)
      throw Invalid_input(name + ": the grid has " + std::to_string(complex.vertex_counts()[a]) +
                          " vertex along axis " + std::to_string(a) + ", so no top cell; 2 at least are needed");
    tops *= complex.vertex_counts()[a] - 1;
  }
  const std::uint64_t n_cells = std::uint64_t(complex.number_of_cells());
  internal::check_cell_count<Index>(n_cells, name);
  const std::vector<double> f = internal::checked_times(top_values, tops, iso, inside, name, "top cell", "top cells");
  std::vector<Index> top_group;
  const std::vector<double> group_time = internal::group_equal_values(f, top_group);
  // Each cell's group, in what becomes the position array.
  std::vector<Index> position(n_cells);
  internal::smallest_top_groups(complex, top_group, position);
  const std::uint64_t dims = std::uint64_t(D) + 1;
  auto key_of = [&](std::uint64_t c) {
    return std::uint64_t(position[c]) * dims + std::uint64_t(complex.cell_dimension(c));
  };
  return internal::filtration_by_group_keys<Index>(n_cells, dims, group_time, std::move(position), key_of);
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_TOP_CELL_FILTRATION_H
