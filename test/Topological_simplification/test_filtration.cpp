// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The filtration layer: lower-star construction, validity, migration, bad
// input. Expected orders and times are computed here from their definitions,
// independently of the counting sort under test.

#include "support/Explicit_simplicial_complex.h"

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <random>
#include <set>
#include <tuple>

namespace TS = CGAL::Topological_simplification;

namespace {

// Quantized random values: many ties, some exactly at the iso value 0.
std::vector<double> quantized_values(std::size_t n, std::mt19937_64& rng, int levels = 5)
{
  std::uniform_int_distribution<int> q(-levels, levels);
  std::vector<double> v(n);
  for(double& x : v)
    x = 0.5 * q(rng);
  return v;
}

// Checks a lower-star filtration against its definition: the time of a cell
// is the largest f of its vertices; the order is (time, dimension, id).
template <class Complex, class Index>
void check_lower_star(const Complex& K, const TS::Filtration<Index>& F, const std::vector<double>& values,
                      double iso, TS::Inside inside)
{
  using Cell = typename Complex::Cell;
  REQUIRE(F.size() == std::size_t(K.number_of_cells()));
  REQUIRE(F.is_valid(K));
  std::vector<std::tuple<double, int, Cell>> expected;
  std::size_t negatives = 0;
  for(Cell c = 0; c < K.number_of_cells(); ++c) {
    double t = -std::numeric_limits<double>::infinity();
    bool all_inside = true;
    K.for_each_vertex(c, [&](Cell v) {
      const double f = inside == TS::Inside::below ? values[v] - iso : iso - values[v];
      t = std::max(t, f);
      all_inside = all_inside && (inside == TS::Inside::below ? values[v] < iso : values[v] > iso);
    });
    expected.emplace_back(t, K.cell_dimension(c), c);
    negatives += all_inside;
  }
  std::sort(expected.begin(), expected.end());
  bool same = true;
  for(std::size_t p = 0; p < expected.size(); ++p) {
    same = same && F.cell(p) == std::get<2>(expected[p]) && F.time_at(p) == std::get<0>(expected[p]) &&
           F.position(F.cell(p)) == p && F.time(F.cell(p)) == std::get<0>(expected[p]);
  }
  CHECK(same);
  // The shape is exactly the set of cells whose vertices are all strictly inside.
  CHECK(F.number_of_negative_cells() == negatives);
  for(std::size_t p = 0; p < F.size(); ++p)
    REQUIRE(F.is_negative(F.cell(p)) == (p < negatives));
}

template <int D>
void check_lower_star_on_random_grids(std::uint64_t max_size, int trials)
{
  std::mt19937_64 rng(99 + D);
  std::uniform_int_distribution<std::uint64_t> size(1, max_size);
  for(int t = 0; t < trials; ++t) {
    typename TS::Cubical_complex<D>::Coordinates n;
    for(auto& x : n)
      x = size(rng);
    const TS::Cubical_complex<D> K(n);
    const std::vector<double> values = quantized_values(std::size_t(K.number_of_vertices()), rng);
    const double iso = (t % 3) * 0.5 - 0.5;
    const TS::Inside inside = t % 2 ? TS::Inside::above : TS::Inside::below;
    INFO("D = " << D << ", trial " << t << ", iso " << iso);
    const auto F = TS::make_lower_star_filtration(K, values, iso, inside);
    check_lower_star(K, F, values, iso, inside);
    CHECK(F.stores_single_precision_times()); // halves are exact floats
    const auto F64 = TS::make_lower_star_filtration<std::uint64_t>(K, values, iso, inside);
    check_lower_star(K, F64, values, iso, inside);
    const auto G = TS::internal::make_lower_star_filtration_by_comparison_sort(K, values, iso, inside);
    CHECK(G.order() == F.order());
  }
}

} // namespace

TEST_CASE("lower-star filtrations on Cubical_complex<1..4>", "[filtration]")
{
  check_lower_star_on_random_grids<1>(30, 20);
  check_lower_star_on_random_grids<2>(8, 20);
  check_lower_star_on_random_grids<3>(5, 15);
  check_lower_star_on_random_grids<4>(3, 10);
}

