// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Algorithm 1: worked examples with hand-checked answers, the geometric
// measures, Proposition 5.1 after every iteration (checked with PHAT and an
// independent Betti oracle), and batches of random cases whose result is
// verified by connected components and the Euler characteristic.

#include "support/Explicit_simplicial_complex.h"
#include "support/betti_oracles.h"
#include "support/dense_reduction.h"
#include "support/z2_homology.h"

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/simplification/simplify.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <random>

namespace TS = CGAL::Topological_simplification;
using Filtration32 = TS::Filtration<std::uint32_t>;

namespace {

template <class Complex>
std::vector<std::size_t> shape_betti(const Complex& K, const Filtration32& F)
{
  using Cell = typename Complex::Cell;
  auto in = [&](Cell c) { return F.is_negative(std::size_t(c)); };
  if(K.dimension() <= 3)
    return toposimp_test::betti_by_components_and_euler(K, in);
  auto b = toposimp_test::z2_betti_numbers(K, in);
  b.pop_back();
  return b;
}

// Proposition 5.1 after each iteration: a valid filtration, the same major
// pairs (found among PHAT's pairs of the new filtration, still active), and
// exactly m fewer minor pairs (by the independent Betti oracle).
template <class Complex>
struct Proposition_5_1_check
{
  const Complex* K;
  std::size_t* checked;
  void operator()(const TS::Iteration_report<std::uint32_t>& r, const Filtration32& F) const
  {
    REQUIRE(F.is_valid(*K));
    const auto phat = toposimp_test::phat_pairs(*K, F);
    std::set<std::pair<std::uint32_t, std::uint32_t>> pairs_by_cell;
    for(const auto& p : phat)
      pairs_by_cell.emplace(F.cell(p.first), F.cell(p.second));
    for(const auto& m : r.major_pairs) {
      if(m.second == std::numeric_limits<std::uint32_t>::max())
        CHECK(F.is_negative(m.first)); // the essential class stays
      else {
        CHECK(pairs_by_cell.count(m) == 1);
        CHECK(F.is_negative(m.first));
        CHECK_FALSE(F.is_negative(m.second));
      }
    }
    std::size_t active_before = 0, active_after = 0;
    for(std::size_t a : r.active)
      active_before += a;
    for(std::size_t b : shape_betti(*K, F))
      active_after += b;
    CHECK(active_after == active_before - r.selected_cuts - r.selected_fills);
    ++*checked;
  }
};

template <class Complex>
TS::Simplification_result<std::uint32_t> simplify_checked(const Complex& K, const Filtration32& F,
                                                          const TS::Target& target,
                                                          TS::Partial_skeletons partial = TS::Partial_skeletons::automatic)
{
  std::size_t checked = 0;
  auto result = TS::simplify(K, F, target,
                             CGAL::parameters::iteration_visitor(Proposition_5_1_check<Complex>{&K, &checked})
                               .partial_skeletons(partial));
  CHECK(checked + 1 == result.iterations.size()); // every iteration but the last migrates
  return result;
}

// A 7 x 7 grid: a square ring of width 1 (value -1) around a 3 x 3 hole
// (value `hole`), the border outside (+1); one ring vertex weaker (`weak`).
std::vector<double> ring_field(double weak, double hole)
{
  std::vector<double> v(49, 1.0);
  for(int y = 1; y <= 5; ++y)
    for(int x = 1; x <= 5; ++x)
      v[std::size_t(x + 7 * y)] = (x == 1 || x == 5 || y == 1 || y == 5) ? -1.0 : hole;
  v[1 + 7 * 3] = weak;
  return v;
}

} // namespace

