// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// 6- and 26-connectivity of voxels: the top-cell filtration (T-construction)
// against a comparison sort of the times computed from their definition,
// its diagrams and Betti numbers against GUDHI's cubical complex of top
// cells, voxel_betti_numbers() against brute force (flood fills and the
// Euler characteristic of the cells) in both conventions and against the
// shared data folder's table, and simplify_volume() with 26-connectivity.

#include <CGAL/topological_simplification.h>

#include <gudhi/Bitmap_cubical_complex.h>
#include <gudhi/Persistent_cohomology.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace TS = CGAL::Topological_simplification;

namespace {

using Diagram = std::multiset<std::tuple<int, double, double>>;
using Gudhi_bitmap = Gudhi::cubical_complex::Bitmap_cubical_complex<Gudhi::cubical_complex::Bitmap_cubical_complex_base<double>>;

// The number of top cells and their sizes per axis.
template <int D>
std::vector<unsigned> top_sizes(const TS::Cubical_complex<D>& K)
{
  std::vector<unsigned> s;
  for(int i = 0; i < D; ++i)
    s.push_back(unsigned(K.vertex_counts()[i] - 1));
  return s;
}

// The reference: each cell's time as the smallest f of the top cells
// reached by repeated cofacets, then a comparison sort.
template <int D>
TS::Filtration<std::uint32_t> reference_top_cell_filtration(const TS::Cubical_complex<D>& K,
                                                            const std::vector<double>& f)
{
  const std::size_t N = std::size_t(K.number_of_cells());
  std::vector<double> t(N, std::numeric_limits<double>::infinity());
  // Top cells first, then every dimension down: a cell's time is the
  // smallest of its cofacets'.
  for(std::size_t c = 0; c < N; ++c)
    if(K.cell_dimension(c) == D) {
      const auto x = K.coordinates(c);
      std::size_t top = 0, stride = 1;
      for(int i = 0; i < D; ++i) {
        top += std::size_t((x[i] - 1) / 2) * stride;
        stride *= std::size_t(K.vertex_counts()[i] - 1);
      }
      t[c] = f[top];
    }
  for(int d = D - 1; d >= 0; --d)
    for(std::size_t c = 0; c < N; ++c)
      if(K.cell_dimension(c) == d)
        K.for_each_cofacet(c, [&](std::uint64_t e) { t[c] = std::min(t[c], t[std::size_t(e)]); });
  std::vector<std::uint32_t> order(N);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return std::make_tuple(t[a], K.cell_dimension(a), a) < std::make_tuple(t[b], K.cell_dimension(b), b);
  });
  std::vector<double> times;
  for(std::uint32_t c : order)
    times.push_back(t[c]);
  return TS::Filtration<std::uint32_t>(std::move(order), times);
}

template <int D>
void require_same_filtration(const TS::Filtration<std::uint32_t>& F, const TS::Filtration<std::uint32_t>& G)
{
  REQUIRE(F.size() == G.size());
  REQUIRE(F.order() == G.order());
  for(std::size_t p = 0; p < F.size(); ++p)
    REQUIRE(F.time(std::size_t(F.order()[p])) == G.time(std::size_t(G.order()[p])));
  REQUIRE(F.number_of_negative_cells() == G.number_of_negative_cells());
}

// Diagram of the persistence pairs of positive persistence and the
// essential classes (death infinite).
template <int D>
Diagram our_diagram(const TS::Cubical_complex<D>& K, const TS::Filtration<std::uint32_t>& F)
{
  const auto P = TS::compute_persistence(K, F);
  Diagram out;
  for(const auto& p : P.pairs())
    if(p.is_essential() || P.death_time(p) > P.birth_time(p))
      out.emplace(p.dimension, P.birth_time(p), P.death_time(p));
  return out;
}

Diagram gudhi_diagram(const std::vector<unsigned>& sizes, const std::vector<double>& f)
{
  Gudhi_bitmap b(sizes, f);
  Gudhi::persistent_cohomology::Persistent_cohomology<Gudhi_bitmap, Gudhi::persistent_cohomology::Field_Zp> pcoh(b);
  pcoh.init_coefficients(2);
  pcoh.compute_persistent_cohomology(0.0);
  Diagram out;
  for(int d = 0; d <= int(sizes.size()); ++d)
    for(const auto& iv : pcoh.intervals_in_dimension(d))
      if(iv.second > iv.first)
        out.emplace(d, iv.first, iv.second);
  return out;
}

