// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Volume_view: a caller's buffer read in place, in any sample type and
// layout. The oracle of the layouts is plain index arithmetic written here;
// the oracle of simplify_volume() on a view is the same run on a
// Scalar_volume holding a copy of the samples, which must agree bit for bit
// (Betti numbers, cells changed, pairs, voxels, mesh).

#include <CGAL/Topological_simplification/shapes/simplify_volume.h>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace TS = CGAL::Topological_simplification;

namespace {

using Size = std::array<std::uint64_t, 3>;

// A noisy solid torus, negative inside, rounded to integers (ties between
// samples, as an integer volume has them): f(i, j, k) at n^3 samples.
std::vector<double> torus_field(std::uint64_t n, std::uint32_t seed)
{
  std::vector<double> f(std::size_t(n * n * n));
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 6.0);
  const double c = 0.5 * double(n - 1), R = 0.3 * double(n), r = 0.13 * double(n);
  std::size_t v = 0;
  for(std::uint64_t k = 0; k < n; ++k)
    for(std::uint64_t j = 0; j < n; ++j)
      for(std::uint64_t i = 0; i < n; ++i, ++v) {
        const double dx = double(i) - c, dy = double(j) - c, dz = double(k) - c;
        const double q = std::sqrt(dx * dx + dy * dy) - R;
        f[v] = std::round(10 * (std::sqrt(q * q + dz * dz) - r) + g(rng));
      }
  return f;
}

// f in a buffer of type T laid out by `strides` (elements, per axis) from
// `first`, the element of sample (0, 0, 0); elements that no sample uses
// hold a value far from the others, so that reading one shows.
template <class T>
struct Laid_out
{
  std::vector<T> buffer;
  std::int64_t first = 0;
  std::array<std::int64_t, 4> strides{{0, 0, 0, 0}};

  Laid_out(const std::vector<double>& f, const Size& n, const std::array<std::int64_t, 3>& s, std::int64_t first_,
           std::size_t elements)
    : buffer(elements, T(100)), first(first_), strides{{s[0], s[1], s[2], 0}}
  {
    std::size_t v = 0;
    for(std::uint64_t k = 0; k < n[2]; ++k)
      for(std::uint64_t j = 0; j < n[1]; ++j)
        for(std::uint64_t i = 0; i < n[0]; ++i, ++v)
          buffer[std::size_t(first + std::int64_t(i) * s[0] + std::int64_t(j) * s[1] + std::int64_t(k) * s[2])] =
            T(f[v]);
  }
  TS::Volume_view view(const Size& n) const
  {
    return TS::Volume_view::strided(buffer.data() + first, 3, {{n[0], n[1], n[2], 1}}, strides);
  }
};

// The cells the run changed, after checking it against the copy's.
std::size_t check_same_run(const TS::Volume_view& view, const TS::Scalar_volume& copy, const TS::Level_set& ls,
                    const TS::Target& target)
{
  TS::Shape_simplification_options o;
  o.target = target;
  o.voxels = true;
  const auto a = TS::simplify_volume(view, ls, o);
  const auto b = TS::simplify_volume(copy, ls, o);
  CHECK(a.success());
  CHECK(a.input_betti == b.input_betti);
  CHECK(a.betti == b.betti);
  CHECK(a.cut_cells == b.cut_cells);
  CHECK(a.filled_cells == b.filled_cells);
  CHECK(a.input_pairs == b.input_pairs);
  CHECK(a.voxels.inside == b.voxels.inside);
  CHECK(a.voxels.changes == b.voxels.changes);
  CHECK(a.mesh.number_of_faces() == b.mesh.number_of_faces());
  CHECK(a.mesh.number_of_vertices() == b.mesh.number_of_vertices());
  return a.cut_cells + a.filled_cells;
}

} // namespace

