// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The scan for apparent pairs (r, c): r the youngest facet of c and c the
// oldest co-facet of r. Such a pair is a pair of the reduction (no earlier
// column can reach r), found from positions alone, in cell id order so that
// the reads are local. Any complex: one pass over the cell ids. Cubical
// grids: rows along the first axis, where the parities of the other
// coordinates fix the dimension of the even and of the odd cells of the row,
// so that cells of other dimensions are stepped over and no cell id is
// decoded (the generic pass decodes three per cell and spends most of its
// time there: 2-3 times slower at 192^3).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_APPARENT_PAIRS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_APPARENT_PAIRS_H

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>

#include <array>
#include <cstdint>
#include <limits>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Calls found(r, c) for every apparent pair whose upper cell c has dimension
// in [lo, hi] (here by increasing c; the cubical scan takes the even cells
// of a row before its odd ones); `position` maps cell ids to filtration
// positions. Returns their number.
template <class Complex, class Index, class Found>
std::size_t for_each_apparent_pair(const Complex& K, const Index* position, int lo, int hi, Found&& found)
{
  using Cell = typename Complex::Cell;
  constexpr Index none = std::numeric_limits<Index>::max();
  const std::uint64_t n = std::uint64_t(K.number_of_cells());
  std::size_t count = 0;
  for(std::uint64_t id = 0; id < n; ++id) {
    const Index c = Index(id);
    const int d = K.cell_dimension(Cell(c));
    if(d < lo || d > hi)
      continue;
    Index r = none, pr = 0;
    K.for_each_facet(Cell(c), [&](Cell f) {
      const Index p = position[std::size_t(f)];
      if(r == none || p > pr) {
        r = Index(f);
        pr = p;
      }
    });
    if(r == none)
      continue;
    const Index pc = position[c];
    bool oldest = true;
    K.for_each_cofacet(Cell(r), [&](Cell g) { oldest = oldest && position[std::size_t(g)] >= pc; });
    if(!oldest)
      continue;
    found(r, c);
    ++count;
  }
  return count;
}

template <int D, class Index, class Found>
std::size_t for_each_apparent_pair(const Cubical_complex<D>& K, const Index* position, int lo, int hi, Found&& found)
{
  const auto& size = K.khalimsky_sizes();
  const auto& stride = K.strides();
  std::size_t count = 0;
  std::array<std::uint64_t, D> x{}; // x[0] stays 0: the row's start
  for(;;) {
    std::uint64_t row = 0;
    int row_dimension = 0;
    for(int i = 1; i < D; ++i) {
      row += x[i] * stride[i];
      row_dimension += int(x[i] & 1u);
    }
    for(int odd0 = 0; odd0 < 2; ++odd0) { // the even cells of the row, then the odd ones
      const int k = row_dimension + odd0;
      if(k < lo || k > hi || k == 0) // a vertex has no facet
        continue;
      std::array<int, D> odd_axes{};
      int odd_count = 0;
      if(odd0)
        odd_axes[std::size_t(odd_count++)] = 0;
      for(int i = 1; i < D; ++i)
        if(x[i] & 1u)
          odd_axes[std::size_t(odd_count++)] = i;
      for(std::uint64_t x0 = std::uint64_t(odd0); x0 < size[0]; x0 += 2) {
        const std::uint64_t c = row + x0;
        // The youngest facet: a step down or up along an odd axis.
        Index pr = 0;
        std::uint64_t r = 0;
        int axis = -1;
        bool up = false;
        for(int j = 0; j < odd_count; ++j) {
          const std::uint64_t s = stride[std::size_t(odd_axes[std::size_t(j)])];
          const Index below = position[c - s], above = position[c + s];
          if(axis < 0 || below > pr) {
            pr = below;
            r = c - s;
            axis = odd_axes[std::size_t(j)];
            up = false;
          }
          if(above > pr) {
            pr = above;
            r = c + s;
            axis = odd_axes[std::size_t(j)];
            up = true;
          }
        }
        // Its co-facets: a step along each of its even coordinates (those of
        // c, and `axis`), inside the grid; c is one of them.
        const Index pc = position[c];
        bool oldest = true;
        for(int i = 0; i < D && oldest; ++i) {
          std::uint64_t xi = i == 0 ? x0 : x[std::size_t(i)];
          if(i == axis)
            xi = up ? xi + 1 : xi - 1;
          if(xi & 1u)
            continue;
          const std::uint64_t s = stride[std::size_t(i)];
          oldest = !(xi > 0 && position[r - s] < pc) && !(xi + 1 < size[std::size_t(i)] && position[r + s] < pc);
        }
        if(!oldest)
          continue;
        found(Index(r), Index(c));
        ++count;
      }
    }
    int i = 1; // the next row
    while(i < D && ++x[std::size_t(i)] == size[std::size_t(i)]) {
      x[std::size_t(i)] = 0;
      ++i;
    }
    if(i >= D)
      return count;
  }
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_APPARENT_PAIRS_H
