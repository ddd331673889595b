// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// simplify()'s protected_cells(): a hole kept by protecting it (the ring is
// cut instead), a component kept by protecting it (the others are joined to
// it), pairs blocked when both ways are protected, and random fields with
// random protected sets. The Betti numbers come from the independent
// components-and-Euler oracle; protected cells are checked cell by cell.

#include "support/betti_oracles.h"

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/shapes/simplify_volume.h>
#include <CGAL/Topological_simplification/simplification/simplify.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using Filtration32 = TS::Filtration<std::uint32_t>;

namespace {

template <class Complex>
std::vector<std::size_t> shape_betti(const Complex& K, const Filtration32& F)
{
  return toposimp_test::betti_by_components_and_euler(
    K, [&](typename Complex::Cell c) { return F.is_negative(std::size_t(c)); });
}

// Every facet of a shape cell is in the shape (the shape is a closed subcomplex).
template <class Complex>
bool shape_is_closed(const Complex& K, const Filtration32& F)
{
  bool closed = true;
  for(typename Complex::Cell c = 0; c < K.number_of_cells(); ++c)
    if(F.is_negative(std::size_t(c)))
      K.for_each_facet(c, [&](typename Complex::Cell f) { closed = closed && F.is_negative(std::size_t(f)); });
  return closed;
}

// No protected cell changed side, and none is listed as cut or filled.
template <class Protected>
void check_protected_cells_kept(const Filtration32& before, const TS::Simplification_result<std::uint32_t>& r,
                                const Protected& is_protected)
{
  std::size_t changed = 0, listed = 0;
  for(std::size_t c = 0; c < before.size(); ++c)
    if(is_protected(std::uint64_t(c)) && before.is_negative(c) != r.filtration.is_negative(c))
      ++changed;
  for(const auto& c : r.cut_cells)
    listed += is_protected(std::uint64_t(c.cell)) ? 1 : 0;
  for(const auto& c : r.filled_cells)
    listed += is_protected(std::uint64_t(c.cell)) ? 1 : 0;
  CHECK(changed == 0);
  CHECK(listed == 0);
}

// A square ring (value -1) of vertices 1..5 in x and y around a hole of
// 3 x 3 vertices (value `hole`), one side weaker (`weak`, so the ring has
// a cheap cut); in 3D the ring is a solid torus over the vertex layers 1
// to 3 of z. Everything else is +1. The grid has `nx` vertices in x.
template <int D>
std::vector<double> ring_field(const TS::Cubical_complex<D>& K, double weak, double hole)
{
  const auto& n = K.vertex_counts();
  std::vector<double> v(std::size_t(K.number_of_vertices()), 1.0);
  for(std::uint32_t z = 0; z < (D == 3 ? n[D - 1] : 1u); ++z) {
    if(D == 3 && (z < 1 || z > 3))
      continue;
    for(std::uint32_t y = 1; y <= 5; ++y)
      for(std::uint32_t x = 1; x <= 5; ++x) {
        typename TS::Cubical_complex<D>::Coordinates p{};
        p[0] = x;
        p[1] = y;
        if(D == 3)
          p[D - 1] = z;
        const bool ring = x == 1 || x == 5 || y == 1 || y == 5;
        v[std::size_t(K.vertex(p))] = !ring ? hole : x == 1 && y == 3 ? weak : -1.0;
      }
  }
  return v;
}

// Cells whose Khalimsky x and y lie in [lo, hi] (every z).
template <int D>
auto column(const TS::Cubical_complex<D>& K, std::uint32_t lo, std::uint32_t hi)
{
  return [&K, lo, hi](std::uint64_t c) {
    const auto x = K.coordinates(typename TS::Cubical_complex<D>::Cell(c));
    return x[0] >= lo && x[0] <= hi && x[1] >= lo && x[1] <= hi;
  };
}

// One component and nothing else.
template <int D>
TS::Target keep_one_component()
{
  std::vector<std::size_t> b(D, std::size_t(0));
  b[0] = 1;
  return TS::Target::betti_numbers(b);
}

template <int D>
void keep_this_hole(const TS::Cubical_complex<D>& K)
{
  const auto F = TS::make_lower_star_filtration(K, ring_field(K, -0.5, 0.05));
  std::vector<std::size_t> ring_betti(D, std::size_t(0));
  ring_betti[0] = ring_betti[1] = 1;
  REQUIRE(shape_betti(K, F) == ring_betti);
  // Without protection the shallow hole is filled (0.05 < 0.5).
  const auto free = TS::simplify(K, F, keep_one_component<D>());
  REQUIRE(free.maximal);
  REQUIRE(free.cut_cells.empty());
  REQUIRE_FALSE(free.filled_cells.empty());
  // The cells strictly inside the ring (Khalimsky 3..9), over every z: every
  // disk that the ring bounds meets them, so no fill is left; the ring is cut.
  const auto hole = column(K, 3, 9);
  const auto r = TS::simplify(K, F, keep_one_component<D>(), CGAL::parameters::protected_cells(hole));
  CHECK(r.maximal);
  CHECK(r.reason.empty());
  CHECK(r.blocked_pairs.empty());
  std::vector<std::size_t> disk_betti(D, std::size_t(0));
  disk_betti[0] = 1;
  CHECK(shape_betti(K, r.filtration) == disk_betti);
  CHECK(r.betti == disk_betti);
  CHECK(r.filled_cells.empty());
  CHECK_FALSE(r.cut_cells.empty());
  CHECK(r.filtration.is_valid(K));
  check_protected_cells_kept(F, r, hole);
}

} // namespace

