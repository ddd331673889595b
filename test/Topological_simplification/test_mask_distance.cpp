// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// signed_distance_to_mask() and the mask filtrations of the shapes layer.
// Oracles: a brute-force transform here (every voxel against every voxel of
// the other side, on a grid padded with a shell of outside), the mask itself
// voxel for voxel, and the pipeline's Betti numbers of the mask. The point of
// it: a noisy 0/1 torus mask is repaired with far fewer changed cells on its
// distance field than on its two values (the 96^3 numbers and the timing of
// the transform: benchmark/.../mask_distance_benchmark.cpp).

#include <CGAL/Topological_simplification/filtration/signed_distance.h>
#include <CGAL/Topological_simplification/shapes/mask_filtration.h>
#include <CGAL/Topological_simplification/shapes/simplify_volume.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using Catch::Matchers::Contains;

namespace {

// The oracle: on the grid padded by one voxel per side, whose shell is
// outside, the least squared distance from each voxel to a voxel of the
// other side, by trying them all; then the documented convention.
template <std::size_t D>
std::vector<double> brute_force_signed_distance(const std::vector<std::uint8_t>& inside,
                                                const std::array<std::size_t, D>& size,
                                                const std::array<double, D>& spacing)
{
  std::array<std::size_t, D> padded;
  std::size_t n_padded = 1;
  for(std::size_t a = 0; a < D; ++a) {
    padded[a] = size[a] + 2;
    n_padded *= padded[a];
  }
  auto coordinates = [&](std::size_t p) { // padded index to coordinates in the original grid (shell: -1, n)
    std::array<long, D> c;
    for(std::size_t a = 0; a < D; ++a) {
      c[a] = long(p % padded[a]) - 1;
      p /= padded[a];
    }
    return c;
  };
  auto original = [&](const std::array<long, D>& c, std::size_t& index) {
    index = 0;
    std::size_t stride = 1;
    for(std::size_t a = 0; a < D; ++a) {
      if(c[a] < 0 || c[a] >= long(size[a]))
        return false;
      index += std::size_t(c[a]) * stride;
      stride *= size[a];
    }
    return true;
  };
  double h = spacing[0], diagonal = 0;
  for(std::size_t a = 0; a < D; ++a) {
    h = std::min(h, spacing[a]);
    diagonal += (double(size[a]) * spacing[a]) * (double(size[a]) * spacing[a]);
  }
  diagonal = std::sqrt(diagonal);
  std::vector<double> f(inside.size());
  for(std::size_t p = 0; p < n_padded; ++p) {
    const auto c = coordinates(p);
    std::size_t v;
    if(!original(c, v))
      continue;
    const bool in = inside[v] != 0;
    double best = std::numeric_limits<double>::infinity();
    for(std::size_t q = 0; q < n_padded; ++q) {
      const auto e = coordinates(q);
      std::size_t w;
      const bool q_in = original(e, w) && inside[w] != 0;
      if(q_in == in)
        continue;
      double d2 = 0;
      for(std::size_t a = 0; a < D; ++a) {
        const double d = double(c[a] - e[a]) * spacing[a];
        d2 += d * d;
      }
      best = std::min(best, d2);
    }
    if(best == std::numeric_limits<double>::infinity())
      f[v] = diagonal;
    else
      f[v] = in ? -(std::sqrt(best) - h / 2) : std::sqrt(best) - h / 2;
  }
  return f;
}

template <std::size_t D>
void compare_with_brute_force(std::mt19937& rng, std::size_t max_size, int cases)
{
  std::uniform_int_distribution<std::size_t> side(1, max_size);
  std::uniform_real_distribution<double> u(0, 1);
  for(int c = 0; c < cases; ++c) {
    std::array<std::size_t, D> size;
    std::array<double, D> spacing;
    std::size_t n = 1;
    for(std::size_t a = 0; a < D; ++a) {
      size[a] = side(rng);
      spacing[a] = c % 3 == 0 ? 1.0 : 0.3 + 2.2 * u(rng); // isotropic, then anisotropic
      n *= size[a];
    }
    // Densities: empty, full, then sparse to dense.
    const double density = c == 0 ? 0.0 : c == 1 ? 1.0 : std::vector<double>{0.05, 0.3, 0.5, 0.8, 0.97}[c % 5];
    std::vector<std::uint8_t> inside(n);
    for(auto& x : inside)
      x = u(rng) < density ? 1 : 0;
    const auto expected = brute_force_signed_distance<D>(inside, size, spacing);
    const auto one = TS::signed_distance_to_mask<D>(inside, size, spacing, 1);
    const auto two = TS::signed_distance_to_mask<D>(inside, size, spacing, 2);
    INFO("D = " << D << ", case " << c << ", " << n << " voxels, density " << density);
    REQUIRE(one.size() == n);
    CHECK(one == two);
    std::size_t wrong = 0;
    for(std::size_t v = 0; v < n; ++v) {
      if(!std::isfinite(one[v]) || std::abs(one[v] - expected[v]) > 1e-12 * std::abs(expected[v]))
        ++wrong;
      if((one[v] < 0) != (inside[v] != 0))
        ++wrong;
    }
    CHECK(wrong == 0);
  }
}

TS::Scalar_volume volume_of(const std::vector<std::uint8_t>& mask, const std::array<std::uint64_t, 3>& size,
                            const std::array<double, 3>& spacing)
{
  TS::Scalar_volume v;
  v.size = size;
  v.spacing = spacing;
  v.origin = {{-1.5, 2, 0.25}};
  v.source_type = "uint8";
  v.values.assign(mask.begin(), mask.end());
  return v;
}

// A solid torus around the z axis through the centre of an n^3 grid (radii
// in voxels), with specks: voxels flipped at random, with a fixed seed, both
// inside (cavities) and outside (components).
std::vector<std::uint8_t> noisy_torus_mask(std::uint64_t n, double R, double r, double speck, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<std::uint8_t> mask(std::size_t(n * n * n));
  const double c = double(n - 1) / 2;
  for(std::uint64_t k = 0; k < n; ++k)
    for(std::uint64_t j = 0; j < n; ++j)
      for(std::uint64_t i = 0; i < n; ++i) {
        const double q = std::hypot(double(i) - c, double(j) - c) - R;
        const bool in = std::hypot(q, double(k) - c) < r;
        mask[std::size_t(i + n * (j + n * k))] = (u(rng) < speck) != in ? 1 : 0;
      }
  return mask;
}

std::size_t changed(const TS::Shape_simplification_result& r) { return r.cut_cells + r.filled_cells; }

} // namespace