TEST_CASE("Volume_view: layouts are read by their strides", "[view]")
{
  const Size n{{5, 4, 3}};
  std::vector<double> f(60);
  for(std::size_t v = 0; v < f.size(); ++v)
    f[v] = double(v) - 17;
  const auto at = [&](std::uint64_t i, std::uint64_t j, std::uint64_t k) { return f[std::size_t(i + 5 * (j + 4 * k))]; };
  // Contiguous (x fastest), "Fortran" as numpy sees ours reversed (z fastest),
  // and a reversed, every-other-row slice of a larger buffer.
  const Laid_out<std::int16_t> c(f, n, {{1, 5, 20}}, 0, 60);
  const Laid_out<float> z_fastest(f, n, {{12, 3, 1}}, 0, 60);
  const Laid_out<std::int64_t> sliced(f, n, {{-1, 10, 80}}, 4, 240);
  for(const TS::Volume_view& v : {c.view(n), z_fastest.view(n), sliced.view(n)}) {
    REQUIRE_NOTHROW(v.check("test: "));
    CHECK(v.number_of_samples() == 60);
    for(std::uint64_t k = 0; k < 3; ++k)
      for(std::uint64_t j = 0; j < 4; ++j)
        for(std::uint64_t i = 0; i < 5; ++i)
          CHECK(v.value(i, j, k) == at(i, j, k));
    std::size_t count = 0;
    v.for_each_value([&](const std::array<std::uint64_t, 4>& p, double x) {
      CHECK(p[3] == 0);
      CHECK(x == at(p[0], p[1], p[2]));
      CHECK(std::size_t(p[0] + 5 * (p[1] + 4 * p[2])) == count); // axis 0 fastest
      ++count;
    });
    CHECK(count == 60);
  }
  CHECK(c.view(n).is_contiguous());
  CHECK_FALSE(z_fastest.view(n).is_contiguous());
  CHECK_FALSE(sliced.view(n).is_contiguous());
  // Every integer type, at its extremes, and the float types.
  const std::int8_t i8[2] = {-128, 127};
  const std::uint64_t u64[2] = {0, std::uint64_t(1) << 53};
  const float f32[2] = {-0.5f, 3.25f};
  CHECK(TS::Volume_view::of(i8, std::array<std::uint64_t, 1>{{2}}).value(0) == -128);
  CHECK(TS::Volume_view::of(u64, std::array<std::uint64_t, 1>{{2}}).value(1) == 9007199254740992.0);
  CHECK(TS::Volume_view::of(f32, std::array<std::uint64_t, 2>{{1, 2}}).value(0, 1) == 3.25);
  CHECK(TS::Volume_view::of(f32, std::array<std::uint64_t, 2>{{1, 2}}).type == TS::Sample_type::float32);
  // A Scalar_volume's view is its values, contiguous, in its frame.
  TS::Scalar_volume s;
  s.size = n;
  s.values = f;
  s.spacing = {{0.5, 2, 3}};
  s.origin = {{1, -1, 7}};
  const TS::Volume_view sv = s.view();
  CHECK(sv.data == s.values.data());
  CHECK(sv.is_contiguous());
  CHECK(sv.spacing == s.spacing);
  CHECK(sv.origin == s.origin);
  CHECK(sv.value(4, 3, 2) == f.back());
}

