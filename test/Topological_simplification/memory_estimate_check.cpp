// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// simplify_volume()'s memory estimate against its measured peak at three
// sizes of two kinds of field (smooth noise of scale 8: many features; a
// torus: one), each run in a child process so that its peak is its own:
// within ±15 %. The tool's allocator (huge pages for large arrays), as in
// the runs the estimate was fitted on. A program of its own (CTest label
// heavy): under a sanitizer, memory is not the product's.

#include "benchmark_support.h" // the benchmarks' field, child processes and peak RSS

#include <CGAL/Topological_simplification/shapes/memory_estimate.h>
#include <CGAL/Topological_simplification/shapes/simplify_volume.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace TS = CGAL::Topological_simplification;

namespace {

TS::Scalar_volume field(const std::string& kind, std::uint64_t n)
{
  TS::Scalar_volume v;
  v.dimension = 3;
  v.size = {n, n, n};
  v.source_type = "float32";
  if(kind == "noise") {
    const auto f = toposimp_bench::smooth_random_field(n, 8.0, 5);
    v.values.assign(f.begin(), f.end());
    return v;
  }
  v.values.resize(n * n * n);
  for(std::uint64_t z = 0; z < n; ++z)
    for(std::uint64_t y = 0; y < n; ++y)
      for(std::uint64_t x = 0; x < n; ++x) {
        const double X = double(x) / double(n) - 0.5, Y = double(y) / double(n) - 0.5, Z = double(z) / double(n) - 0.5;
        const double q = std::sqrt(X * X + Y * Y) - 0.3;
        v.values[(z * n + y) * n + x] = std::sqrt(q * q + Z * Z) - 0.1 + 0.01 * std::sin(40 * X) * std::cos(37 * Y);
      }
  return v;
}

} // namespace

int main()
{
  int failures = 0;
  for(const std::string kind : {"noise", "torus"})
    for(std::uint64_t n : {64, 96, 128}) {
      const std::string line = toposimp_bench::run_isolated([&] {
        const TS::Scalar_volume v = field(kind, n);
        const double before = toposimp_bench::peak_rss_bytes();
        TS::Shape_simplification_options o;
        o.target = TS::Target::betti_numbers({1, 0, 0});
        const auto r = TS::simplify_volume(v, TS::Level_set{0, TS::Inside::below}, o);
        const double added = toposimp_bench::peak_rss_bytes() - before, estimate = double(r.memory_estimate.bytes);
        const double error = estimate / added - 1;
        char buf[256];
        std::snprintf(buf, sizeof buf, "%s %s %llu^3: measured %.1f MB, estimated %.1f MB (%+.1f %%)%s",
                      std::abs(error) <= 0.15 ? "ok  " : "FAIL", kind.c_str(), static_cast<unsigned long long>(n),
                      added / 1e6, estimate / 1e6, 100 * error, r.success() ? "" : ", not simplified");
        return std::string(buf);
      });
      std::printf("%s\n", line.c_str());
      failures += line.compare(0, 2, "ok") != 0;
    }
  return failures ? 1 : 0;
}
