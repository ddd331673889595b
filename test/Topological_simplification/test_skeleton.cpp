// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Section 5.3: skeletons and generating sets, checked with brute-force Z/2
// homology: collapses and generating sets must not change the topology.

#include "support/Explicit_simplicial_complex.h"
#include "support/z2_homology.h"

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/simplification/internal/generating_sets.h>
#include <CGAL/Topological_simplification/simplification/internal/skeleton.h>

#include <catch2/catch.hpp>

#include <random>
#include <set>

namespace TS = CGAL::Topological_simplification;
using TS::internal::Background_side;
using TS::internal::Shape_side;

namespace {

// Whether the shape cell `c` is the upper cell of a simple pair of the shape
// skeleton: alive, unprotected, with no alive co-facet there, and with an
// alive unprotected facet whose only alive co-facet it is.
template <class Complex, class Filtration, class Skeleton>
bool upper_cell_of_simple_pair(const Complex& K, const Filtration& F, const Skeleton& S, typename Complex::Cell c)
{
  using Cell = typename Complex::Cell;
  auto in_skeleton = [&](Cell x) { return F.is_negative(std::size_t(x)) && S.is_alive(std::size_t(x)); };
  auto up = [&](Cell x) {
    std::size_t k = 0;
    K.for_each_cofacet(x, [&](Cell g) { k += in_skeleton(g) ? 1 : 0; });
    return k;
  };
  if(!in_skeleton(c) || S.is_protected(std::size_t(c)) || up(c) != 0)
    return false;
  bool simple = false;
  K.for_each_facet(c, [&](Cell f) {
    simple = simple || (in_skeleton(f) && !S.is_protected(std::size_t(f)) && up(f) == 1);
  });
  return simple;
}

// What every collapse (full or partial) of both sides must satisfy: the
// shape skeleton is a subcomplex with the shape's topology that keeps the
// protected cells, every removed cell has a partner of the same side and an
// adjacent dimension, `is_isolated()` means no co-face left, and adding the
// collapsed positive cells to the shape (elementary expansions) keeps the
// topology. With `maximal`, no simple pair is left in the shape skeleton.
template <class Complex, class Filtration, class Skeleton, class Protected>
void check_collapse(const Complex& K, const Filtration& F, const Skeleton& S, const Protected& protect_shape,
                    const Protected& protect_background, const std::vector<std::size_t>& shape_betti, bool maximal)
{
  using Cell = typename Complex::Cell;
  auto shape = [&](Cell c) { return F.is_negative(std::size_t(c)); };
  auto in_skeleton = [&](Cell c) { return shape(c) && S.is_alive(std::size_t(c)); };
  bool closed = true, no_simple_pair = true, pairs_ok = true, isolated_ok = true;
  for(Cell c = 0; c < K.number_of_cells(); ++c) {
    if(in_skeleton(c)) {
      K.for_each_facet(c, [&](Cell f) { closed = closed && in_skeleton(f); });
      std::size_t up = 0;
      K.for_each_cofacet(c, [&](Cell g) { up += in_skeleton(g); });
      isolated_ok = isolated_ok && S.is_isolated(std::size_t(c)) == (up == 0);
      no_simple_pair = no_simple_pair && !upper_cell_of_simple_pair(K, F, S, c);
    } else if(shape(c) || S.partner(std::size_t(c)) != S.no_partner) {
      const std::size_t p = S.partner(std::size_t(c));
      pairs_ok = pairs_ok && p != S.no_partner && S.partner(p) == c && shape(Cell(p)) == shape(c);
      pairs_ok = pairs_ok && std::abs(K.cell_dimension(c) - K.cell_dimension(Cell(p))) == 1;
    }
  }
  for(auto c : protect_shape)
    CHECK(S.is_alive(c));
  for(auto c : protect_background)
    CHECK(S.is_alive(c));
  CHECK(closed);
  CHECK(isolated_ok);
  if(maximal)
    CHECK(no_simple_pair);
  CHECK(pairs_ok);
  CHECK(toposimp_test::z2_betti_numbers(K, in_skeleton) == shape_betti);
  auto expanded = [&](Cell c) { return shape(c) || !S.is_alive(std::size_t(c)); };
  bool expanded_closed = true;
  for(Cell c = 0; c < K.number_of_cells(); ++c)
    if(expanded(c))
      K.for_each_facet(c, [&](Cell f) { expanded_closed = expanded_closed && expanded(f); });
  CHECK(expanded_closed);
  CHECK(toposimp_test::z2_betti_numbers(K, expanded) == shape_betti);
}

// The generating set of a shape cell `b` isolated in `S`: it holds `b`, is
// closed under co-faces in the shape, and removing it from the shape has
// the effect of removing `b` from the skeleton.
template <class Complex, class Filtration, class Skeleton>
void check_shape_generating_set(const Complex& K, const Filtration& F, const Skeleton& S, std::size_t b,
                                TS::internal::Cell_marker& marker)
{
  using Cell = typename Complex::Cell;
  auto shape = [&](Cell c) { return F.is_negative(std::size_t(c)); };
  auto in_skeleton = [&](Cell c) { return shape(c) && S.is_alive(std::size_t(c)); };
  TS::internal::Cell_sets<std::uint32_t> sets;
  TS::internal::append_generating_set<Shape_side>(K, F, S, b, marker, sets);
  const std::set<Cell> G(sets.begin(0), sets.end(0));
  bool closed_up = true;
  for(Cell c : G)
    K.for_each_cofacet(c, [&](Cell g) { closed_up = closed_up && (!shape(g) || G.count(g)); });
  CHECK(closed_up);
  CHECK(G.count(Cell(b)) == 1);
  const auto without_G = toposimp_test::z2_betti_numbers(K, [&](Cell c) { return shape(c) && !G.count(c); });
  const auto skeleton_without_b =
    toposimp_test::z2_betti_numbers(K, [&](Cell c) { return in_skeleton(c) && c != Cell(b); });
  CHECK(without_G == skeleton_without_b);
}

// The collapse that the sweep must equal, by its definition: over and
// over, the highest-priority cell of the side that is alive, unprotected
// and without alive up-neighbours, and has a candidate (an alive,
// unprotected down-neighbour whose only alive up-neighbour it is), is
// removed with its highest-priority candidate. A quadratic scan, for small
// complexes. Writes each cell's partner (or `none`).
template <class Side, class Complex, class Filtration>
void greedy_collapse(const Complex& K, const Filtration& F, const std::set<std::uint32_t>& protect,
                     std::vector<std::size_t>& partner, std::size_t none)
{
  using Cell = typename Complex::Cell;
  const std::size_t n = F.size();
  std::vector<char> alive(n);
  for(std::size_t c = 0; c < n; ++c)
    alive[c] = Side::contains(F, c);
  auto alive_up = [&](std::size_t c) {
    std::size_t count = 0;
    Side::up(K, Cell(c), [&](Cell u) { count += alive[std::size_t(u)] ? 1 : 0; });
    return count;
  };
  for(;;) {
    std::size_t best_sigma = none, best_phi = none;
    for(std::size_t c = 0; c < n; ++c) {
      if(!alive[c] || protect.count(std::uint32_t(c)) || alive_up(c) != 0)
        continue;
      if(best_sigma != none && Side::priority(F, c) < Side::priority(F, best_sigma))
        continue;
      std::size_t phi = none;
      Side::down(K, Cell(c), [&](Cell d) {
        const std::size_t x = std::size_t(d);
        if(alive[x] && !protect.count(std::uint32_t(x)) && alive_up(x) == 1 &&
           (phi == none || Side::priority(F, x) > Side::priority(F, phi)))
          phi = x;
      });
      if(phi != none) {
        best_sigma = c;
        best_phi = phi;
      }
    }
    if(best_sigma == none)
      return;
    alive[best_sigma] = alive[best_phi] = 0;
    partner[best_sigma] = best_phi;
    partner[best_phi] = best_sigma;
  }
}

// A random lower-star filtration of K (small integer values, some halves)
// and `count` random protected cells on each side.
template <class Complex>
TS::Filtration<std::uint32_t> random_filtration(const Complex& K, std::mt19937_64& rng, int count,
                                               std::set<std::uint32_t>& protect_shape,
                                               std::set<std::uint32_t>& protect_background)
{
  std::uniform_int_distribution<int> q(-3, 3);
  std::vector<double> values(std::size_t(K.number_of_vertices()));
  for(double& v : values)
    v = q(rng) + 0.5 * (q(rng) > 2);
  auto F = TS::make_lower_star_filtration(K, values, 0.25);
  const std::size_t n = F.size(), split = F.number_of_negative_cells();
  if(split > 0)
    for(int i = 0; i < count; ++i)
      protect_shape.insert(F.cell(std::uniform_int_distribution<std::size_t>(0, split - 1)(rng)));
  if(split < n)
    for(int i = 0; i < count; ++i)
      protect_background.insert(F.cell(std::uniform_int_distribution<std::size_t>(split, n - 1)(rng)));
  return F;
}

template <class Complex>
void check_skeletons(const Complex& K, std::mt19937_64& rng)
{
  using Cell = typename Complex::Cell;
  // Protect a few random shape cells and a few random positive cells.
  std::set<std::uint32_t> protect_shape, protect_background;
  const auto F = random_filtration(K, rng, 3, protect_shape, protect_background);
  const std::size_t n = F.size();
  auto shape = [&](Cell c) { return F.is_negative(std::size_t(c)); };
  const auto shape_betti = toposimp_test::z2_betti_numbers(K, shape);

  // The skeleton of the complex (on small cubical grids a byte per cell,
  // partners as step codes), and 32-bit words with an array of partner
  // ids as a reference: the same collapse.
  TS::internal::Skeleton_for<Complex, std::uint32_t> S(F);
  S.template collapse<Shape_side>(K, F, protect_shape);
  S.template collapse<Background_side>(K, F, protect_background);
  TS::internal::Skeleton<std::uint32_t, std::uint32_t> R(F);
  R.template collapse<Shape_side>(K, F, protect_shape);
  R.template collapse<Background_side>(K, F, protect_background);
  bool same = R.number_of_removed_pairs() == S.number_of_removed_pairs();
  for(std::size_t c = 0; c < n; ++c)
    same = same && R.is_alive(c) == S.is_alive(c) && R.is_isolated(c) == S.is_isolated(c) && R.partner(c) == S.partner(c);
  CHECK(same);
  // Both equal the greedy collapse by definition (the sweep, the heap of
  // revived cells and the marks that spare most searches are shortcuts).
  {
    const std::size_t none = std::size_t(-1);
    std::vector<std::size_t> partner(n, none);
    greedy_collapse<Shape_side>(K, F, protect_shape, partner, none);
    greedy_collapse<Background_side>(K, F, protect_background, partner, none);
    bool same_greedy = true;
    for(std::size_t c = 0; c < n; ++c)
      same_greedy = same_greedy && S.is_alive(c) == (partner[c] == none) &&
                    (partner[c] == none ? S.partner(c) == S.no_partner : std::size_t(S.partner(c)) == partner[c]);
    CHECK(same_greedy);
  }
  // Both sides at once, on one thread and on two, with the counts set up by
  // the collapse, or first, or one side at a time (as Algorithm 1 does
  // beside the persistence) from nothing or after a collapse: the same
  // collapse, word for word.
  using Skeleton = TS::internal::Skeleton_for<Complex, std::uint32_t>;
  for(int variant = 0; variant < 8; ++variant) {
    const bool two = variant & 1;
    const int setup = variant >> 1;
    Skeleton B = setup == 2 ? Skeleton() : Skeleton(F);
    if(setup == 1)
      B.count_up_neighbours(K, F);
    if(setup >= 2) {
      if(setup == 3)
        B.collapse_both(K, F, protect_shape, protect_background, two);
      B.template prepare_side<Background_side>(K, F);
      B.reset_partners(F);
      B.template prepare_side<Shape_side>(K, F);
    }
    B.collapse_both(K, F, protect_shape, protect_background, two);
    bool same_both = B.number_of_removed_pairs() == S.number_of_removed_pairs() &&
                     B.number_of_alive_cells() == S.number_of_alive_cells();
    for(std::size_t c = 0; c < n; ++c)
      same_both = same_both && B.is_alive(c) == S.is_alive(c) && B.is_isolated(c) == S.is_isolated(c) &&
                  B.is_protected(c) == S.is_protected(c) && B.partner(c) == S.partner(c);
    CHECK(same_both);
  }

  check_collapse(K, F, S, protect_shape, protect_background, shape_betti, true);

  // Generating sets of isolated protected cells, on both sides.
  TS::internal::Cell_marker marker(n);
  for(auto b : protect_shape)
    if(S.is_isolated(b))
      check_shape_generating_set(K, F, S, b, marker);
  for(auto d : protect_background) {
    if(!S.is_isolated(d))
      continue;
    TS::internal::Cell_sets<std::uint32_t> sets;
    TS::internal::append_generating_set<Background_side>(K, F, S, d, marker, sets);
    const std::set<Cell> G(sets.begin(0), sets.end(0));
    bool closed_down = true;
    for(Cell c : G)
      K.for_each_facet(c, [&](Cell f) { closed_down = closed_down && (shape(f) || G.count(f)); });
    CHECK(closed_down);
    // Adding a fill to the shape gives a complex.
    bool complex_after = true;
    for(Cell c : G)
      K.for_each_facet(c, [&](Cell f) { complex_after = complex_after && (shape(f) || G.count(f)); });
    CHECK(complex_after);
  }
}

// Partial collapses (the sweep restricted to regions, in rounds): still
// collapses that keep the protected cells and the topology, with generating
// sets that act as in the full collapse; a region of every cell is the full
// collapse, word for word.
template <class Complex>
void check_partial_skeletons(const Complex& K, std::mt19937_64& rng)
{
  using Cell = typename Complex::Cell;
  using Skeleton = TS::internal::Skeleton_for<Complex, std::uint32_t>;
  std::set<std::uint32_t> protect_shape, protect_background;
  const auto F = random_filtration(K, rng, 2, protect_shape, protect_background);
  const std::size_t n = F.size();
  auto shape = [&](Cell c) { return F.is_negative(std::size_t(c)); };
  const auto shape_betti = toposimp_test::z2_betti_numbers(K, shape);

  // Every cell of its side: the full collapse.
  {
    std::vector<std::uint32_t> all_shape, all_background;
    for(std::size_t c = 0; c < n; ++c)
      (shape(Cell(c)) ? all_shape : all_background).push_back(std::uint32_t(c));
    Skeleton full(F), regions(F);
    full.collapse_both(K, F, protect_shape, protect_background, false);
    regions.count_up_neighbours(K, F);
    regions.collapse_both_in_regions(K, F, protect_shape, protect_background, all_shape, all_background, false);
    bool same = full.number_of_removed_pairs() == regions.number_of_removed_pairs();
    for(std::size_t c = 0; c < n; ++c)
      same = same && full.is_alive(c) == regions.is_alive(c) && full.partner(c) == regions.partner(c) &&
             full.is_isolated(c) == regions.is_isolated(c);
    CHECK(same);
  }

  // Two rounds of random regions on each side (the second round goes on
  // from the first), then the checks of a collapse.
  Skeleton S(F);
  std::bernoulli_distribution pick(0.35);
  for(int round = 0; round < 2; ++round) {
    std::vector<std::uint32_t> region_shape, region_background;
    for(std::size_t c = 0; c < n; ++c)
      if(pick(rng))
        (shape(Cell(c)) ? region_shape : region_background).push_back(std::uint32_t(c));
    S.collapse_both_in_regions(K, F, protect_shape, protect_background, region_shape, region_background, round == 1);
    // No swept cell is left collapsible (why a later round may skip the
    // cells swept before), checked by brute force on the shape side.
    bool none_collapsible = true;
    for(const std::uint32_t c : region_shape)
      none_collapsible = none_collapsible && !upper_cell_of_simple_pair(K, F, S, Cell(c));
    CHECK(none_collapsible);
  }
  check_collapse(K, F, S, protect_shape, protect_background, shape_betti, false);
  auto in_skeleton = [&](Cell c) { return shape(c) && S.is_alive(std::size_t(c)); };
  // Generating sets of the isolated skeleton cells: closed under co-faces,
  // and removing one acts as removing the cell from the skeleton.
  TS::internal::Cell_marker marker(n);
  for(Cell b = 0; b < K.number_of_cells(); ++b) {
    if(!in_skeleton(b) || !S.is_isolated(std::size_t(b)) || S.is_protected(std::size_t(b)))
      continue;
    check_shape_generating_set(K, F, S, std::size_t(b), marker);
    break; // one per trial: brute-force ranks are slow
  }
}

} // namespace