TEST_CASE("lower-star filtrations on the explicit simplicial model", "[filtration][simplicial]")
{
  std::mt19937_64 rng(7);
  const auto K = toposimp_test::kuhn_triangulation<3>({4, 3, 3});
  for(int t = 0; t < 10; ++t) {
    const std::vector<double> values = quantized_values(K.number_of_vertices(), rng, 3);
    const auto F = TS::make_lower_star_filtration(K, values, 0.0, t % 2 ? TS::Inside::above : TS::Inside::below);
    check_lower_star(K, F, values, 0.0, t % 2 ? TS::Inside::above : TS::Inside::below);
  }
}

TEST_CASE("a value exactly at the iso value is outside; ties go by dimension then id", "[filtration]")
{
  // 1D grid of 3 vertices with values (0, -1, 0): only the middle vertex is inside.
  const TS::Cubical_complex<1> K({3});
  const std::vector<int> values{0, -1, 0};
  const auto F = TS::make_lower_star_filtration(K, values);
  CHECK(F.number_of_negative_cells() == 1);
  CHECK(F.cell(0) == 2); // the middle vertex
  // Time 0: vertices 0 and 4 first (dimension 0, by id), then edges 1 and 3.
  CHECK(F.order() == std::vector<std::uint32_t>{2, 0, 4, 1, 3});
  CHECK(F.time(0) == 0.0);
  CHECK_FALSE(F.is_negative(0));
  // Inside above with the same data and iso -0.5: values above -0.5 are inside.
  const auto G = TS::make_lower_star_filtration(K, values, -0.5, TS::Inside::above);
  CHECK(G.number_of_negative_cells() == 2);
  CHECK(G.time(2) == Approx(0.5));
  CHECK(G.time(0) == Approx(-0.5));
}

TEST_CASE("times are stored in single precision exactly when lossless", "[filtration]")
{
  const TS::Cubical_complex<2> K({3, 3});
  std::vector<double> v(9);
  for(int i = 0; i < 9; ++i)
    v[std::size_t(i)] = i - 4;
  CHECK(TS::make_lower_star_filtration(K, v).stores_single_precision_times());
  v[3] = 0.1; // not a float
  const auto F = TS::make_lower_star_filtration(K, v);
  CHECK_FALSE(F.stores_single_precision_times());
  CHECK(F.time(K.vertex_cell(3)) == 0.1);
  // 12 bytes per cell with 32-bit indices and float times.
  const TS::Cubical_complex<3> L({20, 20, 20});
  std::vector<float> w(std::size_t(L.number_of_vertices()), 1.0f);
  const auto G = TS::make_lower_star_filtration(L, w);
  CHECK(G.memory_bytes() == 12 * std::size_t(L.number_of_cells()));
}

TEST_CASE("bad input to the lower-star construction throws Invalid_input", "[filtration][errors]")
{
  const TS::Cubical_complex<2> K({3, 4});
  std::vector<double> v(12, 1.0);
  CHECK_THROWS_WITH(TS::make_lower_star_filtration(K, std::vector<double>(11, 1.0)),
                    Catch::Contains("11 vertex values given for a complex with 12 vertices"));
  v[5] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(TS::make_lower_star_filtration(K, v), Catch::Contains("vertex 5 is NaN"));
  v[5] = -std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(TS::make_lower_star_filtration(K, v), Catch::Contains("vertex 5 is infinite"));
  v[5] = 1.0;
  CHECK_THROWS_WITH(TS::make_lower_star_filtration(K, v, std::nan("")), Catch::Contains("iso value"));
  v[5] = std::numeric_limits<double>::max();
  CHECK_THROWS_WITH(TS::make_lower_star_filtration(K, v, -std::numeric_limits<double>::max()),
                    Catch::Contains("overflows"));
  // More cells than 32-bit indices hold: refused before anything is allocated.
  const TS::Cubical_complex<3> huge({1024, 1024, 2048});
  CHECK_THROWS_WITH(TS::make_lower_star_filtration(huge, std::vector<float>()), Catch::Contains("32-bit"));
}

