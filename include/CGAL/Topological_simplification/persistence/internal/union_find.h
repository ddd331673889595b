// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Union-find on a plain array of parent indices with path halving. The
// representative of a set is chosen by the caller (link(child, root)), which
// is how the elder rule keeps the oldest cell as representative.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_UNION_FIND_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_UNION_FIND_H

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/complexes/internal/fast_division.h>
#include <CGAL/Topological_simplification/internal/incidence.h>
#include <CGAL/Topological_simplification/internal/lookahead.h>
#include <CGAL/Topological_simplification/persistence/internal/huge_pages.h>

#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

template <class Index>
class Union_find
{
public:
  explicit Union_find(std::size_t n) : parent_(n)
  {
    for(std::size_t i = 0; i < n; ++i)
      parent_[i] = Index(i);
  }
  Index find(Index x)
  {
    while(parent_[x] != x) {
      const Index g = parent_[parent_[x]];
      parent_[x] = g;
      x = g;
    }
    return x;
  }
  // Makes root `child` point to root `root`.
  void link(Index child, Index root) { parent_[child] = root; }
  std::size_t memory_bytes() const { return parent_.capacity() * sizeof(Index); }

private:
  std::vector<Index> parent_;
};


// Union-find whose roots carry a key (the filtration position of the
// component's oldest cell), stored next to the parent so that a find and
// the elder-rule comparison touch one cache line.
template <class Index>
class Keyed_union_find
{
public:
  explicit Keyed_union_find(std::size_t n) { assign_with_huge_pages(nodes_, n, Node{0, 0}); }
  void init(Index x, Index key) { nodes_[x] = Node{x, key}; }
  Index find(Index x)
  {
    while(nodes_[x].parent != x) {
      const Index g = nodes_[nodes_[x].parent].parent;
      nodes_[x].parent = g;
      x = g;
    }
    return x;
  }
  Index key(Index root) const { return nodes_[root].key; }
  void prefetch(Index x) const { prefetch_for_write(&nodes_[x]); } // find() writes it
  void link(Index child, Index root) { nodes_[child].parent = root; }
  std::size_t memory_bytes() const { return nodes_.capacity() * sizeof(Node); }

private:
  struct Node
  {
    Index parent, key;
  };
  std::vector<Node> nodes_;
};

// Union-find nodes of the vertices and of the top cells of a complex: by
// default their cell ids (arrays over all cells).
template <class Complex, class Index>
struct Union_find_nodes
{
  using Cell = typename Complex::Cell;
  explicit Union_find_nodes(const Complex& K) : n_(std::size_t(K.number_of_cells())) {}
  std::size_t vertex_count() const { return n_; }
  std::size_t top_count() const { return n_; }
  Index vertex_node(Cell c) const { return Index(c); }
  Cell vertex_cell(Index v) const { return Cell(v); }
  Index top_node(Cell c) const { return Index(c); }
  Cell top_cell(Index t) const { return Cell(t); }
  std::size_t n_;
};

// Cubical grids: vertices by vertex id and top cells by their index in the
// grid of cubes, so that the arrays have one entry per node (8 times fewer
// than cells in 3D) and neighbouring nodes are close in memory.
template <int D, class Index>
struct Union_find_nodes<Cubical_complex<D>, Index>
{
  using Complex = Cubical_complex<D>;
  using Cell = typename Complex::Cell;
  explicit Union_find_nodes(const Complex& K) : K_(K)
  {
    std::uint64_t s = 1;
    for(int i = 0; i < D; ++i) {
      const std::uint64_t m = K.vertex_counts()[i] - 1;
      top_strides_[i] = s;
      top_divisors_[i] = Fast_divisor(m ? m : 1);
      s *= m;
    }
    top_count_ = s;
  }
  std::size_t vertex_count() const { return std::size_t(K_.number_of_vertices()); }
  std::size_t top_count() const { return std::size_t(top_count_); }
  // Strides of the grid of cubes: the node of the cube at Khalimsky
  // coordinates x is the sum of (x_i >> 1) * top_strides()[i].
  const std::array<std::uint64_t, D>& top_strides() const { return top_strides_; }
  Index vertex_node(Cell c) const { return Index(K_.cell_vertex(c)); }
  Cell vertex_cell(Index v) const { return K_.vertex_cell(Cell(v)); }
  Index top_node(Cell c) const
  {
    const auto x = K_.coordinates(c);
    std::uint64_t t = 0;
    for(int i = 0; i < D; ++i)
      t += (x[i] >> 1) * top_strides_[i];
    return Index(t);
  }
  Cell top_cell(Index t) const
  {
    std::uint64_t rest = t, k = 0;
    Cell c = 0;
    for(int i = 0; i < D - 1; ++i) {
      top_divisors_[i].divide(rest, rest, k);
      c += (2 * k + 1) * K_.strides()[i];
    }
    return c + (2 * rest + 1) * K_.strides()[D - 1];
  }

private:
  const Complex& K_;
  std::array<std::uint64_t, D> top_strides_;
  std::array<Fast_divisor, D> top_divisors_;
  std::uint64_t top_count_ = 0;
};

// The nodes of the first two ends of the link `c` in `ends`: its facets
// (vertices) for an edge, its co-facets (top cells) for an (n-1)-cell with
// `Dual`. Returns the number of its ends.
template <bool Dual, class Complex, class Index>
int link_end_nodes(const Complex& K, const Union_find_nodes<Complex, Index>& nodes, typename Complex::Cell c,
                   Index ends[2])
{
  int m = 0;
  auto end = [&](typename Complex::Cell x) {
    if(m < 2)
      ends[m] = Dual ? nodes.top_node(x) : nodes.vertex_node(x);
    ++m;
  };
  for_each_incident<Dual>(K, c, end);
  return m;
}

// The nodes of the two vertices of edge `e` in `ends`; returns the number of
// its facets (2 for an edge; the nodes of the first two are kept).
template <class Complex, class Index>
int edge_end_nodes(const Complex& K, const Union_find_nodes<Complex, Index>& nodes, typename Complex::Cell e,
                   Index ends[2])
{
  return link_end_nodes<false>(K, nodes, e, ends);
}

// Dually, the nodes of the top cells on both sides of the (n-1)-cell `s`,
// `outside` for a side without one; returns the number of its co-facets.
template <class Complex, class Index>
int dual_edge_end_nodes(const Complex& K, const Union_find_nodes<Complex, Index>& nodes, typename Complex::Cell s,
                        Index outside, Index ends[2])
{
  ends[0] = ends[1] = outside;
  return link_end_nodes<true>(K, nodes, s, ends);
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_UNION_FIND_H
