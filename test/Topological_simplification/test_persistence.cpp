// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The persistence layer against independent oracles: PHAT's twist reduction
// on the same boundary matrix (pairs), GUDHI's cubical persistence
// (diagrams), a dense exhaustive reduction (generators and co-generators),
// brute-force Z/2 Betti numbers, connected components and the Euler
// characteristic of the shape (active counts).

#include "support/Explicit_simplicial_complex.h"
#include "support/dense_reduction.h"
#include "support/z2_homology.h"

#include <CGAL/topological_simplification.h>

#include <gudhi/Bitmap_cubical_complex.h>
#include <gudhi/Persistent_cohomology.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <tuple>

namespace TS = CGAL::Topological_simplification;
using toposimp_test::Explicit_simplicial_complex;

namespace {

std::vector<double> quantized(std::size_t n, std::mt19937_64& rng, int levels)
{
  std::uniform_int_distribution<int> q(-levels, levels);
  std::vector<double> v(n);
  for(double& x : v)
    x = 0.25 * q(rng);
  return v;
}

// The same vertex values with the shape {v < 0} cut down to the component
// of its lowest vertex (the others raised to 1): a connected shape, which
// may keep handles and voids.
template <class Complex>
std::vector<double> one_component(const Complex& K, std::vector<double> v)
{
  using Cell = typename Complex::Cell;
  std::size_t lowest = 0;
  for(std::size_t i = 1; i < v.size(); ++i)
    if(v[i] < v[lowest])
      lowest = i;
  if(v.empty() || !(v[lowest] < 0))
    return v;
  std::vector<char> reached(v.size(), 0);
  std::vector<std::size_t> stack{lowest};
  reached[lowest] = 1;
  while(!stack.empty()) {
    const std::size_t x = stack.back();
    stack.pop_back();
    K.for_each_cofacet(K.vertex_cell(Cell(x)), [&](Cell e) {
      K.for_each_vertex(e, [&](Cell w) {
        const std::size_t y = std::size_t(w);
        if(!reached[y] && v[y] < 0) {
          reached[y] = 1;
          stack.push_back(y);
        }
      });
    });
  }
  for(std::size_t i = 0; i < v.size(); ++i)
    if(!reached[i] && v[i] < 0)
      v[i] = 1;
  return v;
}

// A random filtration that is not lower-star: a quantized value per cell,
// raised to the largest time of its facets, ordered by (time, dimension, id).
template <class Complex>
TS::Filtration<std::uint32_t> random_cell_filtration(const Complex& K, std::mt19937_64& rng, int levels)
{
  using Cell = typename Complex::Cell;
  const std::size_t n = std::size_t(K.number_of_cells());
  std::vector<double> t = quantized(n, rng, levels);
  std::vector<std::uint32_t> by_dim(n);
  for(std::size_t c = 0; c < n; ++c)
    by_dim[c] = std::uint32_t(c);
  std::stable_sort(by_dim.begin(), by_dim.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return K.cell_dimension(Cell(a)) < K.cell_dimension(Cell(b)); });
  for(std::uint32_t c : by_dim)
    K.for_each_facet(Cell(c), [&](Cell f) { t[c] = std::max(t[c], t[std::size_t(f)]); });
  std::vector<std::uint32_t> order = by_dim;
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return std::make_tuple(t[a], K.cell_dimension(Cell(a)), a) < std::make_tuple(t[b], K.cell_dimension(Cell(b)), b);
  });
  std::vector<double> times(n);
  for(std::size_t p = 0; p < n; ++p)
    times[p] = t[order[p]];
  return TS::Filtration<std::uint32_t>(std::move(order), times);
}

template <class Complex, class P>
std::set<std::pair<std::size_t, std::size_t>> our_pairs(const P& per, const TS::Filtration<std::uint32_t>& F,
                                                        std::set<std::size_t>& essential)
{
  std::set<std::pair<std::size_t, std::size_t>> out;
  for(const auto& pr : per.pairs()) {
    if(pr.is_essential())
      essential.insert(F.position(pr.birth));
    else
      out.emplace(F.position(pr.birth), F.position(pr.death));
  }
  return out;
}

