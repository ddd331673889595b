// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A label map of N^3 voxels with L labels, each a noisy blob or a noisy solid
// torus, every label simplified by simplify_label_map() (blobs to (1, 0, 0),
// tori to (1, 1, 0)), against one whole-volume run in the same process: the
// union of the labels as one mask through simplify_volume() with its
// distance filtration and its voxels, to (1, *, *).
//
//   label_map_benchmark [N [L]]   default: 256 50

#include "benchmark_support.h"

#include <CGAL/Topological_simplification/shapes/mask_filtration.h>
#include <CGAL/Topological_simplification/shapes/simplify_label_map.h>
#include <CGAL/Topological_simplification/shapes/simplify_volume.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using namespace toposimp_bench;

namespace {

struct Object
{
  double x, y, z, r;
  bool torus;
};

// Objects on a jittered lattice, so that they do not overlap; every voxel
// takes the first object whose noisy field is negative there.
TS::Scalar_volume label_map(std::uint64_t n, int labels, std::vector<Object>& objects)
{
  const int per_axis = int(std::ceil(std::cbrt(double(labels))));
  const double cell = double(n) / per_axis;
  std::mt19937 rng(50);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for(int l = 0; l < labels; ++l) {
    const int a = l % per_axis, b = (l / per_axis) % per_axis, c = l / (per_axis * per_axis);
    objects.push_back({(a + 0.5 + u(rng)) * cell, (b + 0.5 + u(rng)) * cell, (c + 0.5 + u(rng)) * cell,
                       0.3 * cell, l % 3 == 0});
  }
  const std::vector<float> noise = smooth_random_field(n, 3.0, 77);
  TS::Scalar_volume v;
  v.size = {{n, n, n}};
  v.source_type = "uint8";
  v.values.assign(std::size_t(n * n * n), 0.0);
  std::size_t at = 0;
  for(std::uint64_t k = 0; k < n; ++k)
    for(std::uint64_t j = 0; j < n; ++j)
      for(std::uint64_t i = 0; i < n; ++i, ++at) {
        const int a = std::min(per_axis - 1, int(double(i) / cell)), b = std::min(per_axis - 1, int(double(j) / cell)),
                  c = std::min(per_axis - 1, int(double(k) / cell));
        const int l = a + per_axis * (b + per_axis * c);
        if(l >= labels)
          continue;
        const Object& o = objects[std::size_t(l)];
        const double dx = double(i) - o.x, dy = double(j) - o.y, dz = double(k) - o.z;
        const double d = o.torus ? std::hypot(std::hypot(dx, dy) - o.r, dz) - 0.4 * o.r
                                 : std::sqrt(dx * dx + dy * dy + dz * dz) - o.r;
        if(d + 0.25 * o.r * noise[at] < 0)
          v.values[at] = double(l + 1);
      }
  return v;
}

} // namespace

int main(int argc, char** argv)
{
  const char* usage = "label_map_benchmark [N [L]]";
  const std::uint64_t n = argc > 1 ? size_argument(argv[0], argv[1], usage) : 256;
  const int labels = argc > 2 ? int(size_argument(argv[0], argv[2], usage)) : 50;
  std::vector<Object> objects;
  const TS::Scalar_volume map = label_map(n, labels, objects);

  TS::Label_map_simplification_options lopt;
  for(int l = 0; l < labels; ++l)
    lopt.labels.emplace_back(l + 1, TS::Target::betti_numbers({1, objects[std::size_t(l)].torus ? 1u : 0u, 0}));
  auto t0 = std::chrono::steady_clock::now();
  const TS::Label_map_simplification_result r = TS::simplify_label_map(map, lopt);
  const double t_labels = seconds_since(t0);
  std::size_t verified = 0, changed = 0;
  for(const auto& l : r.per_label) {
    verified += l.written && l.result.success();
    changed += l.result.voxels.voxels_cut + l.result.voxels.voxels_filled;
    if(!(l.written && l.result.success())) {
      const auto& b = l.result.input_betti;
      const auto& a = l.result.betti;
      std::printf("  label %lld: (%zu, %zu, %zu) -> (%zu, %zu, %zu), %s; %s\n", l.label, b[0], b[1], b[2], a[0], a[1],
                  a[2], l.result.maximal ? "maximal" : l.result.reason.c_str(),
                  l.result.voxels.attempts.empty() ? "" : l.result.voxels.attempts.back().c_str());
    }
  }

  // One whole-volume run: the union of the labels as one mask.
  t0 = std::chrono::steady_clock::now();
  TS::Scalar_volume mask = map;
  for(double& x : mask.values)
    x = x != 0 ? 1.0 : 0.0;
  TS::Shape_simplification_options o;
  o.target.set(0, TS::Dimension_target::count(1));
  o.contour = false;
  o.voxels = true;
  const auto whole = TS::simplify_volume(TS::mask_distance_field(mask, TS::Level_set{0.5, TS::Inside::above}),
                                         TS::Level_set{}, o);
  const double t_whole = seconds_since(t0);
  std::printf("label map %llu^3, %d labels: %zu verified, %zu voxels changed, %.2f s\n",
              static_cast<unsigned long long>(n), labels, verified, changed, t_labels);
  std::printf("one whole-volume run (the union as one mask, to (1, *, *)): %s, %.2f s\n",
              whole.success() ? "verified" : "NOT verified", t_whole);
  std::printf("all labels / one whole-volume run: %.2fx\n", t_labels / t_whole);
  return verified == std::size_t(labels) ? 0 : 1;
}
