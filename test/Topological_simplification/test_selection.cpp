// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Section 5.4: the min-cut selection against brute-force enumeration of all
// independent sets on small random bipartite graphs.

#include <CGAL/Topological_simplification/simplification/internal/bipartite_independent_set.h>

#include <catch2/catch.hpp>

#include <random>

namespace TS = CGAL::Topological_simplification;

namespace {

struct Best
{
  std::size_t size = 0;
  double weight = 0;
};

// Largest independent set, then smallest weight, by enumerating all subsets.
Best brute_force(const std::vector<double>& wl, const std::vector<double>& wr,
                 const std::vector<std::pair<std::size_t, std::size_t>>& edges)
{
  const std::size_t nl = wl.size(), n = nl + wr.size();
  Best best;
  bool first = true;
  for(std::uint32_t mask = 0; mask < (1u << n); ++mask) {
    bool independent = true;
    for(const auto& e : edges)
      if((mask >> e.first & 1u) && (mask >> (nl + e.second) & 1u)) {
        independent = false;
        break;
      }
    if(!independent)
      continue;
    std::size_t size = 0;
    double weight = 0;
    for(std::size_t v = 0; v < n; ++v)
      if(mask >> v & 1u) {
        ++size;
        weight += v < nl ? wl[v] : wr[v - nl];
      }
    if(first || size > best.size || (size == best.size && weight < best.weight)) {
      best = {size, weight};
      first = false;
    }
  }
  return best;
}

} // namespace

TEST_CASE("min-cut selection equals brute-force maximum independent sets of minimum weight", "[selection]")
{
  std::mt19937_64 rng(2026);
  int graphs = 0;
  for(int trial = 0; trial < 600; ++trial) {
    std::uniform_int_distribution<std::size_t> side(0, 7);
    const std::size_t nl = side(rng), nr = side(rng);
    if(nl + nr == 0)
      continue;
    // Integer weights (exact after scaling) on half the graphs, reals on the others.
    std::uniform_int_distribution<int> iw(0, 20);
    std::uniform_real_distribution<double> rw(0.0, 5.0);
    std::vector<double> wl(nl), wr(nr);
    for(double& w : wl)
      w = trial % 2 ? rw(rng) : iw(rng);
    for(double& w : wr)
      w = trial % 2 ? rw(rng) : iw(rng);
    std::bernoulli_distribution coin(0.1 + 0.6 * (trial % 5) / 4.0);
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    for(std::size_t l = 0; l < nl; ++l)
      for(std::size_t r = 0; r < nr; ++r)
        if(coin(rng))
          edges.emplace_back(l, r);
    const auto set = TS::internal::minimum_weight_maximum_independent_set(wl, wr, edges);
    INFO("trial " << trial << ": " << nl << " cuts, " << nr << " fills, " << edges.size() << " conflicts");
    for(const auto& e : edges)
      REQUIRE_FALSE((set.left[e.first] && set.right[e.second]));
    std::size_t size = 0;
    double weight = 0;
    for(std::size_t v = 0; v < nl; ++v)
      if(set.left[v]) {
        ++size;
        weight += wl[v];
      }
    for(std::size_t v = 0; v < nr; ++v)
      if(set.right[v]) {
        ++size;
        weight += wr[v];
      }
    const Best best = brute_force(wl, wr, edges);
    REQUIRE(size == best.size);
    REQUIRE(weight == Approx(best.weight).margin(1e-9));
    ++graphs;
  }
  CHECK(graphs >= 500);
}

TEST_CASE("selection rejects invalid weights and edges", "[selection][errors]")
{
  using TS::internal::minimum_weight_maximum_independent_set;
  CHECK_THROWS_AS(minimum_weight_maximum_independent_set({-1.0}, {1.0}, {{0, 0}}), TS::Invalid_input);
  CHECK_THROWS_AS(minimum_weight_maximum_independent_set({1.0}, {std::nan("")}, {{0, 0}}), TS::Invalid_input);
  CHECK_THROWS_AS(minimum_weight_maximum_independent_set({1.0}, {1.0}, {{0, 1}}), TS::Invalid_input);
  // A large component with huge and tiny weights: no overflow, still optimal in cardinality.
  std::vector<double> wl(300), wr(300);
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for(std::size_t i = 0; i < 300; ++i) {
    wl[i] = i % 2 ? 1e300 : 1e-300;
    wr[i] = 1.0;
    edges.emplace_back(i, i);
    edges.emplace_back(i, (i + 1) % 300);
  }
  const auto set = minimum_weight_maximum_independent_set(wl, wr, edges);
  std::size_t size = 0;
  for(std::size_t i = 0; i < 300; ++i)
    size += set.left[i] + set.right[i];
  CHECK(size == 300); // a cycle of 600 vertices: the maximum independent set has 300
}
