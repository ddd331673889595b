// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// End to end for closed meshes through the tetrahedral path: read, Step 1
// (tetrahedralize_mesh() with its sub-phases, then the lower-star
// filtration), Step 2 towards (1, 0, 0), Step 3 (contouring) and the checks,
// on the meshes of ../shared/data/meshes/closed when present. Prints the
// time of every phase ("read" includes the repair and the winding number
// hierarchy), the total, peak RSS, the path taken, the Betti
// numbers in and out and success; each case in its own process.
//
//   mesh_benchmark [--refine|--uniform] [--no-gaps] [resolution]      default: 64
//
// (--refine: TetGen's quality refinement instead of graded Steiner points;
// --uniform: that with one volume bound everywhere, the former default;
// --no-gaps: without the gap refinement.)

#include "benchmark_support.h"
#include "roughness_lines.h"

#include <CGAL/Topological_simplification/shapes/io/read_mesh.h>
#include <CGAL/Topological_simplification/shapes/mesh_roughness.h>
#include <CGAL/Topological_simplification/shapes/repair_triangle_soup.h>
#include <CGAL/Topological_simplification/shapes/simplify_simplicial_shape.h>
#include <CGAL/Topological_simplification/shapes/tetrahedralize_mesh.h>
#include <CGAL/Topological_simplification/shapes/winding_number.h>


#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using namespace toposimp_bench;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

namespace {

using Inside_test = std::function<std::vector<char>(const std::vector<Point>&)>;

// Reading and the inside test, as simplify_mesh() does them: the package's
// reader, repair and generalized winding numbers.
bool read_soup_and_inside_test(const std::string& path, TS::Triangle_soup& soup, Inside_test& inside)
{
  soup = TS::read_mesh(path);
  TS::repair_triangle_soup(soup);
  auto winding = std::make_shared<TS::Fast_winding_number>(soup);
  inside = [winding](const std::vector<Point>& q) {
    const std::vector<double> w = (*winding)(q);
    std::vector<char> in(q.size());
    for(std::size_t i = 0; i < q.size(); ++i)
      in[i] = w[i] >= 0.5;
    return in;
  };
  return true;
}

std::string run_case(const std::string& path, const TS::Tetrahedralization_options& topt)
{
  return run_isolated([&]() {
    const auto t0 = std::chrono::steady_clock::now();
    TS::Triangle_soup soup;
    Inside_test inside;
    if(!read_soup_and_inside_test(path, soup, inside))
      return std::string("cannot read ") + path;
    const double t_read = seconds_since(t0);
    const TS::Tetrahedral_shape shape = TS::tetrahedralize_mesh(soup, inside, topt);
    const auto& st = shape.statistics;
    TS::Shape_simplification_options opt;
    opt.target = TS::Target::betti_numbers({1, 0, 0});
    opt.smoothing.measure_roughness = true; // timed apart
    const auto r = TS::simplify_tetrahedral_shape(shape.complex, shape.values, TS::Level_set{}, opt);
    const double total = seconds_since(t0);
    char line[2048];
    int n = std::snprintf(
      line, sizeof line,
      "%-22s %7zu %8zu %8zu  %-11s (%zu,%zu,%zu)->(%zu,%zu,%zu) %-3s %7.2f %7.0f\n"
      "    read %.2f | tetrahedralize %.2f [prepare %.2f, steiner %.2f (%zu pts), self-intersections %.2f "
      "(%zu pairs, %zu dropped), tetgen %.2f (%zu runs, %s), transfer %.2f, distances %.2f, inside %.2f, gaps %.2f, complex %.2f]",
      std::filesystem::path(path).filename().string().c_str(), soup.triangles.size(), st.vertices, st.tetrahedra,
      st.path == TS::Tetrahedralization_path::constrained ? "constrained" : "Delaunay", r.input_betti[0],
      r.input_betti[1], r.input_betti[2], r.betti[0], r.betti[1], r.betti[2], r.success() ? "ok" : "NO", total,
      peak_rss_bytes() / 1e6, t_read, st.seconds, st.seconds_prepare, st.seconds_steiner, st.steiner_points,
      st.seconds_self_intersections, st.intersecting_pairs, st.dropped_triangles, st.seconds_tetgen, st.tetgen_runs,
      st.switches.c_str(), st.seconds_transfer, st.seconds_distances, st.seconds_inside, st.seconds_gaps, st.seconds_complex);
    std::string out(line, std::size_t(std::max(0, std::min(n, int(sizeof line) - 1))));
    if(topt.refine_gaps) {
      out += "\n    gaps: " +
             (st.gap_sides_from_regions ? "sides from " + std::to_string(st.gap_regions) + " regions (" +
                                            std::to_string(st.gap_unknown_regions) + " unknown, " +
                                            std::to_string(st.gap_blocked_tetrahedra) + " tets blocked), "
                                        : std::string("sides from samples, ")) +
             std::to_string(st.gap_inside_queries) + " inside queries, " +
             (st.gap_sides_from_segments ? std::to_string(st.gap_inside_by_segments) + " settled by segments, " : "") +
             std::to_string(st.gap_vertices) +
             " vertices added; splits per round";
      const char* dim[3] = {"edges", "triangles", "tetrahedra"};
      for(std::size_t d = 0; d < 3; ++d) {
        out += std::string(" | ") + dim[d] + " (" + std::to_string(st.gap_candidates[d]) + " examined):";
        for(std::size_t k : st.gap_splits[d])
          out += " " + std::to_string(k);
        if(st.gap_skipped[d])
          out += ", " + std::to_string(st.gap_skipped[d]) + " skipped";
      }
    }
    out += "\n   ";
    for(const auto& p : r.phases) {
      std::snprintf(line, sizeof line, " | %s %.2f", p.name.c_str(), p.seconds);
      out += line;
    }
    double pipeline = 0;
    for(const auto& p : r.phases)
      pipeline += p.seconds;
    out += roughness_lines(r, pipeline);
    if(!st.fallback_reason.empty())
      out += "\n    fallback: " + st.fallback_reason;
    return out;
  });
}

} // namespace

int main(int argc, char** argv)
{
  TS::Tetrahedralization_options topt;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--refine")
      topt.tetgen_refinement = true;
    else if(a == "--uniform")
      topt.uniform_size = true;
    else if(a == "--no-gaps")
      topt.refine_gaps = false;
    else
      topt.resolution = number_argument("mesh_benchmark", argv[i], 2, 4096,
                                        "mesh_benchmark [--refine|--uniform] [--no-gaps] [resolution]");
  }
  std::printf("closed mesh -> tetrahedra -> (1,0,0) -> checked mesh; resolution %g, %s, gap refinement %s; times in "
              "seconds\n",
              topt.resolution, 
              topt.uniform_size ? "uniform size" : topt.tetgen_refinement ? "TetGen refinement" : "graded Steiner points",
              topt.refine_gaps ? "on" : "off");
  std::printf("%-22s %7s %8s %8s  %-11s %-22s %-3s %7s %7s\n", "input", "tris", "verts", "tets", "path",
              "Betti in->out", "", "total s", "peak MB");
  const std::string dir = TOPOSIMP_SHARED_DATA_DIR "/meshes/closed/";
  for(const char* file : {"fertility.off", "1002_tray_bottom.STL", "lucy.ply", "horse.ply"}) {
    const std::string path = dir + file;
    if(!std::filesystem::exists(path)) {
      std::printf("%-22s skipped: %s not found\n", file, path.c_str());
      continue;
    }
    std::printf("%s\n", run_case(path, topt).c_str());
    std::fflush(stdout);
  }
  return 0;
}