TEST_CASE("protected cells: keep this hole, the ring is cut instead", "[protected]")
{
  SECTION("2D annulus") { keep_this_hole(TS::Cubical_complex<2>({7, 7})); }
  SECTION("3D solid torus") { keep_this_hole(TS::Cubical_complex<3>({7, 7, 5})); }
}

TEST_CASE("protected cells: never delete this part, the others are joined to it or removed", "[protected]")
{
  // Vertices in a row of 13: a large component {0..3} (-1), small ones at
  // 6 (-0.3), 10 (-0.2) and 12 (-0.25); the gap 4-5 at 0.5, the others at
  // 1: every cut is cheaper than a fill, and 6 dies joining {0..3}.
  const TS::Cubical_complex<1> K1({13});
  const std::vector<double> v{-1, -1, -1, -1, 0.5, 0.5, -0.3, 1, 1, 1, -0.2, 1, -0.25};
  const auto F = TS::make_lower_star_filtration(K1, v);
  REQUIRE(shape_betti(K1, F) == std::vector<std::size_t>{4});
  const auto free = TS::simplify(K1, F, TS::Target::betti_numbers({1}));
  REQUIRE(free.maximal);
  REQUIRE(free.filled_cells.empty()); // every small component is cut
  const auto six = K1.vertex_cell(6);
  auto part = [&](std::uint64_t c) { return c == six; };
  const auto r = TS::simplify(K1, F, TS::Target::betti_numbers({1}), CGAL::parameters::protected_cells(part));
  CHECK(r.maximal);
  CHECK(shape_betti(K1, r.filtration) == std::vector<std::size_t>{1});
  CHECK(r.filtration.is_negative(six));
  check_protected_cells_kept(F, r, part);
  // The protected part is joined to the large component through 4 and 5.
  for(std::uint64_t x = 0; x <= 6; ++x)
    CHECK(r.filtration.is_negative(K1.vertex_cell(x)));

  SECTION("2D: a protected blob among specks, target (1,0)")
  {
    // A 3 x 3 blob (-1), a protected 2 x 2 blob (-0.4) and two specks (-0.2, -0.3).
    const TS::Cubical_complex<2> K({12, 8});
    std::vector<double> w(std::size_t(K.number_of_vertices()), 1.0);
    auto at = [&](std::uint32_t x, std::uint32_t y) -> double& { return w[std::size_t(K.vertex({x, y}))]; };
    for(std::uint32_t y = 1; y <= 3; ++y)
      for(std::uint32_t x = 1; x <= 3; ++x)
        at(x, y) = -1;
    for(std::uint32_t y = 5; y <= 6; ++y)
      for(std::uint32_t x = 7; x <= 8; ++x)
        at(x, y) = -0.4;
    at(10, 1) = -0.2;
    at(5, 6) = -0.3;
    const auto G = TS::make_lower_star_filtration(K, w);
    REQUIRE(shape_betti(K, G) == std::vector<std::size_t>{4, 0});
    // The protected part: every cell of the 2 x 2 blob (Khalimsky 14..16, 10..12).
    auto blob = [&](std::uint64_t c) {
      const auto x = K.coordinates(c);
      return x[0] >= 14 && x[0] <= 16 && x[1] >= 10 && x[1] <= 12;
    };
    const auto s = TS::simplify(K, G, TS::Target::betti_numbers({1, 0}), CGAL::parameters::protected_cells(blob));
    CHECK(s.maximal);
    CHECK(shape_betti(K, s.filtration) == std::vector<std::size_t>{1, 0});
    CHECK(shape_is_closed(K, s.filtration));
    check_protected_cells_kept(G, s, blob);
    for(std::uint32_t y = 10; y <= 12; ++y)
      for(std::uint32_t x = 14; x <= 16; ++x)
        CHECK(s.filtration.is_negative(K.cell({x, y})));
  }
}

