// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The complexes layer: Cubical_complex<D> for D = 1..4 and the explicit
// simplicial test model through the same concept tests.

#include "support/Explicit_simplicial_complex.h"
#include "support/concept_checks.h"

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <random>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using toposimp_test::check_cell_complex_concept;
using toposimp_test::count_cells_by_dimension;

namespace {

// A model that lacks for_each_cofacet: must not pass the concept trait.
struct No_cofacets
{
  using Cell = std::uint32_t;
  int dimension() const { return 1; }
  Cell number_of_cells() const { return 1; }
  int cell_dimension(Cell) const { return 0; }
  template <class F> void for_each_facet(Cell, F&&) const {}
  template <class F> void for_each_vertex(Cell, F&&) const {}
  Cell number_of_vertices() const { return 1; }
  Cell vertex_cell(Cell v) const { return v; }
};

template <int D>
void check_random_cubical_grids(std::uint64_t max_size, int trials)
{
  std::mt19937_64 rng(1234 + D);
  std::uniform_int_distribution<std::uint64_t> size(1, max_size);
  for(int t = 0; t < trials; ++t) {
    typename TS::Cubical_complex<D>::Coordinates n;
    for(auto& x : n)
      x = size(rng);
    const TS::Cubical_complex<D> K(n);
    INFO("D = " << D << ", trial " << t);
    check_cell_complex_concept(K);
    // Closed-form counts per dimension against a count of cell_dimension().
    const auto counts = count_cells_by_dimension(K);
    std::uint64_t total = 0;
    for(int k = 0; k <= D; ++k) {
      CHECK(K.number_of_cells(k) == counts[std::size_t(k)]);
      total += K.number_of_cells(k);
    }
    CHECK(total == K.number_of_cells());
    std::uint64_t expected_cells = 1, expected_vertices = 1;
    for(int i = 0; i < D; ++i) {
      expected_cells *= 2 * n[std::size_t(i)] - 1;
      expected_vertices *= n[std::size_t(i)];
    }
    CHECK(K.number_of_cells() == expected_cells);
    CHECK(K.number_of_vertices() == expected_vertices);
    // A k-cell has 2k facets and 2^k vertices; coordinates round-trip.
    bool ok = true;
    for(std::uint64_t c = 0; c < K.number_of_cells(); ++c) {
      const int k = K.cell_dimension(c);
      int facets = 0, vertices = 0;
      K.for_each_facet(c, [&](std::uint64_t) { ++facets; });
      K.for_each_vertex(c, [&](std::uint64_t) { ++vertices; });
      ok = ok && facets == 2 * k && vertices == (1 << k) && K.cell(K.coordinates(c)) == c;
    }
    CHECK(ok);
    for(std::uint64_t v = 0; v < K.number_of_vertices(); ++v) {
      REQUIRE(K.cell_vertex(K.vertex_cell(v)) == v);
      REQUIRE(K.vertex(K.vertex_coordinates(v)) == v);
    }
  }
}

} // namespace

TEST_CASE("Cubical_complex<1> models CellComplex on random grids", "[complexes]")
{
  check_random_cubical_grids<1>(40, 20);
}
TEST_CASE("Cubical_complex<2> models CellComplex on random grids", "[complexes]")
{
  check_random_cubical_grids<2>(9, 20);
}
TEST_CASE("Cubical_complex<3> models CellComplex on random grids", "[complexes]")
{
  check_random_cubical_grids<3>(5, 15);
}
TEST_CASE("Cubical_complex<4> models CellComplex on random grids", "[complexes]")
{
  check_random_cubical_grids<4>(3, 10);
}

