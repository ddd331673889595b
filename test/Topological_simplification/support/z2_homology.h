// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Brute-force Z/2 homology for small complexes: dense boundary matrices
// reduced by Gaussian elimination. An oracle independent of the package's
// persistence code: b_k = n_k - rank(d_k) - rank(d_{k+1}).

#ifndef TOPOSIMP_TEST_Z2_HOMOLOGY_H
#define TOPOSIMP_TEST_Z2_HOMOLOGY_H

#include <cstdint>
#include <vector>

namespace toposimp_test {

// Rank over Z/2 of a matrix given as rows of 64-bit words.
inline std::size_t z2_rank(std::vector<std::vector<std::uint64_t>> rows)
{
  std::size_t rank = 0;
  if(rows.empty())
    return 0;
  const std::size_t words = rows[0].size();
  for(std::size_t col = 0; col < words * 64 && rank < rows.size(); ++col) {
    const std::size_t w = col / 64;
    const std::uint64_t bit = std::uint64_t(1) << (col % 64);
    std::size_t pivot = rank;
    while(pivot < rows.size() && !(rows[pivot][w] & bit))
      ++pivot;
    if(pivot == rows.size())
      continue;
    std::swap(rows[pivot], rows[rank]);
    for(std::size_t r = 0; r < rows.size(); ++r)
      if(r != rank && (rows[r][w] & bit))
        for(std::size_t j = 0; j < words; ++j)
          rows[r][j] ^= rows[rank][j];
    ++rank;
  }
  return rank;
}

// Betti numbers b_0..b_dim of the subcomplex of cells for which
// `in(cell)` holds (the caller guarantees it is closed under faces).
template <class Complex, class InSubcomplex>
std::vector<std::size_t> z2_betti_numbers(const Complex& K, InSubcomplex in)
{
  using Cell = typename Complex::Cell;
  const int n = K.dimension();
  std::vector<std::vector<Cell>> cells(n + 1);
  std::vector<std::size_t> local(std::size_t(K.number_of_cells()));
  for(Cell c = 0; c < K.number_of_cells(); ++c)
    if(in(c)) {
      const int k = K.cell_dimension(c);
      local[c] = cells[k].size();
      cells[k].push_back(c);
    }
  // rank of d_k: rows are k-cells, columns (k-1)-cells.
  std::vector<std::size_t> rank(n + 2, 0);
  for(int k = 1; k <= n; ++k) {
    const std::size_t words = (cells[k - 1].size() + 63) / 64 + 1;
    std::vector<std::vector<std::uint64_t>> rows;
    for(Cell c : cells[k]) {
      std::vector<std::uint64_t> row(words, 0);
      K.for_each_facet(c, [&](Cell f) {
        if(in(f))
          row[local[f] / 64] ^= std::uint64_t(1) << (local[f] % 64);
      });
      rows.push_back(std::move(row));
    }
    rank[k] = z2_rank(std::move(rows));
  }
  std::vector<std::size_t> betti(n + 1);
  for(int k = 0; k <= n; ++k)
    betti[k] = cells[k].size() - rank[k] - rank[k + 1];
  return betti;
}

} // namespace toposimp_test

#endif // TOPOSIMP_TEST_Z2_HOMOLOGY_H
