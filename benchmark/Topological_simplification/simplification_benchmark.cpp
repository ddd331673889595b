// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// All of Step 2 (Algorithm 1: persistence, skeletons, cuts and fills,
// selection, migration, every iteration) on smooth noisy fields down to a
// trivial target, against persistence alone on the same filtration, in the
// same run: three rounds of persistence alone then Step 2, each in its own
// process (so that its peak RSS is its own); the ratio is that of the
// medians (the load of a shared host drifts within a run, and a single run
// of persistence alone can be off by a quarter).
//
//   simplification_benchmark [N ...]     default: 128 192

#include "benchmark_support.h"

#include <CGAL/topological_simplification.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using namespace toposimp_bench;

int main(int argc, char** argv)
{
  std::vector<std::uint64_t> sizes;
  for(int i = 1; i < argc; ++i)
    sizes.push_back(size_argument("simplification_benchmark", argv[i], "simplification_benchmark [N ...]"));
  if(sizes.empty())
    sizes = {128, 192};
  std::printf("Step 2 on a smooth random float field (scale 6 voxels, iso 0), target (1, 0, 0)\n");
  for(std::uint64_t n : sizes) {
    // Persistence alone, timed in a process of its own (one round).
    auto alone = [&]() {
      return run_isolated([&]() {
        const TS::Cubical_complex<3> grid({n, n, n});
        const std::vector<float> field = smooth_random_field(n, 6.0, 7);
        const auto f = TS::make_lower_star_filtration(grid, field);
        const auto t0 = std::chrono::steady_clock::now();
        TS::Persistence<TS::Cubical_complex<3>> P(grid, f);
        const double s = seconds_since(t0);
        const double cells = double(grid.number_of_cells());
        const auto b = P.betti_numbers();
        char buf[512];
        std::snprintf(buf, sizeof buf,
                      "%.6f\tN=%llu cells=%.0f betti=(%zu,%zu,%zu)\n  persistence alone (pairs + generators): %.2f s, "
                      "%.3f us/cell, peak RSS %.0f MB (%.1f B/cell)",
                      s, (unsigned long long)n, cells, b[0], b[1], b[2], s, 1e6 * s / cells, peak_rss_bytes() / 1e6,
                      peak_rss_bytes() / cells);
        return std::string(buf);
      });
    };
    // "seconds<TAB>text" from a child: the seconds (0 if missing) and the text.
    auto split = [](const std::string& out, double& seconds) {
      const std::size_t tab = out.find('\t');
      seconds = tab == std::string::npos ? 0 : std::strtod(out.c_str(), nullptr);
      return tab == std::string::npos ? out : out.substr(tab + 1);
    };
    auto step = [&]() {
      return run_isolated([&]() {
        const TS::Cubical_complex<3> grid({n, n, n});
        const std::vector<float> field = smooth_random_field(n, 6.0, 7);
        auto f = TS::make_lower_star_filtration(grid, field);
        const double cells = double(grid.number_of_cells());
        const auto t0 = std::chrono::steady_clock::now();
        // Handed over, as the pipelines do: simplify() works in place.
        const auto r = TS::simplify(grid, std::move(f), TS::Target::betti_numbers({1, 0, 0}),
                                    CGAL::parameters::validate_input_filtration(false));
        const double s = seconds_since(t0);
        char buf[512];
        std::snprintf(buf, sizeof buf, "%.6f\t", s);
        std::string out = buf;
        std::snprintf(buf, sizeof buf, "  Step 2 (simplify): %.2f s, %.3f us/cell, peak RSS %.0f MB (%.1f B/cell), %s\n",
                      s, 1e6 * s / cells, peak_rss_bytes() / 1e6, peak_rss_bytes() / cells,
                      r.maximal ? "maximal" : ("NOT maximal: " + r.reason).c_str());
        out += buf;
        std::snprintf(buf, sizeof buf, "  %-4s %-16s %-14s %-11s %8s %8s %8s %8s %8s %8s\n", "it", "minor b0/b1/b2",
                      "cuts/fills", "selected", "pers s", "skel s", "cand s", "select s", "migr s", "betti s");
        out += buf;
        for(const auto& it : r.iterations) {
          char minor[64], cand[64], sel[64];
          std::snprintf(minor, sizeof minor, "%zu/%zu/%zu", it.minor[0], it.minor[1], it.minor[2]);
          std::snprintf(cand, sizeof cand, "%zu/%zu", it.candidate_cuts, it.candidate_fills);
          std::snprintf(sel, sizeof sel, "%zu/%zu", it.selected_cuts, it.selected_fills);
          const std::string notes = std::string(it.from_betti_numbers ? "  (from the Betti check)" : "") +
                                    (it.skipped_dimension_0 ? "  (persistence without dimension 0)" : "") +
                                    (it.partial_skeletons ? "  (partial skeletons)" : "");
          std::snprintf(buf, sizeof buf, "  %-4zu %-16s %-14s %-11s %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f%s\n", it.iteration,
                        minor, cand, sel, it.seconds_persistence, it.seconds_skeletons, it.seconds_candidates,
                        it.seconds_selection, it.seconds_migration, it.seconds_betti_check, notes.c_str());
          out += buf;
        }
        return out;
      });
    };
    constexpr int rounds = 3;
    std::vector<double> alone_s, step_s;
    for(int round = 0; round < rounds; ++round) {
      double a = 0, t = 0;
      const std::string pa = split(alone(), a);
      // The header line once, then only the timing line of each round.
      std::printf("%s\n", round == 0 ? pa.c_str() : ("  persistence alone, round " + std::to_string(round + 1) + ":" +
                                                      pa.substr(pa.find(':', pa.find("alone")) + 1)).c_str());
      const std::string st = split(step(), t);
      std::printf("%s", round == 0 ? st.c_str() : st.substr(0, st.find('\n') + 1).c_str());
      std::fflush(stdout);
      if(a > 0 && t > 0) {
        alone_s.push_back(a);
        step_s.push_back(t);
      }
    }
    if(alone_s.size() == std::size_t(rounds)) {
      std::sort(alone_s.begin(), alone_s.end());
      std::sort(step_s.begin(), step_s.end());
      const double step_median = step_s[rounds / 2], alone_median = alone_s[rounds / 2];
      std::printf("  Step 2 / persistence alone (medians of %d rounds: %.2f s / %.2f s): %.2fx\n", rounds, step_median,
                  alone_median, step_median / alone_median);
    }
    std::fflush(stdout);
  }
  return 0;
}