TEST_CASE("validity check and user-given filtrations", "[filtration][errors]")
{
  const TS::Cubical_complex<2> K({2, 2}); // 9 cells
  std::mt19937_64 rng(3);
  const auto good = TS::make_lower_star_filtration(K, quantized_values(4, rng));
  std::vector<double> times(good.size());
  for(std::size_t p = 0; p < good.size(); ++p)
    times[p] = good.time_at(p);
  const TS::Filtration<> copy(good.order(), times);
  CHECK(copy.is_valid(K));
  CHECK_NOTHROW(copy.validate(K));

  SECTION("a cell before one of its facets")
  {
    std::vector<std::uint32_t> order = good.order();
    const std::size_t p_square = good.position(K.cell({1, 1}));
    std::swap(order[p_square], order[0]);
    const TS::Filtration<> bad(order, std::vector<double>(order.size(), 0.0));
    CHECK_FALSE(bad.is_valid(K));
    CHECK_THROWS_WITH(bad.validate(K), Catch::Contains("comes after it"));
  }
  SECTION("a time that decreases")
  {
    std::vector<double> t = times;
    t[3] = t[2] - 1.0;
    const TS::Filtration<> bad(good.order(), t);
    CHECK_THROWS_WITH(bad.validate(K), Catch::Contains("time decreases along the order at position 3"));
  }
  SECTION("a filtration of another complex")
  {
    const TS::Cubical_complex<2> L({3, 2});
    CHECK_THROWS_WITH(copy.validate(L), Catch::Contains("9 cells but the complex has 15"));
  }
  SECTION("not a permutation, NaN times, size mismatch")
  {
    std::vector<std::uint32_t> order = good.order();
    order[4] = order[5];
    CHECK_THROWS_WITH(TS::Filtration<>(order, times), Catch::Contains("appears twice"));
    order[4] = 9;
    CHECK_THROWS_WITH(TS::Filtration<>(order, times), Catch::Contains("out of range"));
    std::vector<double> t = times;
    t[0] = std::nan("");
    CHECK_THROWS_WITH(TS::Filtration<>(good.order(), t), Catch::Contains("not finite"));
    t.pop_back();
    CHECK_THROWS_WITH(TS::Filtration<>(good.order(), t), Catch::Contains("9 cells in the order but 8 times"));
  }
}

namespace {

// The cut of a negative cell: it and its negative co-faces, recursively
// (closed under co-faces inside the shape). The fill of a positive cell: it
// and its positive faces, recursively.
template <class Complex, class Index>
std::set<std::uint64_t> closure(const Complex& K, const TS::Filtration<Index>& F, std::uint64_t seed, bool up)
{
  std::set<std::uint64_t> out{seed};
  std::vector<std::uint64_t> stack{seed};
  const bool negative = F.is_negative(seed);
  while(!stack.empty()) {
    const std::uint64_t c = stack.back();
    stack.pop_back();
    auto visit = [&](std::uint64_t g) {
      if(F.is_negative(g) == negative && out.insert(g).second)
        stack.push_back(g);
    };
    if(up)
      K.for_each_cofacet(c, visit);
    else
      K.for_each_facet(c, visit);
  }
  return out;
}

} // namespace

