// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The simplicial models of CellComplex: the explicit Simplicial_complex and
// the adapters of CGAL's Triangulation_2, Triangulation_3 and dD
// Triangulation. Each passes the concept tests; its persistence equals
// PHAT's on the same boundary matrix; Algorithm 1 reaches random targets on
// it (checked by independent Betti oracles); bad input gives clear errors.

#include "support/Explicit_simplicial_complex.h"
#include "support/betti_oracles.h"
#include "support/concept_checks.h"
#include "support/dense_reduction.h"
#include "support/z2_homology.h"

#include <CGAL/Topological_simplification/complexes/Simplicial_complex.h>
#include <CGAL/Topological_simplification/complexes/Triangulation_2_complex.h>
#include <CGAL/Topological_simplification/complexes/Triangulation_3_complex.h>
#include <CGAL/Topological_simplification/complexes/Triangulation_dD_complex.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/persistence/Persistence.h>
#include <CGAL/Topological_simplification/simplification/simplify.h>

#include <CGAL/Delaunay_triangulation.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Epick_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <catch2/catch.hpp>

#include <array>
#include <chrono>
#include <random>
#include <set>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using Filtration32 = TS::Filtration<std::uint32_t>;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using DT2 = CGAL::Delaunay_triangulation_2<Epick>;
using DT3 = CGAL::Delaunay_triangulation_3<Epick>;
using Epick4 = CGAL::Epick_d<CGAL::Dimension_tag<4>>;
using DT4 = CGAL::Delaunay_triangulation<Epick4>;

namespace {

// Kuhn triangulation of a grid of n_0 x ... x n_{D-1} vertices, flat.
template <int D>
TS::Simplex_array kuhn_flat(const std::array<std::uint32_t, D>& n)
{
  std::array<std::uint32_t, D> stride;
  std::uint32_t total = 1;
  for(int i = 0; i < D; ++i) {
    stride[i] = total;
    total *= n[i];
  }
  TS::Simplex_array out;
  out.dimension = D;
  std::array<int, D> perm;
  std::array<std::uint32_t, D> x{};
  for(bool more = true; more;) {
    std::uint32_t base = 0;
    for(int i = 0; i < D; ++i)
      base += x[i] * stride[i];
    for(int i = 0; i < D; ++i)
      perm[i] = i;
    do {
      std::uint32_t v = base;
      out.vertices.push_back(v);
      for(int i = 0; i < D; ++i)
        out.vertices.push_back(v += stride[perm[i]]);
    } while(std::next_permutation(perm.begin(), perm.end()));
    more = false;
    for(int i = 0; i < D && !more; ++i) {
      if(++x[i] + 1 < n[i])
        more = true;
      else
        x[i] = 0;
    }
  }
  return out;
}

template <class Complex>
std::vector<std::size_t> shape_betti(const Complex& K, const Filtration32& F)
{
  using Cell = typename Complex::Cell;
  auto in = [&](Cell c) { return F.is_negative(std::size_t(c)); };
  // The components oracle assumes a pure complex (a ball); small or mixed
  // complexes get brute-force ranks.
  if(K.dimension() >= 1 && K.dimension() <= 3 && K.number_of_cells() > 400)
    return toposimp_test::betti_by_components_and_euler(K, in);
  auto b = toposimp_test::z2_betti_numbers(K, in);
  b.pop_back();
  return b;
}

std::vector<double> random_values(std::size_t n, std::mt19937_64& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(n);
  for(double& x : v)
    x = u(rng);
  return v;
}

// Persistence pairs (in positions) equal PHAT's, and the essential classes
// are the unpaired positions.
template <class Complex>
void check_persistence_against_phat(const Complex& K, const Filtration32& F)
{
  REQUIRE(F.is_valid(K));
  const auto per = TS::compute_persistence(K, F);
  std::set<std::pair<std::size_t, std::size_t>> ours;
  std::set<std::size_t> essential;
  for(const auto& p : per.pairs()) {
    if(p.is_essential())
      essential.insert(F.position(p.birth));
    else
      ours.emplace(F.position(p.birth), F.position(p.death));
  }
  const auto phat = toposimp_test::phat_pairs(K, F);
  REQUIRE(ours == phat);
  std::vector<bool> paired(F.size(), false);
  for(const auto& p : phat)
    paired[p.first] = paired[p.second] = true;
  std::set<std::size_t> unpaired;
  for(std::size_t i = 0; i < F.size(); ++i)
    if(!paired[i])
      unpaired.insert(i);
  CHECK(essential == unpaired);
  CHECK(essential.size() == 1); // contractible: one essential class, a component
}

// Algorithm 1 on random feasible targets; verified by the Betti oracles.
template <class Complex>
int simplify_random_target(const Complex& K, const Filtration32& F, std::mt19937_64& rng)
{
  const std::vector<std::size_t> before = shape_betti(K, F);
  std::vector<std::size_t> target(before.size());
  for(std::size_t k = 0; k < before.size(); ++k)
    target[k] = std::uniform_int_distribution<std::size_t>(0, before[k])(rng);
  if(target[0] == 0 && before[0] > 0 && std::uniform_int_distribution<int>(0, 3)(rng) > 0)
    target[0] = 1;
  if(target[0] == 0)
    std::fill(target.begin(), target.end(), 0);
  const auto r = TS::simplify(K, F, TS::Target::betti_numbers(target));
  const std::vector<std::size_t> after = shape_betti(K, r.filtration);
  INFO("before " << Catch::Detail::stringify(before) << " target " << Catch::Detail::stringify(target)
                 << " reason: " << r.reason);
  CHECK(r.filtration.is_valid(K));
  CHECK(r.maximal);
  CHECK(after == target);
  CHECK(r.betti == target);
  return before != target;
}

template <class Tr, class Gen>
Tr random_delaunay(std::size_t n, Gen&& make_point)
{
  Tr tr;
  for(std::size_t i = 0; i < n; ++i)
    tr.insert(make_point());
  return tr;
}

} // namespace