TEST_CASE("1D: components joined by the cheapest fills", "[simplification][examples]")
{
  // Three components {0,1}, {3}, {5,6}; gaps at 2 (+0.2) and 4 (+0.9).
  const TS::Cubical_complex<1> K({7});
  const std::vector<double> v{-1, -1, 0.2, -0.5, 0.9, -2, -2};
  const auto F = TS::make_lower_star_filtration(K, v);
  CHECK(shape_betti(K, F) == std::vector<std::size_t>{3});
  SECTION("keep one component: both gaps are filled (0.2 + 0.9 < 1 + 0.5 for the two cuts)")
  {
    const auto r = simplify_checked(K, F, TS::Target::betti_numbers({1}));
    CHECK(r.maximal);
    CHECK(r.input_betti == std::vector<std::size_t>{3});
    CHECK(r.betti == std::vector<std::size_t>{1});
    CHECK(shape_betti(K, r.filtration) == std::vector<std::size_t>{1});
    // Minor pairs: {0,1} (born -1, dies at the gap 4, 0.9) and {3} (born
    // -0.5, dies at the gap 2, 0.2). Every cut conflicts with every fill
    // (a cut cell is a facet of a fill cell, or the same pair), so two
    // removals are either both cuts (1 + 0.5) or both fills (0.9 + 0.2).
    for(std::uint64_t x = 0; x < 7; ++x)
      CHECK(r.filtration.is_negative(K.vertex_cell(x)));
    CHECK(r.cut_cells.empty());
    CHECK(r.filled_cells.size() == 6);
  }
  SECTION("keep two: only the least persistent component goes")
  {
    const auto r = simplify_checked(K, F, TS::Target::betti_numbers({2}));
    CHECK(r.maximal);
    CHECK(shape_betti(K, r.filtration) == std::vector<std::size_t>{2});
    // {0,1} has persistence 1.9, {3} 0.7: {3} goes, by filling the gap at 2
    // (0.2) rather than cutting it (0.5).
    CHECK(r.filtration.is_negative(K.vertex_cell(2)));
    CHECK(r.filtration.is_negative(K.vertex_cell(3)));
    CHECK_FALSE(r.filtration.is_negative(K.vertex_cell(4)));
  }
  SECTION("a target above the input is clamped with a warning")
  {
    const auto r = TS::simplify(K, F, TS::Target::betti_numbers({5}));
    CHECK(r.maximal);
    CHECK(r.target_betti == std::vector<std::size_t>{3});
    REQUIRE(r.warnings.size() == 1);
    CHECK_THAT(r.warnings[0], Catch::Contains("clamped"));
    CHECK(r.cut_cells.empty());
    CHECK(r.filled_cells.empty());
  }
}