// Betti numbers of {f < 0} from a diagram: classes born below 0 that die at
// 0 or later.
std::array<std::size_t, 3> betti_at_zero(const Diagram& d)
{
  std::array<std::size_t, 3> b{{0, 0, 0}};
  for(const auto& [dim, birth, death] : d)
    if(birth < 0 && !(death < 0) && dim < 3)
      ++b[std::size_t(dim)];
  return b;
}

std::vector<double> random_field(std::size_t n, std::mt19937_64& rng, bool quantize)
{
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> v(n);
  for(double& x : v)
    x = quantize ? std::round(3 * g(rng)) / 4 : g(rng);
  return v;
}

// A 3D volume of random 0/1 voxels (2D when nz == 1), `density` of ones.
TS::Scalar_volume random_mask(std::array<std::uint64_t, 3> n, std::mt19937_64& rng, double density)
{
  TS::Scalar_volume v;
  v.dimension = n[2] == 1 ? 2 : 3;
  v.size = n;
  std::bernoulli_distribution one(density);
  v.values.resize(std::size_t(n[0] * n[1] * n[2]));
  for(double& x : v.values)
    x = one(rng) ? 1.0 : 0.0;
  return v;
}

const TS::Level_set mask_26{0.5, TS::Inside::above, TS::Connectivity::twenty_six};
const TS::Level_set mask_6{0.5, TS::Inside::above, TS::Connectivity::six};

// Brute force on a padded copy of the voxel set: b0 by flood fill of the
// foreground with its connectivity, b2 by flood fill of the background with
// the other minus one, the Euler characteristic of the cells of the voxel
// corners grid (26: every cell of an inside closed cube) or of the voxel
// grid (6: every cell whose voxels are all inside), and b1 from the three.
struct Brute_force
{
  long X, Y, Z;
  std::vector<char> in;

  Brute_force(const TS::Scalar_volume& v, const TS::Level_set& ls)
    : X(long(v.size[0]) + 2), Y(long(v.size[1]) + 2), Z(long(v.size[2]) + 2), in(std::size_t(X * Y * Z), 0)
  {
    for(long z = 0; z < Z - 2; ++z)
      for(long y = 0; y < Y - 2; ++y)
        for(long x = 0; x < X - 2; ++x) {
          const double val = v.value(std::uint64_t(x), std::uint64_t(y), std::uint64_t(z));
          in[id(x + 1, y + 1, z + 1)] = ls.inside == TS::Inside::above ? val > ls.iso : val < ls.iso;
        }
  }
  std::size_t id(long x, long y, long z) const { return std::size_t(x + X * (y + Y * z)); }
  bool at(long x, long y, long z) const
  {
    return x >= 0 && y >= 0 && z >= 0 && x < X && y < Y && z < Z && in[id(x, y, z)];
  }

  // Components of the voxels with in == side, with 26 (full) or 6 neighbours.
  long components(char side, bool full) const
  {
    std::vector<char> seen(in.size(), 0);
    long count = 0;
    std::vector<std::array<long, 3>> stack;
    for(long z = 0; z < Z; ++z)
      for(long y = 0; y < Y; ++y)
        for(long x = 0; x < X; ++x) {
          if(in[id(x, y, z)] != side || seen[id(x, y, z)])
            continue;
          ++count;
          seen[id(x, y, z)] = 1;
          stack.push_back({{x, y, z}});
          while(!stack.empty()) {
            const auto p = stack.back();
            stack.pop_back();
            for(long dz = -1; dz <= 1; ++dz)
              for(long dy = -1; dy <= 1; ++dy)
                for(long dx = -1; dx <= 1; ++dx) {
                  const long steps = std::labs(dx) + std::labs(dy) + std::labs(dz);
                  if(steps == 0 || (!full && steps > 1))
                    continue;
                  const long a = p[0] + dx, b = p[1] + dy, c = p[2] + dz;
                  if(a < 0 || b < 0 || c < 0 || a >= X || b >= Y || c >= Z)
                    continue;
                  if(in[id(a, b, c)] == side && !seen[id(a, b, c)]) {
                    seen[id(a, b, c)] = 1;
                    stack.push_back({{a, b, c}});
                  }
                }
          }
        }
    return count;
  }