// ---------------------------------------------------------------------------
// Simplicial_complex

TEST_CASE("Simplicial_complex: one tetrahedron, ids by dimension then lexicographic", "[simplicial]")
{
  using SC = TS::Simplicial_complex<>;
  STATIC_REQUIRE(TS::is_cell_complex<SC>::value);
  STATIC_REQUIRE_FALSE(TS::is_embedded_cell_complex<SC>::value);
  const SC K(std::vector<std::array<int, 4>>{{3, 1, 0, 2}});
  CHECK(K.dimension() == 3);
  CHECK(K.number_of_cells() == 15);
  CHECK(K.number_of_vertices() == 4);
  for(int k = 0; k <= 3; ++k)
    CHECK(K.number_of_cells(k) == std::vector<std::uint64_t>{4, 6, 4, 1}[std::size_t(k)]);
  CHECK(K.offset(1) == 4);
  CHECK(K.offset(2) == 10);
  CHECK(K.offset(3) == 14);
  CHECK(K.offset(4) == 15);
  // Edges 01, 02, 03, 12, 13, 23 are cells 4..9.
  CHECK(K.find_simplex(std::vector<int>{1, 0}) == 4);
  CHECK(K.find_simplex(std::vector<int>{3, 2}) == 9);
  CHECK(K.find_simplex(std::vector<int>{1, 2, 3}) == 13);
  CHECK(K.find_simplex(std::vector<int>{0, 0}) == K.number_of_cells());
  CHECK(K.find_simplex(std::vector<int>{0, 7}) == K.number_of_cells());
  CHECK(K.input_simplex_cell(0) == 14);
  CHECK(K.euler_characteristic() == 1);
  // Facet i omits vertex i: facets of 013 (cell 11) are 13, 03, 01.
  REQUIRE(K.find_simplex(std::vector<int>{0, 1, 3}) == 11);
  std::vector<std::uint64_t> facets;
  K.for_each_facet(11, [&](std::uint64_t f) { facets.push_back(f); });
  CHECK(facets == std::vector<std::uint64_t>{8, 6, 4});
  std::vector<std::uint64_t> cofacets;
  K.for_each_cofacet(0, [&](std::uint64_t f) { cofacets.push_back(f); });
  CHECK(cofacets == std::vector<std::uint64_t>{4, 5, 6});
  toposimp_test::check_cell_complex_concept(K);
}

