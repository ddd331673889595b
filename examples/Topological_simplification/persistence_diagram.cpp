// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The persistence diagram of a 2D or 3D scalar field: the lower-star
// filtration on the field's own grid (no padding), its pairs, the Betti
// numbers of the shape {f < 0}, and optionally a CSV of the pairs, a JSON
// summary and an SVG picture.
//
//   persistence_diagram INPUT [--iso V] [--inside below|above]
//                       [--pairs P.csv] [--summary S.json] [--diagram D.svg]
//                       [--raw-dims X,Y,Z --raw-type T [--raw-endian little|big]]
//
// Times are filtration times: value - iso (inside below) or iso - value
// (inside above). Exit codes: 0 done, 2 bad input or usage.

#include <CGAL/topological_simplification.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_simplification;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::size_t peak_rss_bytes()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return std::size_t(u.ru_maxrss) * 1024;
}

struct Options
{
  std::string input, pairs, summary, diagram;
  double iso = 0;
  std::string inside = "below";
  std::string raw_dims, raw_type, raw_endian = "little";
};

template <int D>
int run(const TS::Scalar_volume& volume, const Options& opt, nlohmann::json& summary)
{
  typename TS::Cubical_complex<D>::Coordinates size;
  typename TS::Cubical_complex<D>::Point spacing, origin;
  for(int i = 0; i < D; ++i) {
    size[std::size_t(i)] = volume.size[std::size_t(i)];
    spacing[std::size_t(i)] = volume.spacing[std::size_t(i)];
    origin[std::size_t(i)] = volume.origin[std::size_t(i)];
  }
  const TS::Cubical_complex<D> grid(size, spacing, origin);
  auto t0 = std::chrono::steady_clock::now();
  const auto F = TS::make_lower_star_filtration(grid, volume.values, opt.iso,
                                                opt.inside == "above" ? TS::Inside::above : TS::Inside::below);
  const double t_filtration = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const TS::Persistence<TS::Cubical_complex<D>> P(grid, F, TS::Persistence_options{false, false});
  const double t_persistence = seconds_since(t0);

  std::vector<std::size_t> pair_count(D + 1, 0), finite_count(D + 1, 0), essential_count(D + 1, 0);
  for(const auto& p : P.pairs()) {
    ++pair_count[std::size_t(p.dimension)];
    if(p.is_essential())
      ++essential_count[std::size_t(p.dimension)];
    else if(P.death_time(p) > P.birth_time(p))
      ++finite_count[std::size_t(p.dimension)];
  }
  auto betti = P.betti_numbers();
  betti.resize(D);

  double t_outputs = 0;
  t0 = std::chrono::steady_clock::now();
  if(!opt.pairs.empty())
    TS::write_staged_stream(opt.pairs, [&](std::ostream& out) {
      out << "dim,birth,death,birth_cell,death_cell,active\n";
      char line[160];
      for(const auto& p : P.pairs()) {
        if(!p.is_essential() && !(P.death_time(p) > P.birth_time(p)))
          continue;
        if(p.is_essential())
          std::snprintf(line, sizeof line, "%d,%.17g,inf,%llu,,%d\n", p.dimension, P.birth_time(p),
                        (unsigned long long)p.birth, P.is_active(p) ? 1 : 0);
        else
          std::snprintf(line, sizeof line, "%d,%.17g,%.17g,%llu,%llu,%d\n", p.dimension, P.birth_time(p),
                        P.death_time(p), (unsigned long long)p.birth, (unsigned long long)p.death,
                        P.is_active(p) ? 1 : 0);
        out << line;
      }
    });
  if(!opt.diagram.empty()) {
    std::vector<TS::Diagram_point> points;
    for(const auto& p : P.pairs())
      if(p.is_essential() || P.death_time(p) > P.birth_time(p))
        points.push_back({p.dimension, P.birth_time(p), P.death_time(p)});
    TS::Diagram_svg_options svg;
    svg.title = "Persistence diagram of " + opt.input;
    TS::write_staged_stream(opt.diagram, [&](std::ostream& out) { TS::write_persistence_diagram_svg(out, points, svg); });
  }
  t_outputs = seconds_since(t0);

  std::vector<std::size_t> cells_per_dim(D + 1), active(D);
  for(int k = 0; k <= D; ++k)
    cells_per_dim[std::size_t(k)] = std::size_t(grid.number_of_cells(k));
  for(int k = 0; k < D; ++k)
    active[std::size_t(k)] = P.active_pairs(k).size();
  summary["input"] = opt.input;
  summary["dimension"] = D;
  summary["grid"] = std::vector<std::uint64_t>(size.begin(), size.end());
  summary["iso"] = opt.iso;
  summary["inside"] = opt.inside;
  summary["cells"] = grid.number_of_cells();
  summary["cells_per_dimension"] = cells_per_dim;
  summary["shape_cells"] = F.number_of_negative_cells();
  summary["betti"] = betti;
  summary["active_pairs"] = active;
  summary["pairs"] = {{"all", pair_count}, {"positive_persistence", finite_count}, {"essential", essential_count}};
  summary["timings"] = {{"filtration", t_filtration}, {"persistence", t_persistence}, {"outputs", t_outputs}};
  summary["peak_memory_bytes"] = peak_rss_bytes();

  std::cerr << opt.input << ": " << grid.number_of_cells() << " cells, shape Betti numbers (";
  for(int k = 0; k < D; ++k)
    std::cerr << (k ? ", " : "") << betti[std::size_t(k)];
  std::cerr << "), persistence in " << t_persistence << " s\n";
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  Options opt;
  CLI::App app{"The persistence diagram of the lower-star filtration of a 2D or 3D scalar field: NumPy (.npy), "
               "NRRD, MetaImage, MRC/CCP4, legacy VTK, VTK XML image data (.vti), NIfTI (.nii/.nii.gz/.hdr/.img), "
               "TIFF (.tif/.tiff), VolVis SLC, or RAW (.raw with "
               "--raw-dims and --raw-type)."};
  app.add_option("INPUT", opt.input, "input field")->required();
  app.add_option("--iso", opt.iso, "iso value (default 0)");
  app.add_option("--inside", opt.inside, "which side of the iso value is the shape")
    ->check(CLI::IsMember({"below", "above"}));
  app.add_option("--pairs", opt.pairs, "CSV of the pairs: dim,birth,death,birth_cell,death_cell,active");
  app.add_option("--summary", opt.summary, "JSON summary: cells, Betti numbers, pair counts, timings, memory");
  app.add_option("--diagram", opt.diagram, "SVG picture of the diagram");
  app.add_option("--raw-dims", opt.raw_dims, "RAW input: X,Y,Z (Z = 1 for a 2D image)");
  app.add_option("--raw-type", opt.raw_type, "RAW input: uint8|int8|uint16|int16|uint32|int32|float32|float64");
  app.add_option("--raw-endian", opt.raw_endian, "RAW input: little (default) or big")
    ->check(CLI::IsMember({"little", "big"}));
  app.footer("Examples:\n  persistence_diagram ct.npy --iso 300 --inside above --diagram d.svg --pairs p.csv\n"
             "  persistence_diagram skull.raw --raw-dims 256,256,256 --raw-type uint8 --iso 60 --inside above\n"
             "Exit codes: 0 done, 2 bad input or usage.");
  try {
    app.parse(argc, argv);
  } catch(const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch(const CLI::ParseError& e) {
    std::cerr << "persistence_diagram: " << e.what() << " (see --help)\n";
    return 2;
  }
  try {
    TS::Volume_read_options ropt;
    if(!opt.raw_dims.empty() || !opt.raw_type.empty())
      ropt = TS::raw_read_options(opt.raw_dims, opt.raw_type, opt.raw_endian);
    const TS::Scalar_volume volume = TS::read_volume(opt.input, ropt);
    nlohmann::json summary;
    int rc = volume.dimension == 2 ? run<2>(volume, opt, summary) : run<3>(volume, opt, summary);
    if(!opt.summary.empty())
      TS::write_staged_stream(opt.summary, [&](std::ostream& out) { out << summary.dump(2) << "\n"; });
    return rc;
  } catch(const TS::Invalid_input& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch(const std::bad_alloc&) {
    std::cerr << "persistence_diagram: " << opt.input << ": not enough memory\n";
    return 2;
  }
}
