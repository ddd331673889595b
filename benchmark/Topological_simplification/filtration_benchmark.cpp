// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Lower-star filtrations of smooth random float fields on N^3 grids: the
// package's counting sort against a comparison sort of all cells, and the
// top-cell filtration (26-connectivity) of the same field as N^3 voxels on
// the grid of their (N+1)^3 corners, in the same run. Each case runs in its
// own process so its peak RSS is its own.
//
//   filtration_benchmark [N ...]            default: 128 192 256
//   filtration_benchmark --no-compare [N ...]

#include "benchmark_support.h"

#include <CGAL/topological_simplification.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using namespace toposimp_bench;

int main(int argc, char** argv)
{
  std::vector<std::uint64_t> sizes;
  bool compare = true;
  for(int i = 1; i < argc; ++i) {
    if(std::strcmp(argv[i], "--no-compare") == 0)
      compare = false;
    else
      sizes.push_back(size_argument("filtration_benchmark", argv[i], "filtration_benchmark [--no-compare] [N ...]"));
  }
  if(sizes.empty())
    sizes = {128, 192, 256};

  std::printf("lower-star filtration of a smooth random float field (scale 8 voxels), iso 0\n");
  std::printf("%-6s %-12s %-18s %9s %9s %11s %9s %12s\n", "N", "cells", "method", "time s", "us/cell",
              "peak RSS MB", "B/cell", "filt. B/cell");
  for(std::uint64_t n : sizes) {
    for(int method : compare ? std::vector<int>{0, 1, 2} : std::vector<int>{0, 2}) {
      const std::string row = run_isolated([&]() {
        const std::uint64_t corners = method == 2 ? n + 1 : n;
        const TS::Cubical_complex<3> grid({corners, corners, corners});
        const std::vector<float> field = smooth_random_field(n, 8.0, 42);
        const auto t0 = std::chrono::steady_clock::now();
        const auto f = method == 0   ? TS::make_lower_star_filtration(grid, field)
                       : method == 1 ? TS::internal::make_lower_star_filtration_by_comparison_sort(grid, field)
                                     : TS::make_top_cell_filtration(grid, field);
        const double s = seconds_since(t0);
        const double cells = double(grid.number_of_cells());
        char buf[512];
        std::snprintf(buf, sizeof buf, "%-6llu %-12.0f %-18s %9.2f %9.4f %11.0f %9.1f %12.1f",
                      (unsigned long long)n, cells,
                      method == 0 ? "counting sort" : (method == 1 ? "comparison sort" : "top-cell (26)"), s,
                      1e6 * s / cells, peak_rss_bytes() / 1e6, peak_rss_bytes() / cells,
                      double(f.memory_bytes()) / cells);
        return std::string(buf);
      });
      std::printf("%s\n", row.c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}