TEST_CASE("Simplicial_complex: the same cells as the test-only explicit model", "[simplicial]")
{
  // Both order cells by dimension, then lexicographically: ids must agree.
  const auto flat = kuhn_flat<3>({3, 4, 3});
  std::vector<toposimp_test::Explicit_simplicial_complex::Simplex> top;
  for(std::size_t j = 0; j < flat.vertices.size(); j += 4)
    top.push_back({flat.vertices.begin() + std::ptrdiff_t(j), flat.vertices.begin() + std::ptrdiff_t(j + 4)});
  const toposimp_test::Explicit_simplicial_complex E(top);
  const TS::Simplicial_complex<> K(flat);
  REQUIRE(K.number_of_cells() == E.number_of_cells());
  bool same = true;
  for(std::uint64_t c = 0; c < K.number_of_cells(); ++c) {
    std::vector<std::uint64_t> a, b;
    K.for_each_vertex(c, [&](std::uint64_t v) { a.push_back(v); });
    E.for_each_vertex(std::uint32_t(c), [&](std::uint32_t v) { b.push_back(v); });
    same = same && a == b && K.cell_dimension(c) == E.cell_dimension(std::uint32_t(c));
    std::multiset<std::uint64_t> fa, fb, ca, cb;
    K.for_each_facet(c, [&](std::uint64_t f) { fa.insert(f); });
    E.for_each_facet(std::uint32_t(c), [&](std::uint32_t f) { fb.insert(f); });
    K.for_each_cofacet(c, [&](std::uint64_t f) { ca.insert(f); });
    E.for_each_cofacet(std::uint32_t(c), [&](std::uint32_t f) { cb.insert(f); });
    same = same && fa == fb && ca == cb;
  }
  CHECK(same);
}

TEST_CASE("Simplicial_complex: concept tests on balls of dimension 1 to 4, and mixed input", "[simplicial]")
{
  using SC = TS::Simplicial_complex<>;
  toposimp_test::check_cell_complex_concept(SC(kuhn_flat<1>({9})));
  toposimp_test::check_cell_complex_concept(SC(kuhn_flat<2>({5, 6})));
  toposimp_test::check_cell_complex_concept(SC(kuhn_flat<3>({3, 3, 4})));
  toposimp_test::check_cell_complex_concept(SC(kuhn_flat<4>({2, 3, 2, 2})));
  toposimp_test::check_cell_complex_concept(SC(kuhn_flat<3>({8, 7, 6})), 0); // larger, no brute-force ranks
  toposimp_test::check_cell_complex_concept(SC(std::vector<std::vector<int>>{{0}}));
  // A triangle with a dangling edge and a dangling tetrahedron on its vertices, in any order.
  const SC M(std::vector<std::vector<int>>{{2, 3}, {0, 1, 2}, {4, 1, 5, 6}, {1, 2}, {0}});
  CHECK(M.dimension() == 3);
  CHECK(M.number_of_vertices() == 7);
  CHECK(M.euler_characteristic() == 1);
  CHECK(M.number_of_input_simplices() == 5);
  CHECK(M.cell_dimension(M.input_simplex_cell(0)) == 1);
  CHECK(M.input_simplex_cell(3) == M.find_simplex(std::vector<int>{2, 1}));
  CHECK(M.input_simplex_cell(4) == 0);
  toposimp_test::check_cell_complex_concept(M);
  // Flat arrays of several dimensions.
  const SC A(std::vector<TS::Simplex_array>{{2, {0, 1, 2, 1, 2, 3}}, {1, {3, 4}}});
  CHECK(A.number_of_cells() == 5 + 6 + 2);
  toposimp_test::check_cell_complex_concept(A);
}

TEST_CASE("Simplicial_complex: with points it is an EmbeddedCellComplex", "[simplicial]")
{
  using P = std::array<double, 2>;
  using SC = TS::Simplicial_complex<P>;
  STATIC_REQUIRE(TS::is_embedded_cell_complex<SC>::value);
  const SC K(std::vector<std::array<unsigned, 3>>{{0, 1, 2}, {1, 3, 2}}, {P{0, 0}, P{1, 0}, P{0, 1}, P{1, 1}});
  CHECK(K.point(3) == P{1, 1});
  CHECK(K.number_of_cells() == 4 + 5 + 2);
  toposimp_test::check_cell_complex_concept(K);
  // A vertex beyond the points is an error.
  CHECK_THROWS_WITH(SC(std::vector<std::array<unsigned, 3>>{{0, 1, 5}}, {P{0, 0}, P{1, 0}, P{0, 1}}),
                    Catch::Contains("vertex 5, out of range: there are 3 points"));
}