  // Euler characteristic. Closed cubes: the cells of the corner grid, at
  // Khalimsky point (i, j, k) from 0 to 2 X, whose voxels (the odd points
  // around it) include an inside one. Vertices: the cells of the voxel grid
  // whose voxels (the even points around the Khalimsky point) are all inside.
  long euler(bool closed_cubes) const
  {
    long chi = 0;
    const long kx = closed_cubes ? 2 * X + 1 : 2 * X - 1, ky = closed_cubes ? 2 * Y + 1 : 2 * Y - 1,
               kz = closed_cubes ? 2 * Z + 1 : 2 * Z - 1;
    for(long k = 0; k < kz; ++k)
      for(long j = 0; j < ky; ++j)
        for(long i = 0; i < kx; ++i) {
          const long p[3] = {i, j, k};
          long lo[3], hi[3];
          int dim = 0;
          for(int a = 0; a < 3; ++a) {
            const bool odd = p[a] & 1;
            if(closed_cubes) { // voxel v spans Khalimsky 2v .. 2v + 2
              lo[a] = odd ? (p[a] - 1) / 2 : p[a] / 2 - 1;
              hi[a] = odd ? lo[a] : p[a] / 2;
              dim += odd;
            } else { // voxel v is Khalimsky 2v
              lo[a] = p[a] / 2;
              hi[a] = odd ? lo[a] + 1 : lo[a];
              dim += odd;
            }
          }
          bool any = false, all = true;
          for(long z = lo[2]; z <= hi[2]; ++z)
            for(long y = lo[1]; y <= hi[1]; ++y)
              for(long x = lo[0]; x <= hi[0]; ++x) {
                any = any || at(x, y, z);
                all = all && at(x, y, z);
              }
          if(closed_cubes ? any : all)
            chi += (dim % 2) ? -1 : 1;
        }
    return chi;
  }

  std::array<std::size_t, 3> betti(TS::Connectivity c) const
  {
    const bool cubes = c == TS::Connectivity::twenty_six;
    const long b0 = components(1, cubes), b2 = components(0, !cubes) - 1;
    return {{std::size_t(b0), std::size_t(b0 + b2 - euler(cubes)), std::size_t(b2)}};
  }
};

// GUDHI on the padded top cells of a voxel set: -1 inside, +1 outside.
std::array<std::size_t, 3> gudhi_betti_26(const TS::Scalar_volume& v, const TS::Level_set& ls)
{
  const Brute_force B(v, ls);
  std::vector<double> f(B.in.size());
  for(std::size_t i = 0; i < f.size(); ++i)
    f[i] = B.in[i] ? -1.0 : 1.0;
  return betti_at_zero(gudhi_diagram({unsigned(B.X), unsigned(B.Y), unsigned(B.Z)}, f));
}

std::string shared_data()
{
#ifdef TOPOSIMP_SHARED_DATA_DIR
  const std::string d = std::string(TOPOSIMP_SHARED_DATA_DIR);
  if(std::filesystem::is_directory(d + "/volumes"))
    return d;
#endif
  return "";
}

// {value >= iso} as the open side of a Level_set: value > the double below iso.
TS::Level_set at_least(double iso, TS::Connectivity c)
{
  return TS::Level_set{std::nextafter(iso, -std::numeric_limits<double>::infinity()), TS::Inside::above, c};
}

// The voxels equal to `label`, cropped to their bounding box, as a 0/1 mask.
TS::Scalar_volume label_mask(const TS::Scalar_volume& v, double label)
{
  std::array<std::uint64_t, 3> lo{{v.size[0], v.size[1], v.size[2]}}, hi{{0, 0, 0}};
  for(std::uint64_t z = 0; z < v.size[2]; ++z)
    for(std::uint64_t y = 0; y < v.size[1]; ++y)
      for(std::uint64_t x = 0; x < v.size[0]; ++x)
        if(v.value(x, y, z) == label) {
          const std::uint64_t p[3] = {x, y, z};
          for(int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], p[a]);
            hi[a] = std::max(hi[a], p[a]);
          }
        }
  TS::Scalar_volume m;
  for(int a = 0; a < 3; ++a)
    m.size[a] = hi[a] - lo[a] + 1;
  for(std::uint64_t z = lo[2]; z <= hi[2]; ++z)
    for(std::uint64_t y = lo[1]; y <= hi[1]; ++y)
      for(std::uint64_t x = lo[0]; x <= hi[0]; ++x)
        m.values.push_back(v.value(x, y, z) == label ? 1.0 : 0.0);
  return m;
}

} // namespace