TEST_CASE("2D: a ring whose hole is filled or whose ring is cut, by measure", "[simplification][examples][measures]")
{
  const TS::Cubical_complex<2> K({7, 7});
  SECTION("time measure: a shallow hole is filled, a weak ring is cut")
  {
    const auto F_fill = TS::make_lower_star_filtration(K, ring_field(-0.5, 0.05));
    CHECK(shape_betti(K, F_fill) == std::vector<std::size_t>{1, 1});
    const auto r = simplify_checked(K, F_fill, TS::Target::betti_numbers({1, 0}));
    CHECK(r.maximal);
    CHECK(shape_betti(K, r.filtration) == std::vector<std::size_t>{1, 0});
    CHECK(r.cut_cells.empty());
    CHECK(r.filled_cells.size() >= 9);
    CHECK(r.filtration.is_negative(K.vertex_cell(3 + 7 * 3))); // the centre is filled

    const auto F_cut = TS::make_lower_star_filtration(K, ring_field(-0.02, 0.8));
    const auto s = simplify_checked(K, F_cut, TS::Target::betti_numbers({1, 0}));
    CHECK(s.maximal);
    CHECK(shape_betti(K, s.filtration) == std::vector<std::size_t>{1, 0});
    CHECK(s.filled_cells.empty());
    CHECK_FALSE(s.cut_cells.empty());
    CHECK_FALSE(s.filtration.is_negative(K.vertex_cell(3 + 7 * 3)));
  }
  SECTION("size, prefer-cut and prefer-fill measures change the choice")
  {
    // Time prefers the fill (0.05 < 0.5); size prefers the 1-cell cut.
    const auto F = TS::make_lower_star_filtration(K, ring_field(-0.5, 0.05));
    const auto by_size = TS::simplify(K, F, TS::Target::betti_numbers({1, 0}),
                                      CGAL::parameters::geometric_measure(TS::Size_measure()));
    CHECK(by_size.maximal);
    CHECK(by_size.filled_cells.empty());
    CHECK(by_size.cut_cells.size() == 1);
    const auto cut = TS::simplify(K, F, TS::Target::betti_numbers({1, 0}),
                                  CGAL::parameters::geometric_measure(TS::Prefer_cut_measure()));
    CHECK(cut.filled_cells.empty());
    CHECK_FALSE(cut.cut_cells.empty());
    const auto G = TS::make_lower_star_filtration(K, ring_field(-0.02, 0.8));
    const auto fill = TS::simplify(K, G, TS::Target::betti_numbers({1, 0}),
                                   CGAL::parameters::geometric_measure(TS::Prefer_fill_measure()));
    CHECK(fill.cut_cells.empty());
    CHECK_FALSE(fill.filled_cells.empty());
    // A user functor: cost 0 for fills, 1 for cuts.
    auto user = [](const TS::Candidate<std::uint32_t>& c) { return c.kind == TS::Candidate_kind::cut ? 1.0 : 0.0; };
    const auto u = TS::simplify(K, G, TS::Target::betti_numbers({1, 0}), CGAL::parameters::geometric_measure(user));
    CHECK(u.cut_cells.empty());
    CHECK(u.maximal);
    // A measure returning a negative cost is refused.
    auto bad = [](const TS::Candidate<std::uint32_t>&) { return -1.0; };
    CHECK_THROWS_AS(TS::simplify(K, G, TS::Target::betti_numbers({1, 0}), CGAL::parameters::geometric_measure(bad)),
                    TS::Invalid_input);
  }
  SECTION("keep-everything and persistence-threshold targets")
  {
    const auto F = TS::make_lower_star_filtration(K, ring_field(-0.5, 0.05));
    const auto all = TS::simplify(K, F, TS::Target());
    CHECK(all.maximal);
    CHECK(all.iterations.size() == 1);
    CHECK(all.betti == std::vector<std::size_t>{1, 1});
    // The handle has persistence 0.55: kept at T = 0.5, removed at T = 0.6.
    CHECK(TS::simplify(K, F, TS::Target::persistence_threshold(0.5)).betti == std::vector<std::size_t>{1, 1});
    const auto removed = TS::simplify(K, F, TS::Target().set(1, TS::Dimension_target::persistence_at_least(0.6)));
    CHECK(removed.betti == std::vector<std::size_t>{1, 0});
    CHECK(TS::simplify(K, F, TS::Target::top_percent(0)).betti == std::vector<std::size_t>{0, 0});
  }
}

TEST_CASE("3D: a blob with a tunnel and a void", "[simplification][examples]")
{
  // An 8^3 solid block (value -1) in a 12^3 grid, with a tunnel along z
  // through its middle columns (x, y) in {5, 6}^2 (value +0.3) and a
  // one-vertex void at (3, 3, 5) (value +0.1), away from the tunnel.
  const TS::Cubical_complex<3> K({12, 12, 12});
  auto at = [](int x, int y, int z) { return std::size_t(x + 12 * (y + 12 * z)); };
  std::vector<double> v(1728, 1.0);
  for(int z = 2; z <= 9; ++z)
    for(int y = 2; y <= 9; ++y)
      for(int x = 2; x <= 9; ++x)
        v[at(x, y, z)] = -1.0;
  for(int z = 0; z <= 11; ++z)
    for(int y = 5; y <= 6; ++y)
      for(int x = 5; x <= 6; ++x)
        v[at(x, y, z)] = 0.3;
  v[at(3, 3, 5)] = 0.1;
  const auto F = TS::make_lower_star_filtration(K, v);
  REQUIRE(shape_betti(K, F) == std::vector<std::size_t>{1, 1, 1});
  const auto trivial = simplify_checked(K, F, TS::Target::betti_numbers({1, 0, 0}));
  CHECK(trivial.maximal);
  CHECK(trivial.betti == std::vector<std::size_t>{1, 0, 0});
  CHECK(shape_betti(K, trivial.filtration) == std::vector<std::size_t>{1, 0, 0});
  CHECK(trivial.filtration.is_negative(K.vertex_cell(at(3, 3, 5)))); // the void is filled (0.1 < 1)
  const auto keep_tunnel = simplify_checked(K, F, TS::Target::betti_numbers({1, 1, 0}));
  CHECK(keep_tunnel.maximal);
  CHECK(shape_betti(K, keep_tunnel.filtration) == std::vector<std::size_t>{1, 1, 0});
  CHECK(keep_tunnel.filtration.is_negative(K.vertex_cell(at(3, 3, 5))));
  for(int z = 0; z <= 11; ++z) // the tunnel (persistence 1.3 > 1.1 of the void) is untouched
    CHECK_FALSE(keep_tunnel.filtration.is_negative(K.vertex_cell(at(5, 5, z))));
}