TEST_CASE("Simplicial_complex: a sphere is accepted but has Euler characteristic 2", "[simplicial]")
{
  const TS::Simplicial_complex<> S(std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}});
  CHECK(S.euler_characteristic() == 2);
  const auto b = toposimp_test::z2_betti_numbers(S, [](std::uint64_t) { return true; });
  CHECK(b == std::vector<std::size_t>{1, 0, 1});
}

TEST_CASE("Simplicial_complex: bad input gives a clear Invalid_input", "[simplicial][errors]")
{
  using SC = TS::Simplicial_complex<>;
  using V = std::vector<std::vector<int>>;
  CHECK_THROWS_AS(SC(V{}), TS::Invalid_input);
  CHECK_THROWS_WITH(SC(V{}), Catch::Contains("no simplex given"));
  CHECK_THROWS_WITH(SC(V{{0, 1}, {}}), Catch::Contains("simplex 1 has no vertex"));
  CHECK_THROWS_WITH(SC(V{{0, 1, 1}}), Catch::Contains("simplex 0 repeats vertex 1"));
  CHECK_THROWS_WITH(SC(V{{0, -1}}), Catch::Contains("negative vertex id"));
  CHECK_THROWS_WITH(SC(V{{0, 1}, {3, 4}}), Catch::Contains("vertex 2 is in no simplex"));
  V big(1);
  for(int i = 0; i < 18; ++i)
    big[0].push_back(i);
  CHECK_THROWS_WITH(SC(big), Catch::Contains("dimensions above 16 are not supported"));
  CHECK_THROWS_WITH(SC(TS::Simplex_array{2, {0, 1, 2, 3}}), Catch::Contains("not a multiple of 3"));
  CHECK_THROWS_WITH(SC(TS::Simplex_array{17, {}}), Catch::Contains("is not in [0, 16]"));
  CHECK_THROWS_WITH(SC(TS::Simplex_array{3, {}}), Catch::Contains("no simplex given"));
  // A 16-simplex is fine (2^17 - 1 faces).
  big[0].pop_back();
  const SC K(big);
  CHECK(K.dimension() == 16);
  CHECK(K.number_of_cells() == (1u << 17) - 1);
  CHECK(K.euler_characteristic() == 1);
}

TEST_CASE("Simplicial_complex: persistence equals PHAT and Algorithm 1 reaches random targets",
          "[simplicial][persistence][simplification]")
{
  std::mt19937_64 rng(61);
  int with_work = 0, cases = 0;
  for(int t = 0; t < 12; ++t) {
    const TS::Simplicial_complex<> K2(kuhn_flat<2>({7, 8}));
    const TS::Simplicial_complex<> K3(kuhn_flat<3>({4, 5, 4}));
    const auto F2 = TS::make_lower_star_filtration(K2, random_values(std::size_t(K2.number_of_vertices()), rng));
    const auto F3 = TS::make_lower_star_filtration(K3, random_values(std::size_t(K3.number_of_vertices()), rng));
    check_persistence_against_phat(K2, F2);
    check_persistence_against_phat(K3, F3);
    with_work += simplify_random_target(K2, F2, rng);
    with_work += simplify_random_target(K3, F3, rng);
    cases += 2;
  }
  // Mixed dimensions (dangling simplices): the same, on a small complex.
  const TS::Simplicial_complex<> M(std::vector<std::vector<int>>{{0, 1, 2, 3}, {3, 4}, {4, 5, 6}, {6, 7}, {2, 8}});
  for(int t = 0; t < 10; ++t) {
    const auto F = TS::make_lower_star_filtration(M, random_values(9, rng));
    check_persistence_against_phat(M, F);
    with_work += simplify_random_target(M, F, rng);
    ++cases;
  }
  CHECK(with_work > cases / 2);
}

// ---------------------------------------------------------------------------
// Triangulation adapters