struct Stats
{
  std::size_t active = 0, generator_cells = 0, cases = 0, without_dimension_0 = 0;
};

// Every check on one filtration of one complex.
template <class Complex>
void check_persistence(const Complex& K, const TS::Filtration<std::uint32_t>& F, Stats& stats, bool dense = true)
{
  using Cell = typename Complex::Cell;
  REQUIRE(F.is_valid(K));
  const std::size_t N = F.size();
  const auto per = TS::compute_persistence(K, F);
  ++stats.cases;

  // Pairs: PHAT on the same boundary matrix.
  std::set<std::size_t> essential;
  const auto ours = our_pairs<Complex>(per, F, essential);
  const auto phat = toposimp_test::phat_pairs(K, F);
  REQUIRE(ours == phat);
  std::set<std::size_t> unpaired;
  {
    std::vector<bool> seen(N, false);
    for(const auto& pr : phat)
      seen[pr.first] = seen[pr.second] = true;
    for(std::size_t p = 0; p < N; ++p)
      if(!seen[p])
        unpaired.insert(p);
  }
  REQUIRE(essential == unpaired);
  for(const auto& pr : per.pairs())
    REQUIRE(pr.dimension == K.cell_dimension(Cell(pr.birth)));

  // The reduction-only path gives the same pairs, generators, co-generators.
  TS::Persistence_options reference;
  reference.use_union_find = false;
  const auto ref = TS::compute_persistence(K, F, reference);
  REQUIRE(ref.pairs() == per.pairs());
  REQUIRE(!ref.used_union_find_dimension_0());
  if(K.dimension() >= 1)
    REQUIRE(per.used_union_find_dimension_0());
  // One thread, and two (apparent pairs and dimension 0 beside dimension
  // n-1, generators beside co-generators): the same pairs, generators and
  // co-generators, bit for bit.
  // With a caller's jobs beside phase 1 too: each runs once.
  for(std::size_t threads : {1, 2}) {
    TS::Persistence_options o;
    o.threads = threads;
    std::atomic<int> calls[3] = {{0}, {0}, {0}};
    TS::internal::Persistence_hooks hooks;
    for(auto& c : calls)
      hooks.beside_phase_1.push_back([&c]() { ++c; });
    const TS::Persistence<Complex, std::uint32_t> other(K, F, o, hooks);
    for(const auto& c : calls)
      REQUIRE(c == 1);
    REQUIRE(other.pairs() == per.pairs());
    for(int k = 0; k <= K.dimension(); ++k) {
      REQUIRE(other.active_pairs(k) == per.active_pairs(k));
      for(std::size_t i : per.active_pairs(k)) {
        const auto g = per.generator(i), h = other.generator(i);
        REQUIRE(std::vector<std::uint32_t>(g.begin(), g.end()) == std::vector<std::uint32_t>(h.begin(), h.end()));
        if(!per.pairs()[i].is_essential()) {
          const auto cg = per.cogenerator(i), ch = other.cogenerator(i);
          REQUIRE(std::vector<std::uint32_t>(cg.begin(), cg.end()) == std::vector<std::uint32_t>(ch.begin(), ch.end()));
        }
      }
    }
  }

  // Active pairs only (what Algorithm 1 asks for): the active pairs of the
  // full list, in the same order, ranked alike, with the same generators;
  // the same without dimension 0 when the shape has at most one component.
  for(bool dimension_0 : {true, false}) {
    if(!dimension_0 && (K.dimension() < 2 || per.betti_numbers()[0] > 1))
      continue;
    TS::Persistence_options o;
    o.all_pairs = false;
    TS::internal::Persistence_hooks hooks;
    hooks.dimension_0 = dimension_0;
    const TS::Persistence<Complex, std::uint32_t> act(K, F, o, hooks);
    stats.without_dimension_0 += dimension_0 ? 0 : 1;
    std::vector<TS::Persistence_pair<std::uint32_t>> expect;
    std::vector<std::size_t> slot(per.pairs().size(), std::size_t(-1));
    for(std::size_t i = 0; i < per.pairs().size(); ++i)
      if(per.is_active(per.pairs()[i])) {
        slot[i] = expect.size();
        expect.push_back(per.pairs()[i]);
      }
    REQUIRE(act.pairs() == expect);
    REQUIRE(act.betti_numbers() == per.betti_numbers());
    for(int k = 0; k <= K.dimension(); ++k) {
      REQUIRE(act.active_pairs(k).size() == per.active_pairs(k).size());
      for(std::size_t j = 0; j < per.active_pairs(k).size(); ++j) {
        const std::size_t i = per.active_pairs(k)[j], a = act.active_pairs(k)[j];
        REQUIRE(a == slot[i]);
        const auto g = per.generator(i), h = act.generator(a);
        REQUIRE(std::vector<std::uint32_t>(g.begin(), g.end()) == std::vector<std::uint32_t>(h.begin(), h.end()));
        const auto cg = per.cogenerator(i), ch = act.cogenerator(a);
        REQUIRE(std::vector<std::uint32_t>(cg.begin(), cg.end()) == std::vector<std::uint32_t>(ch.begin(), ch.end()));
      }
    }
  }

  // Active counts: brute-force Betti numbers of the shape.
  const auto shape = [&](Cell c) { return F.is_negative(std::size_t(c)); };
  const auto betti = toposimp_test::z2_betti_numbers(K, shape);
  REQUIRE(per.betti_numbers() == betti);
  // ... and connected components plus the Euler characteristic.
  {
    std::vector<std::size_t> comp(N);
    for(std::size_t c = 0; c < N; ++c)
      comp[c] = c;
    std::function<std::size_t(std::size_t)> find = [&](std::size_t x) {
      while(comp[x] != x)
        x = comp[x] = comp[comp[x]];
      return x;
    };
    long chi = 0;
    std::size_t components = 0;
    for(std::size_t c = 0; c < N; ++c)
      if(shape(Cell(c))) {
        chi += (K.cell_dimension(Cell(c)) % 2) ? -1 : 1;
        if(K.cell_dimension(Cell(c)) == 0)
          ++components;
        if(K.cell_dimension(Cell(c)) == 1) { // connected-component labelling over vertices and edges
          std::vector<std::size_t> ends;
          K.for_each_facet(Cell(c), [&](Cell f) { ends.push_back(std::size_t(f)); });
          const std::size_t a = find(ends[0]), b = find(ends[1]);
          if(a != b) {
            comp[a] = b;
            --components;
          }
        }
      }
    const auto b = per.betti_numbers();
    REQUIRE(b[0] == components);
    long alt = 0;
    for(std::size_t k = 0; k < b.size(); ++k)
      alt += (k % 2 ? -1 : 1) * long(b[k]);
    REQUIRE(alt == chi);
  }

  // Ranking.
  for(int k = 0; k <= K.dimension(); ++k) {
    const auto& a = per.active_pairs(k);
    for(std::size_t i = 0; i < a.size(); ++i) {
      REQUIRE(per.is_active(per.pairs()[a[i]]));
      REQUIRE(per.pairs()[a[i]].dimension == k);
      if(i > 0) {
        const auto &p0 = per.pairs()[a[i - 1]], &p1 = per.pairs()[a[i]];
        const double q0 = per.persistence(p0), q1 = per.persistence(p1);
        REQUIRE((q0 > q1 || (q0 == q1 && p0.birth < p1.birth)));
      }
    }
  }

  std::unique_ptr<toposimp_test::Dense_reduction> hom, coh;
  if(dense) {
    hom.reset(new toposimp_test::Dense_reduction(toposimp_test::boundary_in_positions(K, F)));
    coh.reset(new toposimp_test::Dense_reduction(toposimp_test::coboundary_anti_transposed(K, F)));
  }
  const std::size_t split = F.number_of_negative_cells();
  std::size_t active_seen = 0;
  for(std::size_t i = 0; i < per.pairs().size(); ++i) {
    const auto& pr = per.pairs()[i];
    if(!per.is_active(pr)) {
      REQUIRE_THROWS_AS(per.generator(i), TS::Invalid_input);
      continue;
    }
    ++active_seen;
    const auto gen = per.generator(i);
    const auto cogen = per.cogenerator(i);
    const std::vector<std::uint32_t> g(gen.begin(), gen.end()), cg(cogen.begin(), cogen.end());
    stats.generator_cells += g.size() + cg.size();
    REQUIRE(!g.empty());
    // Generator: sorted by position, youngest b, all negative, zero boundary.
    REQUIRE(g.back() == pr.birth);
    std::map<std::size_t, int> parity;
    for(std::size_t j = 0; j < g.size(); ++j) {
      REQUIRE(F.position(g[j]) < split);
      REQUIRE(K.cell_dimension(Cell(g[j])) == pr.dimension);
      if(j > 0)
        REQUIRE(F.position(g[j - 1]) < F.position(g[j]));
      K.for_each_facet(Cell(g[j]), [&](Cell f) { parity[std::size_t(f)] ^= 1; });
    }
    for(const auto& kv : parity)
      REQUIRE(kv.second == 0);
    // Co-generator: sorted, oldest d, all positive, zero coboundary.
    if(pr.is_essential())
      REQUIRE(cg.empty());
    else {
      REQUIRE(!cg.empty());
      REQUIRE(cg.front() == pr.death);
      parity.clear();
      for(std::size_t j = 0; j < cg.size(); ++j) {
        REQUIRE(F.position(cg[j]) >= split);
        REQUIRE(K.cell_dimension(Cell(cg[j])) == pr.dimension + 1);
        if(j > 0)
          REQUIRE(F.position(cg[j - 1]) < F.position(cg[j]));
        K.for_each_cofacet(Cell(cg[j]), [&](Cell f) { parity[std::size_t(f)] ^= 1; });
      }
      for(const auto& kv : parity)
        REQUIRE(kv.second == 0);
    }
    // The reduction-only path gives the same (co-)generators.
    const auto rg = ref.generator(i), rc = ref.cogenerator(i);
    REQUIRE(std::vector<std::uint32_t>(rg.begin(), rg.end()) == g);
    REQUIRE(std::vector<std::uint32_t>(rc.begin(), rc.end()) == cg);
    // Equal to the dense exhaustive reduction.
    if(dense && !pr.is_essential()) {
      std::vector<std::uint32_t> expect;
      for(std::size_t r : hom->rows(F.position(pr.death)))
        expect.push_back(F.cell(r));
      REQUIRE(expect == g);
      expect.clear();
      for(std::size_t r : coh->rows(N - 1 - F.position(pr.birth)))
        expect.push_back(F.cell(N - 1 - r));
      std::reverse(expect.begin(), expect.end());
      REQUIRE(expect == cg);
    }
  }
  stats.active += active_seen;
  REQUIRE(active_seen == per.statistics().stored_columns * 0 + [&] {
    std::size_t s = 0;
    for(auto b : betti)
      s += b;
    return s;
  }());
}