TEST_CASE("top-cell filtration: the order and times of its definition (1D, 2D, 3D)", "[connectivity]")
{
  std::mt19937_64 rng(26);
  for(int s = 0; s < 12; ++s) {
    const bool q = s % 2 == 0;
    const TS::Cubical_complex<1> K1({std::uint64_t(2 + s)});
    const auto f1 = random_field(std::size_t(K1.vertex_counts()[0] - 1), rng, q);
    require_same_filtration<1>(TS::make_top_cell_filtration(K1, f1), reference_top_cell_filtration(K1, f1));
    const TS::Cubical_complex<2> K2({std::uint64_t(2 + s), std::uint64_t(9 - s % 5)});
    const auto f2 = random_field(std::size_t((K2.vertex_counts()[0] - 1) * (K2.vertex_counts()[1] - 1)), rng, q);
    require_same_filtration<2>(TS::make_top_cell_filtration(K2, f2), reference_top_cell_filtration(K2, f2));
    const TS::Cubical_complex<3> K3({std::uint64_t(3 + s % 4), std::uint64_t(2 + s % 3), std::uint64_t(4 + s % 2)});
    std::size_t tops = 1;
    for(int i = 0; i < 3; ++i)
      tops *= std::size_t(K3.vertex_counts()[i] - 1);
    const auto f3 = random_field(tops, rng, q);
    const double iso = q ? 0.25 : 0.1;
    auto F = TS::make_top_cell_filtration(K3, f3, iso, TS::Inside::above);
    std::vector<double> g(f3.size());
    for(std::size_t i = 0; i < g.size(); ++i)
      g[i] = iso - f3[i];
    require_same_filtration<3>(F, reference_top_cell_filtration(K3, g));
  }
}

TEST_CASE("top-cell filtration: the two-thread path gives the one-thread order", "[connectivity]")
{
  // 2^20 cells and more take the second thread (when there is a core for it).
  std::mt19937_64 rng(3);
  const TS::Cubical_complex<3> K({66, 65, 64});
  const auto f = random_field(std::size_t(65 * 64 * 63), rng, true);
  REQUIRE(K.number_of_cells() > (std::uint64_t(1) << 20));
  require_same_filtration<3>(TS::make_top_cell_filtration(K, f), reference_top_cell_filtration(K, f));
}

TEST_CASE("top-cell filtration: bad input is refused with the parameter named", "[connectivity]")
{
  const TS::Cubical_complex<2> K({3, 4});
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(TS::make_top_cell_filtration(K, std::vector<double>(5, 0.0)),
                    "Topological_simplification: top-cell filtration: 5 top cell values given for a complex with 6 top cells");
  CHECK_THROWS_WITH(TS::make_top_cell_filtration(K, std::vector<double>{0, 1, nan, 0, 0, 0}),
                    "Topological_simplification: top-cell filtration: the value of top cell 2 is NaN");
  CHECK_THROWS_WITH(TS::make_top_cell_filtration(K, std::vector<double>{0, 1, 0, 0, 0, -inf}),
                    "Topological_simplification: top-cell filtration: the value of top cell 5 is infinite");
  CHECK_THROWS_WITH(TS::make_top_cell_filtration(K, std::vector<double>(6, 0.0), inf),
                    "Topological_simplification: top-cell filtration: the iso value is not finite");
  CHECK_THROWS_WITH(TS::make_top_cell_filtration(K, std::vector<double>{1e308, 0, 0, 0, 0, 0}, -1e308),
                    "Topological_simplification: top-cell filtration: value - iso overflows at top cell 0");
  CHECK_THROWS_WITH(TS::make_top_cell_filtration(TS::Cubical_complex<2>({1, 4}), std::vector<double>()),
                    Catch::Contains("1 vertex along axis 0, so no top cell"));
  // The lower-star messages are those of before.
  CHECK_THROWS_WITH(TS::make_lower_star_filtration(K, std::vector<double>(5, 0.0)),
                    "Topological_simplification: lower-star filtration: 5 vertex values given for a complex with 12 vertices");
}