TEST_CASE("simplify() with a moved filtration and the input persistence callback", "[simplification]")
{
  // A blob with a void and a tunnel as above, and a second component.
  const TS::Cubical_complex<3> K({12, 12, 12});
  auto at = [](int x, int y, int z) { return std::size_t(x + 12 * (y + 12 * z)); };
  std::vector<double> v(1728, 1.0);
  for(int z = 2; z <= 9; ++z)
    for(int y = 2; y <= 6; ++y)
      for(int x = 2; x <= 9; ++x)
        v[at(x, y, z)] = -1.0 + 0.01 * x;
  for(int z = 0; z <= 11; ++z)
    v[at(5, 4, z)] = 0.3;
  v[at(3, 3, 5)] = 0.1;
  v[at(10, 9, 9)] = -0.5;
  const auto F = TS::make_lower_star_filtration(K, v);
  const std::vector<std::size_t> input = shape_betti(K, F); // independent: components + Euler characteristic
  REQUIRE(input == std::vector<std::size_t>{2, 1, 1});
  const auto copied = TS::simplify(K, F, TS::Target::betti_numbers({1, 0, 0}));
  std::size_t calls = 0;
  std::vector<std::size_t> seen_betti;
  auto moved_input = F;
  const auto moved = TS::simplify(K, std::move(moved_input), TS::Target::betti_numbers({1, 0, 0}),
                                  CGAL::parameters::input_persistence_callback([&](const auto& P) {
                                    ++calls;
                                    seen_betti = P.betti_numbers();
                                    CHECK(!P.pairs().empty());
                                  }));
  CHECK(calls == 1);
  seen_betti.resize(3);
  CHECK(seen_betti == input);
  CHECK(moved.input_betti == input);
  CHECK(moved.betti == std::vector<std::size_t>{1, 0, 0});
  CHECK(shape_betti(K, moved.filtration) == std::vector<std::size_t>{1, 0, 0});
  // The same simplification as with a copied filtration.
  CHECK(moved.iterations.size() == copied.iterations.size());
  CHECK(moved.cut_cells.size() == copied.cut_cells.size());
  CHECK(moved.filled_cells.size() == copied.filled_cells.size());
  bool same_shape = true;
  for(std::size_t c = 0; c < F.size(); ++c)
    same_shape = same_shape && moved.filtration.is_negative(c) == copied.filtration.is_negative(c) &&
                 moved.filtration.position(c) == copied.filtration.position(c);
  CHECK(same_shape);
}