TEST_CASE("Triangulation_3_complex: the finite part of a Delaunay triangulation is a ball",
          "[simplicial][triangulation]")
{
  using K3 = TS::Triangulation_3_complex<DT3>;
  STATIC_REQUIRE(TS::is_embedded_cell_complex<K3>::value);
  STATIC_REQUIRE(std::is_same<K3::Point, DT3::Point>::value);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for(std::size_t n : {4u, 5u, 12u, 30u, 200u}) {
    const DT3 tr = random_delaunay<DT3>(n, [&] { return DT3::Point(u(rng), u(rng), u(rng)); });
    REQUIRE(tr.dimension() == 3);
    const K3 K(tr);
    CHECK(K.dimension() == 3);
    CHECK(K.number_of_vertices() == tr.number_of_vertices());
    CHECK(K.number_of_cells(1) == tr.number_of_finite_edges());
    CHECK(K.number_of_cells(2) == tr.number_of_finite_facets());
    CHECK(K.number_of_cells(3) == tr.number_of_finite_cells());
    CHECK(K.euler_characteristic() == 1);
    // The infinite vertex is not a vertex of the complex.
    CHECK(K.vertex_id(tr.infinite_vertex()) == K.number_of_vertices());
    bool handles_ok = true;
    for(std::uint64_t v = 0; v < K.number_of_vertices(); ++v)
      handles_ok = handles_ok && K.vertex_id(K.vertex_handle(v)) == v && K.point(v) == K.vertex_handle(v)->point();
    for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
      handles_ok = handles_ok && K.cell_handle(K.cell_of(c)) == DT3::Cell_handle(c);
    CHECK(K.cell_of(tr.infinite_vertex()->cell()) == K.number_of_cells());
    CHECK(handles_ok);
    toposimp_test::check_cell_complex_concept(K);
  }
}

TEST_CASE("Triangulation_3_complex: degenerate point sets give a polygon, a segment, a point",
          "[simplicial][triangulation]")
{
  using K3 = TS::Triangulation_3_complex<DT3>;
  DT3 plane;
  for(double p : {0.0, 1.0, 2.5, 3.0})
    for(double q : {0.0, 0.7, 2.0})
      plane.insert(DT3::Point(p, q + 0.1 * p, 0.0));
  REQUIRE(plane.dimension() == 2);
  const K3 P(plane);
  CHECK(P.dimension() == 2);
  CHECK(P.number_of_vertices() == 12);
  toposimp_test::check_cell_complex_concept(P);
  DT3 line;
  for(double p : {0.0, 1.0, 2.5, 3.0})
    line.insert(DT3::Point(p, 2 * p, -p));
  const K3 L(line);
  CHECK(L.dimension() == 1);
  CHECK(L.number_of_cells() == 7);
  toposimp_test::check_cell_complex_concept(L);
  DT3 one;
  one.insert(DT3::Point(1, 2, 3));
  const K3 O(one);
  CHECK(O.dimension() == 0);
  CHECK(O.number_of_cells() == 1);
  CHECK(O.point(0) == DT3::Point(1, 2, 3));
  toposimp_test::check_cell_complex_concept(O);
  CHECK_THROWS_WITH(K3(DT3()), Catch::Contains("no finite vertex"));
}

TEST_CASE("Triangulation_2_complex: finite part of Delaunay triangulations, degenerate ones too",
          "[simplicial][triangulation]")
{
  using K2 = TS::Triangulation_2_complex<DT2>;
  STATIC_REQUIRE(TS::is_embedded_cell_complex<K2>::value);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0, 1);
  for(std::size_t n : {3u, 10u, 60u, 500u}) {
    const DT2 tr = random_delaunay<DT2>(n, [&] { return DT2::Point(u(rng), u(rng)); });
    const K2 K(tr);
    CHECK(K.dimension() == 2);
    CHECK(K.number_of_vertices() == tr.number_of_vertices());
    CHECK(K.number_of_cells(2) == tr.number_of_faces());
    CHECK(K.euler_characteristic() == 1);
    CHECK(K.vertex_id(tr.infinite_vertex()) == K.number_of_vertices());
    bool handles_ok = true;
    for(auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f)
      handles_ok = handles_ok && K.face_handle(K.cell_of(f)) == DT2::Face_handle(f);
    CHECK(handles_ok);
    CHECK(K.cell_of(tr.infinite_face()) == K.number_of_cells());
    toposimp_test::check_cell_complex_concept(K);
  }
  DT2 line;
  for(double p : {0.0, 1.0, 2.5, 3.0, 7.0})
    line.insert(DT2::Point(p, 2 * p));
  const K2 L(line);
  CHECK(L.dimension() == 1);
  CHECK(L.number_of_cells() == 9);
  toposimp_test::check_cell_complex_concept(L);
  DT2 one;
  one.insert(DT2::Point(1, 2));
  toposimp_test::check_cell_complex_concept(K2(one));
  CHECK_THROWS_AS(K2(DT2()), TS::Invalid_input);
}