TEST_CASE("top-cell filtration: diagrams equal GUDHI's top-cell cubical persistence", "[connectivity][gudhi]")
{
  std::mt19937_64 rng(27);
  std::size_t compared = 0;
  for(int s = 0; s < 16; ++s) {
    const bool q = s % 2 == 0;
    const TS::Cubical_complex<2> K2({std::uint64_t(6 + s), std::uint64_t(12 - s / 2)});
    const auto sizes2 = top_sizes(K2);
    const auto f2 = random_field(std::size_t(sizes2[0]) * sizes2[1], rng, q);
    const Diagram d2 = our_diagram(K2, TS::make_top_cell_filtration(K2, f2));
    REQUIRE(d2 == gudhi_diagram(sizes2, f2));
    const TS::Cubical_complex<3> K3({std::uint64_t(5 + s % 4), std::uint64_t(7 - s % 3), std::uint64_t(6 + s % 2)});
    const auto sizes3 = top_sizes(K3);
    const auto f3 = random_field(std::size_t(sizes3[0]) * sizes3[1] * sizes3[2], rng, q);
    const Diagram d3 = our_diagram(K3, TS::make_top_cell_filtration(K3, f3));
    REQUIRE(d3 == gudhi_diagram(sizes3, f3));
    compared += d2.size() + d3.size();
  }
  CHECK(compared > 200);
}

TEST_CASE("voxel_betti_numbers: GUDHI and brute force on random voxel sets, both conventions", "[connectivity][gudhi]")
{
  std::mt19937_64 rng(6);
  std::set<std::array<std::size_t, 3>> seen26;
  std::size_t differ = 0;
  for(int s = 0; s < 60; ++s) {
    const bool flat = s % 4 == 3;
    const std::array<std::uint64_t, 3> n{{std::uint64_t(3 + s % 5), std::uint64_t(4 + s % 3),
                                          flat ? 1 : std::uint64_t(3 + s % 4)}};
    const TS::Scalar_volume v = random_mask(n, rng, 0.3 + 0.05 * (s % 8));
    const Brute_force B(v, mask_26);
    const auto b26 = TS::voxel_betti_numbers(v, mask_26), b6 = TS::voxel_betti_numbers(v, mask_6);
    REQUIRE(b26 == B.betti(TS::Connectivity::twenty_six));
    REQUIRE(b26 == gudhi_betti_26(v, mask_26));
    REQUIRE(b6 == B.betti(TS::Connectivity::six));
    if(flat)
      REQUIRE(b26[2] == 0);
    seen26.insert(b26);
    differ += b26 != b6;
  }
  // The cases are not all alike, and the conventions differ on most.
  CHECK(seen26.size() > 20);
  CHECK(differ > 30);
}

// The memory estimate's counts (one pass over two slices): the Euler
// characteristic against GUDHI (26) and brute force (6), the cells.
TEST_CASE("estimate_simplify_volume_memory: its Euler characteristic in both conventions, its cells",
          "[connectivity][gudhi][memory]")
{
  std::mt19937_64 rng(16);
  for(int s = 0; s < 40; ++s) {
    const std::array<std::uint64_t, 3> n{{std::uint64_t(2 + s % 6), std::uint64_t(3 + s % 4), std::uint64_t(1 + s % 5)}};
    TS::Scalar_volume v = random_mask(n, rng, 0.25 + 0.06 * (s % 9));
    v.dimension = 3;
    const auto e26 = TS::estimate_simplify_volume_memory(v.view(), mask_26);
    const auto e6 = TS::estimate_simplify_volume_memory(v.view(), mask_6);
    const auto g = gudhi_betti_26(v, mask_26);
    const auto b = Brute_force(v, mask_6).betti(TS::Connectivity::six);
    REQUIRE(e26.euler_characteristic == std::int64_t(g[0]) - std::int64_t(g[1]) + std::int64_t(g[2]));
    REQUIRE(e6.euler_characteristic == std::int64_t(b[0]) - std::int64_t(b[1]) + std::int64_t(b[2]));
    REQUIRE(e6.cells == (2 * n[0] + 3) * (2 * n[1] + 3) * (2 * n[2] + 3));
  }
}