TEST_CASE("signed_distance_to_mask equals a brute-force transform in 1 to 4 dimensions", "[mask_distance]")
{
  std::mt19937 rng(27);
  compare_with_brute_force<1>(rng, 40, 40);
  compare_with_brute_force<2>(rng, 12, 40);
  compare_with_brute_force<3>(rng, 7, 30);
  compare_with_brute_force<4>(rng, 5, 20);
}

TEST_CASE("signed_distance_to_mask: known values", "[mask_distance]")
{
  // One inside voxel in 1D: neighbours at 1 and 2 spacings, the voxel itself
  // at half a spacing from its neighbours (border not nearer).
  const std::vector<bool> line{false, false, true, false, false, false};
  const auto f = TS::signed_distance_to_mask<1>(line, {{6}}, {{0.5}});
  CHECK(f == std::vector<double>{0.75, 0.25, -0.25, 0.25, 0.75, 1.25});
  // Everything inside: the border is outside, so the middle of 5 voxels is 3 spacings deep.
  const std::vector<int> full(5, 1);
  CHECK(TS::signed_distance_to_mask<1>(full, {{5}}, {{2.0}}) == std::vector<double>{-1, -3, -5, -3, -1});
  // Nothing inside: the diagonal of the box everywhere.
  const std::vector<int> empty(4, 0);
  CHECK(TS::signed_distance_to_mask<2>(empty, {{2, 2}}, {{1.5, 2.0}}) == std::vector<double>(4, 5.0));
  // Anisotropic 2D: a voxel's outside neighbour across the larger spacing.
  const std::vector<int> row{1, 1, 1, 0, 0, 0}; // 3 x 2: the first row inside
  const auto g = TS::signed_distance_to_mask<2>(row, {{3, 2}}, {{1.0, 3.0}});
  CHECK(g == std::vector<double>{-0.5, -1.5, -0.5, 2.5, 2.5, 2.5});
}