TEST_CASE("partial skeletons: collapses in regions, continued in rounds", "[simplification][skeleton]")
{
  std::mt19937_64 rng(23);
  for(int t = 0; t < 20; ++t) {
    INFO("trial " << t);
    check_partial_skeletons(TS::Cubical_complex<2>({7, 6}), rng);
    check_partial_skeletons(TS::Cubical_complex<3>({4, 4, 3}), rng);
  }
  for(int t = 0; t < 8; ++t) {
    INFO("simplicial trial " << t);
    check_partial_skeletons(toposimp_test::kuhn_triangulation<3>({4, 3, 3}), rng);
  }
}

TEST_CASE("skeletons keep the topology and the protected cells; generating sets", "[simplification][skeleton]")
{
  std::mt19937_64 rng(5);
  for(int t = 0; t < 25; ++t) {
    INFO("trial " << t);
    check_skeletons(TS::Cubical_complex<2>({7, 6}), rng);
    check_skeletons(TS::Cubical_complex<3>({4, 4, 3}), rng);
  }
  for(int t = 0; t < 10; ++t) {
    INFO("simplicial trial " << t);
    check_skeletons(toposimp_test::kuhn_triangulation<3>({4, 3, 3}), rng);
    check_skeletons(TS::Cubical_complex<1>({15}), rng);
    // A flat axis: two axes have the same stride, so a step code may name
    // either (both decode to the same cell).
    check_skeletons(TS::Cubical_complex<3>({1, 6, 5}), rng);
    check_skeletons(TS::Cubical_complex<3>({5, 1, 6}), rng);
    // 32-bit words with 8 step codes.
    check_skeletons(TS::Cubical_complex<4>({3, 3, 2, 3}), rng);
  }
}

#include "support/betti_oracles.h"

TEST_CASE("the component/Euler Betti oracle agrees with brute-force ranks", "[oracle]")
{
  std::mt19937_64 rng(17);
  auto run = [&](const auto& K) {
    using Cell = typename std::decay_t<decltype(K)>::Cell;
    std::uniform_int_distribution<int> q(-2, 2);
    std::vector<double> values(std::size_t(K.number_of_vertices()));
    for(double& v : values)
      v = q(rng);
    const auto F = TS::make_lower_star_filtration(K, values, 0.5);
    auto in = [&](Cell c) { return F.is_negative(std::size_t(c)); };
    auto brute = toposimp_test::z2_betti_numbers(K, in);
    REQUIRE(brute.back() == 0); // b_n of a proper subcomplex of a contractible complex
    brute.pop_back();
    CHECK(toposimp_test::betti_by_components_and_euler(K, in) == brute);
  };
  for(int t = 0; t < 30; ++t) {
    run(TS::Cubical_complex<1>({12}));
    run(TS::Cubical_complex<2>({8, 7}));
    run(TS::Cubical_complex<3>({5, 4, 4}));
    run(toposimp_test::kuhn_triangulation<3>({4, 4, 3}));
  }
}
