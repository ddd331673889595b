// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The simplified shape as voxels: voxel_betti_numbers() against the cell
// complex oracle of support/betti_oracles.h (components and Euler
// characteristic of the cells), in both conventions; and simplify_volume()
// with `voxels`, whose written voxels are counted again by that oracle.

#include <CGAL/Topological_simplification/shapes/simplify_label_map.h>
#include <CGAL/Topological_simplification/shapes/simplify_volume.h>
#include <CGAL/Topological_simplification/shapes/voxel_topology.h>

#include "benchmark_support.h" // smooth_random_field()
#include "support/betti_oracles.h"
#include "support/z2_homology.h"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace TS = CGAL::Topological_simplification;

namespace {

using Size = std::array<std::uint64_t, 3>;

// The oracle: the voxels' complex on a grid padded by a layer of
// background. With 6-connectivity the voxels are the vertices of the grid
// and a cell is in when all its vertices are; with 26 the voxels are the
// cubes of the grid of their corners and a cell is in when one of the
// cubes around it is.
std::vector<std::size_t> oracle_betti(const std::vector<std::uint8_t>& in, const Size& n, int connectivity)
{
  auto voxel = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    if(i < 0 || j < 0 || k < 0 || i >= std::int64_t(n[0]) || j >= std::int64_t(n[1]) || k >= std::int64_t(n[2]))
      return false;
    return in[std::size_t(i + std::int64_t(n[0]) * (j + std::int64_t(n[1]) * k))] != 0;
  };
  const std::uint64_t extra = connectivity == 6 ? 2 : 3; // padding, and the corners' one more
  const TS::Cubical_complex<3> K(TS::Cubical_complex<3>::Coordinates{{n[0] + extra, n[1] + extra, n[2] + extra}});
  return toposimp_test::betti_by_components_and_euler(K, [&](std::uint64_t c) {
    const auto x = K.coordinates(c);
    if(connectivity == 6) {
      bool all = true;
      K.for_each_vertex(c, [&](std::uint64_t v) {
        const auto p = K.vertex_coordinates(v);
        all = all && voxel(std::int64_t(p[0]) - 1, std::int64_t(p[1]) - 1, std::int64_t(p[2]) - 1);
      });
      return all;
    }
    // Cube (a, b, c) of the corner grid spans Khalimsky 2a..2a+2; it is the
    // voxel (a-1, b-1, c-1). The cubes around x: for an even coordinate
    // both sides, for an odd one the cube it lies in.
    for(int dz = -1; dz <= 1; dz += 2)
      for(int dy = -1; dy <= 1; dy += 2)
        for(int dx = -1; dx <= 1; dx += 2) {
          const int d[3] = {dx, dy, dz};
          std::int64_t q[3];
          for(int a = 0; a < 3; ++a)
            q[a] = (std::int64_t(x[std::size_t(a)]) + ((x[std::size_t(a)] & 1) ? 0 : d[a])) / 2;
          if(voxel(q[0] - 1, q[1] - 1, q[2] - 1))
            return true;
        }
    return false;
  });
}

std::vector<std::uint8_t> random_mask(const Size& n, double p, std::mt19937& rng)
{
  std::bernoulli_distribution b(p);
  std::vector<std::uint8_t> m(std::size_t(n[0] * n[1] * n[2]));
  for(auto& x : m)
    x = b(rng) ? 1 : 0;
  return m;
}

std::vector<std::size_t> as_vector(const std::array<std::size_t, 3>& b) { return {b[0], b[1], b[2]}; }
Size first_three(const std::array<std::uint64_t, 4>& n) { return {{n[0], n[1], n[2]}}; }

} // namespace