template <class Complex>
void run_random_cases(const Complex& K, int seeds, Stats& stats)
{
  std::mt19937_64 rng(1234 + K.number_of_cells());
  for(int s = 0; s < seeds; ++s) {
    const int levels = 2 + s % 6;
    const auto values = quantized(std::size_t(K.number_of_vertices()), rng, levels);
    check_persistence(K, TS::make_lower_star_filtration(K, values), stats);
    check_persistence(K, TS::make_lower_star_filtration(K, one_component(K, values)), stats);
    check_persistence(K, random_cell_filtration(K, rng, levels), stats);
  }
}

} // namespace

TEST_CASE("persistence: pairs equal PHAT, generators equal a dense exhaustive reduction (cubical D=1..4)",
          "[persistence]")
{
  Stats stats;
  run_random_cases(TS::Cubical_complex<1>({40}), 30, stats);
  run_random_cases(TS::Cubical_complex<1>({1}), 2, stats);
  run_random_cases(TS::Cubical_complex<2>({9, 8}), 30, stats);
  run_random_cases(TS::Cubical_complex<2>({1, 7}), 5, stats);
  run_random_cases(TS::Cubical_complex<3>({5, 5, 4}), 20, stats);
  run_random_cases(TS::Cubical_complex<3>({2, 6, 1}), 5, stats);
  run_random_cases(TS::Cubical_complex<4>({3, 3, 4, 3}), 8, stats);
  CHECK(stats.active > 500);
  CHECK(stats.without_dimension_0 > 20);
  WARN("cubical: " << stats.cases << " filtrations, " << stats.active << " active pairs, " << stats.generator_cells
                   << " generator cells checked");
}

