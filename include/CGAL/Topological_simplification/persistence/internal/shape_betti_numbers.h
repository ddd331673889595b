// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact Betti numbers of the shape {f < 0} of a filtration of a contractible
// complex of dimension 1 to 3, without persistence: one pass over the cells
// in id order (local accesses; on two threads, a half each; on cubical
// grids without decoding cell ids), two union-finds and a cell count.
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
#include <CGAL/Topological_simplification/internal/side_by_side.h>
#include <CGAL/Topological_simplification/persistence/internal/union_find.h>

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// The cells of ids [begin, ...) one after the other, with what the count
// below asks of each: its dimension, the nodes at the ends of an edge, the
// nodes on both sides of an (n-1)-cell. Any complex: each is decoded from
// the cell id.
template <class Complex, class Index>
class Cell_walk
{
public:
  using Cell = typename Complex::Cell;
  Cell_walk(const Complex& K, const Union_find_nodes<Complex, Index>& nodes, std::size_t begin)
    : K_(K), nodes_(nodes), c_(Cell(begin))
  {}
  int dimension() const { return K_.cell_dimension(c_); }
  int edge_ends(Index ends[2]) const { return edge_end_nodes(K_, nodes_, c_, ends); }
  int dual_edge_ends(Index outside, Index ends[2]) const { return dual_edge_end_nodes(K_, nodes_, c_, outside, ends); }
  void next() { ++c_; }

private:
  const Complex& K_;
  const Union_find_nodes<Complex, Index>& nodes_;
  Cell c_;
};

// Cubical grids: the Khalimsky coordinates are kept and stepped with the
// id (the first axis fastest), so nothing is decoded; the node ids are
// those of Union_find_nodes (vertex ids, and cubes in the grid of cubes).
template <int D, class Index>
class Cell_walk<Cubical_complex<D>, Index>
{
public:
  using Complex = Cubical_complex<D>;
  Cell_walk(const Complex& K, const Union_find_nodes<Complex, Index>& nodes, std::size_t begin)
    : size_(K.khalimsky_sizes()), vertex_stride_(K.vertex_strides()), top_stride_(nodes.top_strides()),
      x_(K.coordinates(typename Complex::Cell(begin)))
  {
    count_odd();
  }
  int dimension() const { return odd_; }
  // An edge: one odd axis a; its vertices are x - e_a and x + e_a.
  int edge_ends(Index ends[2]) const
  {
    std::uint64_t v = 0, step = 0;
    for(int i = 0; i < D; ++i) {
      v += (x_[i] >> 1) * vertex_stride_[i];
      if(x_[i] & 1u)
        step = vertex_stride_[i];
    }
    ends[0] = Index(v);
    ends[1] = Index(v + step);
    return 2;
  }
  // An (n-1)-cell: one even axis a; its co-facets are the cubes at x - e_a
  // and x + e_a that lie inside the grid, in that order.
  int dual_edge_ends(Index outside, Index ends[2]) const
  {
    std::uint64_t t = 0;
    int a = 0;
    for(int i = 0; i < D; ++i) {
      if(x_[i] & 1u)
        t += (x_[i] >> 1) * top_stride_[i];
      else
        a = i;
    }
    ends[0] = ends[1] = outside;
    int m = 0;
    if(x_[a] > 0)
      ends[m++] = Index(t + (x_[a] / 2 - 1) * top_stride_[a]);
    if(x_[a] + 1 < size_[a])
      ends[m++] = Index(t + (x_[a] / 2) * top_stride_[a]);
    return m;
  }
  void next()
  {
    if(++x_[0] < size_[0]) {
      odd_ += (x_[0] & 1u) ? 1 : -1;
      return;
    }
    for(int i = 0; i < D; ++i) {
      if(i > 0 && ++x_[i] < size_[i])
        break;
      x_[i] = 0;
    }
    count_odd();
  }

private:
  void count_odd()
  {
    odd_ = 0;
    for(int i = 0; i < D; ++i)
      odd_ += int(x_[i] & 1u);
  }