TEST_CASE("protected cells: a pair with both ways protected is blocked, listed, and the run ends", "[protected]")
{
  const TS::Cubical_complex<2> K({10, 7});
  auto values = ring_field(K, -0.5, 0.05);
  values[std::size_t(K.vertex({8, 3}))] = -0.3; // a speck beside the ring, free to go
  const auto F = TS::make_lower_star_filtration(K, values);
  REQUIRE(shape_betti(K, F) == std::vector<std::size_t>{2, 1});
  // The ring and its hole (Khalimsky 2..10): no cut and no fill of the 1-cycle.
  const auto everything = column(K, 2, 10);
  const auto r = TS::simplify(K, F, TS::Target::betti_numbers({1, 0}), CGAL::parameters::protected_cells(everything));
  CHECK_FALSE(r.maximal);
  CHECK(r.reason == "1 pair(s) blocked by protected cells");
  CHECK_THAT(r.summary(), Catch::Contains("not maximal: 1 pair(s) blocked by protected cells"));
  REQUIRE(r.blocked_pairs.size() == 1);
  const auto& b = r.blocked_pairs[0];
  CHECK(b.dimension == 1);
  CHECK(b.cut_blocked);
  CHECK(b.fill_blocked);
  CHECK(K.cell_dimension(b.birth) == 1);
  CHECK(K.cell_dimension(b.death) == 2);
  CHECK(b.birth_time == F.time(b.birth));
  CHECK(b.death_time == F.time(b.death));
  CHECK(b.birth_time < 0);
  CHECK(b.death_time == Approx(0.05));
  // The speck went, the hole stayed: b1 as in the input.
  CHECK(shape_betti(K, r.filtration) == std::vector<std::size_t>{1, 1});
  CHECK(r.betti == std::vector<std::size_t>{1, 1});
  CHECK_FALSE(r.filtration.is_negative(K.vertex_cell(K.vertex({8, 3}))));
  CHECK(r.iterations.size() <= 3);
  check_protected_cells_kept(F, r, everything);

  SECTION("only the cut protected: the fill is not blocked and is taken")
  {
    const auto ring = [&](std::uint64_t c) { return everything(c) && F.is_negative(std::size_t(c)); };
    const auto s = TS::simplify(K, F, TS::Target::betti_numbers({1, 0}),
                                CGAL::parameters::geometric_measure(TS::Prefer_cut_measure()).protected_cells(ring));
    CHECK(s.maximal);
    CHECK(s.blocked_pairs.empty());
    CHECK(shape_betti(K, s.filtration) == std::vector<std::size_t>{1, 0});
    check_protected_cells_kept(F, s, ring);
  }
  SECTION("an essential class whose only way out (its cut) is protected")
  {
    const TS::Cubical_complex<1> K1({5});
    const auto G = TS::make_lower_star_filtration(K1, std::vector<double>{1, -1, -1, 1, 1});
    auto all = [](std::uint64_t) { return true; };
    const auto e = TS::simplify(K1, G, TS::Target::betti_numbers({0}), CGAL::parameters::protected_cells(all));
    CHECK_FALSE(e.maximal);
    REQUIRE(e.blocked_pairs.size() == 1);
    CHECK(e.blocked_pairs[0].cut_blocked);
    CHECK_FALSE(e.blocked_pairs[0].fill_blocked);
    CHECK(e.blocked_pairs[0].death == std::numeric_limits<std::uint32_t>::max());
    CHECK(shape_betti(K1, e.filtration) == std::vector<std::size_t>{1});
  }
}