TEST_CASE("migration moves cuts after and fills before time 0 (Section 5.2)", "[filtration][migration]")
{
  std::mt19937_64 rng(11);
  int migrated = 0;
  for(int t = 0; t < 60; ++t) {
    const TS::Cubical_complex<3> K({5, 4, 4});
    std::vector<double> values(std::size_t(K.number_of_vertices()));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for(double& x : values)
      x = t % 2 ? u(rng) : std::round(4 * u(rng)) / 4; // doubles and exact floats
    auto F = TS::make_lower_star_filtration(K, values, 0.1);
    const auto before = F;
    const std::size_t n = F.size(), split = F.number_of_negative_cells();
    if(split == 0 || split == n)
      continue;
    // A few disjoint cuts and fills, grown as generating sets would be.
    std::set<std::uint64_t> cut, fill;
    std::uniform_int_distribution<std::size_t> neg(0, split - 1), pos(split, n - 1);
    for(int j = 0; j < 3; ++j) {
      const auto c = closure(K, F, F.cell(neg(rng)), true);
      cut.insert(c.begin(), c.end());
    }
    for(int j = 0; j < 3; ++j) {
      const auto g = closure(K, F, F.cell(pos(rng)), false);
      // keep the fill only if no cut cell is a facet of one of its cells
      bool disjoint = true;
      for(std::uint64_t x : g)
        K.for_each_facet(x, [&](std::uint64_t f) { disjoint = disjoint && !cut.count(f); });
      if(disjoint)
        fill.insert(g.begin(), g.end());
    }
    const std::vector<std::uint64_t> fills(fill.begin(), fill.end()), cuts(cut.rbegin(), cut.rend());
    auto F2 = F;
    F.migrate(fills, cuts, 1);
    F2.migrate(fills, cuts, 2); // the two compactions side by side: the same arrays
    REQUIRE(F2.order() == F.order());
    REQUIRE(F2.positions() == F.positions());
    for(std::size_t p = 0; p < n; ++p)
      REQUIRE(F2.time_at(p) == F.time_at(p));
    ++migrated;
    INFO("trial " << t << ": " << cuts.size() << " cuts, " << fills.size() << " fills");
    // Lemma A.1: still a filtration.
    REQUIRE(F.is_valid(K));
    CHECK(F.number_of_negative_cells() == split - cuts.size() + fills.size());
    // The new order is {kept negatives, fills, cuts, kept positives}, each in its old relative order.
    std::vector<std::uint32_t> expected;
    for(int group = 0; group < 4; ++group)
      for(std::size_t p = 0; p < n; ++p) {
        const std::uint32_t c = before.cell(p);
        const int g = p < split ? (cut.count(c) ? 2 : 0) : (fill.count(c) ? 1 : 3);
        if(g == group)
          expected.push_back(c);
      }
    CHECK(F.order() == expected);
    bool times_ok = true;
    for(std::size_t p = 0; p < n; ++p) {
      const std::uint32_t c = F.cell(p);
      times_ok = times_ok && F.position(c) == p;
      if(cut.count(c))
        times_ok = times_ok && F.time(c) >= 0;
      else if(fill.count(c))
        times_ok = times_ok && F.time(c) < 0;
      else
        times_ok = times_ok && F.time(c) == before.time(c);
    }
    CHECK(times_ok);
    CHECK(F.stores_single_precision_times() == before.stores_single_precision_times());
  }
  CHECK(migrated > 40);
}

TEST_CASE("migration refuses cells on the wrong side or given twice", "[filtration][migration][errors]")
{
  const TS::Cubical_complex<1> K({4});
  auto F = TS::make_lower_star_filtration(K, std::vector<double>{-2, -1, 1, 2});
  const std::vector<std::uint64_t> none;
  const std::uint64_t negative_cell = K.vertex_cell(0), positive_cell = K.vertex_cell(3);
  CHECK_THROWS_WITH(F.migrate(none, std::vector<std::uint64_t>{positive_cell}), Catch::Contains("not negative"));
  CHECK_THROWS_WITH(F.migrate(std::vector<std::uint64_t>{negative_cell}, none), Catch::Contains("not positive"));
  CHECK_THROWS_WITH(F.migrate(none, std::vector<std::uint64_t>{negative_cell, negative_cell}),
                    Catch::Contains("given twice"));
  CHECK_THROWS_WITH(F.migrate(none, std::vector<std::uint64_t>{99}), Catch::Contains("out of range"));
  // Migrating everything negative and nothing else empties the shape.
  F.migrate(none, std::vector<std::uint64_t>{K.vertex_cell(1), K.cell({1}), negative_cell});
  CHECK(F.number_of_negative_cells() == 0);
  CHECK(F.is_valid(K));
  // And migrating every cell as a fill makes it all shape, with times below 0.
  std::vector<std::uint64_t> all;
  for(std::uint64_t c = 0; c < K.number_of_cells(); ++c)
    all.push_back(c);
  F.migrate(all, none);
  CHECK(F.number_of_negative_cells() == F.size());
  CHECK(F.is_valid(K));
  CHECK(F.time_at(F.size() - 1) < 0);
}