TEST_CASE("persistence: pairs equal PHAT on the explicit simplicial model", "[persistence]")
{
  Stats stats;
  run_random_cases(toposimp_test::kuhn_triangulation<2>({7, 6}), 20, stats);
  run_random_cases(toposimp_test::kuhn_triangulation<3>({4, 4, 3}), 10, stats);
  // A complex whose (n-1)-cells have up to three co-facets: the top
  // dimension falls back to reduction. Three triangles on one edge, plus a fan.
  const Explicit_simplicial_complex book({{0, 1, 2}, {0, 1, 3}, {0, 1, 4}, {1, 2, 5}, {2, 5, 6}});
  std::mt19937_64 rng(7);
  for(int s = 0; s < 20; ++s) {
    const auto F = TS::make_lower_star_filtration(book, quantized(book.number_of_vertices(), rng, 3));
    check_persistence(book, F, stats);
    REQUIRE(!TS::compute_persistence(book, F).used_union_find_top_dimension());
  }
  CHECK(stats.active > 100);
}

TEST_CASE("persistence: a larger cubical case without the dense oracle", "[persistence]")
{
  Stats stats;
  std::mt19937_64 rng(99);
  const TS::Cubical_complex<3> K({14, 13, 12});
  for(int s = 0; s < 3; ++s)
    check_persistence(K, TS::make_lower_star_filtration(K, quantized(K.number_of_vertices(), rng, 6)), stats, false);
  CHECK(stats.active > 10);
}

