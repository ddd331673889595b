// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The CellComplex concept tests, written once against the concept and run on
// every model: boundary of boundary, facet/co-facet symmetry, dimensions,
// vertices as the 0-cells of the closure, Euler characteristic and Betti
// numbers of a contractible complex by brute-force Z/2 ranks.

#ifndef TOPOSIMP_TEST_CONCEPT_CHECKS_H
#define TOPOSIMP_TEST_CONCEPT_CHECKS_H

#include "z2_homology.h"

#include <CGAL/Topological_simplification/complexes/cell_complex_traits.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <set>
#include <vector>

namespace toposimp_test {

// Cells per dimension, counted from cell_dimension().
template <class Complex>
std::vector<std::uint64_t> count_cells_by_dimension(const Complex& K)
{
  std::vector<std::uint64_t> count(std::size_t(K.dimension()) + 1, 0);
  for(typename Complex::Cell c = 0; c < K.number_of_cells(); ++c)
    ++count.at(std::size_t(K.cell_dimension(c)));
  return count;
}

// `max_cells_for_homology`: the brute-force ranks are dense, so only small
// complexes get them.
template <class Complex>
void check_cell_complex_concept(const Complex& K, std::size_t max_cells_for_homology = 1500)
{
  using Cell = typename Complex::Cell;
  STATIC_REQUIRE(CGAL::Topological_simplification::is_cell_complex<Complex>::value);
  const Cell n = K.number_of_cells();
  const int dim = K.dimension();
  REQUIRE(n > 0);

  std::vector<std::uint32_t> seen(std::size_t(n), 0);
  bool dd_zero = true, symmetric = true, dims_ok = true, vertices_ok = true;
  for(Cell c = 0; c < n; ++c) {
    const int k = K.cell_dimension(c);
    if(k < 0 || k > dim)
      dims_ok = false;
    // Facets: one dimension down, and c is among each facet's co-facets.
    std::size_t facets = 0;
    K.for_each_facet(c, [&](Cell f) {
      ++facets;
      if(f >= n || K.cell_dimension(f) != k - 1)
        dims_ok = false;
      bool found = false;
      K.for_each_cofacet(f, [&](Cell g) { found = found || g == c; });
      symmetric = symmetric && found;
    });
    if(k == 0 && facets != 0)
      dims_ok = false;
    // Co-facets: one dimension up, and c is among each co-facet's facets.
    K.for_each_cofacet(c, [&](Cell g) {
      if(g >= n || K.cell_dimension(g) != k + 1)
        dims_ok = false;
      bool found = false;
      K.for_each_facet(g, [&](Cell f) { found = found || f == c; });
      symmetric = symmetric && found;
    });
    // Boundary of boundary over Z/2: every (k-2)-face is reached an even number of times.
    std::vector<Cell> touched;
    K.for_each_facet(c, [&](Cell f) {
      K.for_each_facet(f, [&](Cell g) {
        if(seen[g]++ == 0)
          touched.push_back(g);
      });
    });
    for(Cell g : touched) {
      if(seen[g] % 2 != 0)
        dd_zero = false;
      seen[g] = 0;
    }
    // Vertices: exactly the 0-cells of the closure of c, through vertex_cell().
    std::set<Cell> from_closure, from_vertices;
    std::vector<Cell> stack{c};
    std::set<Cell> visited{c};
    while(!stack.empty()) {
      const Cell x = stack.back();
      stack.pop_back();
      if(K.cell_dimension(x) == 0)
        from_closure.insert(x);
      K.for_each_facet(x, [&](Cell f) {
        if(visited.insert(f).second)
          stack.push_back(f);
      });
    }
    K.for_each_vertex(c, [&](Cell v) {
      if(v >= K.number_of_vertices() || !from_vertices.insert(K.vertex_cell(v)).second)
        vertices_ok = false;
    });
    vertices_ok = vertices_ok && from_closure == from_vertices;
  }
  CHECK(dims_ok);
  CHECK(symmetric);
  CHECK(dd_zero);
  CHECK(vertices_ok);

  // vertex_cell is a bijection from vertex ids to 0-cells.
  const std::vector<std::uint64_t> counts = count_cells_by_dimension(K);
  CHECK(std::uint64_t(K.number_of_vertices()) == counts[0]);
  std::set<Cell> vertex_cells;
  for(Cell v = 0; v < K.number_of_vertices(); ++v) {
    const Cell c = K.vertex_cell(v);
    CHECK(K.cell_dimension(c) == 0);
    vertex_cells.insert(c);
  }
  CHECK(vertex_cells.size() == std::size_t(K.number_of_vertices()));

  // Contractible: Euler characteristic 1 and Betti numbers (1, 0, ..., 0).
  long long euler = 0;
  for(std::size_t k = 0; k < counts.size(); ++k)
    euler += (k % 2 ? -1 : 1) * static_cast<long long>(counts[k]);
  CHECK(euler == 1);
  if(std::size_t(n) <= max_cells_for_homology) {
    const std::vector<std::size_t> betti = z2_betti_numbers(K, [](Cell) { return true; });
    std::vector<std::size_t> expected(betti.size(), 0);
    expected[0] = 1;
    CHECK(betti == expected);
  }
}

} // namespace toposimp_test

#endif // TOPOSIMP_TEST_CONCEPT_CHECKS_H