TEST_CASE("Algorithm 1 on the explicit simplicial model", "[simplification][simplicial]")
{
  std::mt19937_64 rng(8);
  const auto K = toposimp_test::kuhn_triangulation<3>({6, 6, 5});
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int reached = 0;
  for(int t = 0; t < 20; ++t) {
    std::vector<double> values(K.number_of_vertices());
    for(double& x : values)
      x = u(rng);
    const auto F = TS::make_lower_star_filtration(K, values, -0.1);
    const auto before = shape_betti(K, F);
    std::vector<std::size_t> target(3);
    for(int k = 0; k < 3; ++k)
      target[std::size_t(k)] = std::uniform_int_distribution<std::size_t>(k == 0 ? std::min<std::size_t>(1, before[0]) : 0,
                                                                          before[std::size_t(k)])(rng);
    const auto r = simplify_checked(K, F, TS::Target::betti_numbers(target));
    INFO("trial " << t);
    CHECK(r.maximal);
    CHECK(shape_betti(K, r.filtration) == target);
    reached += r.maximal;
  }
  CHECK(reached == 20);
}

namespace {

// Smooth random field on an n_1 x ... grid: value noise at `scale` vertices.
template <int D>
std::vector<double> smooth_field(const TS::Cubical_complex<D>& K, double scale, std::mt19937_64& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto& n = K.vertex_counts();
  std::array<std::size_t, D> m;
  std::size_t total = 1;
  for(int i = 0; i < D; ++i) {
    m[std::size_t(i)] = std::size_t(double(n[std::size_t(i)]) / scale) + 2;
    total *= m[std::size_t(i)];
  }
  std::vector<double> lattice(total);
  for(double& x : lattice)
    x = u(rng);
  std::vector<double> values(std::size_t(K.number_of_vertices()));
  for(std::uint64_t v = 0; v < K.number_of_vertices(); ++v) {
    const auto p = K.vertex_coordinates(v);
    double sum = 0;
    for(unsigned corner = 0; corner < (1u << D); ++corner) {
      double w = 1;
      std::size_t index = 0, stride = 1;
      for(int i = 0; i < D; ++i) {
        const double f = double(p[std::size_t(i)]) / scale;
        const std::size_t base = std::size_t(f);
        const double a = f - double(base);
        const bool up = corner >> i & 1u;
        w *= up ? a : 1 - a;
        index += (base + up) * stride;
        stride *= m[std::size_t(i)];
      }
      sum += w * lattice[index];
    }
    values[std::size_t(v)] = sum;
  }
  return values;
}

template <int D>
void random_batch(int cases, std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  int reached = 0, with_work = 0, partial = 0;
  for(int t = 0; t < cases; ++t) {
    // Later iterations with partial skeletons (regions grown as needed),
    // with full ones, and by default (full on complexes this small).
    const TS::Partial_skeletons mode = t % 3 == 0 ? TS::Partial_skeletons::always
                                       : t % 3 == 1 ? TS::Partial_skeletons::never
                                                    : TS::Partial_skeletons::automatic;
    std::uniform_int_distribution<std::uint64_t> size(D == 2 ? 12 : 6, D == 2 ? 40 : 14);
    typename TS::Cubical_complex<D>::Coordinates n;
    for(auto& x : n)
      x = size(rng);
    const TS::Cubical_complex<D> K(n);
    const double scale = std::uniform_real_distribution<double>(1.5, 4.0)(rng);
    const auto values = smooth_field(K, scale, rng);
    const double iso = std::uniform_real_distribution<double>(-0.3, 0.3)(rng);
    const auto F = TS::make_lower_star_filtration(K, values, iso, t % 2 ? TS::Inside::above : TS::Inside::below);
    const auto before = shape_betti(K, F);
    // Random feasible targets: a shape with no component has nothing else.
    std::vector<std::size_t> target(D);
    for(int k = 0; k < D; ++k)
      target[std::size_t(k)] = std::uniform_int_distribution<std::size_t>(0, before[std::size_t(k)])(rng);
    if(target[0] == 0 && before[0] > 0 && std::uniform_int_distribution<int>(0, 3)(rng) > 0)
      target[0] = 1;
    if(target[0] == 0)
      std::fill(target.begin(), target.end(), 0);
    const auto r = simplify_checked(K, F, TS::Target::betti_numbers(target), mode);
    const auto after = shape_betti(K, r.filtration);
    for(const auto& it : r.iterations) {
      CHECK((!it.partial_skeletons || mode == TS::Partial_skeletons::always));
      partial += it.partial_skeletons;
    }
    INFO("case " << t << " D=" << D << " before " << Catch::Detail::stringify(before) << " target "
                 << Catch::Detail::stringify(target) << " reason: " << r.reason);
    CHECK(r.maximal);
    CHECK(after == target);
    CHECK(r.betti == target);
    reached += (r.maximal && after == target);
    with_work += (before != target);
    if(t % 4 == 0) { // two threads (persistence, skeletons): the same filtration, cell for cell
      const auto r2 = TS::simplify(K, F, TS::Target::betti_numbers(target),
                                   CGAL::parameters::number_of_threads(2).partial_skeletons(mode));
      bool same = r2.iterations.size() == r.iterations.size() && r2.cut_cells.size() == r.cut_cells.size() &&
                  r2.filled_cells.size() == r.filled_cells.size();
      for(std::size_t c = 0; same && c < F.size(); ++c)
        same = r2.filtration.position(c) == r.filtration.position(c);
      CHECK(same);
    }
  }
  CHECK(reached == cases);
  CHECK(with_work > cases / 2);
  INFO("iterations with partial skeletons: " << partial);
  CHECK(partial > 0); // the partial path is exercised
}

int batch_size(int sample)
{
  const char* full = std::getenv("TOPOSIMP_FULL_BATCH");
  return full && *full == '1' ? sample * 5 : sample;
}

} // namespace