TEST_CASE("persistence: co-generator slots shared from both ends come back in slot order", "[persistence]")
{
  // Every split of n slots between the front and the back, in every
  // interleaving of the two takers that a fixed seed gives: each slot once,
  // and the joined lists in slot order.
  std::mt19937_64 rng(5);
  for(std::size_t n : {0, 1, 2, 7, 40}) {
    for(int trial = 0; trial < 20; ++trial) {
      TS::internal::Two_ended_range slots(n);
      TS::internal::Two_ended_lists<std::uint32_t> lists;
      lists.front.offsets.assign(1, 0);
      lists.back.offsets.assign(1, 0);
      std::vector<int> seen(n, 0);
      std::vector<std::uint32_t> cells;
      for(std::size_t slot;;) {
        const bool from_back = rng() % 2 == 0;
        if(!slots.take(from_back, slot))
          break;
        ++seen[slot];
        cells.assign(slot % 3, std::uint32_t(slot)); // slot s has s mod 3 cells, all s
        (from_back ? lists.back : lists.front)
          .append(TS::Cell_range<std::uint32_t>(cells.data(), cells.size()));
      }
      REQUIRE(std::count(seen.begin(), seen.end(), 1) == std::ptrdiff_t(n));
      const auto joined = lists.joined();
      REQUIRE(joined.size() == n);
      for(std::size_t s = 0; s < n; ++s) {
        const auto list = joined.list(s);
        REQUIRE(list.size() == s % 3);
        for(const std::uint32_t c : list)
          REQUIRE(c == s);
      }
    }
  }
}