TEST_CASE("Cubical_complex ids, vertex order and embedding", "[complexes]")
{
  const TS::Cubical_complex<3> K({4, 3, 2}, {0.5, 2.0, 1.0}, {-1.0, 10.0, 0.25});
  // First axis fastest in the Khalimsky grid of 7 x 5 x 3 points.
  CHECK(K.khalimsky_sizes() == TS::Cubical_complex<3>::Coordinates{7, 5, 3});
  CHECK(K.cell({1, 0, 0}) == 1);
  CHECK(K.cell({0, 1, 0}) == 7);
  CHECK(K.cell({0, 0, 1}) == 35);
  CHECK(K.cell_dimension(K.cell({1, 1, 1})) == 3);
  CHECK(K.cell_dimension(K.cell({2, 1, 2})) == 1);
  // Vertex ids are the linear indices of the 4 x 3 x 2 vertex grid.
  CHECK(K.vertex({1, 2, 1}) == 1 + 4 * 2 + 12 * 1);
  CHECK(K.vertex_cell(K.vertex({1, 2, 1})) == K.cell({2, 4, 2}));
  std::vector<std::uint64_t> v;
  K.for_each_vertex(K.cell({1, 1, 1}), [&](std::uint64_t x) { v.push_back(x); });
  CHECK(v == std::vector<std::uint64_t>{0, 1, 4, 5, 12, 13, 16, 17});
  const auto p = K.point(K.vertex({3, 1, 1}));
  CHECK(p[0] == Approx(-1.0 + 3 * 0.5));
  CHECK(p[1] == Approx(10.0 + 2.0));
  CHECK(p[2] == Approx(0.25 + 1.0));
  // Boundary cells have fewer co-facets.
  int cofacets = 0;
  K.for_each_cofacet(K.cell({0, 0, 0}), [&](std::uint64_t) { ++cofacets; });
  CHECK(cofacets == 3);
  cofacets = 0;
  K.for_each_cofacet(K.cell({2, 2, 0}), [&](std::uint64_t) { ++cofacets; });
  CHECK(cofacets == 5);
}

TEST_CASE("Cubical_complex rejects bad grids with a clear message", "[complexes][errors]")
{
  using K3 = TS::Cubical_complex<3>;
  CHECK_THROWS_AS(K3({4, 0, 2}), TS::Invalid_input);
  CHECK_THROWS_WITH(K3({4, 0, 2}), Catch::Contains("axis 1 is 0"));
  const std::uint64_t big = std::uint64_t(1) << 22;
  CHECK_THROWS_WITH(K3({big, big, big}), Catch::Contains("overflows 64 bits"));
  CHECK_THROWS_WITH(TS::Cubical_complex<1>({std::uint64_t(1) << 63}), Catch::Contains("overflows"));
  CHECK_THROWS_WITH(K3({2, 2, 2}, {1.0, 0.0, 1.0}), Catch::Contains("spacing along axis 1"));
  CHECK_THROWS_WITH(K3({2, 2, 2}, {1.0, 1.0, 1.0}, {0.0, 0.0, std::nan("")}),
                    Catch::Contains("origin along axis 2"));
  // Large but valid: the count is computed, nothing is allocated.
  const K3 huge({2048, 2048, 2048});
  CHECK(huge.number_of_cells() == 4095ull * 4095ull * 4095ull);
  CHECK(huge.number_of_cells(3) == 2047ull * 2047ull * 2047ull);
}

TEST_CASE("the concept trait accepts models and rejects other types", "[complexes]")
{
  STATIC_REQUIRE(TS::is_cell_complex<TS::Cubical_complex<2>>::value);
  STATIC_REQUIRE(TS::is_embedded_cell_complex<TS::Cubical_complex<3>>::value);
  STATIC_REQUIRE(TS::is_cell_complex<toposimp_test::Explicit_simplicial_complex>::value);
  STATIC_REQUIRE_FALSE(TS::is_cell_complex<int>::value);
  STATIC_REQUIRE_FALSE(TS::is_cell_complex<No_cofacets>::value);
  STATIC_REQUIRE_FALSE(TS::is_embedded_cell_complex<No_cofacets>::value);
}

TEST_CASE("explicit simplicial complexes pass the same concept tests", "[complexes][simplicial]")
{
  using toposimp_test::Explicit_simplicial_complex;
  SECTION("a triangulated disc: a fan of 7 triangles around a centre")
  {
    std::vector<Explicit_simplicial_complex::Simplex> top;
    for(std::uint32_t i = 0; i < 7; ++i)
      top.push_back({0, 1 + i, 1 + (i + 1) % 7});
    const Explicit_simplicial_complex K(top);
    CHECK(K.dimension() == 2);
    CHECK(count_cells_by_dimension(K) == std::vector<std::uint64_t>{8, 14, 7});
    check_cell_complex_concept(K);
  }
  SECTION("Kuhn triangulations of 2D and 3D grids")
  {
    check_cell_complex_concept(toposimp_test::kuhn_triangulation<2>({5, 4}));
    check_cell_complex_concept(toposimp_test::kuhn_triangulation<3>({3, 3, 4}));
    const auto K = toposimp_test::kuhn_triangulation<3>({2, 2, 2});
    CHECK(count_cells_by_dimension(K) == std::vector<std::uint64_t>{8, 19, 18, 6});
  }
  SECTION("a single vertex and a single edge")
  {
    using Top = std::vector<Explicit_simplicial_complex::Simplex>;
    check_cell_complex_concept(Explicit_simplicial_complex(Top{{0}}));
    check_cell_complex_concept(Explicit_simplicial_complex(Top{{0, 1}}));
  }
}