TEST_CASE("mask_distance_field: the sign is the mask, the pipeline sees the same shape", "[mask_distance]")
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for(int c = 0; c < 6; ++c) {
    const std::array<std::uint64_t, 3> size{{9 + std::uint64_t(c), 11, 8 + std::uint64_t(c % 2)}};
    const std::array<double, 3> spacing{{1.0, c % 2 ? 0.6 : 1.0, c % 3 ? 2.5 : 1.0}};
    // Blobs of random radius, so the shape has components, tunnels, cavities.
    std::vector<std::uint8_t> mask(std::size_t(size[0] * size[1] * size[2]), 0);
    for(int b = 0; b < 14; ++b) {
      const double x = u(rng) * double(size[0]), y = u(rng) * double(size[1]), z = u(rng) * double(size[2]);
      const double r = 1 + 2.5 * u(rng);
      for(std::uint64_t k = 0; k < size[2]; ++k)
        for(std::uint64_t j = 0; j < size[1]; ++j)
          for(std::uint64_t i = 0; i < size[0]; ++i)
            if(std::hypot(double(i) - x, double(j) - y, double(k) - z) < r)
              mask[std::size_t(i + size[0] * (j + size[1] * k))] ^= 1;
    }
    const TS::Scalar_volume v = volume_of(mask, size, spacing);
    const TS::Scalar_volume d = TS::mask_distance_field(v, TS::Level_set{0.5, TS::Inside::above});
    CHECK(d.size == v.size);
    CHECK(d.spacing == v.spacing);
    CHECK(d.origin == v.origin);
    CHECK(d.direction == v.direction);
    CHECK(d.dimension == 3);
    REQUIRE(d.values.size() == mask.size());
    std::size_t wrong = 0;
    for(std::size_t i = 0; i < mask.size(); ++i)
      wrong += (d.values[i] < 0) != (mask[i] != 0) ? 1 : 0;
    CHECK(wrong == 0);
    // The same selection as the complement's distance, with the sides swapped.
    const TS::Scalar_volume e = TS::mask_distance_field(v, TS::Level_set{0.5, TS::Inside::below});
    for(std::size_t i = 0; i < mask.size(); ++i)
      wrong += (e.values[i] < 0) != (mask[i] == 0) ? 1 : 0;
    CHECK(wrong == 0);
    TS::Shape_simplification_options o;
    o.simplify = false;
    o.contour = false;
    const auto on_mask = TS::simplify_volume(v, TS::Level_set{0.5, TS::Inside::above}, o);
    const auto on_distance = TS::simplify_volume(d, TS::Level_set{0, TS::Inside::below}, o);
    INFO("case " << c);
    CHECK(on_mask.input_betti == on_distance.input_betti);
    CHECK(on_mask.cells == on_distance.cells);
  }
}

