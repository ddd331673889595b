// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Test oracles for persistence, independent of the package's persistence
// code: a naive dense exhaustive Z/2 reduction of the whole boundary matrix
// (and of its anti-transpose), and PHAT's twist reduction on the same
// boundary matrix.

#ifndef TOPOSIMP_TEST_DENSE_REDUCTION_H
#define TOPOSIMP_TEST_DENSE_REDUCTION_H

#include <CGAL/Topological_simplification/filtration/Filtration.h>

#include <phat/boundary_matrix.h>
#include <phat/compute_persistence_pairs.h>
#include <phat/persistence_pairs.h>
#include <phat/algorithms/twist_reduction.h>
#include <phat/representations/default_representations.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

namespace toposimp_test {

// Exhaustive reduction (Edelsbrunner-Zomorodian) of a dense N x N matrix
// whose column j lists row indices < j: every entry that is the pivot of an
// earlier column is eliminated, bottom-up. low[j] = pivot row or -1.
struct Dense_reduction
{
  std::size_t n = 0, words = 0;
  std::vector<std::vector<std::uint64_t>> column;
  std::vector<long> low, column_of_low;

  explicit Dense_reduction(const std::vector<std::vector<std::size_t>>& columns)
    : n(columns.size()), words((columns.size() + 63) / 64), column(n), low(n, -1), column_of_low(n, -1)
  {
    for(std::size_t j = 0; j < n; ++j) {
      std::vector<std::uint64_t>& c = column[j];
      c.assign(words, 0);
      for(std::size_t r : columns[j])
        c[r / 64] ^= std::uint64_t(1) << (r % 64);
      for(std::size_t r = j; r-- > 0;)
        if(bit(c, r) && column_of_low[r] >= 0) {
          const auto& o = column[std::size_t(column_of_low[r])];
          for(std::size_t w = 0; w < words; ++w)
            c[w] ^= o[w];
        }
      for(std::size_t r = j; r-- > 0;)
        if(bit(c, r)) {
          low[j] = long(r);
          column_of_low[r] = long(j);
          break;
        }
    }
  }
  static bool bit(const std::vector<std::uint64_t>& c, std::size_t r) { return (c[r / 64] >> (r % 64)) & 1u; }
  std::vector<std::size_t> rows(std::size_t j) const
  {
    std::vector<std::size_t> out;
    for(std::size_t r = 0; r < n; ++r)
      if(bit(column[j], r))
        out.push_back(r);
    return out;
  }
};

// Boundary matrix in filtration positions: column p = positions of the facets
// of the cell at position p (sorted).
template <class Complex, class Index>
std::vector<std::vector<std::size_t>> boundary_in_positions(const Complex& K,
                                                            const CGAL::Topological_simplification::Filtration<Index>& F)
{
  std::vector<std::vector<std::size_t>> cols(F.size());
  for(std::size_t p = 0; p < F.size(); ++p) {
    K.for_each_facet(typename Complex::Cell(F.cell(p)),
                     [&](typename Complex::Cell f) { cols[p].push_back(F.position(std::size_t(f))); });
    std::sort(cols[p].begin(), cols[p].end());
  }
  return cols;
}

// The anti-transposed matrix: column q = N-1-p lists N-1-position of the
// co-facets of the cell at position p.
template <class Complex, class Index>
std::vector<std::vector<std::size_t>> coboundary_anti_transposed(
  const Complex& K, const CGAL::Topological_simplification::Filtration<Index>& F)
{
  const std::size_t n = F.size();
  std::vector<std::vector<std::size_t>> cols(n);
  for(std::size_t p = 0; p < n; ++p) {
    auto& c = cols[n - 1 - p];
    K.for_each_cofacet(typename Complex::Cell(F.cell(p)),
                       [&](typename Complex::Cell f) { c.push_back(n - 1 - F.position(std::size_t(f))); });
    std::sort(c.begin(), c.end());
  }
  return cols;
}

// PHAT's pairs (birth position, death position) of the same boundary matrix.
template <class Complex, class Index>
std::set<std::pair<std::size_t, std::size_t>> phat_pairs(const Complex& K,
                                                         const CGAL::Topological_simplification::Filtration<Index>& F)
{
  const auto cols = boundary_in_positions(K, F);
  phat::boundary_matrix<phat::vector_vector> m;
  m.set_num_cols(phat::index(cols.size()));
  std::vector<phat::index> col;
  for(std::size_t p = 0; p < cols.size(); ++p) {
    m.set_dim(phat::index(p), phat::dimension(K.cell_dimension(typename Complex::Cell(F.cell(p)))));
    col.assign(cols[p].begin(), cols[p].end());
    m.set_col(phat::index(p), col);
  }
  phat::persistence_pairs pairs;
  phat::compute_persistence_pairs<phat::twist_reduction>(pairs, m);
  std::set<std::pair<std::size_t, std::size_t>> out;
  for(phat::index i = 0; i < pairs.get_num_pairs(); ++i) {
    const auto pr = pairs.get_pair(i);
    out.emplace(std::size_t(pr.first), std::size_t(pr.second));
  }
  return out;
}

} // namespace toposimp_test

#endif // TOPOSIMP_TEST_DENSE_REDUCTION_H