// The refusal: before allocating, an estimate above the limit throws with
// the estimate, the limit and a smaller grid; at the limit, the run goes on.
TEST_CASE("simplify_volume: refuses a volume whose estimated peak exceeds max_memory_bytes", "[memory]")
{
  std::mt19937_64 rng(17);
  TS::Scalar_volume v = random_mask({{24, 20, 16}}, rng, 0.4);
  TS::Shape_simplification_options o;
  o.target = TS::Target::betti_numbers({1, 0, 0});
  const TS::Memory_estimate e = TS::estimate_simplify_volume_memory(v.view(), mask_6, o);
  REQUIRE(e.bytes > 0);
  o.max_memory_bytes = e.bytes / 3;
  try {
    TS::simplify_volume(v, mask_6, o);
    FAIL("no refusal");
  } catch(const TS::Insufficient_memory& x) {
    const std::string what = x.what();
    CHECK(x.estimate() == e.bytes);
    CHECK(x.limit() == e.bytes / 3);
    CHECK(what.find("simplify_volume: this volume needs about") != std::string::npos);
    CHECK(what.find("allowed") != std::string::npos);
    // the grid that would fit: each axis scaled by 3^(-1/3) (the estimate grows with the volume)
    const std::size_t at = what.find("would fit is about ");
    REQUIRE(at != std::string::npos);
    unsigned a = 0, b = 0, c = 0;
    REQUIRE(std::sscanf(what.c_str() + at + 19, "%ux%ux%u", &a, &b, &c) == 3);
    CHECK((a == 16 && b == 13 && c == 11));
  }
  o.max_memory_bytes = e.bytes; // exactly the estimate: allowed
  const auto r = TS::simplify_volume(v, mask_6, o);
  CHECK(r.memory_estimate.bytes == e.bytes);
  CHECK(r.success());
  o.max_memory_bytes = 1;
  CHECK_THROWS_AS(TS::simplify_volume(v, mask_6, o), TS::Invalid_input);
  o.max_memory_bytes = std::numeric_limits<std::uint64_t>::max(); // no check
  CHECK(TS::simplify_volume(v, mask_6, o).success());
  o.voxels = true; // the volume output's share
  CHECK(TS::estimate_simplify_volume_memory(v.view(), mask_6, o).bytes > e.bytes);
}

TEST_CASE("voxel_betti_numbers: the shapes whose answer is known", "[connectivity]")
{
  // Two voxels touching at a corner: one component in 26, two in 6.
  TS::Scalar_volume v;
  v.size = {{2, 2, 2}};
  v.values = {1, 0, 0, 0, 0, 0, 0, 1};
  CHECK(TS::voxel_betti_numbers(v, mask_26) == std::array<std::size_t, 3>{{1, 0, 0}});
  CHECK(TS::voxel_betti_numbers(v, mask_6) == std::array<std::size_t, 3>{{2, 0, 0}});
  // A diagonal ring of 4 voxels in a plane: a loop in 26 (8 in 2D), 4 pieces in 6.
  TS::Scalar_volume r;
  r.dimension = 2;
  r.size = {{3, 3, 1}};
  r.values = {0, 1, 0, 1, 0, 1, 0, 1, 0};
  CHECK(TS::voxel_betti_numbers(r, mask_26) == std::array<std::size_t, 3>{{1, 1, 0}});
  CHECK(TS::voxel_betti_numbers(r, mask_6) == std::array<std::size_t, 3>{{4, 0, 0}});
  // A hollow 3x3x3 cube: a void in both.
  TS::Scalar_volume h;
  h.size = {{3, 3, 3}};
  h.values.assign(27, 1.0);
  h.values[13] = 0;
  CHECK(TS::voxel_betti_numbers(h, mask_26) == std::array<std::size_t, 3>{{1, 0, 1}});
  CHECK(TS::voxel_betti_numbers(h, mask_6) == std::array<std::size_t, 3>{{1, 0, 1}});
  // Without a corner voxel: in 26 the background is 6-connected and the
  // void stays; in 6 it is 26-connected and the void opens.
  h.values[0] = 0;
  CHECK(TS::voxel_betti_numbers(h, mask_26) == std::array<std::size_t, 3>{{1, 0, 1}});
  CHECK(TS::voxel_betti_numbers(h, mask_6) == std::array<std::size_t, 3>{{1, 0, 0}});
  CHECK_THROWS_WITH(TS::voxel_betti_numbers(h, TS::Level_set{std::nan(""), TS::Inside::above}),
                    "Topological_simplification: voxel_betti_numbers: the iso value is not finite");
  TS::Scalar_volume empty;
  CHECK_THROWS_AS(TS::voxel_betti_numbers(empty, mask_26), TS::Invalid_input);
}