TEST_CASE("label_distance_field: one label of a label map, 2D and 3D", "[mask_distance]")
{
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> label(-2, 3);
  TS::Scalar_volume v;
  v.size = {{7, 6, 5}};
  v.spacing = {{0.5, 1, 1.5}};
  v.values.resize(std::size_t(v.number_of_voxels()));
  for(double& x : v.values)
    x = label(rng);
  TS::Scalar_volume flat = v; // 2D: the first slice
  flat.dimension = 2;
  flat.size[2] = 1;
  flat.values.resize(std::size_t(flat.number_of_voxels()));
  for(const TS::Scalar_volume* w : {&v, &flat}) {
    const std::vector<long long> labels = TS::labels_present(*w);
    const std::set<long long> oracle(w->values.begin(), w->values.end());
    CHECK(labels == std::vector<long long>(oracle.begin(), oracle.end()));
    for(long long l : labels) {
      const TS::Scalar_volume d = TS::label_distance_field(*w, l);
      CHECK(d.dimension == w->dimension);
      std::vector<std::uint8_t> mask(w->values.size());
      for(std::size_t i = 0; i < mask.size(); ++i)
        mask[i] = w->values[i] == double(l) ? 1 : 0;
      std::vector<double> expected;
      if(w->dimension == 2)
        expected = brute_force_signed_distance<2>(mask, {{7, 6}}, {{0.5, 1}});
      else
        expected = brute_force_signed_distance<3>(mask, {{7, 6, 5}}, {{0.5, 1, 1.5}});
      std::size_t wrong = 0;
      for(std::size_t i = 0; i < mask.size(); ++i)
        wrong += std::abs(d.values[i] - expected[i]) > 1e-12 * std::abs(expected[i]) ? 1 : 0;
      INFO("label " << l << ", dimension " << w->dimension);
      CHECK(wrong == 0);
    }
  }
  // Sparse labels (a range far larger than the volume): the sorting path.
  TS::Scalar_volume sparse;
  sparse.size = {{3, 2, 1}};
  sparse.values = {1e12, -4, 7, 1e12, -9e15, 7};
  CHECK(TS::labels_present(sparse) == std::vector<long long>{-9000000000000000LL, -4, 7, 1000000000000LL});
}

TEST_CASE("is_two_valued detects masks", "[mask_distance]")
{
  TS::Scalar_volume v;
  double lo = 0, hi = 0;
  CHECK_FALSE(TS::is_two_valued(v, lo, hi)); // empty
  v.values = {1, 0, 0, 1, 1};
  CHECK(TS::is_two_valued(v, lo, hi));
  CHECK((lo == 0 && hi == 1));
  v.values = {255, 255, -3};
  CHECK(TS::is_two_valued(v, lo, hi));
  CHECK((lo == -3 && hi == 255));
  v.values = {4, 4, 4};
  CHECK(TS::is_two_valued(v, lo, hi));
  CHECK((lo == 4 && hi == 4));
  v.values = {0, 1, 2};
  CHECK_FALSE(TS::is_two_valued(v, lo, hi));
  v.values = {0, 1, 0.5, 1};
  CHECK_FALSE(TS::is_two_valued(v, lo, hi));
  v.values = {0, std::numeric_limits<double>::infinity()};
  CHECK_FALSE(TS::is_two_valued(v, lo, hi));
  v.values = {std::nan(""), 1};
  CHECK_FALSE(TS::is_two_valued(v, lo, hi));
}

TEST_CASE("mask_distance_field: a noisy torus mask is repaired with about one cell per speck and void", "[mask_distance]")
{
  const std::uint64_t n = 40;
  const std::vector<std::uint8_t> mask = noisy_torus_mask(n, 11, 4.5, 0.01, 2027);
  const TS::Scalar_volume v = volume_of(mask, {{n, n, n}}, {{1, 1, 1}});
  TS::Shape_simplification_options o;
  o.target = TS::Target::betti_numbers({1, 1, 0});
  const auto raw = TS::simplify_volume(v, TS::Level_set{0.5, TS::Inside::above}, o);
  const auto distance =
    TS::simplify_volume(TS::mask_distance_field(v, TS::Level_set{0.5, TS::Inside::above}), TS::Level_set{}, o);
  std::cout << "noisy torus mask " << n << "^3: input Betti (" << raw.input_betti[0] << ", " << raw.input_betti[1]
            << ", " << raw.input_betti[2] << "); cells changed: raw 0/1 mask " << changed(raw) << " (cut "
            << raw.cut_cells << ", filled " << raw.filled_cells << "), distance field " << changed(distance) << " (cut "
            << distance.cut_cells << ", filled " << distance.filled_cells << ")\n";
  CHECK(raw.input_betti == distance.input_betti);
  CHECK(raw.input_betti[0] > 20); // the specks are there to be removed
  CHECK(raw.input_betti[2] >= 10);
  CHECK(distance.betti == std::vector<std::size_t>{1, 1, 0});
  CHECK(distance.mesh_matches);
  // The distance ranks the specks and voids by size: about one cell each
  // goes. The raw mask, all of whose costs are equal, is left to the
  // tie-break by size (before it, it joined specks by long fills: 5x more).
  CHECK(changed(distance) <= changed(raw));
  CHECK(changed(distance) < 2 * (distance.input_betti[0] - 1 + distance.input_betti[2]));
}

