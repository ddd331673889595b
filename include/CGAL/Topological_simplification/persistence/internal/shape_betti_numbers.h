// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact Betti numbers of the shape {f < 0} of a filtration of a contractible
// complex of dimension 1 to 3, without persistence: one pass over the cells
// in id order (local accesses), two union-finds and a cell count.
//  - b_0: components of the graph of negative vertices and edges;
//  - b_{n-1}: by duality, the components of the positive top cells joined
//    through positive (n-1)-cells, plus one outside node that every
//    (n-1)-cell with a single co-facet joins, minus one. This is the graph
//    that Persistence's top-dimension union-find sweeps: after its positive
//    (n-1)-cells, each component without the outside node has one root top
//    cell, which a negative (n-1)-cell kills later (the complex is
//    contractible, so every top cell dies): one active (n-1)-pair;
//  - n == 3: b_1 = b_0 + b_2 - chi, chi the Euler characteristic of the
//    shape (b_3 = 0 for a subcomplex of a contractible 3-complex).
// Answers "unknown" (false) where these arguments do not apply: n outside
// 1..3, an edge without two vertices, an (n-1)-cell with more than two
// co-facets (Persistence then reduces instead), or counts that contradict
// the Euler characteristic (the complex is not contractible).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_SHAPE_BETTI_NUMBERS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_SHAPE_BETTI_NUMBERS_H

#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/persistence/internal/union_find.h>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

template <class Index>
bool unite(Union_find<Index>& uf, Index a, Index b)
{
  a = uf.find(a);
  b = uf.find(b);
  if(a == b)
    return false;
  uf.link(a, b);
  return true;
}

// Writes (b_0, ..., b_{n-1}) of {f < 0} to `betti` and returns true, or
// returns false when it cannot tell (see above).
template <class Complex, class Index>
bool shape_betti_numbers(const Complex& K, const Filtration<Index>& F, std::vector<std::size_t>& betti)
{
  using Cell = typename Complex::Cell;
  const int n = K.dimension();
  if(n < 1 || n > 3)
    return false;
  const Union_find_nodes<Complex, Index> nodes(K);
  const bool dual = n >= 2; // for n == 1, b_{n-1} is b_0
  Union_find<Index> vertices(nodes.vertex_count());
  Union_find<Index> tops(dual ? nodes.top_count() + 1 : 0);
  const Index outside = Index(nodes.top_count());
  std::int64_t negative[4] = {0, 0, 0, 0};
  std::int64_t vertex_merges = 0, positive_tops = 0, top_merges = 0;
  const std::size_t N = std::size_t(K.number_of_cells());
  for(std::size_t c = 0; c < N; ++c) {
    const int k = K.cell_dimension(Cell(c));
    if(F.is_negative(c)) {
      ++negative[k];
      if(k != 1)
        continue;
      Index ends[2] = {0, 0};
      if(edge_end_nodes(K, nodes, Cell(c), ends) != 2)
        return false;
      vertex_merges += unite(vertices, ends[0], ends[1]) ? 1 : 0;
    } else if(dual) {
      if(k == n) {
        ++positive_tops;
        continue;
      }
      if(k != n - 1)
        continue;
      Index ends[2];
      const int m = dual_edge_end_nodes(K, nodes, Cell(c), outside, ends);
      if(m > 2)
        return false;
      if(m > 0) // no co-facet: a zero column of the anti-transposed matrix, as in Persistence
        top_merges += unite(tops, ends[0], ends[1]) ? 1 : 0;
    }
  }
  const std::int64_t b0 = negative[0] - vertex_merges;
  const std::int64_t euler = negative[0] - negative[1] + negative[2] - negative[3];
  betti.assign(std::size_t(n), 0);
  betti[0] = std::size_t(b0);
  if(n == 1)
    return true;
  const std::int64_t top = positive_tops - top_merges; // components of the positive part without the outside one
  betti[std::size_t(n - 1)] = std::size_t(top);
  if(n == 2)
    return euler == b0 - top;
  const std::int64_t b1 = b0 + top - euler;
  betti[1] = std::size_t(b1);
  return b1 >= 0;
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_SHAPE_BETTI_NUMBERS_H
