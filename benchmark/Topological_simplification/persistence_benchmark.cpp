// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Persistence of lower-star filtrations on 3D grids, in one run on the same
// inputs: this package (all pairs + generators + co-generators of the
// active pairs), PHAT's twist reduction (default representation) on the same
// boundary matrix, GUDHI's Bitmap_cubical_complex with the same
// vertex-based filtration. Each case runs in its own process, so peak RSS is
// per case; it includes the input field and, for the package, the
// filtration (12 B/cell).
//
//   persistence_benchmark [--sizes 128,192] [--phat-max CELLS] [--gudhi-max CELLS] [--only-ours]

#include "benchmark_support.h"

#include <CGAL/topological_simplification.h>

#include <gudhi/Bitmap_cubical_complex.h>
#include <gudhi/Persistent_cohomology.h>
#include <phat/algorithms/twist_reduction.h>
#include <phat/boundary_matrix.h>
#include <phat/compute_persistence_pairs.h>
#include <phat/persistence_pairs.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using namespace toposimp_bench;

namespace {

struct Case
{
  std::string name;
  std::array<std::uint64_t, 3> dims;
  std::function<std::vector<float>()> field;
  double iso;
  TS::Inside inside;
};

std::vector<float> read_raw(const std::string& path, std::uint64_t n, bool is_float)
{
  std::ifstream in(path, std::ios::binary);
  std::vector<float> v(n);
  if(is_float) {
    in.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * 4));
  } else {
    std::vector<unsigned char> b(n);
    in.read(reinterpret_cast<char*>(b.data()), std::streamsize(n));
    for(std::uint64_t i = 0; i < n; ++i)
      v[i] = float(b[i]);
  }
  if(!in)
    throw std::runtime_error("cannot read " + path);
  return v;
}

std::string row(const char* method, double seconds, double cells, const std::string& extra)
{
  const double rss = peak_rss_bytes();
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-8s %9.3f %8.3f %9.0f %7.1f  %s", method, seconds, 1e6 * seconds / cells, rss / 1048576.0,
                rss / cells, extra.c_str());
  return buf;
}