TEST_CASE("mask filtrations: bad input names the parameter", "[mask_distance]")
{
  const std::vector<int> four(4, 1);
  using Sizes = std::array<std::size_t, 2>;
  using Spacings = std::array<double, 2>;
  auto sd = [&](const std::vector<int>& m, Sizes s, Spacings h) { TS::signed_distance_to_mask<2>(m, s, h); };
  CHECK_THROWS_WITH(sd(four, {{2, 0}}, {{1, 1}}), Contains("size: axis 1 has no voxels"));
  CHECK_THROWS_WITH(sd(four, {{std::size_t(1) << 40, std::size_t(1) << 40}}, {{1, 1}}),
                    Contains("size: the number of voxels overflows"));
  CHECK_THROWS_WITH(sd(four, {{2, 2}}, {{0, 1}}), Contains("spacing: axis 0"));
  CHECK_THROWS_WITH(sd(four, {{2, 2}}, {{1, -2}}), Contains("spacing: axis 1"));
  CHECK_THROWS_WITH(sd(four, {{2, 2}}, {{1, std::nan("")}}), Contains("spacing: axis 1"));
  CHECK_THROWS_WITH(sd(four, {{2, 2}}, {{std::numeric_limits<double>::infinity(), 1}}), Contains("spacing: axis 0"));
  CHECK_THROWS_WITH(sd(four, {{2, 2}}, {{1e-200, 1}}), Contains("spacing: axis 0 is too small"));
  CHECK_THROWS_WITH(sd(four, {{2, 2}}, {{1, 1e200}}), Contains("spacing: squared distances across the grid overflow"));
  CHECK_THROWS_WITH(sd(four, {{2, 3}}, {{1, 1}}), Contains("inside: 4 values for a grid of 6 voxels"));
  CHECK_THROWS_AS(sd(four, {{2, 3}}, {{1, 1}}), TS::Invalid_input);

  TS::Scalar_volume v;
  v.size = {{2, 2, 1}};
  v.values = {0, 1, 1, 0};
  const TS::Level_set mask_level{0.5, TS::Inside::above};
  TS::Scalar_volume w = v;
  w.dimension = 4;
  CHECK_THROWS_WITH(TS::mask_distance_field(w, mask_level), Contains("mask_distance_field: volume: dimension 4"));
  w = v;
  w.dimension = 2;
  w.size[2] = 2;
  CHECK_THROWS_WITH(TS::mask_distance_field(w, mask_level), Contains("volume: a 2D volume with 2 slices"));
  w = v;
  w.values.pop_back();
  CHECK_THROWS_WITH(TS::mask_distance_field(w, mask_level), Contains("volume: 3 values for 4 voxels"));
  CHECK_THROWS_WITH(TS::labels_present(w), Contains("labels_present: volume: 3 values for 4 voxels"));
  CHECK_THROWS_WITH(TS::mask_distance_field(v, TS::Level_set{std::nan(""), TS::Inside::above}),
                    Contains("level_set: the iso value is not finite"));
  w = v;
  w.spacing[1] = 0;
  CHECK_THROWS_WITH(TS::mask_distance_field(w, mask_level), Contains("mask_distance_field: spacing: axis 1"));
  CHECK_THROWS_WITH(TS::label_distance_field(w, 1), Contains("label_distance_field: spacing: axis 1"));
  CHECK_THROWS_WITH(TS::label_distance_field(v, 7), Contains("label: 7 is not a label of the volume"));
  w = v;
  w.values[2] = 2.5;
  CHECK_THROWS_WITH(TS::labels_present(w), Contains("volume: voxel 2 has the value 2.5, not an integer label"));
  CHECK_THROWS_WITH(TS::label_distance_field(w, 1), Contains("volume: voxel 2 has the value 2.5"));
  w.values[2] = 1e19;
  CHECK_THROWS_WITH(TS::labels_present(w), Contains("volume: voxel 2"));
  w.values[2] = std::nan("");
  CHECK_THROWS_AS(TS::labels_present(w), TS::Invalid_input);
}