#include <CGAL/Topological_simplification/complexes/internal/fast_division.h>

TEST_CASE("fast division by run-time divisors is exact", "[complexes]")
{
  std::mt19937_64 rng(77);
  const std::uint64_t divisors[] = {1, 2, 3, 7, 255, 511, 1023, 4095, 65535, 1000003, 4294967295ull,
                                    (1ull << 40) + 1, ~0ull, ~0ull - 1};
  for(std::uint64_t d : divisors) {
    const TS::internal::Fast_divisor fd(d);
    for(int t = 0; t < 20000; ++t) {
      std::uint64_t x = rng();
      if(t % 4 == 1)
        x >>= (t % 64);
      if(t % 4 == 2)
        x = ~0ull - std::uint64_t(t);
      if(t % 4 == 3)
        x = d * std::uint64_t(t) + (t % 3 ? d - 1 : 0);
      std::uint64_t q, r;
      fd.divide(x, q, r);
      REQUIRE(q == x / d);
      REQUIRE(r == x % d);
    }
  }
}

namespace {

// Cell arithmetic of a grid with more than 2^32 cells, checked against plain
// 64-bit division and multiplication, on random cells above 2^32: nothing
// per cell is allocated, so the grid costs nothing.
template <int D>
void check_cells_above_2_to_the_32(const typename TS::Cubical_complex<D>::Coordinates& vertices, std::uint64_t seed)
{
  using K = TS::Cubical_complex<D>;
  const K complex(vertices);
  std::array<std::uint64_t, D> m, stride, vstride;
  std::uint64_t cells = 1, points = 1;
  for(int a = 0; a < D; ++a) {
    m[a] = 2 * vertices[a] - 1;
    stride[a] = cells;
    vstride[a] = points;
    cells *= m[a];
    points *= vertices[a];
  }
  REQUIRE(cells > (std::uint64_t(1) << 32));
  CHECK(complex.number_of_cells() == cells);
  CHECK(complex.number_of_vertices() == points);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::uint64_t> pick(std::uint64_t(1) << 32, cells - 1);
  for(int round = 0; round < 20000; ++round) {
    const std::uint64_t c = pick(rng);
    std::array<std::uint64_t, D> x;
    std::uint64_t rest = c;
    int odd = 0;
    for(int a = 0; a < D; ++a) {
      x[a] = rest % m[a];
      rest /= m[a];
      odd += int(x[a] & 1);
    }
    REQUIRE(complex.coordinates(c) == x);
    REQUIRE(complex.cell(x) == c);
    REQUIRE(complex.cell_dimension(c) == odd);
    std::vector<std::uint64_t> facets, expected;
    complex.for_each_facet(c, [&](std::uint64_t f) { facets.push_back(f); });
    for(int a = 0; a < D; ++a)
      if(x[a] & 1)
        for(int s : {-1, 1})
          expected.push_back(c + std::uint64_t(std::int64_t(s)) * stride[a]);
    REQUIRE(facets == expected);
    // The vertices: both neighbours along each odd coordinate, in increasing id order.
    std::vector<std::uint64_t> corners{0};
    for(int a = 0; a < D; ++a) {
      std::vector<std::uint64_t> next;
      for(std::uint64_t v : corners)
        if(x[a] & 1) {
          next.push_back(v + (x[a] - 1) / 2 * vstride[a]);
          next.push_back(v + (x[a] + 1) / 2 * vstride[a]);
        } else {
          next.push_back(v + x[a] / 2 * vstride[a]);
        }
      corners = next;
    }
    std::sort(corners.begin(), corners.end());
    std::vector<std::uint64_t> seen;
    complex.for_each_vertex(c, [&](std::uint64_t v) { seen.push_back(v); });
    REQUIRE(seen == corners);
    if(odd == 0) {
      REQUIRE(complex.vertex_cell(complex.cell_vertex(c)) == c);
      REQUIRE(complex.cell_vertex(c) == corners.front());
    }
  }
}

} // namespace

TEST_CASE("Cubical_complex: cell ids above 2^32 without allocating the grid", "[complexes]")
{
  check_cells_above_2_to_the_32<3>({{2050, 2049, 2051}}, 1); // 6.9e10 cells, a 2048^3 volume padded
  check_cells_above_2_to_the_32<4>({{300, 301, 299, 250}}, 2);
  check_cells_above_2_to_the_32<2>({{70001, 69999}}, 3);
}