  const typename Complex::Coordinates& size_;
  const typename Complex::Coordinates& vertex_stride_;
  const std::array<std::uint64_t, D>& top_stride_;
  typename Complex::Coordinates x_;
  int odd_ = 0;
};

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
// returns false when it cannot tell (see above). With `two_threads`, each
// half of the cell ids is counted on its own thread, each with the nodes of
// its own half (the vertices and top cells below or above the middle cell,
// the outside node in the upper half): an edge between the halves waits
// for the end, so that no node is written by both threads.
template <class Complex, class Index>
bool shape_betti_numbers(const Complex& K, const Filtration<Index>& F, std::vector<std::size_t>& betti,
                         bool two_threads = false)
{
  const int n = K.dimension();
  if(n < 1 || n > 3)
    return false;
  const Union_find_nodes<Complex, Index> nodes(K);
  const bool dual = n >= 2; // for n == 1, b_{n-1} is b_0
  Union_find<Index> vertices(nodes.vertex_count());
  Union_find<Index> tops(dual ? nodes.top_count() + 1 : 0);
  const Index outside = Index(nodes.top_count());
  const std::size_t N = std::size_t(K.number_of_cells());
  const std::size_t middle = two_threads ? N / 2 : N;
  // The first node of the upper half: node order follows cell order on the
  // models (for any other order the split is still safe, only slower).
  auto first_node_above = [&](std::size_t count, auto cell_of) {
    std::size_t lo = 0, hi = count;
    while(lo < hi) {
      const std::size_t m = lo + (hi - lo) / 2;
      if(std::size_t(cell_of(Index(m))) < middle)
        lo = m + 1;
      else
        hi = m;
    }
    return Index(lo);
  };
  const Index vertex_split = first_node_above(nodes.vertex_count(), [&](Index v) { return nodes.vertex_cell(v); });
  const Index top_split = dual ? first_node_above(nodes.top_count(), [&](Index t) { return nodes.top_cell(t); }) : 0;
  // One per thread, each on cache lines of its own: the counters are
  // written at nearly every cell, and a line shared by the two threads
  // would pass to and fro.
  struct alignas(64) Counts
  {
    std::int64_t negative[4] = {0, 0, 0, 0};
    std::int64_t vertex_merges = 0, positive_tops = 0, top_merges = 0;
    std::vector<std::pair<Index, Index>> edges_between, faces_between; // across the halves
    bool known = true;
  } half[2];
  auto count = [&](int h, std::size_t begin, std::size_t end) {
    Counts& k = half[h];
    auto own_vertex = [&](Index v) { return !two_threads || (v >= vertex_split) == (h == 1); };
    auto own_top = [&](Index t) { return !two_threads || (t >= top_split) == (h == 1); };
    Cell_walk<Complex, Index> cell(K, nodes, begin);
    for(std::size_t c = begin; c < end; ++c, cell.next()) {
      const int d = cell.dimension();
      if(F.is_negative(c)) {
        ++k.negative[d];
        if(d != 1)
          continue;
        Index ends[2] = {0, 0};
        if(cell.edge_ends(ends) != 2) {
          k.known = false;
          return;
        }
        if(own_vertex(ends[0]) && own_vertex(ends[1]))
          k.vertex_merges += unite(vertices, ends[0], ends[1]) ? 1 : 0;
        else
          k.edges_between.emplace_back(ends[0], ends[1]);
      } else if(dual) {
        if(d == n) {
          ++k.positive_tops;
          continue;
        }
        if(d != n - 1)
          continue;
        Index ends[2];
        const int m = cell.dual_edge_ends(outside, ends);
        if(m > 2) {
          k.known = false;
          return;
        }
        if(m == 0) // no co-facet: a zero column of the anti-transposed matrix, as in Persistence
          continue;
        if(own_top(ends[0]) && own_top(ends[1]))
          k.top_merges += unite(tops, ends[0], ends[1]) ? 1 : 0;
        else
          k.faces_between.emplace_back(ends[0], ends[1]);
      }
    }
  };
  run_side_by_side(
    two_threads, [&]() { count(0, 0, middle); }, [&]() { count(1, middle, N); });
  if(!half[0].known || !half[1].known)
    return false;
  std::int64_t negative[4] = {0, 0, 0, 0};
  std::int64_t vertex_merges = 0, positive_tops = 0, top_merges = 0;
  for(const Counts& k : half) {
    for(int d = 0; d < 4; ++d)
      negative[d] += k.negative[d];
    vertex_merges += k.vertex_merges;
    positive_tops += k.positive_tops;
    top_merges += k.top_merges;
    for(const auto& e : k.edges_between)
      vertex_merges += unite(vertices, e.first, e.second) ? 1 : 0;
    for(const auto& e : k.faces_between)
      top_merges += unite(tops, e.first, e.second) ? 1 : 0;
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