TEST_CASE("Volume_view: check() names what is wrong", "[view]")
{
  const double x[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  using Catch::Matchers::Contains;
  TS::Volume_view v = TS::Volume_view::of(x, Size{{2, 2, 2}});
  REQUIRE_NOTHROW(v.check("t: "));
  TS::Volume_view bad = v;
  bad.data = nullptr;
  CHECK_THROWS_WITH(bad.check("t: "), Contains("t: the volume view has no data"));
  bad = v;
  bad.dimension = 5;
  CHECK_THROWS_WITH(bad.check("t: "), Contains("1 to 4 dimensions"));
  bad = v;
  bad.size[1] = 0;
  CHECK_THROWS_WITH(bad.check("t: "), Contains("empty (axis 1"));
  bad = v;
  bad.type = TS::Sample_type::float16;
  CHECK_THROWS_WITH(bad.check("t: "), Contains("float16"));
  bad = v;
  bad.spacing[2] = -1;
  CHECK_THROWS_WITH(bad.check("t: "), Contains("spacing 2"));
  bad = v;
  bad.origin[0] = std::nan("");
  CHECK_THROWS_WITH(bad.check("t: "), Contains("origin 0"));
  bad = v;
  bad.dimension = 2;
  CHECK_THROWS_WITH(bad.check("t: "), Contains("axis 2 is beyond the dimension"));
  bad = v;
  bad.size = {{std::uint64_t(1) << 31, std::uint64_t(1) << 31, 2, 1}};
  CHECK_THROWS_WITH(bad.check("t: "), Contains("more than 2^62"));
  // simplify_volume refuses what is not a 3D view, and NaN samples.
  CHECK_THROWS_WITH(TS::simplify_volume(TS::Volume_view::of(x, std::array<std::uint64_t, 2>{{2, 4}}), TS::Level_set{}),
                    Contains("simplify_volume: a 3D volume is needed (this one is 2D)"));
  const double with_nan[8] = {0, 1, 2, std::nan(""), 4, 5, 6, 7};
  CHECK_THROWS_AS(TS::simplify_volume(TS::Volume_view::of(with_nan, Size{{2, 2, 2}}), TS::Level_set{}),
                  TS::Invalid_input);
}

TEST_CASE("simplify_volume on a view in any layout and type equals the run on a copy", "[view]")
{
  const std::uint64_t m = 20;
  const Size n{{m, m, m}};
  std::size_t changed = 0;
  for(std::uint32_t seed : {1u, 2u}) {
    const std::vector<double> f = torus_field(m, seed);
    TS::Scalar_volume copy;
    copy.size = n;
    copy.values = f;
    copy.spacing = {{0.8, 1.0, 1.25}};
    const std::int64_t M = std::int64_t(m);
    const Laid_out<std::int16_t> c(f, n, {{1, M, M * M}}, 0, std::size_t(M * M * M));
    const Laid_out<float> z_fastest(f, n, {{M * M, M, 1}}, 0, std::size_t(M * M * M));
    // Every other sample along y and z of a buffer twice as large there,
    // with x reversed.
    const Laid_out<std::int32_t> sliced(f, n, {{-1, 2 * M, 4 * M * M}}, M - 1, std::size_t(8 * M * M * M));
    const TS::Volume_view views[3] = {c.view(n), z_fastest.view(n), sliced.view(n)};
    for(int layout = 0; layout < 3; ++layout) {
      TS::Volume_view v = views[layout];
      v.spacing = copy.spacing;
      for(TS::Connectivity conn : {TS::Connectivity::six, TS::Connectivity::twenty_six}) {
        INFO("seed " << seed << ", layout " << layout << ", connectivity " << (conn == TS::Connectivity::six ? 6 : 26));
        changed += check_same_run(v, copy, TS::Level_set{0, TS::Inside::below, conn},
                                  TS::Target::betti_numbers({1, 1, 0}));
        changed += check_same_run(v, copy, TS::Level_set{-5, TS::Inside::below, conn},
                                  TS::Target::betti_numbers({1, 0, 0}));
      }
    }
  }
  CHECK(changed > 0); // the runs had something to simplify
}

TEST_CASE("mask_distance_field and is_two_valued read a view as they read a copy", "[view]")
{
  const Size n{{9, 7, 5}};
  std::mt19937 rng(5);
  std::vector<double> f(315);
  for(auto& x : f)
    x = double(rng() % 3 == 0 ? 255 : 0);
  TS::Scalar_volume copy;
  copy.size = n;
  copy.values = f;
  copy.spacing = {{0.5, 1, 2}};
  const Laid_out<std::uint8_t> z_fastest(f, n, {{35, 5, 1}}, 0, 315);
  TS::Volume_view v = z_fastest.view(n);
  v.spacing = copy.spacing;
  double lo = 0, hi = 0;
  REQUIRE(TS::is_two_valued(v, lo, hi));
  CHECK(lo == 0);
  CHECK(hi == 255);
  const TS::Level_set mask{127.5, TS::Inside::above};
  CHECK(TS::mask_distance_field(v, mask).values == TS::mask_distance_field(copy, mask).values);
  // 2D and 1D views get the distance of their own dimension.
  TS::Scalar_volume plane;
  plane.dimension = 2;
  plane.size = {{9, 7, 1}};
  plane.values.assign(f.begin(), f.begin() + 63);
  const Laid_out<std::uint8_t> row_major(plane.values, {{9, 7, 1}}, {{1, 9, 0}}, 0, 63);
  TS::Volume_view v2 = row_major.view({{9, 7, 1}});
  v2.dimension = 2;
  CHECK(TS::mask_distance_field(v2, mask).values == TS::mask_distance_field(plane, mask).values);
  const std::uint8_t line[6] = {0, 1, 1, 1, 0, 1};
  const auto d1 = TS::mask_distance_field(TS::Volume_view::of(line, std::array<std::uint64_t, 1>{{6}}),
                                          TS::Level_set{0.5, TS::Inside::above});
  CHECK(d1.dimension == 1);
  CHECK(d1.values[2] < d1.values[1]); // the middle of the run is deepest
  CHECK(d1.values[1] < 0);
  CHECK(d1.values[0] > 0);
  f[4] = 7;
  const Laid_out<std::uint8_t> three(f, n, {{1, 9, 63}}, 0, 315);
  CHECK_FALSE(TS::is_two_valued(three.view(n), lo, hi));
}

TEST_CASE("Volume_view: the index type is chosen from the grid size at run time", "[volume_view]")
{
  // Only the sizes are read: no samples are needed to choose.
  const auto index_bits = [](std::array<std::uint64_t, 4> size, int dimension, TS::Connectivity c) {
    TS::Volume_view v;
    v.dimension = dimension;
    v.size = size;
    int bits = 0;
    TS::internal::with_index_type(TS::internal::volume_grid_cells(v, c),
                                  [&](auto index) { bits = int(8 * sizeof(index)); });
    return bits;
  };
  // Cells of the padded grid: (2 (n + 2) - 1)^3 with 6, (2 (n + 3) - 1)^3 with 26; 32-bit
  // indices up to 2^32 - 2 cells.
  CHECK(index_bits({{2048, 2048, 2048, 1}}, 3, TS::Connectivity::six) == 64);       // 6.9e10
  CHECK(index_bits({{811, 811, 811, 1}}, 3, TS::Connectivity::six) == 32);          // 1625^3 = 4.291e9
  CHECK(index_bits({{812, 811, 811, 1}}, 3, TS::Connectivity::six) == 64);          // 4.296e9
  CHECK(index_bits({{810, 810, 810, 1}}, 3, TS::Connectivity::twenty_six) == 32);   // 1625^3
  CHECK(index_bits({{811, 810, 810, 1}}, 3, TS::Connectivity::twenty_six) == 64);   // 1627 * 1625^2
  CHECK(index_bits({{130, 130, 130, 12}}, 4, TS::Connectivity::six) == 32);         // 263^3 * 27 = 4.9e8
  CHECK(index_bits({{200, 200, 200, 60}}, 4, TS::Connectivity::six) == 64);         // 403^3 * 123 = 8.1e9
}