TEST_CASE("voxel_betti_numbers equals the cell complex oracle, 6- and 26-connectivity", "[voxels]")
{
  std::mt19937 rng(2027);
  for(int round = 0; round < 120; ++round) {
    const Size n{{std::uint64_t(1 + rng() % 6), std::uint64_t(1 + rng() % 6), std::uint64_t(1 + rng() % 5)}};
    const double p = 0.2 + 0.6 * double(rng() % 100) / 100.0;
    const auto m = random_mask(n, p, rng);
    for(int connectivity : {6, 26}) {
      INFO("round " << round << ", " << n[0] << "x" << n[1] << "x" << n[2] << ", connectivity " << connectivity);
      CHECK(as_vector(TS::voxel_betti_numbers(m, n, connectivity)) == oracle_betti(m, n, connectivity));
    }
  }
}

TEST_CASE("voxel_betti_numbers of known shapes and bad input", "[voxels]")
{
  // A 3x3x3 block with its centre removed: one void (6), or with a ring of
  // four voxels in a plane: a handle under 6 but not 26 when diagonal.
  const Size n{{3, 3, 3}};
  std::vector<std::uint8_t> shell(27, 1);
  shell[13] = 0;
  CHECK(as_vector(TS::voxel_betti_numbers(shell, n, 6)) == std::vector<std::size_t>{1, 0, 1});
  CHECK(as_vector(TS::voxel_betti_numbers(shell, n, 26)) == std::vector<std::size_t>{1, 0, 1});
  std::vector<std::uint8_t> diamond(27, 0);
  for(int v : {1, 3, 5, 7}) // the four edge-midpoints of the bottom slice
    diamond[std::size_t(v)] = 1;
  CHECK(as_vector(TS::voxel_betti_numbers(diamond, n, 6)) == std::vector<std::size_t>{4, 0, 0});
  CHECK(as_vector(TS::voxel_betti_numbers(diamond, n, 26)) == std::vector<std::size_t>{1, 1, 0});
  CHECK_THROWS_AS(TS::voxel_betti_numbers(shell, n, 18), TS::Invalid_input);
  CHECK_THROWS_AS(TS::voxel_betti_numbers(shell, Size{{3, 3, 2}}, 6), TS::Invalid_input);
}

namespace {

// A noisy solid torus as a field (negative inside), n^3 voxels.
TS::Scalar_volume noisy_torus(std::uint64_t n, std::uint32_t seed, double noise)
{
  TS::Scalar_volume v;
  v.size = {{n, n, n}};
  v.values.resize(std::size_t(n * n * n));
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, noise);
  const double c = 0.5 * double(n - 1), R = 0.3 * double(n), r = 0.12 * double(n);
  std::size_t i = 0;
  for(std::uint64_t z = 0; z < n; ++z)
    for(std::uint64_t y = 0; y < n; ++y)
      for(std::uint64_t x = 0; x < n; ++x, ++i) {
        const double dx = double(x) - c, dy = double(y) - c, dz = double(z) - c;
        const double q = std::sqrt(dx * dx + dy * dy) - R;
        v.values[i] = std::sqrt(q * q + dz * dz) - r + g(rng);
      }
  return v;
}

// A sum of 24 random plane waves of wavelength `wave` voxels: many handles
// whose necks are one voxel thick, side by side with other parts.
TS::Scalar_volume plane_waves(std::uint64_t n, double wave, std::uint32_t seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> phase(0.0, 2 * CGAL_PI);
  std::vector<std::array<double, 4>> waves(24);
  for(auto& k : waves) {
    const double x = g(rng), y = g(rng), z = g(rng);
    const double s = 2 * CGAL_PI / wave / std::sqrt(x * x + y * y + z * z);
    k = {{x * s, y * s, z * s, phase(rng)}};
  }
  TS::Scalar_volume v;
  v.size = {{n, n, n}};
  v.values.resize(std::size_t(n * n * n));
  std::size_t i = 0;
  for(std::uint64_t z = 0; z < n; ++z)
    for(std::uint64_t y = 0; y < n; ++y)
      for(std::uint64_t x = 0; x < n; ++x, ++i)
        for(const auto& k : waves)
          v.values[i] += std::sin(k[0] * double(x) + k[1] * double(y) + k[2] * double(z) + k[3]);
  return v;
}