TEST_CASE("iteration reports convert to another index type member for member", "[simplification]")
{
  const TS::Cubical_complex<2> K({7, 7});
  const auto F = TS::make_lower_star_filtration(K, ring_field(-0.5, 0.05));
  const auto r = TS::simplify(K, F, TS::Target::betti_numbers({1, 0}));
  REQUIRE(r.iterations.size() == 2);
  for(const auto& it : r.iterations) {
    const TS::Iteration_report<std::uint64_t> c(it);
    CHECK(c.iteration == it.iteration);
    CHECK(c.active == it.active);
    CHECK(c.major == it.major);
    CHECK(c.minor == it.minor);
    CHECK(c.candidate_cuts == it.candidate_cuts);
    CHECK(c.candidate_fills == it.candidate_fills);
    CHECK(c.conflicts == it.conflicts);
    CHECK(c.selected_cuts == it.selected_cuts);
    CHECK(c.selected_fills == it.selected_fills);
    CHECK(c.cells_cut == it.cells_cut);
    CHECK(c.cells_filled == it.cells_filled);
    CHECK(c.flow == it.flow);
    CHECK(c.from_betti_numbers == it.from_betti_numbers);
    CHECK(c.partial_skeletons == it.partial_skeletons);
    CHECK(c.seconds_persistence == it.seconds_persistence);
    CHECK(c.seconds_skeletons == it.seconds_skeletons);
    CHECK(c.seconds_candidates == it.seconds_candidates);
    CHECK(c.seconds_selection == it.seconds_selection);
    CHECK(c.seconds_migration == it.seconds_migration);
    CHECK(c.seconds_betti_check == it.seconds_betti_check);
    REQUIRE(c.major_pairs.size() == it.major_pairs.size());
    for(std::size_t i = 0; i < c.major_pairs.size(); ++i) {
      CHECK(c.major_pairs[i].first == it.major_pairs[i].first);
      // The essential component keeps the "no death cell" mark.
      if(it.major_pairs[i].second == std::numeric_limits<std::uint32_t>::max())
        CHECK(c.major_pairs[i].second == std::numeric_limits<std::uint64_t>::max());
      else
        CHECK(c.major_pairs[i].second == it.major_pairs[i].second);
    }
  }
  CHECK(r.iterations.back().from_betti_numbers);
  CHECK_FALSE(r.iterations.back().major_pairs.empty());
}

