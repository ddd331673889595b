// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Section 5.4: the bipartite conflict graph of candidate cuts and fills. A
// cut and a fill conflict when a cell of the cut is a facet of a cell of the
// fill (codimension 1 suffices, Lemma A.1), and the cut and the fill of the
// same pair always conflict. Built without quadratic scans: the cut cells are
// sorted once, then the facets of every fill cell are looked up.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_CONFLICT_GRAPH_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_CONFLICT_GRAPH_H

#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/simplification/internal/generating_sets.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// `cut_pair[i]` / `fill_pair[j]`: the pair that cut i / fill j removes.
template <class Complex, class Index>
std::vector<std::pair<std::size_t, std::size_t>> conflict_edges(const Complex& K, const Filtration<Index>& F,
                                                                 const Cell_sets<Index>& cuts,
                                                                 const std::vector<std::size_t>& cut_pair,
                                                                 const Cell_sets<Index>& fills,
                                                                 const std::vector<std::size_t>& fill_pair)
{
  using Cell = typename Complex::Cell;
  std::vector<std::pair<Index, std::size_t>> cut_cells; // (cell, cut)
  cut_cells.reserve(cuts.total_size());
  for(std::size_t i = 0; i < cuts.size(); ++i)
    for(const Index* c = cuts.begin(i); c != cuts.end(i); ++c)
      cut_cells.emplace_back(*c, i);
  std::sort(cut_cells.begin(), cut_cells.end());

  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for(std::size_t j = 0; j < fills.size(); ++j)
    for(const Index* y = fills.begin(j); y != fills.end(j); ++y)
      K.for_each_facet(Cell(*y), [&](Cell x) {
        if(!F.is_negative(std::size_t(x)))
          return;
        auto it = std::lower_bound(cut_cells.begin(), cut_cells.end(), std::make_pair(Index(x), std::size_t(0)));
        for(; it != cut_cells.end() && it->first == Index(x); ++it)
          edges.emplace_back(it->second, j);
      });
  // Same pair: match cuts and fills by pair index.
  std::vector<std::pair<std::size_t, std::size_t>> by_pair; // (pair, fill)
  for(std::size_t j = 0; j < fill_pair.size(); ++j)
    by_pair.emplace_back(fill_pair[j], j);
  std::sort(by_pair.begin(), by_pair.end());
  for(std::size_t i = 0; i < cut_pair.size(); ++i) {
    auto it = std::lower_bound(by_pair.begin(), by_pair.end(), std::make_pair(cut_pair[i], std::size_t(0)));
    if(it != by_pair.end() && it->first == cut_pair[i])
      edges.emplace_back(i, it->second);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_CONFLICT_GRAPH_H