// What simplify_volume() gives as voxels is counted again by the oracle,
// and its changes are exactly the differences to the input mask.
TS::Simplified_voxels check_voxels(const TS::Scalar_volume& v, const TS::Level_set& ls, const TS::Target& target)
{
  TS::Shape_simplification_options opt;
  opt.target = target;
  opt.voxels = true;
  opt.contour = false;
  const TS::Volume_simplification_result r = TS::simplify_volume(v, ls, opt);
  REQUIRE(r.maximal);
  const TS::Simplified_voxels& w = r.voxels;
  INFO(w.attempts.back());
  REQUIRE(w.grid != TS::Simplified_voxels::Grid::none);
  CHECK(w.matches);
  CHECK(w.betti == r.betti);
  const bool cubes = ls.connectivity == TS::Connectivity::twenty_six && w.grid == TS::Simplified_voxels::Grid::input;
  CHECK(oracle_betti(w.inside, first_three(w.size), cubes ? 26 : 6) == r.betti);
  if(w.grid == TS::Simplified_voxels::Grid::input) {
    std::size_t cut = 0, filled = 0;
    for(std::size_t i = 0; i < w.inside.size(); ++i) {
      const bool before = ls.inside == TS::Inside::below ? v.values[i] < ls.iso : v.values[i] > ls.iso;
      const int expected = before == (w.inside[i] != 0) ? 0 : (before ? 1 : 2);
      REQUIRE(int(w.changes[i]) == expected);
      cut += expected == 1;
      filled += expected == 2;
    }
    CHECK(cut == w.voxels_cut);
    CHECK(filled == w.voxels_filled);
  }
  return w;
}

} // namespace

TEST_CASE("simplify_volume gives voxels with the achieved Betti numbers", "[voxels]")
{
  for(std::uint32_t seed = 1; seed <= 6; ++seed) {
    INFO("seed " << seed);
    const TS::Scalar_volume v = noisy_torus(24, seed, 0.9);
    check_voxels(v, TS::Level_set{}, TS::Target::betti_numbers({1, 1, 0}));
    check_voxels(v, TS::Level_set{}, TS::Target::betti_numbers({1, 0, 0}));
  }
  // Random fields to (1, 0, 0), both sides inside.
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  for(int round = 0; round < 8; ++round) {
    TS::Scalar_volume v;
    v.size = {{10, 9, 8}};
    v.values.resize(720);
    for(double& x : v.values)
      x = g(rng);
    check_voxels(v, TS::Level_set{0.3, round % 2 ? TS::Inside::above : TS::Inside::below}, TS::Target::betti_numbers({1, 0, 0}));
  }
}

TEST_CASE("simplify_volume gives voxels with 26-connectivity (voxels as closed cubes)", "[voxels][connectivity]")
{
  // The cells a fill adds without a cube (a square between voxels) become
  // a voxel; cut cubes take their lone faces with them.
  const TS::Level_set cubes{0, TS::Inside::below, TS::Connectivity::twenty_six};
  std::size_t input_grid = 0, runs = 0;
  for(std::uint32_t seed = 1; seed <= 6; ++seed) {
    INFO("seed " << seed);
    const TS::Scalar_volume v = noisy_torus(24, seed, 0.9);
    for(const auto& target : {TS::Target::betti_numbers({1, 1, 0}), TS::Target::betti_numbers({1, 0, 0})}) {
      input_grid += check_voxels(v, cubes, target).grid == TS::Simplified_voxels::Grid::input;
      ++runs;
    }
  }
  for(std::uint32_t seed = 1; seed <= 4; ++seed) {
    INFO("waves, seed " << seed);
    for(const TS::Inside side : {TS::Inside::below, TS::Inside::above}) {
      const TS::Level_set ls{0, side, TS::Connectivity::twenty_six};
      input_grid += check_voxels(plane_waves(24, 6, seed), ls, TS::Target::betti_numbers({1, 0, 0})).grid ==
                    TS::Simplified_voxels::Grid::input;
      ++runs;
    }
  }
  CHECK(input_grid == runs);
}