namespace {

using Gudhi_bitmap = Gudhi::cubical_complex::Bitmap_cubical_complex<Gudhi::cubical_complex::Bitmap_cubical_complex_base<double>>;

// GUDHI's diagram of the vertex-based lower-star filtration: a bitmap of the
// same Khalimsky grid with every cell's value set (GUDHI 3.x builds only
// top-cell filtrations), as multiset of (dim, birth, death) with death > birth.
template <int D>
std::multiset<std::tuple<int, double, double>> gudhi_diagram(const TS::Cubical_complex<D>& K,
                                                             const TS::Filtration<std::uint32_t>& F)
{
  std::vector<unsigned> sizes;
  std::size_t tops = 1;
  for(int i = 0; i < D; ++i) {
    sizes.push_back(unsigned(K.vertex_counts()[i] - 1));
    tops *= sizes.back();
  }
  Gudhi_bitmap b(sizes, std::vector<double>(tops, 0.0));
  for(std::size_t c = 0; c < F.size(); ++c)
    b.get_cell_data(c) = F.time(c);
  b.initialize_simplex_associated_to_key();
  Gudhi::persistent_cohomology::Persistent_cohomology<Gudhi_bitmap, Gudhi::persistent_cohomology::Field_Zp> pcoh(b);
  pcoh.init_coefficients(2);
  pcoh.compute_persistent_cohomology(0.0);
  std::multiset<std::tuple<int, double, double>> out;
  for(int d = 0; d <= D; ++d)
    for(const auto& iv : pcoh.intervals_in_dimension(d))
      if(iv.second > iv.first)
        out.emplace(d, iv.first, iv.second);
  return out;
}

template <int D>
void compare_with_gudhi(const TS::Cubical_complex<D>& K, const std::vector<double>& values)
{
  const auto F = TS::make_lower_star_filtration(K, values);
  const auto per = TS::compute_persistence(K, F);
  std::multiset<std::tuple<int, double, double>> ours;
  for(const auto& pr : per.pairs())
    if(per.persistence(pr) > 0)
      ours.emplace(pr.dimension, per.birth_time(pr), per.death_time(pr));
  REQUIRE(ours == gudhi_diagram(K, F));
}

} // namespace

TEST_CASE("persistence: diagrams equal GUDHI's cubical persistence (2D and 3D fields)", "[persistence][gudhi]")
{
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  for(int s = 0; s < 10; ++s) {
    const TS::Cubical_complex<2> K2({std::uint64_t(10 + s), std::uint64_t(13 - s / 2)});
    std::vector<double> v(K2.number_of_vertices());
    for(double& x : v)
      x = s % 2 ? g(rng) : std::round(4 * g(rng)) / 4;
    compare_with_gudhi(K2, v);
    const TS::Cubical_complex<3> K3({std::uint64_t(6 + s % 3), 7, std::uint64_t(5 + s % 2)});
    std::vector<double> w(K3.number_of_vertices());
    for(double& x : w)
      x = s % 2 ? g(rng) : std::round(4 * g(rng)) / 4;
    compare_with_gudhi(K3, w);
  }
}

TEST_CASE("persistence: options and errors", "[persistence]")
{
  const TS::Cubical_complex<2> K({6, 6});
  std::vector<double> v(36, 1.0);
  v[7] = v[28] = -1.0; // two components
  const auto F = TS::make_lower_star_filtration(K, v);
  TS::Persistence_options none;
  none.generators = none.cogenerators = false;
  const auto per = TS::compute_persistence(K, F, none);
  REQUIRE(per.betti_numbers() == std::vector<std::size_t>{2, 0, 0});
  const auto& a = per.active_pairs(0);
  REQUIRE(a.size() == 2);
  REQUIRE(per.pairs()[a[0]].is_essential());
  REQUIRE(std::isinf(per.persistence(per.pairs()[a[0]])));
  REQUIRE_THROWS_AS(per.generator(a[0]), TS::Invalid_input);
  REQUIRE_THROWS_AS(per.cogenerator(a[1]), TS::Invalid_input);
  REQUIRE(per.active_pairs(7).empty());
  const auto full = TS::compute_persistence(K, F);
  REQUIRE(full.generator(a[0]).size() == 1);
  REQUIRE(full.generator(a[1]).size() == 2);
  REQUIRE_THROWS_AS(full.generator(per.pairs().size()), TS::Invalid_input);
  const TS::Cubical_complex<2> other({5, 5});
  REQUIRE_THROWS_AS(TS::compute_persistence(other, F), TS::Invalid_input);
  // Skipping dimension 0 needs the list of active pairs only.
  TS::internal::Persistence_hooks skip;
  skip.dimension_0 = false;
  REQUIRE_THROWS_WITH((TS::Persistence<TS::Cubical_complex<2>, std::uint32_t>(K, F, {}, skip)),
                      Catch::Contains("all_pairs = false"));
}

