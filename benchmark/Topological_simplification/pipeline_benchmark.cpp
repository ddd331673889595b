// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// End to end for volumes (read, Step 1, Step 2, Step 3, checks, write) on
// smooth random fields down to (1, 0, 0), and on the volumes of
// ../shared/data/converted when present. Prints the time of every phase and
// the peak RSS at its end, µs/cell, peak RSS and bytes per cell, and the
// memory estimate against the peak's growth; each case in its own process.
// `ct` adds a synthetic trunk CT of 512 x 512 x 400 uint16 samples
// (ct_phantom.h; 847 M cells), thresholded at bone; `ct=NXxNYxNZ` another size.
//
//   pipeline_benchmark [N ... | ct | ct=NXxNYxNZ ...]      default: 128 192 256 ct

#include "benchmark_support.h"
#include "roughness_lines.h"
#include "ct_phantom.h"

#include <CGAL/Topological_simplification/shapes/io/read_volume.h>
#include <CGAL/Topological_simplification/shapes/io/write_mesh.h>
#include <CGAL/Topological_simplification/shapes/simplify_volume.h>
#include <CGAL/Topological_simplification/shapes/io/write_volume.h>
#include <CGAL/Topological_simplification/shapes/mesh_roughness.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using namespace toposimp_bench;

namespace {

std::string run_case(const std::string& name, const std::function<TS::Scalar_volume()>& make, double iso,
                     TS::Inside inside)
{
  // A case that fails (a refusal for memory, say) still names itself.
  const std::string row = run_isolated([&]() {
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = cpu_seconds();
    const TS::Scalar_volume volume = make();
    const double t_read = seconds_since(t0), peak_before = peak_rss_bytes();
    TS::Shape_simplification_options opt;
    opt.target = TS::Target::betti_numbers({1, 0, 0});
    // TOPOSIMP_BENCH_VOXELS=1: the volume output too, its phase and its writing timed apart.
    const bool voxels = std::getenv("TOPOSIMP_BENCH_VOXELS") != nullptr;
    opt.voxels = voxels;
    // TOPOSIMP_BENCH_NO_SMOOTHING=1: Step 3 without its smoothing (to compare).
    opt.smoothing.enabled = std::getenv("TOPOSIMP_BENCH_NO_SMOOTHING") == nullptr;
    opt.smoothing.measure_roughness = true; // timed apart
    const auto r = TS::simplify_volume(volume, TS::Level_set{iso, inside}, opt);
    const auto t1 = std::chrono::steady_clock::now();
    // TOPOSIMP_BENCH_KEEP=dir keeps every case's mesh (to compare two builds).
    const char* keep = std::getenv("TOPOSIMP_BENCH_KEEP");
    std::string file = name;
    std::replace(file.begin(), file.end(), ' ', '_');
    const std::string out = keep ? std::string(keep) + "/" + file + ".ply"
                                 : std::string(std::filesystem::temp_directory_path() / "toposimp_pipeline_benchmark.ply");
    TS::write_mesh(out, r.mesh);
    const double t_write = seconds_since(t1);
    const auto t2 = std::chrono::steady_clock::now();
    if(voxels)
      TS::write_volume(std::string(std::filesystem::temp_directory_path() / "toposimp_pipeline_benchmark.nii.gz"),
                       TS::simplified_voxel_volume(volume, r.voxels));
    const double t_write_volume = seconds_since(t2), total = seconds_since(t0), cpu = cpu_seconds() - cpu0;
    double t_voxels = 0;
    for(const auto& p : r.phases)
      if(p.name == "voxels")
        t_voxels = p.seconds;
    const double cells = double(r.cells);
    std::string phases;
    char buf[256];
    std::snprintf(buf, sizeof buf, " read %.2f", t_read);
    phases += buf;
    for(const auto& p : r.phases) { // with the process's peak at the phase's end
      std::snprintf(buf, sizeof buf, " | %s %.2f (%.0f MB)", p.name.c_str(), p.seconds, double(p.peak_resident_bytes) / 1e6);
      phases += buf;
    }
    std::snprintf(buf, sizeof buf, " | write %.2f", t_write);
    phases += buf;
    if(voxels) {
      const double rest = total - t_voxels - t_write_volume;
      std::snprintf(buf, sizeof buf,
                    " | write volume %.2f\n     volume output (voxels + write volume) %.2f s = %.1f %% of the rest; %s "
                    "grid, %zu voxels changed, %s",
                    t_write_volume, t_voxels + t_write_volume, 100 * (t_voxels + t_write_volume) / rest,
                    r.voxels.grid == TS::Simplified_voxels::Grid::input ? "input" : "DOUBLED",
                    r.voxels.voxels_cut + r.voxels.voxels_filled, r.voxels.matches ? "verified" : "NOT VERIFIED");
      phases += buf;
    }
    std::snprintf(buf, sizeof buf, "\n     %zu iterations, %zu cells cut, %zu filled, mesh %zu vertices | cpu",
                  r.iterations, r.cut_cells, r.filled_cells, r.mesh_report.vertices);
    phases += buf;
    const double added = peak_rss_bytes() - peak_before, estimate = double(r.memory_estimate.bytes);
    std::snprintf(buf, sizeof buf, " %.2f s = %.3f us/cell | memory estimate %.0f MB, added %.0f MB (%+.1f %%)", cpu,
                  1e6 * cpu / cells, estimate / 1e6, added / 1e6, 100 * (estimate / added - 1));
    phases += buf;
    // Are the cuts and fills rougher than the surface left alone, and what did the smoothing do?
    phases += roughness_lines(r, total - t_read - t_write);
    // TOPOSIMP_BENCH_ITERATIONS=1: the phases of every iteration of Algorithm 1.
    if(std::getenv("TOPOSIMP_BENCH_ITERATIONS"))
      for(const auto& it : r.iteration_reports) {
        std::snprintf(buf, sizeof buf,
                      "\n      it %zu: pers %.2f skel %.2f cand %.2f sel %.2f migr %.2f; cuts %zu fills %zu "
                      "conflicts %zu cut %zu filled %zu",
                      it.iteration, it.seconds_persistence, it.seconds_skeletons, it.seconds_candidates,
                      it.seconds_selection, it.seconds_migration, it.selected_cuts, it.selected_fills, it.conflicts,
                      it.cells_cut, it.cells_filled);
        phases += buf;
      }
    char line[4096];
    std::snprintf(line, sizeof line,
                  "%-22s %11.0f  (%zu,%zu,%zu)->(%zu,%zu,%zu) %-3s %8zu %7.1f %7.3f %8.0f %6.1f  %s\n    %s",
                  name.c_str(), cells, r.input_betti[0], r.input_betti[1], r.input_betti[2], r.betti[0], r.betti[1],
                  r.betti[2], r.success() ? "ok" : "NO", r.mesh_report.faces, total, 1e6 * total / cells,
                  peak_rss_bytes() / 1e6, peak_rss_bytes() / cells, r.mesh_matches ? "mesh verified" : "MESH CHECK FAILED",
                  phases.c_str());
    return std::string(line);
  });
  return row.rfind("error: ", 0) == 0 ? name + ": " + row : row;
}

// The phantom of `ct` and of the default run: a clinical trunk CT's size.
const std::array<std::uint64_t, 3> clinical_ct_size = {512, 512, 400};

// `ct` or `ct=NXxNYxNZ`: the phantom's size; false for any other argument.
bool ct_argument(const std::string& arg, std::array<std::uint64_t, 3>& size)
{
  size = clinical_ct_size;
  if(arg == "ct")
    return true;
  if(arg.rfind("ct=", 0) != 0)
    return false;
  unsigned long long x = 0, y = 0, z = 0;
  char end = 0;
  if(std::sscanf(arg.c_str() + 3, "%llux%llux%llu%c", &x, &y, &z, &end) != 3 || x < 8 || y < 8 || z < 8 ||
     x > 4096 || y > 4096 || z > 4096) {
    std::fprintf(stderr, "pipeline_benchmark: '%s' is not ct=NXxNYxNZ with sizes in [8, 4096]\n", arg.c_str());
    std::exit(2);
  }
  size = {x, y, z};
  return true;
}

} // namespace