TEST_CASE("random batch, 2D smooth fields: every case reaches its target", "[simplification][batch]")
{
  random_batch<2>(batch_size(120), 101);
}

TEST_CASE("random batch, 3D smooth fields: every case reaches its target", "[simplification][batch]")
{
  random_batch<3>(batch_size(80), 202);
}

namespace {

// The exact Betti numbers that end Algorithm 1 against the independent
// oracle and against persistence, for the shape of `F`.
template <class Complex>
void check_shape_betti_numbers(const Complex& K, const Filtration32& F)
{
  std::vector<std::size_t> b, halves;
  REQUIRE(TS::internal::shape_betti_numbers(K, F, b));
  CHECK(b == shape_betti(K, F));
  // Each half of the cells on its own thread, the edges between them last.
  REQUIRE(TS::internal::shape_betti_numbers(K, F, halves, true));
  CHECK(halves == b);
  auto persistence = TS::Persistence<Complex, std::uint32_t>(K, F, TS::Persistence_options{false, false}).betti_numbers();
  persistence.resize(std::size_t(K.dimension()));
  CHECK(b == persistence);
}

// Algorithm 1 ended by the Betti check and by a last persistence: the same
// filtration, the same cells, the same outcome.
template <class Complex>
bool same_with_final_persistence(const Complex& K, const Filtration32& F, const TS::Target& target)
{
  const auto quick = simplify_checked(K, F, target);
  const auto full = TS::simplify(K, F, target, CGAL::parameters::final_persistence_check(true));
  CHECK(quick.maximal == full.maximal);
  CHECK(quick.betti == full.betti);
  CHECK(quick.reason == full.reason);
  REQUIRE(quick.iterations.size() == full.iterations.size());
  const auto& q = quick.iterations.back();
  const auto& f = full.iterations.back();
  CHECK_FALSE(f.from_betti_numbers);
  CHECK(q.from_betti_numbers == (quick.iterations.size() > 1 && quick.maximal));
  CHECK(q.active == f.active);
  CHECK(q.major == f.major);
  CHECK(q.minor == f.minor);
  auto sorted = [](std::vector<std::pair<std::uint32_t, std::uint32_t>> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  CHECK(sorted(q.major_pairs) == sorted(f.major_pairs));
  CHECK(quick.cut_cells.size() == full.cut_cells.size());
  CHECK(quick.filled_cells.size() == full.filled_cells.size());
  bool same = true;
  for(std::size_t c = 0; c < F.size(); ++c)
    same = same && quick.filtration.position(c) == full.filtration.position(c);
  CHECK(same);
  return q.from_betti_numbers;
}

} // namespace

TEST_CASE("exact Betti numbers of a shape: union-find, duality and Euler characteristic", "[simplification][betti_check]")
{
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> iso(-0.3, 0.3);
  for(int t = 0; t < 30; ++t) {
    INFO("case " << t);
    const TS::Cubical_complex<1> K1({std::uint64_t(5 + t)});
    check_shape_betti_numbers(K1, TS::make_lower_star_filtration(K1, smooth_field(K1, 1.5, rng), iso(rng)));
    const TS::Cubical_complex<2> K2({std::uint64_t(8 + t), 20});
    check_shape_betti_numbers(K2, TS::make_lower_star_filtration(K2, smooth_field(K2, 2.0, rng), iso(rng)));
    const TS::Cubical_complex<3> K3({9, std::uint64_t(6 + t / 3), 11});
    check_shape_betti_numbers(K3, TS::make_lower_star_filtration(K3, smooth_field(K3, 2.0, rng), iso(rng)));
  }
  // Axes of one vertex: flat grids inside a 3D one.
  for(int t = 0; t < 6; ++t) {
    const TS::Cubical_complex<3> flat({std::uint64_t(7 + t), 1, 9});
    check_shape_betti_numbers(flat, TS::make_lower_star_filtration(flat, smooth_field(flat, 2.0, rng), iso(rng)));
    const TS::Cubical_complex<2> thin({1, std::uint64_t(6 + t)});
    check_shape_betti_numbers(thin, TS::make_lower_star_filtration(thin, smooth_field(thin, 1.5, rng), iso(rng)));
  }
  const auto K = toposimp_test::kuhn_triangulation<3>({6, 5, 5});
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for(int t = 0; t < 20; ++t) {
    std::vector<double> values(K.number_of_vertices());
    for(double& x : values)
      x = u(rng);
    check_shape_betti_numbers(K, TS::make_lower_star_filtration(K, values, iso(rng)));
  }
  // Two middle dimensions: the Euler characteristic does not separate them.
  const TS::Cubical_complex<4> K4({4, 4, 4, 4});
  std::vector<double> values(std::size_t(K4.number_of_vertices()), -1.0);
  std::vector<std::size_t> b;
  CHECK_FALSE(TS::internal::shape_betti_numbers(K4, TS::make_lower_star_filtration(K4, values), b));
}

TEST_CASE("the Betti check ends Algorithm 1 as a last persistence would", "[simplification][betti_check]")
{
  std::mt19937_64 rng(47);
  int ended_by_check = 0;
  for(int t = 0; t < 40; ++t) {
    INFO("case " << t);
    const TS::Cubical_complex<3> K({std::uint64_t(10 + t % 7), 12, 14});
    const auto values = smooth_field(K, 2.5, rng);
    const auto F = TS::make_lower_star_filtration(K, values, std::uniform_real_distribution<double>(-0.3, 0.3)(rng));
    const auto before = shape_betti(K, F);
    std::vector<std::size_t> target{std::min<std::size_t>(before[0], 1 + std::size_t(t % 2)), std::size_t(t % 3 == 0),
                                    0};
    ended_by_check += same_with_final_persistence(K, F, TS::Target::betti_numbers(target));
  }
  CHECK(ended_by_check > 20);
  // Fields where the first migration leaves minor pairs (their cuts and
  // fills conflicted with chosen ones): the first check fails, the second
  // ends. The second persistence skips dimension 0 when the first iteration
  // took every minor 0-pair; the comparison with the final persistence
  // (which never skips) covers it.
  std::size_t skipped = 0;
  for(std::uint64_t seed : {5, 2}) {
    INFO("seed " << seed);
    std::mt19937_64 field_rng(seed);
    const std::uint64_t a = seed == 5 ? 28 : 36;
    const TS::Cubical_complex<3> K({a, a, a});
    const auto F = TS::make_lower_star_filtration(K, smooth_field(K, 2.0, field_rng));
    CHECK(same_with_final_persistence(K, F, TS::Target::betti_numbers({1, 0, 0})));
    const auto r = TS::simplify(K, F, TS::Target::betti_numbers({1, 0, 0}));
    REQUIRE(r.iterations.size() == 3);
    CHECK(r.iterations[1].active != r.iterations[1].major);
    CHECK_FALSE(r.iterations[0].skipped_dimension_0);
    skipped += r.iterations[1].skipped_dimension_0 ? 1 : 0;
  }
  CHECK(skipped > 0);
  // An unreachable target (no component but a handle): every check fails.
  {
    const TS::Cubical_complex<3> K({12, 12, 14});
    const auto F = TS::make_lower_star_filtration(K, smooth_field(K, 2.5, rng));
    same_with_final_persistence(K, F, TS::Target::betti_numbers({0, 1, 0}));
  }
  const TS::Cubical_complex<2> K2({30, 30});
  for(int t = 0; t < 20; ++t) {
    INFO("2D case " << t);
    const auto F = TS::make_lower_star_filtration(K2, smooth_field(K2, 2.0, rng), 0.1);
    same_with_final_persistence(K2, F, TS::Target::betti_numbers({1, 0}));
  }
  const TS::Cubical_complex<1> K1({40});
  const auto F1 = TS::make_lower_star_filtration(K1, smooth_field(K1, 1.5, rng));
  same_with_final_persistence(K1, F1, TS::Target::betti_numbers({1}));
}