TEST_CASE("protected cells: the shape pipeline passes them and reports blocked pairs", "[protected]")
{
  // A solid torus sampled on a grid: protecting every cell blocks its handle.
  TS::Scalar_volume v;
  v.size = {{14, 14, 8}};
  for(std::uint64_t z = 0; z < 8; ++z)
    for(std::uint64_t y = 0; y < 14; ++y)
      for(std::uint64_t x = 0; x < 14; ++x) {
        const double dx = double(x) - 6.5, dy = double(y) - 6.5, dz = double(z) - 3.5;
        const double rho = std::sqrt(dx * dx + dy * dy) - 4.0;
        v.values.push_back(std::sqrt(rho * rho + dz * dz) - 2.0);
      }
  TS::Shape_simplification_options o;
  o.target = TS::Target::betti_numbers({1, 0, 0});
  o.contour = false;
  const auto free = TS::simplify_volume(v, TS::Level_set{}, o);
  REQUIRE(free.input_betti == std::vector<std::size_t>{1, 1, 0});
  REQUIRE(free.maximal);
  REQUIRE(free.blocked_pairs.empty());
  o.protected_cells = [](std::uint64_t) { return true; };
  const auto r = TS::simplify_volume(v, TS::Level_set{}, o);
  CHECK_FALSE(r.maximal);
  CHECK(r.betti == std::vector<std::size_t>{1, 1, 0});
  CHECK(r.cut_cells + r.filled_cells == 0);
  REQUIRE(r.blocked_pairs.size() == 1);
  CHECK(r.blocked_pairs[0].dimension == 1);
  CHECK(r.reason == "1 pair(s) blocked by protected cells");
}

namespace {

// Random fields and protected sets: protected cells never change, the
// output is a closed complex with the Betti numbers it reports, and the
// target is met unless pairs are blocked, when exactly they are kept.
template <int D>
void random_protection(const typename TS::Cubical_complex<D>::Coordinates& n, std::size_t cases, unsigned seed)
{
  const TS::Cubical_complex<D> K(n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1, 1);
  std::size_t blocked_runs = 0, met_runs = 0;
  for(std::size_t k = 0; k < cases; ++k) {
    std::vector<double> v(std::size_t(K.number_of_vertices()));
    for(double& x : v)
      x = value(rng) + 0.3 * std::sin(0.9 * double(&x - v.data()));
    const auto F = TS::make_lower_star_filtration(K, v);
    const double density = std::array<double, 4>{{0.0, 0.02, 0.1, 0.4}}[k % 4];
    std::vector<char> bits(std::size_t(K.number_of_cells()));
    std::bernoulli_distribution coin(density);
    for(char& b : bits)
      b = coin(rng) ? 1 : 0;
    auto is_protected = [&bits](std::uint64_t c) { return bits[std::size_t(c)] != 0; };
    std::vector<std::size_t> target(D, std::size_t(0));
    target[0] = 1;
    const auto partial = k % 3 == 0 ? TS::Partial_skeletons::always : TS::Partial_skeletons::automatic;
    const auto r = TS::simplify(K, F, TS::Target::betti_numbers(target),
                                CGAL::parameters::protected_cells(is_protected).partial_skeletons(partial));
    INFO("case " << k << ", density " << density);
    REQUIRE(r.filtration.is_valid(K));
    CHECK(shape_is_closed(K, r.filtration));
    check_protected_cells_kept(F, r, is_protected);
    const auto b = shape_betti(K, r.filtration);
    CHECK(b == r.betti);
    std::vector<std::size_t> kept = r.target_betti;
    for(const auto& p : r.blocked_pairs)
      ++kept[std::size_t(p.dimension)];
    CHECK(b == kept);
    if(r.blocked_pairs.empty()) {
      CHECK(r.maximal);
      CHECK(b == r.target_betti);
      ++met_runs;
    } else {
      CHECK_FALSE(r.maximal);
      CHECK_THAT(r.reason, Catch::StartsWith(std::to_string(r.blocked_pairs.size()) + " pair(s) blocked"));
      ++blocked_runs;
    }
    if(density == 0.0) { // an empty protected set changes nothing
      const auto plain = TS::simplify(K, F, TS::Target::betti_numbers(target),
                                      CGAL::parameters::partial_skeletons(partial));
      std::size_t moved = 0;
      for(std::size_t c = 0; c < F.size(); ++c)
        moved += plain.filtration.position(c) != r.filtration.position(c) ? 1 : 0;
      CHECK(moved == 0);
      CHECK(plain.cut_cells.size() == r.cut_cells.size());
      CHECK(plain.filled_cells.size() == r.filled_cells.size());
      CHECK(plain.iterations.size() == r.iterations.size());
    }
  }
  CHECK(blocked_runs > 0); // both outcomes are exercised
  CHECK(met_runs > 0);
}

} // namespace

TEST_CASE("protected cells: random 2D fields and protected sets", "[protected][batch]")
{
  random_protection<2>({{9, 8}}, 48, 27);
}

TEST_CASE("protected cells: random 3D fields and protected sets", "[protected][batch]")
{
  random_protection<3>({{6, 5, 5}}, 32, 2027);
}