TEST_CASE("simplify_volume writes cell-thin cuts between one-voxel parts on the input grid", "[voxels]")
{
  // Where a cut separates two one-voxel curves or sheets that touch, one of
  // them is rerouted through added voxels (voxels_detoured) so that the other
  // can lose a voxel without breaking.
  std::size_t rerouted = 0;
  for(std::uint32_t seed = 3; seed <= 5; ++seed) {
    INFO("seed " << seed);
    const TS::Simplified_voxels w =
      check_voxels(plane_waves(32, 5, seed), TS::Level_set{}, TS::Target::betti_numbers({1, 0, 0}));
    CHECK(w.grid == TS::Simplified_voxels::Grid::input);
    rerouted += w.voxels_detoured;
  }
  CHECK(rerouted > 0);
  // Where no reroute is found, the voxels that would have to go are taken
  // out and kept out, and the rest simplified again: still the input grid.
  for(std::uint32_t seed : {1u, 7u}) {
    INFO("seed " << seed);
    const TS::Simplified_voxels w =
      check_voxels(plane_waves(32, 5, seed), TS::Level_set{}, TS::Target::betti_numbers({1, 0, 0}));
    CHECK(w.grid == TS::Simplified_voxels::Grid::input);
    CHECK(w.attempts.size() >= 2); // the settling failed once
  }
}

TEST_CASE("simplify_volume repairs stuck voxels in boxes around them, in both conventions", "[voxels]")
{
  // Waves of 3.5 voxels pack one-voxel filaments side by side: the settling
  // leaves voxels stuck, and the repair simplifies small boxes around them
  // (framed or not) instead of the whole grid. The whole grid is counted
  // again by the oracle.
  const std::pair<TS::Connectivity, std::uint32_t> cases[] = {{TS::Connectivity::six, 1}, {TS::Connectivity::six, 2},
                                                              {TS::Connectivity::six, 3}, {TS::Connectivity::twenty_six, 3},
                                                              {TS::Connectivity::twenty_six, 4}};
  for(const auto& c : cases) {
    INFO("connectivity " << int(c.first) << ", seed " << c.second);
    const TS::Simplified_voxels w = check_voxels(plane_waves(40, 3.5, c.second), TS::Level_set{0, TS::Inside::below, c.first},
                                                 TS::Target::betti_numbers({1, 0, 0}));
    CHECK(w.grid == TS::Simplified_voxels::Grid::input);
    REQUIRE(w.attempts.size() == 2);
    CHECK(w.attempts[0] == "input grid: an extra cell could not be settled by simple voxels");
    CHECK(w.attempts[1].rfind("again in ", 0) == 0);
    CHECK(w.attempts[1].find("boxes around the stuck voxels") != std::string::npos);
    CHECK(w.attempts[1].find("no match") == std::string::npos);
  }
}

TEST_CASE("simplify_volume routes a blocked box repair, and repairs on the whole grid where a box misses",
          "[voxels][heavy]")
{
  // Smooth noise of scale 3 at 96^3 (seed 4): in one box the cheapest join
  // of the piece a stuck voxel cut off is that voxel, so the box is
  // repaired on a field routed around it. Of scale 5 (seed 2): a box grows
  // and misses, and the whole grid is repaired. The oracle counts both.
  const auto field = [](double scale, std::uint64_t seed) {
    TS::Scalar_volume v;
    v.size = {{96, 96, 96}};
    const std::vector<float> f = toposimp_bench::smooth_random_field(96, scale, seed);
    v.values.assign(f.begin(), f.end());
    return v;
  };
  const TS::Level_set six{0, TS::Inside::below, TS::Connectivity::six};
  const TS::Simplified_voxels routed = check_voxels(field(3, 4), six, TS::Target::betti_numbers({1, 0, 0}));
  CHECK(routed.grid == TS::Simplified_voxels::Grid::input);
  REQUIRE(routed.attempts.size() == 2);
  CHECK(routed.attempts[1].find("boxes around the stuck voxels (0 grown, 1 routed;") != std::string::npos);
  CHECK(routed.attempts[1].find("no match") == std::string::npos);
  const TS::Simplified_voxels whole = check_voxels(field(5, 2), six, TS::Target::betti_numbers({1, 0, 0}));
  CHECK(whole.grid == TS::Simplified_voxels::Grid::input);
  REQUIRE(whole.attempts.size() == 3);
  CHECK(whole.attempts[1].find("grew to") != std::string::npos);
  CHECK(whole.attempts[2].rfind("again on the unsettled voxels: ", 0) == 0);
  CHECK(whole.attempts[2].find("kept the doubled grid") == std::string::npos);
}