TEST_CASE("Triangulation_dD_complex: the finite part of a 4D Delaunay triangulation is a ball",
          "[simplicial][triangulation]")
{
  using K4 = TS::Triangulation_dD_complex<DT4>;
  STATIC_REQUIRE(TS::is_embedded_cell_complex<K4>::value);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  for(std::size_t n : {5u, 7u, 9u, 40u}) {
    DT4 tr(4);
    for(std::size_t i = 0; i < n; ++i) {
      const std::array<double, 4> c{u(rng), u(rng), u(rng), u(rng)};
      tr.insert(DT4::Point(c.begin(), c.end()));
    }
    REQUIRE(tr.current_dimension() == 4);
    const K4 K(tr);
    CHECK(K.dimension() == 4);
    CHECK(K.number_of_vertices() == tr.number_of_vertices());
    CHECK(K.number_of_cells(4) == tr.number_of_finite_full_cells());
    CHECK(K.euler_characteristic() == 1);
    CHECK(K.vertex_id(tr.infinite_vertex()) == K.number_of_vertices());
    bool handles_ok = true;
    for(auto c = tr.finite_full_cells_begin(); c != tr.finite_full_cells_end(); ++c) {
      const DT4::Full_cell_const_handle h(c.base());
      handles_ok = handles_ok && K.full_cell_handle(K.cell_of(h)) == h;
    }
    CHECK(handles_ok);
    toposimp_test::check_cell_complex_concept(K);
  }
  // Points in a 2-plane of R^4: a 2-ball.
  DT4 flat(4);
  for(int i = 0; i < 6; ++i) {
    const std::array<double, 4> c{u(rng), u(rng), 0.0, 0.0};
    flat.insert(DT4::Point(c.begin(), c.end()));
  }
  const K4 F(flat);
  CHECK(F.dimension() == 2);
  toposimp_test::check_cell_complex_concept(F);
  CHECK_THROWS_WITH(K4(DT4(4)), Catch::Contains("no finite vertex"));
}

TEST_CASE("Triangulation adapters: persistence equals PHAT, Algorithm 1 reaches random targets",
          "[simplicial][triangulation][persistence][simplification]")
{
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  int with_work = 0, cases = 0;
  for(int t = 0; t < 10; ++t) {
    const DT2 tr2 = random_delaunay<DT2>(120, [&] { return DT2::Point(u(rng), u(rng)); });
    const TS::Triangulation_2_complex<DT2> K2(tr2);
    const auto F2 = TS::make_lower_star_filtration(K2, random_values(std::size_t(K2.number_of_vertices()), rng));
    check_persistence_against_phat(K2, F2);
    with_work += simplify_random_target(K2, F2, rng);

    const DT3 tr3 = random_delaunay<DT3>(80, [&] { return DT3::Point(u(rng), u(rng), u(rng)); });
    const TS::Triangulation_3_complex<DT3> K3(tr3);
    const auto F3 = TS::make_lower_star_filtration(K3, random_values(std::size_t(K3.number_of_vertices()), rng));
    check_persistence_against_phat(K3, F3);
    with_work += simplify_random_target(K3, F3, rng);

    DT4 tr4(4);
    for(int i = 0; i < 14; ++i) {
      const std::array<double, 4> c{u(rng), u(rng), u(rng), u(rng)};
      tr4.insert(DT4::Point(c.begin(), c.end()));
    }
    const TS::Triangulation_dD_complex<DT4> K4(tr4);
    const auto F4 = TS::make_lower_star_filtration(K4, random_values(std::size_t(K4.number_of_vertices()), rng));
    check_persistence_against_phat(K4, F4);
    with_work += simplify_random_target(K4, F4, rng);
    cases += 3;
  }
  CHECK(with_work > cases / 3);
}

// Hidden (run by name): builds a Simplicial_complex from about a million
// tetrahedra and reports the time; the benchmark, not this test, is the
// place for performance claims.
TEST_CASE("Simplicial_complex: a million tetrahedra", "[.][simplicial_large]")
{
  const TS::Simplex_array tets = kuhn_flat<3>({57, 57, 57}); // 56^3 cubes x 6
  const auto t0 = std::chrono::steady_clock::now();
  const TS::Simplicial_complex<> K(tets);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WARN("Simplicial_complex from " << K.number_of_cells(3) << " tetrahedra: " << K.number_of_cells() << " cells in "
                                  << s << " s, " << K.memory_bytes() / 1e6 << " MB");
  CHECK(K.number_of_cells(3) == 6u * 56 * 56 * 56);
  CHECK(K.euler_characteristic() == 1);
}