namespace {

// Two computations of the same filtration (on the same complex, possibly
// behind another type) agree on every pair, ranking, generator and
// co-generator; `active` counts the active pairs compared.
template <class PA, class PB>
void require_same_persistence(const PA& a, const PB& b, int n, std::size_t& active)
{
  REQUIRE(a.pairs() == b.pairs());
  REQUIRE(a.used_union_find_top_dimension() == b.used_union_find_top_dimension());
  for(int k = 0; k <= n; ++k) {
    REQUIRE(a.active_pairs(k) == b.active_pairs(k));
    for(std::size_t i : a.active_pairs(k)) {
      ++active;
      if(!(a.pairs()[i].is_essential() && k > 0)) {
        const auto ga = a.generator(i), gb = b.generator(i);
        REQUIRE(std::vector<std::uint32_t>(ga.begin(), ga.end()) == std::vector<std::uint32_t>(gb.begin(), gb.end()));
      }
      const auto ca = a.cogenerator(i), cb = b.cogenerator(i);
      REQUIRE(std::vector<std::uint32_t>(ca.begin(), ca.end()) == std::vector<std::uint32_t>(cb.begin(), cb.end()));
    }
  }
}

// The same cubical complex behind a type that is not `Cubical_complex`, so
// that persistence takes its generic paths (union-find over cell ids)
// instead of the cubical ones (compact vertex and cube nodes).
template <int D>
struct Generic_cubical_view
{
  using Cell = std::uint64_t;
  const TS::Cubical_complex<D>& K;
  static constexpr int dimension() { return D; }
  Cell number_of_cells() const { return K.number_of_cells(); }
  int cell_dimension(Cell c) const { return K.cell_dimension(c); }
  template <class F>
  void for_each_facet(Cell c, F&& f) const
  {
    K.for_each_facet(c, f);
  }
  template <class F>
  void for_each_cofacet(Cell c, F&& f) const
  {
    K.for_each_cofacet(c, f);
  }
  template <class F>
  void for_each_vertex(Cell c, F&& f) const
  {
    K.for_each_vertex(c, f);
  }
  Cell number_of_vertices() const { return K.number_of_vertices(); }
  Cell vertex_cell(Cell v) const { return K.vertex_cell(v); }
};

template <int D>
void compare_cubical_with_generic(const typename TS::Cubical_complex<D>::Coordinates& sizes, int seeds, std::size_t& active)
{
  const TS::Cubical_complex<D> K(sizes);
  const Generic_cubical_view<D> G{K};
  std::mt19937_64 rng(77 + K.number_of_cells());
  for(int s = 0; s < seeds; ++s) {
    const int levels = 2 + s % 5;
    const auto F = s % 2 ? random_cell_filtration(K, rng, levels)
                         : TS::make_lower_star_filtration(K, quantized(std::size_t(K.number_of_vertices()), rng, levels));
    require_same_persistence(TS::compute_persistence(K, F), TS::compute_persistence(G, F), D, active);
  }
}

// The apparent pairs of the cubical row scan and of the generic scan (over
// the same complex behind Generic_cubical_view), for every range of upper
// dimensions: the same pairs.
template <int D>
void compare_apparent_scans(const typename TS::Cubical_complex<D>::Coordinates& sizes, int seeds, std::size_t& found)
{
  const TS::Cubical_complex<D> K(sizes);
  const Generic_cubical_view<D> G{K};
  std::mt19937_64 rng(91 + K.number_of_cells());
  using Pairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;
  for(int s = 0; s < seeds; ++s) {
    const int levels = 2 + s % 5;
    const auto F = s % 2 ? random_cell_filtration(K, rng, levels)
                         : TS::make_lower_star_filtration(K, quantized(std::size_t(K.number_of_vertices()), rng, levels));
    for(int lo = 0; lo <= D; ++lo)
      for(int hi = lo; hi <= D; ++hi) {
        Pairs rows, generic;
        const std::size_t nr = TS::internal::for_each_apparent_pair(
          K, F.positions().data(), lo, hi, [&](std::uint32_t r, std::uint32_t c) { rows.emplace_back(r, c); });
        const std::size_t ng = TS::internal::for_each_apparent_pair(
          G, F.positions().data(), lo, hi, [&](std::uint32_t r, std::uint32_t c) { generic.emplace_back(r, c); });
        REQUIRE(nr == rows.size());
        REQUIRE(ng == generic.size());
        // The generic scan goes by increasing cell id, the row scan takes a
        // row's even cells first: compare them as sets.
        std::sort(rows.begin(), rows.end());
        std::sort(generic.begin(), generic.end());
        REQUIRE(rows == generic);
        found += rows.size();
      }
  }
}

} // namespace