TEST_CASE("simplify_label_map: each label to its target, no label takes another's voxels", "[voxels][labels]")
{
  // Three noisy blobs side by side, touching: labels 1, 2, 3.
  const std::uint64_t n = 30;
  TS::Scalar_volume map;
  map.size = {{n, n, n}};
  map.values.assign(std::size_t(n * n * n), 0.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::size_t i = 0;
  for(std::uint64_t z = 0; z < n; ++z)
    for(std::uint64_t y = 0; y < n; ++y)
      for(std::uint64_t x = 0; x < n; ++x, ++i)
        for(int l = 0; l < 3; ++l) {
          const double cx = 7.0 + 8.0 * l, d = std::sqrt((x - cx) * (x - cx) + (y - 15.0) * (y - 15.0) +
                                                          (z - 15.0) * (z - 15.0));
          if(map.values[i] == 0 && d - 5.0 + 1.0 * u(rng) < 0)
            map.values[i] = l + 1;
        }
  auto mask_of = [&](const TS::Scalar_volume& m, int l) {
    std::vector<std::uint8_t> out(m.values.size());
    for(std::size_t v = 0; v < out.size(); ++v)
      out[v] = m.values[v] == l ? 1 : 0;
    return out;
  };
  for(const int connectivity : {6, 26}) {
    INFO(connectivity << "-connectivity");
    TS::Label_map_simplification_options opt;
    opt.connectivity = connectivity == 26 ? TS::Connectivity::twenty_six : TS::Connectivity::six;
    for(int l = 1; l <= 3; ++l)
      opt.labels.emplace_back(l, TS::Target::betti_numbers({1, 0, 0}));
    const TS::Label_map_simplification_result r = TS::simplify_label_map(map, opt);
    REQUIRE(r.per_label.size() == 3);
    bool some_work = false;
    for(int l = 1; l <= 3; ++l) {
      INFO("label " << l);
      const auto before = oracle_betti(mask_of(map, l), map.size, connectivity);
      some_work = some_work || before != std::vector<std::size_t>{1, 0, 0};
      const auto& res = r.per_label[std::size_t(l - 1)].result;
      std::string attempts;
      for(const auto& a : res.voxels.attempts)
        attempts += a + " / ";
      INFO(res.reason << "; " << attempts);
      CHECK(r.per_label[std::size_t(l - 1)].written);
      CHECK(oracle_betti(mask_of(r.labels, l), map.size, connectivity) == std::vector<std::size_t>{1, 0, 0});
    }
    CHECK(some_work);
    CHECK(r.success());
    for(std::size_t v = 0; v < map.values.size(); ++v)
      if(map.values[v] != r.labels.values[v])
        REQUIRE((map.values[v] == 0 || r.labels.values[v] == 0));
  }
  TS::Label_map_simplification_options absent_label;
  absent_label.labels = {{7, TS::Target()}};
  CHECK_THROWS_AS(TS::simplify_label_map(map, absent_label), TS::Invalid_input);
}

TEST_CASE("simplify_volume with protected voxels keeps them", "[voxels][protected]")
{
  const TS::Scalar_volume v = noisy_torus(24, 3, 0.3);
  TS::Shape_simplification_options opt;
  opt.target = TS::Target::betti_numbers({1, 0, 0});
  opt.voxels = true;
  opt.contour = false;
  // The column through the hole: the handle must be cut, not filled.
  opt.protected_voxels.assign(v.values.size(), 0);
  std::size_t i = 0;
  for(std::uint64_t z = 0; z < 24; ++z)
    for(std::uint64_t y = 0; y < 24; ++y)
      for(std::uint64_t x = 0; x < 24; ++x, ++i)
        opt.protected_voxels[i] = (x >= 10 && x < 14 && y >= 10 && y < 14) ? 1 : 0;
  const auto r = TS::simplify_volume(v, TS::Level_set{}, opt);
  INFO(r.reason);
  REQUIRE(r.maximal);
  REQUIRE(r.voxels.matches);
  CHECK(oracle_betti(r.voxels.inside, first_three(r.voxels.size), 6) == std::vector<std::size_t>{1, 0, 0});
  for(std::size_t k = 0; k < v.values.size(); ++k)
    if(opt.protected_voxels[k])
      REQUIRE(r.voxels.changes[k] == 0);
  opt.protected_voxels.assign(3, 1);
  CHECK_THROWS_AS(TS::simplify_volume(v, TS::Level_set{}, opt), TS::Invalid_input);
}

namespace {

// The 4D oracle: the Z/2 homology of the voxels' complex (a cell is in when
// all its vertices are, or when a cube on it is), by dense elimination
// (support/z2_homology.h), on the grid of the voxels (6) or of their
// corners (26); beyond the border is background.
std::vector<std::size_t> oracle_betti_4d(const std::vector<std::uint8_t>& in, const std::array<std::uint64_t, 4>& n,
                                         bool cubes)
{
  using K4 = TS::Cubical_complex<4>;
  const std::uint64_t extra = cubes ? 1 : 0;
  const K4 K(K4::Coordinates{{n[0] + extra, n[1] + extra, n[2] + extra, n[3] + extra}});
  const auto voxel = [&](const std::array<std::int64_t, 4>& q) {
    std::uint64_t v = 0;
    for(int a = 3; a >= 0; --a) {
      if(q[std::size_t(a)] < 0 || q[std::size_t(a)] >= std::int64_t(n[std::size_t(a)]))
        return false;
      v = v * n[std::size_t(a)] + std::uint64_t(q[std::size_t(a)]);
    }
    return in[std::size_t(v)] != 0;
  };
  std::vector<std::size_t> b = toposimp_test::z2_betti_numbers(K, [&](std::uint64_t c) {
    const auto x = K.coordinates(c);
    bool all = true, some = false;
    // The vertices of c (6) or the cubes on it (26): per axis, both
    // neighbours where the coordinate has the other parity.
    for(unsigned corner = 0; corner < 16; ++corner) {
      std::array<std::int64_t, 4> q;
      bool distinct = true;
      for(std::size_t a = 0; a < 4; ++a) {
        const bool own = (x[a] & 1) == extra; // c lies on the voxels' parity along a
        const int side = (corner >> a) & 1;
        if(own && side)
          distinct = false;
        const std::int64_t w = std::int64_t(x[a]) + (own ? 0 : side ? 1 : -1);
        q[a] = cubes ? (w - 1) / 2 : w / 2;
      }
      if(!distinct)
        continue;
      const bool v = voxel(q);
      all = all && v;
      some = some || v;
    }
    return cubes ? some : all;
  });
  b.resize(4);
  return b;
}

} // namespace

TEST_CASE("simplify_volume on 4D volumes: voxels with b0..b3 of the result, by brute-force homology",
          "[voxels][4d]")
{
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::array<std::uint64_t, 4> n{{4, 4, 3, 3}};
  int on_input_grid = 0, runs = 0;
  for(int round = 0; round < 6; ++round) {
    std::vector<double> values(std::size_t(n[0] * n[1] * n[2] * n[3]));
    for(double& x : values)
      x = u(rng) + (round % 2 ? 0.3 : -0.3);
    const TS::Volume_view v = TS::Volume_view::of(values.data(), n, 4);
    for(const auto connectivity : {TS::Connectivity::six, TS::Connectivity::twenty_six}) {
      const bool cubes = connectivity == TS::Connectivity::twenty_six;
      INFO("round " << round << ", connectivity " << (cubes ? 26 : 6));
      std::vector<std::uint8_t> input(values.size());
      for(std::size_t k = 0; k < values.size(); ++k)
        input[k] = values[k] < 0 ? 1 : 0;
      const std::vector<std::size_t> before = oracle_betti_4d(input, n, cubes);
      TS::Shape_simplification_options opt;
      opt.voxels = true;
      opt.target = TS::Target::betti_numbers({1, 0, 0, 0});
      const TS::Level_set level_set{0, TS::Inside::below, connectivity};
      const TS::Volume_simplification_result r = TS::simplify_volume<4>(v, level_set, opt);
      if(round == 0) // a 4D view is not for the 3D pipeline, which says where it goes
        CHECK_THROWS_WITH(TS::simplify_volume(v, level_set, opt), Catch::Contains("simplify_volume<4>()"));
      CHECK(r.input_betti == before);
      REQUIRE(r.maximal);
      CHECK(r.betti == std::vector<std::size_t>{before[0] > 0 ? 1u : 0u, 0, 0, 0});
      CHECK_FALSE(r.contoured);
      const TS::Simplified_voxels& w = r.voxels;
      INFO(w.attempts.back());
      REQUIRE(w.dimension == 4);
      CHECK(w.matches);
      CHECK(w.betti == r.betti);
      ++runs;
      if(w.grid != TS::Simplified_voxels::Grid::input)
        continue; // the doubled grid is too large for the dense oracle
      ++on_input_grid;
      CHECK(w.size == n);
      CHECK(oracle_betti_4d(w.inside, n, cubes) == r.betti);
      std::size_t cut = 0, filled = 0;
      for(std::size_t k = 0; k < input.size(); ++k) {
        CHECK(int(w.changes[k]) == (w.inside[k] == input[k] ? 0 : w.inside[k] ? 2 : 1));
        cut += input[k] && !w.inside[k];
        filled += !input[k] && w.inside[k];
      }
      CHECK(cut == w.voxels_cut);
      CHECK(filled == w.voxels_filled);
    }
  }
  CHECK(on_input_grid >= runs - 2); // the input grid is the rule
}

TEST_CASE("simplify_volume on 4D volumes: stuck voxels repaired in a box, counted by brute-force homology",
          "[voxels][4d]")
{
  // Random 4x4x3x3 grids (the seeds where the 6-connected settling leaves a
  // voxel stuck): the repair runs the 4D pipeline again in a box.
  const std::array<std::uint64_t, 4> n{{4, 4, 3, 3}};
  for(const std::uint32_t seed : {17u, 21u, 23u}) {
    INFO("seed " << seed);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<double> values(std::size_t(n[0] * n[1] * n[2] * n[3]));
    for(double& x : values)
      x = u(rng) + 0.3;
    TS::Shape_simplification_options opt;
    opt.voxels = true;
    opt.target = TS::Target::betti_numbers({1, 0, 0, 0});
    const TS::Volume_simplification_result r =
      TS::simplify_volume<4>(TS::Volume_view::of(values.data(), n, 4), TS::Level_set{0, TS::Inside::below}, opt);
    REQUIRE(r.maximal);
    CHECK(r.betti == std::vector<std::size_t>{1, 0, 0, 0});
    const TS::Simplified_voxels& w = r.voxels;
    INFO(w.attempts.back());
    REQUIRE(w.grid == TS::Simplified_voxels::Grid::input);
    REQUIRE(w.attempts.size() == 2);
    CHECK(w.attempts[1].find("boxes around the stuck voxels") != std::string::npos);
    CHECK(oracle_betti_4d(w.inside, n, false) == r.betti);
    std::vector<std::uint8_t> input(values.size());
    for(std::size_t k = 0; k < values.size(); ++k)
      input[k] = values[k] < 0 ? 1 : 0;
    CHECK(oracle_betti_4d(input, n, false) == r.input_betti);
  }
}