int main(int argc, char** argv)
{
  const char* usage = "pipeline_benchmark [N ... | ct | ct=NXxNYxNZ ...]";
  std::vector<std::uint64_t> sizes;
  std::vector<std::array<std::uint64_t, 3>> cts;
  for(int i = 1; i < argc; ++i) {
    std::array<std::uint64_t, 3> ct;
    if(ct_argument(argv[i], ct))
      cts.push_back(ct);
    else
      sizes.push_back(size_argument("pipeline_benchmark", argv[i], usage));
  }
  if(argc == 1) {
    sizes = {128, 192, 256};
    cts = {clinical_ct_size};
  }
  std::printf("volume -> (1,0,0) -> checked mesh; times in seconds\n");
  std::printf("%-22s %11s  %-22s %-3s %8s %7s %7s %8s %6s\n", "input", "cells", "Betti in->out", "", "faces",
              "total s", "us/cell", "peak MB", "B/cell");
  for(std::uint64_t n : sizes) {
    const auto row = run_case("noise " + std::to_string(n) + "^3 (scale 8)", [n]() {
      TS::Scalar_volume v;
      v.dimension = 3;
      v.size = {n, n, n};
      v.source_type = "float32";
      const auto f = smooth_random_field(n, 8.0, 5);
      v.values.assign(f.begin(), f.end());
      return v;
    }, 0.0, TS::Inside::below);
    std::printf("%s\n", row.c_str());
    std::fflush(stdout);
  }
  for(const auto& ct : cts) {
    const std::string name =
      "ct " + std::to_string(ct[0]) + "x" + std::to_string(ct[1]) + "x" + std::to_string(ct[2]) + " uint16";
    const auto row = run_case(name, [ct]() { return ct_phantom(ct[0], ct[1], ct[2]); }, 1350, TS::Inside::above);
    std::printf("%s\n", row.c_str());
    std::fflush(stdout);
  }
  const std::string data = TOPOSIMP_SHARED_DATA_DIR "/converted/";
  const struct { const char* file; const char* dims; const char* type; double iso; } volumes[] = {
    {"neghip_66x66x66_uint8.raw", "66,66,66", "uint8", 40},
    {"ironProt_68x68x68_uint8.raw", "68,68,68", "uint8", 128},
    {"vase_115x101x75_uint8.raw", "115,101,75", "uint8", 100},
    {"hydrogen_64x64x64_float32le.raw", "64,64,64", "float32", 0.05}};
  for(const auto& v : volumes) {
    const std::string path = data + v.file;
    if(!std::filesystem::exists(path))
      continue;
    const auto row = run_case(std::string(v.file).substr(0, std::string(v.file).find('_')) + " iso " +
                                std::to_string(v.iso).substr(0, 4),
                              [&]() { return TS::read_volume(path, TS::raw_read_options(v.dims, v.type, "little")); },
                              v.iso, TS::Inside::above);
    std::printf("%s\n", row.c_str());
    std::fflush(stdout);
  }
  return 0;
}
