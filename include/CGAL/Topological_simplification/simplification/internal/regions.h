// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Regions for the partial skeletons of the later iterations (Section 5.5):
// the cells of one side within a number of steps of a few seed cells,
// stepping through facets and co-facets on that side. Breadth-first, so the
// region grows with the radius, not with the complex.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_REGIONS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_REGIONS_H

#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/simplification/internal/generating_sets.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// The cells of side `Side` at most `radius` steps from `seeds` (cells of
// that side; others are ignored), seeds first. Returns false, with `out`
// cleared, as soon as more than `limit` cells are found: the region is then
// too large to be worth it. `*whole`, when given, says whether the region
// holds every cell that the seeds reach (a larger radius adds nothing).
// `marker` is clear on entry and on return.
template <class Side, class Complex, class Index>
bool cells_near(const Complex& K, const Filtration<Index>& F, const std::vector<std::size_t>& seeds, int radius,
                std::size_t limit, Cell_marker& marker, std::vector<Index>& out, bool* whole = nullptr)
{
  using Cell = typename Complex::Cell;
  out.clear();
  for(std::size_t c : seeds)
    if(Side::contains(F, c) && !marker.test_and_set(c))
      out.push_back(Index(c));
  bool small = out.size() <= limit;
  std::size_t begin = 0; // the last level found is [begin, out.size())
  for(std::size_t level = 0; small && level < std::size_t(radius) && begin < out.size(); ++level) {
    const std::size_t end = out.size();
    auto step = [&](Cell d) {
      const std::size_t c = std::size_t(d);
      if(small && Side::contains(F, c) && !marker.test_and_set(c)) {
        out.push_back(Index(c));
        small = out.size() <= limit;
      }
    };
    for(std::size_t i = begin; i < end && small; ++i) {
      K.for_each_facet(Cell(out[i]), step);
      K.for_each_cofacet(Cell(out[i]), step);
    }
    begin = end;
  }
  if(whole)
    *whole = small && begin == out.size();
  for(const Index c : out)
    marker.reset(std::size_t(c));
  if(!small)
    out.clear();
  return small;
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_REGIONS_H