TEST_CASE("persistence: apparent pairs of the cubical row scan equal the generic scan (D=1..4)", "[persistence]")
{
  std::size_t found = 0;
  compare_apparent_scans<1>({17}, 6, found);
  compare_apparent_scans<1>({1}, 2, found);
  compare_apparent_scans<2>({9, 7}, 8, found);
  compare_apparent_scans<2>({1, 6}, 3, found);
  compare_apparent_scans<2>({6, 1}, 3, found);
  compare_apparent_scans<3>({6, 5, 7}, 6, found);
  compare_apparent_scans<3>({5, 1, 4}, 3, found);
  compare_apparent_scans<4>({3, 4, 3, 2}, 4, found);
  CHECK(found > 5000);
}

TEST_CASE("persistence: cubical fast paths equal the generic paths (D=2,3,4)", "[persistence]")
{
  std::size_t active = 0;
  compare_cubical_with_generic<2>({13, 11}, 20, active);
  compare_cubical_with_generic<2>({1, 9}, 4, active);
  compare_cubical_with_generic<3>({7, 6, 8}, 12, active);
  compare_cubical_with_generic<3>({9, 1, 5}, 4, active);
  compare_cubical_with_generic<4>({4, 3, 4, 3}, 6, active);
  compare_cubical_with_generic<4>({4, 1, 3, 2}, 3, active);
  CHECK(active > 300);
}

TEST_CASE("persistence: a workspace reused across computations changes no result", "[persistence]")
{
  // One workspace for a sequence of complexes of growing, shrinking and
  // growing sizes (its arrays are reused when large enough, replaced when
  // not), including a complex whose top dimension falls back to reduction
  // (the partners are reset halfway) and both listings of pairs.
  TS::Persistence_workspace<> workspace;
  CHECK(workspace.memory_bytes() == 0);
  std::mt19937_64 rng(123);
  std::size_t active = 0;
  const TS::Cubical_complex<3> big({9, 8, 10}), small3({4, 5, 3});
  const TS::Cubical_complex<2> flat({12, 9});
  const Explicit_simplicial_complex book({{0, 1, 2}, {0, 1, 3}, {0, 1, 4}, {1, 2, 5}, {2, 5, 6}});
  for(int round = 0; round < 3; ++round) {
    for(int all = 0; all < 2; ++all) {
      TS::Persistence_options options;
      options.all_pairs = all == 1;
      auto run = [&](const auto& K) {
        using Complex = std::decay_t<decltype(K)>;
        const auto F = TS::make_lower_star_filtration(K, quantized(std::size_t(K.number_of_vertices()), rng, 4));
        const TS::Persistence<Complex> fresh(K, F, options);
        const TS::Persistence<Complex> borrowed(K, F, options, workspace);
        require_same_persistence(fresh, borrowed, K.dimension(), active);
        CHECK(workspace.memory_bytes() >= 5 * std::size_t(K.number_of_cells()));
      };
      run(small3);
      run(big);
      run(flat);
      run(book);
      REQUIRE(!TS::Persistence<Explicit_simplicial_complex>(
                 book, TS::make_lower_star_filtration(book, quantized(book.number_of_vertices(), rng, 3)), options,
                 workspace)
                 .used_union_find_top_dimension());
      run(small3);
    }
  }
  CHECK(active > 100);
  workspace.clear();
  CHECK(workspace.memory_bytes() == 0);
}