using Gudhi_bitmap = Gudhi::cubical_complex::Bitmap_cubical_complex<Gudhi::cubical_complex::Bitmap_cubical_complex_base<double>>;

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::uint64_t> sizes = {128, 192};
  // PHAT holds about 100 B/cell and GUDHI about 60 B/cell: 192^3 (56 M cells)
  // fits in this machine's 24 GB, 256^3 (133 M) would not for PHAT.
  double phat_max = 60e6, gudhi_max = 60e6;
  bool only_ours = false;
  const char* usage = "persistence_benchmark [--sizes 128,192] [--phat-max CELLS] [--gudhi-max CELLS] [--only-ours]";
  for(int i = 1; i < argc; ++i) {
    if(!std::strcmp(argv[i], "--sizes") && i + 1 < argc) {
      sizes.clear();
      for(char* s = std::strtok(argv[++i], ","); s; s = std::strtok(nullptr, ","))
        sizes.push_back(size_argument("persistence_benchmark", s, usage));
    } else if(!std::strcmp(argv[i], "--phat-max") && i + 1 < argc)
      phat_max = number_argument("persistence_benchmark", argv[++i], 0, 1e12, usage);
    else if(!std::strcmp(argv[i], "--gudhi-max") && i + 1 < argc)
      gudhi_max = number_argument("persistence_benchmark", argv[++i], 0, 1e12, usage);
    else if(!std::strcmp(argv[i], "--only-ours"))
      only_ours = true;
    else {
      std::fprintf(stderr, "persistence_benchmark: unknown or incomplete option '%s'; usage: %s\n", argv[i], usage);
      return 2;
    }
  }
  if(sizes.empty()) {
    std::fprintf(stderr, "persistence_benchmark: --sizes needs at least one size; usage: %s\n", usage);
    return 2;
  }

  std::vector<Case> cases;
  for(std::uint64_t n : sizes)
    for(double scale : {4.0, 12.0})
      cases.push_back({"noise " + std::to_string(n) + "^3 s" + std::to_string(int(scale)), {n, n, n},
                       [n, scale]() { return smooth_random_field(n, scale, 42); }, 0.0, TS::Inside::below});
  const std::string dir = "/work/shared/data/converted/";
  struct Vol
  {
    const char* file;
    std::array<std::uint64_t, 3> dims;
    bool is_float;
    double iso;
  };
  for(const Vol& v : {Vol{"neghip_66x66x66_uint8.raw", {66, 66, 66}, false, 40},
                      Vol{"ironProt_68x68x68_uint8.raw", {68, 68, 68}, false, 128},
                      Vol{"hydrogen_64x64x64_float32le.raw", {64, 64, 64}, true, 0.1},
                      Vol{"vase_115x101x75_uint8.raw", {115, 101, 75}, false, 100}}) {
    const std::string path = dir + v.file;
    if(!std::ifstream(path))
      continue;
    const std::uint64_t n = v.dims[0] * v.dims[1] * v.dims[2];
    const bool f = v.is_float;
    cases.push_back({std::string(v.file).substr(0, std::string(v.file).find('_')) + " iso " + std::to_string(v.iso).substr(0, 4),
                     v.dims, [path, n, f]() { return read_raw(path, n, f); }, v.iso, TS::Inside::above});
  }

  std::printf("persistence of lower-star filtrations (Release; \"ours\" with its default threads: two where the machine\n"
              "has them: apparent pairs and dimension 0 beside dimension 2, co-generators beside generators;\n"
              "\"ours-1t\" on one thread; PHAT and GUDHI on one); peak RSS per case, own process; ratios against \"ours\"\n");
  std::printf("%-22s %10s %-8s %9s %8s %9s %7s  %s\n", "case", "cells", "method", "time s", "us/cell", "peak MB", "B/cell",
              "notes");
  for(const Case& c : cases) {
    const TS::Cubical_complex<3> grid(c.dims);
    const double cells = double(grid.number_of_cells());
    double ours_seconds = 0;
    // 0 ours, 1 ours on one thread, 2 PHAT, 3 GUDHI
    for(int method = 0; method < (only_ours ? 2 : 4); ++method) {
      if(method == 2 && cells > phat_max) {
        std::printf("%-22s %10.0f %-8s skipped (> %.0f cells)\n", c.name.c_str(), cells, "PHAT", phat_max);
        continue;
      }
      if(method == 3 && cells > gudhi_max) {
        std::printf("%-22s %10.0f %-8s skipped (> %.0f cells)\n", c.name.c_str(), cells, "GUDHI", gudhi_max);
        continue;
      }
      const std::string out = run_isolated([&]() -> std::string {
        std::vector<float> field = c.field();
        if(method == 3) {
          // GUDHI: the same vertex-based lower-star values on every cell.
          const auto F = TS::make_lower_star_filtration(grid, field, c.iso, c.inside);
          std::vector<float>().swap(field);
          std::vector<unsigned> sz;
          std::size_t tops = 1;
          for(int i = 0; i < 3; ++i) {
            sz.push_back(unsigned(c.dims[i] - 1));
            tops *= sz.back();
          }
          std::vector<double> times(F.size());
          for(std::size_t x = 0; x < F.size(); ++x)
            times[x] = F.time(x);
          Gudhi_bitmap b(sz, std::vector<double>(tops, 0.0));
          for(std::size_t x = 0; x < times.size(); ++x)
            b.get_cell_data(x) = times[x];
          std::vector<double>().swap(times);
          const auto t0 = std::chrono::steady_clock::now();
          b.initialize_simplex_associated_to_key();
          Gudhi::persistent_cohomology::Persistent_cohomology<Gudhi_bitmap, Gudhi::persistent_cohomology::Field_Zp> pcoh(b);
          pcoh.init_coefficients(2);
          pcoh.compute_persistent_cohomology(0.0);
          const double s = seconds_since(t0);
          std::size_t count = 0;
          for(int d = 0; d <= 3; ++d)
            count += pcoh.intervals_in_dimension(d).size();
          return row("GUDHI", s, cells, std::to_string(count) + " intervals with persistence > 0");
        }
        const auto F = TS::make_lower_star_filtration(grid, field, c.iso, c.inside);
        std::vector<float>().swap(field);
        if(method == 2) {
          // PHAT: the boundary matrix in filtration order; only the reduction is timed.
          phat::boundary_matrix<> m;
          m.set_num_cols(phat::index(F.size()));
          std::vector<phat::index> col;
          for(std::size_t p = 0; p < F.size(); ++p) {
            col.clear();
            grid.for_each_facet(F.cell(p), [&](std::uint64_t f) { col.push_back(phat::index(F.position(f))); });
            std::sort(col.begin(), col.end());
            m.set_dim(phat::index(p), phat::dimension(grid.cell_dimension(F.cell(p))));
            m.set_col(phat::index(p), col);
          }
          const auto t0 = std::chrono::steady_clock::now();
          phat::persistence_pairs pairs;
          phat::compute_persistence_pairs<phat::twist_reduction>(pairs, m);
          const double s = seconds_since(t0);
          return row("PHAT", s, cells, std::to_string(pairs.get_num_pairs()) + " pairs");
        }
        TS::Persistence_options options;
        options.threads = method == 1 ? 1 : 0;
        const auto t0 = std::chrono::steady_clock::now();
        const auto per = TS::compute_persistence(grid, F, options);
        const double s = seconds_since(t0);
        const auto& st = per.statistics();
        const auto b = per.betti_numbers();
        std::size_t gen = 0;
        for(int k = 0; k < 3; ++k)
          for(std::size_t i : per.active_pairs(k))
            gen += per.generator(i).size() + per.cogenerator(i).size();
        char extra[512];
        std::snprintf(extra, sizeof extra,
                      "%zu pairs; betti %zu,%zu,%zu; gen+cogen %zu cells; setup %.2f uf %.2f red %.2f pairs %.2f gen %.2f s (uf0 %.2f top %.2f mid %.2f comid %.2f); "
                      "apparent %zu stored %zu cols %zu entries; own peak %.1f B/cell",
                      per.pairs().size(), b[0], b[1], b[2], gen, st.setup_seconds, st.union_find_seconds,
                      st.reduction_seconds, st.pairs_seconds, st.generators_seconds, st.generator_seconds_by_kind[0], st.generator_seconds_by_kind[1], st.generator_seconds_by_kind[2], st.generator_seconds_by_kind[3], st.apparent_pairs, st.stored_columns,
                      st.stored_entries, (double(st.peak_bytes) + double(F.memory_bytes())) / cells);
        if(method == 1)
          return row("ours-1t", s, cells, extra);
        return "ours:" + std::to_string(s) + "\n" + row("ours", s, cells, extra);
      });
      std::string text = out;
      if(text.rfind("ours:", 0) == 0) {
        ours_seconds = std::atof(text.c_str() + 5);
        text = text.substr(text.find('\n') + 1);
      } else if(ours_seconds > 0) {
        const double s = std::atof(text.c_str() + 9);
        char r[96];
        if(method == 3) // the goal is stated as ours over GUDHI's time
          std::snprintf(r, sizeof r, "  [%.1fx ours; ours/GUDHI %.3f]", s / ours_seconds, ours_seconds / s);
        else
          std::snprintf(r, sizeof r, "  [%.1fx ours]", s / ours_seconds);
        text += r;
      }
      std::printf("%-22s %10.0f %s\n", c.name.c_str(), cells, text.c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}
