// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Betti numbers of a subcomplex X of a contractible n-complex without
// persistence and without matrices: b_0 by connected components of the
// vertex-edge graph of X, b_{n-1} by Alexander duality (components of the
// complement, the top cells joined through (n-1)-cells not in X, plus one
// outside node reached through the complex's boundary, minus one), and in
// 3D b_1 from the Euler characteristic. Used where brute-force ranks are too
// slow (the batch of random cases).

#ifndef TOPOSIMP_TEST_BETTI_ORACLES_H
#define TOPOSIMP_TEST_BETTI_ORACLES_H

#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace toposimp_test {

class Union_find
{
public:
  explicit Union_find(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t(0)); }
  std::size_t find(std::size_t x)
  {
    while(parent_[x] != x)
      x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  bool unite(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if(a == b)
      return false;
    parent_[a] = b;
    return true;
  }

private:
  std::vector<std::size_t> parent_;
};

// (b_0, ..., b_{n-1}) of X = {cells c with in(c)} for n <= 3.
template <class Complex, class InSubcomplex>
std::vector<std::size_t> betti_by_components_and_euler(const Complex& K, InSubcomplex in)
{
  using Cell = typename Complex::Cell;
  const int n = K.dimension();
  if(n < 1 || n > 3)
    throw std::logic_error("betti_by_components_and_euler: dimension 1 to 3 only");
  const std::size_t N = std::size_t(K.number_of_cells());
  // b_0: vertices of X joined by the edges of X.
  Union_find vertices(N);
  std::size_t b0 = 0;
  long long euler = 0;
  for(Cell c = 0; c < K.number_of_cells(); ++c) {
    if(!in(c))
      continue;
    const int k = K.cell_dimension(c);
    euler += (k % 2 ? -1 : 1);
    if(k == 0)
      ++b0;
    else if(k == 1) {
      std::vector<Cell> ends;
      K.for_each_facet(c, [&](Cell v) { ends.push_back(v); });
      if(vertices.unite(std::size_t(ends[0]), std::size_t(ends[1])))
        --b0;
    }
  }
  // b_{n-1}: components of the complement through (n-1)-cells not in X,
  // node N standing for the outside of the complex.
  Union_find complement(N + 1);
  std::size_t components = 1; // the outside
  for(Cell c = 0; c < K.number_of_cells(); ++c)
    if(!in(c) && K.cell_dimension(c) == n)
      ++components;
  for(Cell c = 0; c < K.number_of_cells(); ++c) {
    if(in(c) || K.cell_dimension(c) != n - 1)
      continue;
    std::vector<Cell> sides;
    K.for_each_cofacet(c, [&](Cell t) { sides.push_back(t); });
    if(sides.empty()) // no top cell on either side (a flat grid): not in the dual graph
      continue;
    const std::size_t a = std::size_t(sides[0]), b = sides.size() > 1 ? std::size_t(sides[1]) : N;
    if(complement.unite(a, b))
      --components;
  }
  const std::size_t b_top = components - 1;
  std::vector<std::size_t> betti(std::size_t(n), 0);
  betti[0] = b0;
  if(n == 1) {
    if(static_cast<long long>(b0) != euler)
      throw std::logic_error("betti_by_components_and_euler: inconsistent 1D counts");
    return betti;
  }
  betti[std::size_t(n - 1)] = (n == 2 ? 0 : b_top);
  if(n == 2) {
    betti[1] = b_top;
    if(static_cast<long long>(b0) - static_cast<long long>(b_top) != euler)
      throw std::logic_error("betti_by_components_and_euler: inconsistent 2D counts");
    return betti;
  }
  // 3D: chi = b0 - b1 + b2.
  const long long b1 = static_cast<long long>(b0) + static_cast<long long>(b_top) - euler;
  if(b1 < 0)
    throw std::logic_error("betti_by_components_and_euler: negative b1");
  betti[1] = std::size_t(b1);
  return betti;
}

} // namespace toposimp_test

#endif // TOPOSIMP_TEST_BETTI_ORACLES_H