TEST_CASE("simplify_volume with 26-connectivity: maximal, verified meshes on random volumes", "[connectivity]")
{
  std::mt19937_64 rng(2026);
  std::size_t changed = 0;
  for(int s = 0; s < 8; ++s) {
    TS::Scalar_volume v;
    v.size = {{std::uint64_t(7 + s % 3), 8, std::uint64_t(6 + s % 2)}};
    v.spacing = {{1.0, 0.5 + 0.25 * (s % 3), 2.0}};
    v.origin = {{-3.0, 1.0, 0.5 * s}};
    v.values = random_field(std::size_t(v.size[0] * v.size[1] * v.size[2]), rng, s % 2 == 0);
    const TS::Level_set ls{0.3, s % 3 ? TS::Inside::below : TS::Inside::above, TS::Connectivity::twenty_six};
    TS::Shape_simplification_options opt;
    opt.target = TS::Target::betti_numbers({1, 0, 0});
    const auto r = TS::simplify_volume(v, ls, opt);
    INFO("case " << s << ": " << r.mesh_report.to_string());
    REQUIRE(r.grid == std::array<std::uint64_t, 4>{{v.size[0] + 3, v.size[1] + 3, v.size[2] + 3, 1}});
    const auto b = TS::voxel_betti_numbers(v, ls);
    REQUIRE(r.input_betti == std::vector<std::size_t>(b.begin(), b.end()));
    REQUIRE(r.maximal);
    REQUIRE(r.mesh_matches);
    REQUIRE(r.mesh_report.betti == std::array<std::size_t, 3>{{r.betti[0], r.betti[1], r.betti[2]}});
    REQUIRE(r.betti[1] == 0);
    REQUIRE(r.betti[2] == 0);
    REQUIRE(r.betti[0] <= 1);
    changed += r.cut_cells + r.filled_cells;
    // Analysis only: the same input Betti numbers, no mesh.
    TS::Shape_simplification_options analysis;
    analysis.simplify = false;
    REQUIRE(TS::simplify_volume(v, ls, analysis).input_betti == r.input_betti);
  }
  CHECK(changed > 0);
}

