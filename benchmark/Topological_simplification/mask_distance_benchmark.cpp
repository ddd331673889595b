// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Binary masks: signed_distance_to_mask() timed at N^3 on one and two
// threads (wall and CPU time), and the noisy solid torus of issue 27 at M^3
// (a torus' signed distance plus value noise, thresholded to 0/1; also with
// 1 % of the voxels flipped) simplified to (1, 1, 0) on its smooth field,
// on the 0/1 mask and on the mask's distance field: the cells each run
// changes, and the voxels of the written mask that differ from the input.
//
//   mask_distance_benchmark [N [M]]   default: 256 96

#include "benchmark_support.h"

#include <CGAL/Topological_simplification/filtration/signed_distance.h>
#include <CGAL/Topological_simplification/shapes/mask_filtration.h>
#include <CGAL/Topological_simplification/shapes/simplify_volume.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using namespace toposimp_bench;

namespace {

// The torus around the z axis, radii 0.3 n and 0.1 n, plus value noise of
// amplitude 0.08 n and features about n / 16 wide: below 0 is the shape.
TS::Scalar_volume noisy_torus(std::uint64_t n, double amplitude = 0.08)
{
  TS::Scalar_volume v;
  v.size = {{n, n, n}};
  const std::vector<float> noise = smooth_random_field(n, double(n) / 16, 27);
  v.values.resize(noise.size());
  const double c = double(n - 1) / 2, R = 0.3 * double(n), r = 0.1 * double(n);
  for(std::uint64_t k = 0; k < n; ++k)
    for(std::uint64_t j = 0; j < n; ++j)
      for(std::uint64_t i = 0; i < n; ++i) {
        const std::size_t at = std::size_t(i + n * (j + n * k));
        const double x = double(i) - c, y = double(j) - c, z = double(k) - c;
        v.values[at] = std::hypot(std::hypot(x, y) - R, z) - r + amplitude * double(n) * noise[at];
      }
  return v;
}

TS::Scalar_volume thresholded(const TS::Scalar_volume& field)
{
  TS::Scalar_volume m = field;
  for(double& x : m.values)
    x = x < 0 ? 1.0 : 0.0;
  m.source_type = "uint8";
  return m;
}

void run(const char* what, const TS::Scalar_volume& v, const TS::Level_set& level)
{
  TS::Shape_simplification_options o;
  o.target = TS::Target::betti_numbers({1, 1, 0});
  o.voxels = true;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = TS::simplify_volume(v, level, o);
  const auto& b = r.input_betti;
  std::printf("  %-28s input (%zu, %zu, %zu)  changed %8zu cells (cut %7zu, filled %7zu), %8zu voxels on the %s grid"
              "  %s  %.2f s\n", what, b[0], b[1], b[2], r.cut_cells + r.filled_cells, r.cut_cells, r.filled_cells,
              r.voxels.voxels_cut + r.voxels.voxels_filled,
              r.voxels.grid == TS::Simplified_voxels::Grid::input ? "input" : "DOUBLED",
              r.success() ? "verified" : "NOT verified", seconds_since(t0));
}

void time_transform(std::size_t n)
{
  const TS::Scalar_volume field = noisy_torus(n);
  std::vector<std::uint8_t> mask(field.values.size());
  for(std::size_t i = 0; i < mask.size(); ++i)
    mask[i] = field.values[i] < 0 ? 1 : 0;
  for(std::size_t threads : {1, 2}) {
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = cpu_seconds();
    const auto f = TS::signed_distance_to_mask<3>(mask, {{n, n, n}}, {{1.0, 0.8, 1.2}}, threads);
    std::printf("signed_distance_to_mask %zu^3, %zu thread(s): %.3f s wall, %.3f s CPU, %.1f ns/voxel\n", n,
                threads, seconds_since(t0), cpu_seconds() - cpu0, 1e9 * seconds_since(t0) / double(f.size()));
  }
}

} // namespace

int main(int argc, char** argv)
{
  const char* usage = "mask_distance_benchmark [N [M]]";
  const std::size_t n = argc > 1 ? std::size_t(size_argument(argv[0], argv[1], usage)) : 256;
  const std::uint64_t m = argc > 2 ? size_argument(argv[0], argv[2], usage) : 96;
  time_transform(n);

  const TS::Level_set mask_level{0.5, TS::Inside::above};
  const TS::Scalar_volume field = noisy_torus(m);
  const TS::Scalar_volume mask = thresholded(field);
  std::printf("noisy torus %llu^3, target (1, 1, 0):\n", static_cast<unsigned long long>(m));
  run("smooth field", field, TS::Level_set{});
  run("0/1 mask", mask, mask_level);
  run("mask's distance field", TS::mask_distance_field(mask, mask_level), TS::Level_set{});

  TS::Scalar_volume specks = mask; // 1 % of the voxels flipped
  std::mt19937 rng(96);
  std::uniform_real_distribution<double> u(0, 1);
  for(double& x : specks.values)
    if(u(rng) < 0.01)
      x = 1 - x;
  std::printf("the same mask with 1 %% of its voxels flipped:\n");
  run("0/1 mask", specks, mask_level);
  run("mask's distance field", TS::mask_distance_field(specks, mask_level), TS::Level_set{});
  return 0;
}