TEST_CASE("simplify_volume with 26-connectivity: the mesh in the volume's world frame", "[connectivity]")
{
  // One voxel: its cube spans centre +- spacing / 2, the mesh encloses it
  // and stays within one spacing of it.
  TS::Scalar_volume v;
  v.size = {{3, 3, 3}};
  v.spacing = {{1.0, 2.0, 0.5}};
  v.origin = {{10.0, -4.0, 3.0}};
  v.values.assign(27, 0.0);
  v.values[13] = 1.0; // centre at origin + spacing
  TS::Shape_simplification_options opt;
  const auto r = TS::simplify_volume(v, mask_26, opt);
  REQUIRE(r.mesh_matches);
  REQUIRE(r.betti == std::vector<std::size_t>{1, 0, 0});
  std::array<double, 3> lo{{1e9, 1e9, 1e9}}, hi{{-1e9, -1e9, -1e9}};
  for(auto p : r.mesh.points())
    for(int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  for(int a = 0; a < 3; ++a) {
    const double centre = v.origin[a] + v.spacing[a];
    CHECK(lo[a] < centre - v.spacing[a] / 2);
    CHECK(hi[a] > centre + v.spacing[a] / 2);
    CHECK(lo[a] >= centre - 1.5 * v.spacing[a]);
    CHECK(hi[a] <= centre + 1.5 * v.spacing[a]);
    CHECK(std::fabs((lo[a] + hi[a]) / 2 - centre) < 1e-9);
  }
  // Two voxels touching at an edge are one solid in 26.
  v.values[13] = 0;
  v.values[0] = v.values[4] = 1;
  const auto e = TS::simplify_volume(v, mask_26, opt);
  REQUIRE(e.mesh_matches);
  CHECK(e.betti == std::vector<std::size_t>{1, 0, 0});
}

TEST_CASE("simplify_tetrahedral_shape refuses 26-connectivity", "[connectivity]")
{
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  const std::vector<std::vector<std::uint32_t>> tets = {{0, 1, 2, 3}};
  const TS::Simplicial_complex<Point> K(tets, std::vector<Point>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  TS::Level_set ls;
  ls.connectivity = TS::Connectivity::twenty_six;
  CHECK_THROWS_WITH(TS::simplify_tetrahedral_shape(K, std::vector<double>{-1, 1, 1, 1}, ls),
                    Catch::Contains("Level_set::connectivity: twenty_six is a notion of voxel grids"));
}

TEST_CASE("data: voxel_betti_numbers equal the fg26 and fg6 columns of the shared table", "[data][connectivity]")
{
  const std::string d = shared_data();
  if(d.empty()) {
    WARN("shared data folder absent: skipped");
    return;
  }
  using B = std::array<std::size_t, 3>;
  struct Row
  {
    std::string file;
    double iso;
    B fg26, fg6;
  };
  const std::vector<Row> rows = {
    {"volumes/nut.slc", 128, {1, 1, 0}, {1, 1, 0}},
    {"volumes/vase.vti", 10, {1, 1, 0}, {1, 1, 0}},
    {"volumes/vase.vti", 200, {1, 1, 0}, {1, 1, 0}},
    {"volumes/hydrogen.vti", 0.05, {3, 1, 0}, {3, 1, 0}},
    {"volumes/hydrogen.vti", 0.2, {3, 1, 0}, {3, 1, 0}},
    {"volumes/hydrogen.vti", 0.3, {2, 0, 0}, {2, 0, 0}},
    {"volumes/hydrogen.vti", 0.01, {1, 135, 0}, {3, 1, 0}},
    {"volumes/neghip.slc", 128, {17, 8, 0}, {19, 6, 0}},
    {"volumes/neghip.slc", 40, {9, 11, 2}, {35, 5, 0}},
    {"volumes/ironProt.vtk", 128, {19, 2, 0}, {25, 0, 0}},
    {"volumes/HeadMRVolume.mhd", 50, {61, 222, 240}, {210, 233, 20}},
    {"volumes/HeadMRVolume.mhd", 150, {87, 5, 0}, {167, 3, 0}},
  };
  for(const Row& row : rows) {
    INFO(row.file << " at " << row.iso);
    const TS::Scalar_volume v = TS::read_volume(d + "/" + row.file);
    CHECK(TS::voxel_betti_numbers(v, at_least(row.iso, TS::Connectivity::twenty_six)) == row.fg26);
    CHECK(TS::voxel_betti_numbers(v, at_least(row.iso, TS::Connectivity::six)) == row.fg6);
  }
  // Labels of the frog: the voxels equal to the label, on their bounding box.
  const TS::Scalar_volume frog = TS::read_volume(d + "/volumes/frogtissue.mhd");
  const std::vector<std::tuple<double, B, B>> labels = {{2, {1, 1, 2}, {1, 1, 0}}, {13, {124, 575, 88}, {289, 514, 5}}};
  for(const auto& [label, fg26, fg6] : labels) {
    INFO("frogtissue label " << label);
    const TS::Scalar_volume m = label_mask(frog, label);
    CHECK(TS::voxel_betti_numbers(m, mask_26) == fg26);
    CHECK(TS::voxel_betti_numbers(m, mask_6) == fg6);
  }
}

TEST_CASE("data: simplify_volume with 26-connectivity reaches its target on neghip", "[data][connectivity]")
{
  const std::string d = shared_data();
  if(d.empty()) {
    WARN("shared data folder absent: skipped");
    return;
  }
  const TS::Scalar_volume v = TS::read_volume(d + "/volumes/neghip.slc");
  TS::Shape_simplification_options opt;
  opt.target = TS::Target::betti_numbers({1, 0, 0});
  const auto r = TS::simplify_volume(v, at_least(40, TS::Connectivity::twenty_six), opt);
  INFO(r.mesh_report.to_string());
  CHECK(r.input_betti == std::vector<std::size_t>{9, 11, 2});
  REQUIRE(r.maximal);
  REQUIRE(r.mesh_matches);
  CHECK(r.betti == std::vector<std::size_t>{1, 0, 0});
  CHECK(r.mesh_report.betti == std::array<std::size_t, 3>{{1, 0, 0}});
}
