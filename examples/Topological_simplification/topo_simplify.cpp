// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// topo_simplify: simplify the topology of the iso-surface of a volume to a
// target and write a closed manifold mesh whose solid has exactly the
// target Betti numbers, with a report that says so. Without an input it
// runs on a built-in demo volume. See --help.
//
// Exit codes: 0 target reached and mesh verified; 2 bad input or usage;
// 3 a target or mesh check failed (outputs are still written).

#include <CGAL/Topological_simplification/huge_page_allocation.h> // this program's operator new: large arrays on huge pages
#include <CGAL/Topological_simplification/persistence/Persistence_diagram_svg.h>
#include <CGAL/Topological_simplification/shapes/io/Staged_file.h>
#include <CGAL/Topological_simplification/shapes/io/file_formats.h>
#include <CGAL/Topological_simplification/shapes/io/read_mesh.h>
#include <CGAL/Topological_simplification/shapes/io/read_volume.h>
#include <CGAL/Topological_simplification/shapes/io/simplification_report.h>
#include <CGAL/Topological_simplification/shapes/io/write_html_report.h>
#include <CGAL/Topological_simplification/shapes/io/write_mesh.h>
#include <CGAL/Topological_simplification/shapes/io/write_png.h>
#include <CGAL/Topological_simplification/shapes/io/write_volume.h>
#include <CGAL/Topological_simplification/shapes/mask_filtration.h>
#include <CGAL/Topological_simplification/shapes/mesh_to_volume.h>
#include <CGAL/Topological_simplification/shapes/render_mesh_views.h>
#include <CGAL/Topological_simplification/shapes/repair_triangle_soup.h>
#include <CGAL/Topological_simplification/shapes/simplify_label_map.h>
#include <CGAL/Topological_simplification/shapes/simplify_mesh.h>
#include <CGAL/Topological_simplification/shapes/simplify_volume.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using json = nlohmann::json;

namespace {

const char* const description =
  "Simplifies the topology of a shape to prescribed Betti numbers (b0 components, b1 handles, b2 voids)\n"
  "while changing its geometry as little as possible, and writes a closed manifold triangle mesh of the\n"
  "result. The shape is {value < iso} (--inside below) or {value > iso} (--inside above, CT style) of a\n"
  "3D volume: NRRD (.nrrd/.nhdr), MetaImage (.mha/.mhd), NumPy (.npy), MRC/CCP4 (.mrc/.map), legacy VTK\n"
  "(.vtk), VTK XML image data (.vti), NIfTI (.nii/.nii.gz/.hdr/.img), TIFF stacks (.tif/.tiff), VolVis SLC\n"
  "(.slc) or RAW (.raw with --raw-dims and --raw-type).\n"
  "Its topology is that of the inside voxels with 6-connectivity (or 26); the mesh is in the volume's world\n"
  "coordinates (origin, spacing and axis directions from the header). A mesh (.off, .obj, .ply, .stl; any\n"
  "triangle or polygon soup, open, non-manifold or self-intersecting) is repaired; its solid is where\n"
  "the generalized winding number is at least 1/2.\n"
  "It is simplified on a TetGen tetrahedralization of its enlarged box (--complex tetrahedral, the\n"
  "default when the tool is built with TetGen; --resolution = tetrahedron edges along the longest side,\n"
  "default 64) or on a signed distance grid (--complex cubical, the default without TetGen;\n"
  "--resolution = cells along the longest side, default 128).\n"
  "Without INPUT, a built-in demo volume is simplified and the outputs are written into the current\n"
  "folder.";

const char* const examples =
  "Examples:\n"
  "  topo_simplify                                         # the demo\n"
  "  topo_simplify ct.nrrd --iso 300 --inside above --analyze --diagram d.svg\n"
  "  topo_simplify ct.nrrd --iso 300 --inside above --target 1,0,0 -o bone.ply --report r.json\n"
  "  topo_simplify vessels.mha --iso 0.5 --target 2,0,0 --measure prefer-fill -o v.obj\n"
  "  topo_simplify part.stl --analyze                      # the solid's Betti numbers\n"
  "  topo_simplify part.stl --target 1,0,0 -o ball.ply     # tetrahedral complex (TetGen)\n"
  "  topo_simplify scan.stl --target 1,0,0 --complex cubical --resolution 192 -o clean.ply\n"
  "  topo_simplify soup.obj --target 1,1,0 --resolution 40 -o torus.off --report r.json\n"
  "  topo_simplify map.mrc --iso 0.1 --inside above --keep-persistence 0.05 -o m.off\n"
  "  topo_simplify skull.raw --raw-dims 256,256,256 --raw-type uint8 --iso 60 --inside above \\\n"
  "                --target 1,*,0 -o skull.stl          # '*' keeps every feature of a dimension\n"
  "Exit codes: 0 target reached and mesh verified; 2 bad input or usage; 3 a target or mesh check\n"
  "failed (the outputs are still written and the report says what failed).";

struct Options
{
  std::string input, report, diagram, pairs, target, measure = "time", inside = "below";
  std::vector<std::string> outputs;       // -o, each a mesh or a volume by its extension
  std::string changes;                    // --changes: volume of what changed (0, 1 cut, 2 filled)
  std::string figure;                     // --figure: PNG of the output mesh from four sides
  bool no_smoothing = false;              // --no-smoothing: the cuts and fills as contoured
  std::string html;                       // --html: the report as a page with a 3D view
  std::string filtration = "auto";        // --filtration: auto, values or distance
  std::string label;                      // --label: the label of a label map that is the shape
  int connectivity = 6;                   // --connectivity of the foreground
  std::string protect;                    // --protect: a volume on the same grid, nonzero = may not change
  std::string labels;                     // --labels: all, or L1,L2,... of a label map
  std::vector<std::string> label_targets; // --label-target L:B0,B1,B2
  std::uint64_t margin = 3;               // --margin around each label's box
  std::vector<std::string> mesh_outputs() const { return outputs_of(true); }
  std::vector<std::string> volume_outputs() const { return outputs_of(false); }
  std::vector<std::string> outputs_of(bool mesh) const
  {
    std::vector<std::string> out;
    for(const auto& o : outputs)
      if(TS::mesh_format_of(o).empty() != mesh)
        out.push_back(o);
    return out;
  }
  std::string raw_dims, raw_type, raw_endian = "little", complex = TS::to_string(TS::default_mesh_complex());
  std::uint64_t resolution = 0;
  double iso = 0, keep_persistence = -1, keep_percent = -1;
  std::size_t max_iterations = 1000;
  std::string max_memory; // --max-memory SIZE
  bool quiet = false, analyze = false;
};

// Wall-clock seconds since construction.
class Stopwatch
{
public:
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }

private:
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

// A line of progress (nothing with --quiet).
using Say = std::function<void(const std::string&)>;

std::size_t peak_rss_bytes()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return std::size_t(u.ru_maxrss) * 1024;
}

// "8G", "500M", "1.5g", "4096": bytes, with an optional K, M, G or T (powers of 1024).
std::uint64_t parse_memory_size(const std::string& text)
{
  std::size_t used = 0;
  double x = -1;
  try {
    x = std::stod(text, &used);
  } catch(const std::exception&) {
  }
  const std::string unit = text.substr(std::min(used, text.size()));
  const std::string units = "KMGT";
  const std::size_t u = unit.size() == 1 ? units.find(char(std::toupper(static_cast<unsigned char>(unit[0])))) : 0;
  if(!(x > 0) || !std::isfinite(x) || unit.size() > 1 || u == std::string::npos)
    throw TS::Invalid_input("--max-memory: \"" + text + "\" is not a size (a positive number of bytes, or with K, M, G "
                            "or T, e.g. 8G)");
  const double bytes = x * std::pow(1024.0, unit.empty() ? 0.0 : double(u + 1));
  if(bytes >= 1.8e19)
    throw TS::Invalid_input("--max-memory: " + text + " is too large");
  return std::max<std::uint64_t>(1, std::uint64_t(bytes));
}

// "1,0,0", "1,*,0": a count per dimension, '*' keeping everything.
TS::Target parse_target(const std::string& text)
{
  TS::Target t;
  std::stringstream ss(text);
  std::string item;
  int k = 0;
  while(std::getline(ss, item, ',')) {
    if(item == "*" || item == "all")
      t.set(k, TS::Dimension_target::all());
    else {
      std::size_t used = 0;
      long long value = -1;
      try {
        value = std::stoll(item, &used);
      } catch(...) {
        used = 0;
      }
      if(used != item.size() || item.empty() || value < 0)
        throw TS::Invalid_input("--target: '" + item + "' is not a count >= 0 or '*'");
      t.set(k, TS::Dimension_target::count(std::size_t(value)));
    }
    ++k;
  }
  if(k != 3)
    throw TS::Invalid_input("--target: three values B0,B1,B2 are needed, got '" + text + "'");
  return t;
}

TS::Measure_kind parse_measure(const std::string& m)
{
  return TS::measure_kind_from_name(m).value_or(TS::Measure_kind::time); // CLI11 checked the name
}

// The demo: a solid torus (the feature to keep) with value noise that makes
// small handles and bubbles, two voids in the tube and four specks.
TS::Scalar_volume demo_volume()
{
  const std::uint64_t n = 64;
  TS::Scalar_volume v;
  v.dimension = 3;
  v.size = {n, n, n};
  const double h = 2.0 / double(n - 1);
  v.spacing = {h, h, h};
  v.origin = {-1, -1, -1};
  v.source_type = "float64 (built-in demo)";
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::size_t m = n / 3 + 2;
  std::vector<double> noise(m * m * m);
  for(double& x : noise)
    x = u(rng);
  v.values.resize(n * n * n);
  const double voids[2][3] = {{0.55, 0, 0}, {-0.55, 0, 0}};
  const double specks[4][3] = {{0.0, 0.0, 0.7}, {0.8, 0.8, 0.5}, {-0.8, 0.7, -0.6}, {0.2, -0.85, 0.6}};
  for(std::uint64_t k = 0; k < n; ++k)
    for(std::uint64_t j = 0; j < n; ++j)
      for(std::uint64_t i = 0; i < n; ++i) {
        const double x = -1 + double(i) * h, y = -1 + double(j) * h, z = -1 + double(k) * h;
        double d = std::hypot(std::hypot(x, y) - 0.55, z) - 0.26;
        // Value noise: trilinear interpolation of the lattice, 3 voxels apart.
        const double fx = double(i) / 3, fy = double(j) / 3, fz = double(k) / 3;
        const std::size_t i0 = std::size_t(fx), j0 = std::size_t(fy), k0 = std::size_t(fz);
        double w = 0;
        for(int c = 0; c < 8; ++c) {
          const std::size_t di = c & 1, dj = (c >> 1) & 1, dk = c >> 2;
          w += (di ? fx - i0 : 1 - fx + i0) * (dj ? fy - j0 : 1 - fy + j0) * (dk ? fz - k0 : 1 - fz + k0) *
               noise[(i0 + di) + m * ((j0 + dj) + m * (k0 + dk))];
        }
        d += 0.13 * w;
        for(const auto& c : voids)
          d = std::max(d, 0.07 - std::hypot(std::hypot(x - c[0], y - c[1]), z - c[2]));
        for(const auto& c : specks)
          d = std::min(d, std::hypot(std::hypot(x - c[0], y - c[1]), z - c[2]) - 0.05);
        v.values[std::size_t(i + n * (j + n * k))] = d;
      }
  return v;
}

// Output paths are checked before any work: a long run must not end on a
// folder that does not exist.
void check_writable(const std::string& path)
{
  if(path.empty())
    return;
  const std::filesystem::path p(path);
  const std::filesystem::path folder = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if(!std::filesystem::is_directory(folder, ec))
    throw TS::Invalid_input(path + ": cannot write, folder '" + folder.string() + "' does not exist");
  if(access(folder.c_str(), W_OK) != 0)
    throw TS::Invalid_input(path + ": cannot write into folder '" + folder.string() + "'");
  if(std::filesystem::is_directory(p, ec))
    throw TS::Invalid_input(path + ": is a folder");
}

// What a run produced: the pipeline's result and what the report says of
// the input.
struct Run
{
  bool demo = false, mesh_input = false;
  TS::Target target;
  TS::Scalar_volume volume;                       // the input volume (its size and type for the report)
  TS::Shape_simplification_result result;
  TS::Simplified_voxels voxels;                   // the simplified shape as voxels (volume outputs)
  json filtration;                                // which filtration the volume's shape got, and why
  json blocked;                                   // the pairs that protected voxels kept
  TS::Memory_estimate memory;                     // simplify_volume()'s estimate of its peak (volume inputs)
  double distance_seconds = 0;
  json mesh_input_json;                           // what reading and meshing a mesh input did
  std::vector<TS::Pipeline_phase> mesh_phases;    // the phases of simplify_mesh() before the pipeline's
  double read_seconds = 0, write_seconds = 0;
};

// The command line into `opt`; -1 to go on, else the exit code.
int parse_command_line(int argc, char** argv, Options& opt, CLI::App& app)
{
  app.add_option("INPUT", opt.input, "input volume (omit to run the built-in demo)");
  app.add_option("-o,--output", opt.outputs,
                 "output, by extension, may be repeated: a mesh (.ply with cut/fill colours, .off, .obj, .stl) "
                 "or the simplified mask as a volume (.nrrd .nhdr .mha .mhd .nii .nii.gz .npy .mrc .vti .vtk .tif)");
  app.add_option("--changes", opt.changes, "volume of what changed: 0 unchanged, 1 cut, 2 filled (volume inputs)");
  auto* target = app.add_option("--target", opt.target, "Betti numbers to keep, B0,B1,B2 ('*' keeps all of one)");
  auto* persistence = app.add_option("--keep-persistence", opt.keep_persistence,
                                     "keep the features of persistence >= T in every dimension")
                        ->check(CLI::NonNegativeNumber);
  auto* percent = app.add_option("--keep-percent", opt.keep_percent,
                                 "keep the top P % most persistent features of each dimension")
                    ->check(CLI::Range(0.0, 100.0));
  target->excludes(persistence)->excludes(percent);
  persistence->excludes(percent);
  app.add_option("--iso", opt.iso, "iso value (default 0)");
  app.add_option("--inside", opt.inside, "the shape is below or above the iso value (default below)")
    ->check(CLI::IsMember({"below", "above"}));
  app.add_option("--connectivity", opt.connectivity,
                 "of the shape's voxels: 6 (face neighbours, default) or 26 (voxels as closed cubes); the "
                 "background takes the other")
    ->check(CLI::IsMember({6, 26}));
  app.add_option("--label", opt.label, "the shape is the voxels of this label of a label map (integer volume)");
  app.add_option("--protect", opt.protect, "volume on the input's grid: its nonzero voxels may not change");
  app.add_option("--labels", opt.labels, "simplify these labels of a label map, each on its box: all, or L1,L2,...");
  app.add_option("--label-target", opt.label_targets, "with --labels: the target of one label, L:B0,B1,B2 (repeatable)");
  app.add_option("--margin", opt.margin, "with --labels: voxels around each label's box (default 3)");
  app.add_option("--filtration", opt.filtration,
                 "what ranks the features: values (the volume's own), distance (signed distance to the shape's "
                 "voxels, in world units) or auto (default: distance for a two-valued mask or a --label, else values)")
    ->check(CLI::IsMember({"auto", "values", "distance"}));
  app.add_option("--measure", opt.measure, "cost of cuts and fills: time (default), size, prefer-cut, prefer-fill")
    ->check(CLI::IsMember({"time", "size", "prefer-cut", "prefer-fill"}));
  app.add_option("--max-iterations", opt.max_iterations, "iterations of the simplification (default 1000)")
    ->check(CLI::PositiveNumber);
  app.add_option("--max-memory", opt.max_memory,
                 "most memory the run may add, e.g. 8G, 500M (default: the memory available); larger estimates stop "
                 "with exit 2 before allocating");
  app.add_option("--report", opt.report, "JSON report: input, target, achieved Betti numbers, mesh checks, timings");
  app.add_option("--diagram", opt.diagram, "SVG persistence diagram of the input");
  app.add_option("--pairs", opt.pairs, "CSV of the input's pairs: dim,birth,death,active");
  app.add_option("--figure", opt.figure, "PNG of the output mesh from four sides, cuts red and fills blue");
  app.add_option("--html", opt.html,
                 "the report as one HTML page: Betti numbers, checks, timings, the diagram and a 3D view of the "
                 "output mesh (WebGL, no network)");
  app.add_flag("--no-smoothing", opt.no_smoothing,
               "leave the cuts and fills of the mesh as contoured (by default they and a ring around them are "
               "smoothed, each vertex on its grid edge)");
  app.add_flag("--analyze", opt.analyze, "no simplification: the input's Betti numbers and persistence only");
  app.add_flag("-q,--quiet", opt.quiet, "no progress on stderr");
  app.add_option("--raw-dims", opt.raw_dims, "RAW input: X,Y,Z");
  app.add_option("--raw-type", opt.raw_type, "RAW input: uint8|int8|uint16|int16|uint32|int32|float32|float64");
  app.add_option("--raw-endian", opt.raw_endian, "RAW input: little (default) or big")
    ->check(CLI::IsMember({"little", "big"}));
  app.add_option("--resolution", opt.resolution,
                 "mesh input: tetrahedron edges (tetrahedral, default 64) or grid cells (cubical, default 128) "
                 "along the longest side, 2 to 4096")
    ->check(CLI::Range(2, 4096));
  app.add_option("--complex", opt.complex,
                 std::string("mesh input: the cell complex, tetrahedral (TetGen") +
                   (TS::has_tetrahedral_mesh_route() ? ", default)" : "; not in this build)") +
                   " or cubical (a signed distance grid" + (TS::has_tetrahedral_mesh_route() ? ")" : ", default)"))
    ->check(CLI::IsMember({"tetrahedral", "cubical"}));
  app.footer(examples);
  try {
    app.parse(argc, argv);
  } catch(const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch(const CLI::ParseError& e) {
    std::cerr << "topo_simplify: " << e.what() << " (see --help)\n";
    return 2;
  }
  return -1;
}

// An integer of an option, or Invalid_input naming it.
long long integer_of(const std::string& option, const std::string& text)
{
  std::size_t end = 0;
  long long x = 0;
  try {
    x = std::stoll(text, &end);
  } catch(const std::exception&) {
    end = 0;
  }
  if(end == 0 || end != text.size())
    throw TS::Invalid_input(option + " " + text + ": not an integer label");
  return x;
}

bool writable_volume(const std::string& path)
{
  const std::string f = TS::volume_format_of(path);
  return !f.empty() && f != "slc" && f != "raw";
}

// The demo's default outputs and target; the checks of the options that
// need no input read, and of the output paths (before any work).
void complete_and_check(Options& opt, bool demo)
{
  if(demo) {
    if(opt.outputs.empty() && !opt.analyze)
      opt.outputs.push_back("topo_simplify_demo.ply");
    if(opt.report.empty())
      opt.report = "topo_simplify_demo_report.json";
    if(opt.diagram.empty())
      opt.diagram = "topo_simplify_demo_diagram.svg";
    if(opt.figure.empty() && !opt.analyze)
      opt.figure = "topo_simplify_demo.png";
    if(opt.html.empty())
      opt.html = "topo_simplify_demo_report.html";
    if(opt.target.empty() && opt.keep_persistence < 0 && opt.keep_percent < 0)
      opt.target = "1,1,0";
  } else if(!opt.analyze && opt.outputs.empty() && opt.changes.empty())
    throw TS::Invalid_input("-o OUTPUT is needed (or --analyze)");
  if(!opt.analyze && opt.target.empty() && opt.keep_persistence < 0 && opt.keep_percent < 0 &&
     opt.label_targets.empty())
    throw TS::Invalid_input("say what to keep: --target B0,B1,B2, --keep-persistence T or --keep-percent P "
                            "(or --analyze)");
  for(const std::string& o : opt.outputs)
    if(TS::mesh_format_of(o).empty() && !writable_volume(o))
      throw TS::Invalid_input("-o " + o + ": unknown extension (a mesh: .ply, .off, .obj, .stl; a volume: .nrrd, "
                              ".nhdr, .mha, .mhd, .nii, .nii.gz, .npy, .mrc, .vti, .vtk, .tif)");
  if(!opt.changes.empty() && !writable_volume(opt.changes))
    throw TS::Invalid_input("--changes " + opt.changes + ": not a volume extension that can be written (.nrrd, .nhdr, "
                            ".mha, .mhd, .nii, .nii.gz, .npy, .mrc, .vti, .vtk, .tif)");
  const bool mesh_input = !demo && !TS::mesh_format_of(opt.input).empty();
  if(mesh_input && (!opt.volume_outputs().empty() || !opt.changes.empty()))
    throw TS::Invalid_input("volume outputs (-o VOLUME, --changes) need a volume input; " + opt.input + " is a mesh");
  if(opt.analyze && (!opt.volume_outputs().empty() || !opt.changes.empty()))
    throw TS::Invalid_input("--analyze writes no volume (-o VOLUME, --changes)");
  if(!std::isfinite(opt.iso))
    throw TS::Invalid_input("--iso: the iso value must be a finite number");
  if(!opt.labels.empty()) {
    if(demo || !TS::mesh_format_of(opt.input).empty())
      throw TS::Invalid_input("--labels needs a label map (a volume input)");
    if(!opt.label.empty() || opt.analyze || opt.filtration == "values")
      throw TS::Invalid_input("--labels does not go with --label, --analyze or --filtration values");
    if(!opt.mesh_outputs().empty())
      throw TS::Invalid_input("--labels writes the label map (-o VOLUME), not a mesh: " + opt.mesh_outputs()[0]);
  } else if(!opt.label_targets.empty())
    throw TS::Invalid_input("--label-target goes with --labels");
  if(!opt.label.empty())
    (void)integer_of("--label", opt.label);
  if(!opt.figure.empty()) {
    const std::string ext = std::filesystem::path(opt.figure).extension().string();
    if(ext != ".png" && ext != ".PNG")
      throw TS::Invalid_input("--figure " + opt.figure + ": the figure is a PNG (.png)");
    if(opt.analyze || !opt.labels.empty())
      throw TS::Invalid_input("--figure draws the output mesh, which --analyze and --labels do not make");
  }
  if(!opt.html.empty() && !opt.labels.empty())
    throw TS::Invalid_input("--html shows one shape's run; with --labels, use --report");
  if(opt.complex == "tetrahedral" && !TS::has_tetrahedral_mesh_route())
    throw TS::Invalid_input("--complex tetrahedral: this topo_simplify was built without TetGen; use --complex "
                            "cubical");
  for(const std::string& f : opt.outputs)
    check_writable(f);
  for(const std::string* f : {&opt.changes, &opt.report, &opt.diagram, &opt.pairs, &opt.figure, &opt.html})
    check_writable(*f);
}

TS::Target target_of(const Options& opt)
{
  if(!opt.target.empty())
    return parse_target(opt.target);
  if(opt.keep_persistence >= 0)
    return TS::Target::persistence_threshold(opt.keep_persistence);
  if(opt.keep_percent >= 0)
    return TS::Target::top_percent(opt.keep_percent);
  return TS::Target();
}

// An error of the library names the input file.
[[noreturn]] void rethrow_naming(const std::string& file, const TS::Invalid_input& e)
{
  std::string what = e.what();
  const std::string prefix = "Topological_simplification: ";
  if(what.compare(0, prefix.size(), prefix) == 0)
    what = what.substr(prefix.size());
  throw TS::Invalid_input(file + ": " + what);
}

json mesh_input_report(const TS::Mesh_read_report& rr, const TS::Mesh_simplification_result& mr)
{
  const auto& rep = mr.repair;
  json j = {{"format", rr.format},
            {"vertices_read", rr.vertices_read},
            {"polygons_read", rr.polygons_read},
            {"polygons_triangulated", rr.polygons_triangulated},
            {"polygons_dropped", rr.polygons_dropped},
            {"stl_vertices_merged", rr.stl_vertices_merged},
            {"triangles_read", rr.triangles},
            {"vertices_welded", rep.vertices_welded},
            {"unused_vertices_removed", rep.unused_vertices_removed},
            {"repeated_index_faces_removed", rep.repeated_index_faces_removed},
            {"zero_area_faces_removed", rep.zero_area_faces_removed},
            {"duplicate_faces_removed", rep.duplicate_faces_removed},
            {"components", rep.components},
            {"closed_components", rep.closed_components},
            {"non_orientable_components", rep.non_orientable_components},
            {"inner_shells", rep.inner_shells},
            {"faces_flipped", rep.faces_flipped_for_consistency},
            {"components_reversed", rep.components_reversed},
            {"boundary_edges", rep.boundary_edges},
            {"non_manifold_edges", rep.non_manifold_edges},
            {"complex", TS::to_string(mr.complex)},
            {"resolution", mr.resolution},
            {"winding_nodes", mr.winding_nodes}};
  if(mr.complex == TS::Mesh_complex::tetrahedral) {
    const auto& st = mr.tetrahedralization;
    j["tetrahedralization"] = {
      {"path", st.path == TS::Tetrahedralization_path::constrained ? "constrained" : "delaunay"},
      {"fallback_reason", st.fallback_reason},
      {"switches", st.switches},
      {"vertices", st.vertices},
      {"tetrahedra", st.tetrahedra},
      {"input_triangles", st.input_triangles},
      {"delta", st.delta},
      {"mean_edge_length", st.mean_edge_length},
      {"box", st.box},
      {"seconds", st.seconds}};
  } else {
    const auto& sd = mr.signed_distance;
    j["grid"] = {{"size", mr.grid},
                 {"points", sd.points},
                 {"exact_distances", sd.exact_distances},
                 {"inside_points", sd.inside_points},
                 {"degenerate_triangles", sd.degenerate_triangles},
                 {"seconds_winding", sd.seconds_winding},
                 {"seconds_distance", sd.seconds_distance}};
  }
  return j;
}

// A mesh input: read, then simplify_mesh() (repair, winding number, complex, pipeline).
void run_on_mesh(const Options& opt, const CLI::App& app, const TS::Shape_simplification_options& sopt,
                 const Say& say, Run& run)
{
  if(app.count("--iso") || opt.inside != "below" || !opt.raw_dims.empty() || !opt.raw_type.empty())
    throw TS::Invalid_input(opt.input + ": --iso, --inside and --raw-* do not apply to a mesh input");
  const Stopwatch read;
  TS::Mesh_read_report rr;
  const TS::Triangle_soup soup = TS::read_mesh(opt.input, &rr);
  say("read: " + opt.input + ", " + rr.to_string());
  run.read_seconds = read.seconds();
  TS::Mesh_simplification_options mopt;
  mopt.complex = opt.complex == "cubical" ? TS::Mesh_complex::cubical : TS::Mesh_complex::tetrahedral;
  mopt.resolution = double(opt.resolution); // 0: the default of the complex
  mopt.simplification = sopt;
  TS::Mesh_simplification_result mr;
  try {
    mr = TS::simplify_mesh(soup, mopt);
  } catch(const TS::Invalid_input& e) {
    rethrow_naming(opt.input, e);
  }
  run.mesh_input_json = mesh_input_report(rr, mr);
  if(mr.complex == TS::Mesh_complex::cubical) {
    run.volume.size = mr.grid;
    run.volume.source_type = "float64 (signed distance grid)";
  }
  run.mesh_phases = mr.phases;
  run.result = std::move(mr.simplification);
  // Only the pipeline's phases stay in the result; the mesh phases are added to the timings.
  run.mesh_phases.resize(run.mesh_phases.size() - run.result.phases.size());
}

// The field that Step 2 runs on and its level set: the volume's own values,
// or the signed distance to the voxels of the shape (a two-valued mask, or
// one label), so that features are ranked by thickness.
struct Volume_shape
{
  TS::Scalar_volume distance;     // when the distance filtration is used
  const TS::Scalar_volume* field; // the volume or `distance`
  TS::Level_set level_set;
};

Volume_shape shape_of(const Options& opt, const CLI::App& app, const TS::Scalar_volume& v, Run& run, const Say& say)
{
  Volume_shape shape;
  shape.field = &v;
  const TS::Connectivity c = opt.connectivity == 26 ? TS::Connectivity::twenty_six : TS::Connectivity::six;
  shape.level_set = {opt.iso, opt.inside == "above" ? TS::Inside::above : TS::Inside::below, c};
  std::string why;
  bool distance = true;
  if(!opt.label.empty()) {
    if(app.count("--iso") || app.count("--inside"))
      throw TS::Invalid_input("--label selects the voxels equal to the label; --iso and --inside do not apply");
    if(opt.filtration == "values")
      throw TS::Invalid_input("--label " + opt.label + " --filtration values: a label's voxels have no values to rank "
                              "features by; use --filtration distance (the default)");
    why = "--label " + opt.label;
  } else {
    const TS::Shape_filtration asked = opt.filtration == "values"     ? TS::Shape_filtration::values
                                       : opt.filtration == "distance" ? TS::Shape_filtration::distance
                                                                      : TS::Shape_filtration::automatic;
    const TS::Shape_filtration_choice choice =
      TS::choose_shape_filtration(v.view(), shape.level_set, app.count("--iso") || app.count("--inside"), asked);
    using Reason = TS::Shape_filtration_choice::Reason;
    distance = choice.distance;
    shape.level_set = choice.level_set;
    why = choice.reason == Reason::two_valued ? "two-valued input"
          : choice.reason == Reason::asked    ? "--filtration " + opt.filtration
                                              : "default";
    if(choice.shape_is_high_value)
      why += ", the shape is the voxels of value " + json(choice.high).dump();
  }
  run.filtration = {{"kind", distance ? "signed distance" : "values"}, {"why", why}};
  if(!distance)
    return shape;
  const Stopwatch edt;
  shape.distance = opt.label.empty() ? TS::mask_distance_field(v, shape.level_set)
                                     : TS::label_distance_field(v, std::stoll(opt.label));
  shape.field = &shape.distance;
  shape.level_set.iso = 0;
  shape.level_set.inside = TS::Inside::below;
  run.distance_seconds = edt.seconds();
  say("filtration: signed distance to the shape's voxels (" + why + ")");
  return shape;
}

// --protect: a volume on the input's grid, nonzero where nothing may change.
std::vector<std::uint8_t> protected_voxels(const std::string& path, const TS::Scalar_volume& v)
{
  const TS::Scalar_volume p = TS::read_volume(path);
  if(p.size != v.size)
    throw TS::Invalid_input("--protect " + path + ": " + std::to_string(p.size[0]) + "x" + std::to_string(p.size[1]) +
                            "x" + std::to_string(p.size[2]) + " voxels, not the input's " + std::to_string(v.size[0]) +
                            "x" + std::to_string(v.size[1]) + "x" + std::to_string(v.size[2]));
  std::vector<std::uint8_t> out(p.values.size());
  for(std::size_t i = 0; i < out.size(); ++i)
    out[i] = p.values[i] != 0 ? 1 : 0;
  return out;
}

// simplify_volume()'s refusal for memory, named by the input, with the option
// that moves the limit.
TS::Invalid_input named_refusal(const TS::Insufficient_memory& e, const std::string& input, bool limit_given)
{
  return TS::Invalid_input(input + ": " + e.problem() + (limit_given ? "" : "; --max-memory sets the limit"));
}

// A volume input (or the demo): read, then simplify_volume().
void run_on_volume(const Options& opt, const CLI::App& app, const TS::Volume_read_options& ropt,
                   const TS::Shape_simplification_options& sopt, const Say& say, Run& run)
{
  if(app.count("--resolution") || app.count("--complex"))
    throw TS::Invalid_input("--resolution and --complex apply to a mesh input (.off, .obj, .ply, .stl) only");
  const Stopwatch read;
  run.volume = run.demo ? demo_volume() : TS::read_volume(opt.input, ropt);
  const TS::Scalar_volume& v = run.volume;
  if(v.dimension != 3)
    throw TS::Invalid_input((run.demo ? std::string("demo") : opt.input) + ": a 3D volume is needed, this one is " +
                            std::to_string(v.dimension) + "D");
  run.read_seconds = read.seconds();
  say("read: " +
      (run.demo ? std::string("built-in demo volume (a noisy solid torus with voids and specks)") : opt.input) + ", " +
      std::to_string(v.size[0]) + "x" + std::to_string(v.size[1]) + "x" + std::to_string(v.size[2]) + " " +
      v.source_type);
  const Volume_shape shape = shape_of(opt, app, v, run, say);
  TS::Shape_simplification_options vopt = sopt;
  vopt.voxels = !opt.volume_outputs().empty() || !opt.changes.empty();
  if(!opt.protect.empty())
    vopt.protected_voxels = protected_voxels(opt.protect, v);
  TS::Volume_simplification_result vr;
  try {
    vr = TS::simplify_volume(*shape.field, shape.level_set, vopt);
  } catch(const TS::Insufficient_memory& e) {
    throw named_refusal(e, run.demo ? std::string("demo") : opt.input, !opt.max_memory.empty());
  }
  run.voxels = std::move(vr.voxels);
  run.memory = vr.memory_estimate;
  run.blocked = json::array();
  for(const auto& b : vr.blocked_pairs)
    run.blocked.push_back({{"dimension", b.dimension},
                           {"birth", b.birth_time},
                           {"death", b.death_time},
                           {"cut_blocked", b.cut_blocked},
                           {"fill_blocked", b.fill_blocked}});
  run.result = std::move(vr);
}

// Reads the input and runs the pipeline of its kind.
Run run_pipeline(const Options& opt, const CLI::App& app, const Say& say)
{
  Run run;
  run.demo = opt.input.empty();
  run.target = target_of(opt);
  TS::Shape_simplification_options sopt;
  sopt.target = run.target;
  sopt.measure = parse_measure(opt.measure);
  sopt.max_iterations = opt.max_iterations;
  if(!opt.max_memory.empty())
    sopt.max_memory_bytes = parse_memory_size(opt.max_memory);
  sopt.simplify = !opt.analyze;
  sopt.smoothing.enabled = !opt.no_smoothing;
  sopt.smoothing.measure_roughness = true; // for the report
  sopt.progress = say;
  TS::Volume_read_options ropt; // checked first, whatever the input
  if(!opt.raw_dims.empty() || !opt.raw_type.empty())
    ropt = TS::raw_read_options(opt.raw_dims, opt.raw_type, opt.raw_endian);
  run.mesh_input = !run.demo && !TS::mesh_format_of(opt.input).empty();
  if(run.mesh_input)
    run_on_mesh(opt, app, sopt, say, run);
  else
    run_on_volume(opt, app, ropt, sopt, say, run);
  return run;
}

void write_pairs_csv(const std::string& path, const TS::Shape_simplification_result& r)
{
  TS::write_staged_stream(path, [&](std::ostream& out) {
    out << "dim,birth,death,active\n";
    char line[128];
    for(const auto& p : r.input_pairs) {
      if(std::isinf(std::get<2>(p)))
        std::snprintf(line, sizeof line, "%d,%.17g,inf,%d\n", std::get<0>(p), std::get<1>(p), int(std::get<3>(p)));
      else
        std::snprintf(line, sizeof line, "%d,%.17g,%.17g,%d\n", std::get<0>(p), std::get<1>(p), std::get<2>(p),
                      int(std::get<3>(p)));
      out << line;
    }
  });
}

// The SVG persistence diagram of the input (for --diagram and --html).
std::string diagram_svg(const Options& opt, const Run& run)
{
  std::vector<TS::Diagram_point> points;
  for(const auto& p : run.result.input_pairs)
    points.push_back({std::get<0>(p), std::get<1>(p), std::get<2>(p)});
  TS::Diagram_svg_options svg;
  svg.title = "Persistence diagram of " + (run.demo ? std::string("the demo volume") : opt.input);
  std::ostringstream out;
  TS::write_persistence_diagram_svg(out, points, svg);
  return out.str();
}

// The mesh, the pairs and the diagram; returns the files written (the report comes later).
std::vector<std::string> write_outputs(const Options& opt, Run& run)
{
  const Stopwatch write;
  std::vector<std::string> written;
  if(!opt.analyze)
    for(const std::string& o : opt.mesh_outputs()) {
      TS::write_mesh(o, run.result.mesh);
      written.push_back(o);
    }
  const bool label_map = !opt.label.empty() && run.voxels.grid == TS::Simplified_voxels::Grid::input;
  for(const std::string& o : opt.volume_outputs()) {
    const TS::Scalar_volume out = label_map ? TS::simplified_label_volume(run.volume, run.voxels, std::stod(opt.label))
                                            : TS::simplified_voxel_volume(run.volume, run.voxels);
    for(const std::string& f : TS::write_volume(o, out).files)
      written.push_back(f);
  }
  if(!opt.changes.empty())
    for(const std::string& f : TS::write_volume(opt.changes, TS::simplified_voxel_volume(run.volume, run.voxels, true)).files)
      written.push_back(f);
  if(!opt.pairs.empty())
    write_pairs_csv(opt.pairs, run.result);
  if(!opt.diagram.empty()) {
    const std::string svg = diagram_svg(opt, run);
    TS::write_staged_stream(opt.diagram, [&](std::ostream& out) { out << svg; });
  }
  if(!opt.figure.empty())
    TS::write_png(opt.figure, TS::render_mesh_views(run.result.mesh));
  run.write_seconds = write.seconds();
  for(const std::string* f : {&opt.report, &opt.diagram, &opt.pairs, &opt.figure, &opt.html})
    if(!f->empty())
      written.push_back(*f);
  return written;
}

// --analyze: per dimension, the number of features and the most persistent ones.
void print_persistence_summary(const TS::Shape_simplification_result& r)
{
  for(int k = 0; k < 3; ++k) {
    std::vector<double> pers;
    for(const auto& p : r.input_pairs)
      if(std::get<0>(p) == k && std::get<3>(p))
        pers.push_back(std::get<2>(p) - std::get<1>(p));
    std::sort(pers.rbegin(), pers.rend());
    std::ostringstream s;
    s << "b" << k << " = " << pers.size();
    if(!pers.empty()) {
      s << "; most persistent:";
      for(std::size_t i = 0; i < std::min<std::size_t>(8, pers.size()); ++i)
        s << " " << pers[i];
    }
    std::cout << s.str() << "\n";
  }
}

json volume_output_json(const Options& opt, const Run& run)
{
  json j = TS::voxels_json(run.voxels);
  j["files"] = opt.volume_outputs();
  j["changes_file"] = opt.changes;
  return j;
}

// The library's report of the run (TS::simplification_report()), with what
// only the tool knows: files, the input's type and level set, the target's
// rule, reading, writing, memory.
json make_report(const Options& opt, const Run& run, const std::vector<std::string>& failures, double total_seconds)
{
  const TS::Shape_simplification_result& r = run.result;
  json report = TS::simplification_report(r);
  report["input"].update({{"file", run.demo ? "built-in demo" : opt.input},
                          {"size", run.volume.size},
                          {"type", run.volume.source_type},
                          {"iso", opt.iso},
                          {"inside", opt.inside},
                          {"connectivity", opt.connectivity}});
  if(!opt.label.empty()) {
    report["input"]["label"] = std::stoll(opt.label);
    report["input"].erase("iso");
    report["input"].erase("inside");
  }
  if(!run.filtration.is_null())
    report["filtration"] = run.filtration;
  if(!opt.protect.empty())
    report["protected"] = {{"file", opt.protect}, {"blocked_pairs", run.blocked}};
  if(run.mesh_input) {
    report["mesh_input"] = run.mesh_input_json;
    if(run.mesh_input_json["complex"] == "tetrahedral") {
      report["input"].erase("size");
      report["input"]["type"] = "triangle soup on a tetrahedral complex";
    }
  }
  report["target"] = opt.analyze ? json("analysis only")
                                 : json{{"rule", run.target.description(3)}, {"betti", r.target_betti}};
  if(!opt.analyze) {
    report["mesh"] = TS::mesh_check_json(r);
    report["mesh"]["files"] = opt.mesh_outputs();
    if(!opt.figure.empty())
      report["mesh"]["figure"] = opt.figure;
  }
  if(run.voxels.grid != TS::Simplified_voxels::Grid::none)
    report["volume"] = volume_output_json(opt, run);
  json& timings = report["timings"];
  timings["read"] = run.read_seconds;
  if(run.distance_seconds > 0)
    timings["distance"] = run.distance_seconds;
  for(const auto& ph : run.mesh_phases)
    timings[ph.name] = ph.seconds;
  timings["write"] = run.write_seconds;
  timings["total"] = total_seconds;
  report["peak_memory_bytes"] = peak_rss_bytes();
  if(run.memory.cells) // the estimate that was checked against the memory available (--max-memory)
    report["memory_estimate"] = {{"bytes", run.memory.bytes},
                                 {"cells", run.memory.cells},
                                 {"euler_characteristic", run.memory.euler_characteristic},
                                 {"double_times", run.memory.double_times}};
  report["failures"] = failures;
  report["success"] = failures.empty();
  return report;
}

void write_report(const std::string& path, const json& report)
{
  TS::write_staged_stream(path, [&](std::ostream& out) { out << report.dump(2) << "\n"; });
}

// The closing lines on stderr: Betti numbers, the mesh, the voxels, files.
void print_summary(const Options& opt, const Run& run, const std::vector<std::string>& written)
{
  const TS::Shape_simplification_result& r = run.result;
  auto b = [](const std::vector<std::size_t>& v) {
    return "(" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " + std::to_string(v[2]) + ")";
  };
  std::cerr << "input Betti numbers " << b(r.input_betti);
  if(!opt.analyze)
    std::cerr << ", target " << b(r.target_betti) << ", achieved " << b(r.betti) << (r.maximal ? "" : " (NOT maximal)")
              << "; mesh " << r.mesh_report.vertices << " vertices, " << r.mesh_report.faces << " faces, solid "
              << b({r.mesh_report.betti[0], r.mesh_report.betti[1], r.mesh_report.betti[2]})
              << (r.mesh_matches ? ", verified" : ", CHECK FAILED");
  std::cerr << "\n";
  const TS::Simplified_voxels& w = run.voxels;
  if(w.grid != TS::Simplified_voxels::Grid::none)
    std::cerr << "voxels: " << (w.grid == TS::Simplified_voxels::Grid::input ? "input grid" : "DOUBLED grid") << " "
              << w.size[0] << "x" << w.size[1] << "x" << w.size[2] << ", " << w.voxels_cut << " cut, " << w.voxels_filled
              << " filled, Betti numbers " << b(w.betti)
              << (w.matches ? ", verified" : ", CHECK FAILED") << "\n";
  if(!written.empty()) {
    std::cerr << "wrote:";
    for(const auto& f : written)
      std::cerr << " " << f;
    std::cerr << (run.demo ? " (in the current folder)" : "") << "\n";
  }
}

// Warnings and failures, on stderr whatever --quiet says.
void print_problems(const TS::Shape_simplification_result& r, const std::vector<std::string>& failures)
{
  for(const auto& w : r.warnings)
    std::cerr << "warning: " << w << "\n";
  for(const auto& f : failures)
    std::cerr << "FAILED: " << f << "\n";
}

// --labels and --label-target: the labels in order, each with its target.
std::vector<std::pair<long long, TS::Target>> label_targets(const Options& opt, const TS::Scalar_volume& map)
{
  std::vector<long long> labels;
  if(opt.labels == "all") {
    for(long long l : TS::labels_present(map))
      if(l != 0)
        labels.push_back(l);
  } else {
    std::stringstream list(opt.labels);
    for(std::string item; std::getline(list, item, ',');)
      labels.push_back(integer_of("--labels", item));
  }
  const bool common = !opt.target.empty() || opt.keep_persistence >= 0 || opt.keep_percent >= 0;
  std::vector<std::pair<long long, TS::Target>> out;
  for(long long l : labels) {
    std::optional<TS::Target> t;
    for(const std::string& lt : opt.label_targets) {
      const std::size_t colon = lt.find(':');
      if(colon == std::string::npos)
        throw TS::Invalid_input("--label-target " + lt + ": not L:B0,B1,B2");
      if(integer_of("--label-target", lt.substr(0, colon)) == l)
        t = parse_target(lt.substr(colon + 1));
    }
    if(!t && !common)
      throw TS::Invalid_input("label " + std::to_string(l) + " has no target: give --target or --label-target " +
                              std::to_string(l) + ":B0,B1,B2");
    out.emplace_back(l, t ? *t : target_of(opt));
  }
  return out;
}

json label_json(const TS::Label_simplification& l)
{
  const auto& r = l.result;
  return {{"label", l.label},
          {"box_first", l.box_first},
          {"box_size", l.box_size},
          {"input_betti", r.input_betti},
          {"target_betti", r.target_betti},
          {"betti", r.betti},
          {"maximal", r.maximal},
          {"reason", r.reason},
          {"voxels_cut", r.voxels.voxels_cut},
          {"voxels_filled", r.voxels.voxels_filled},
          {"grid", r.voxels.grid == TS::Simplified_voxels::Grid::input ? "input" : "doubled"},
          {"voxels_betti", r.voxels.betti},
          {"written", l.written}};
}

// --labels: the chosen labels of a label map, each on its box, the map
// written back; its own report. Returns the exit code.
int run_label_map(const Options& opt, const Say& say, const Stopwatch& total)
{
  const Stopwatch read;
  const TS::Scalar_volume map = TS::read_volume(opt.input);
  const double read_seconds = read.seconds();
  TS::Label_map_simplification_options lopt;
  lopt.labels = label_targets(opt, map);
  lopt.margin = opt.margin;
  lopt.connectivity = opt.connectivity == 26 ? TS::Connectivity::twenty_six : TS::Connectivity::six;
  lopt.measure = parse_measure(opt.measure);
  lopt.max_iterations = opt.max_iterations;
  if(!opt.max_memory.empty())
    lopt.max_memory_bytes = parse_memory_size(opt.max_memory);
  if(!opt.protect.empty())
    lopt.protected_voxels = protected_voxels(opt.protect, map);
  lopt.progress = say;
  say("read: " + opt.input + ", " + std::to_string(lopt.labels.size()) + " label(s) to simplify");
  TS::Label_map_simplification_result r;
  try {
    r = TS::simplify_label_map(map, lopt);
  } catch(const TS::Insufficient_memory& e) {
    throw named_refusal(e, opt.input, !opt.max_memory.empty());
  }
  std::vector<std::string> written;
  for(const std::string& o : opt.volume_outputs())
    for(const std::string& f : TS::write_volume(o, r.labels).files)
      written.push_back(f);
  if(!opt.changes.empty()) {
    TS::Scalar_volume changes = r.labels;
    changes.nifti.reset();
    changes.source_type = "uint8";
    for(std::size_t v = 0; v < changes.values.size(); ++v)
      changes.values[v] = map.values[v] == r.labels.values[v] ? 0 : (r.labels.values[v] == 0 ? 1 : 2);
    for(const std::string& f : TS::write_volume(opt.changes, changes).files)
      written.push_back(f);
  }
  json report = {{"input", {{"file", opt.input}, {"size", map.size}, {"type", map.source_type}}},
                 {"filtration", {{"kind", "signed distance"}, {"why", "--labels"}}},
                 {"margin", opt.margin},
                 {"labels", json::array()}};
  std::vector<std::string> failures;
  for(const auto& l : r.per_label) {
    report["labels"].push_back(label_json(l));
    if(!l.result.maximal)
      failures.push_back("label " + std::to_string(l.label) + ": target not reached: " + l.result.reason);
    else if(l.result.target_clamped)
      failures.push_back("label " + std::to_string(l.label) + ": target not reachable as asked: " +
                         l.result.warnings.front());
    else if(!l.written)
      failures.push_back("label " + std::to_string(l.label) + ": its voxels could not be written on the input grid "
                         "with the achieved Betti numbers; left unchanged");
  }
  report["timings"] = {{"read", read_seconds}, {"total", total.seconds()}};
  report["peak_memory_bytes"] = peak_rss_bytes();
  report["failures"] = failures;
  report["success"] = failures.empty();
  if(!opt.report.empty()) {
    write_report(opt.report, report);
    written.push_back(opt.report);
  }
  for(const auto& l : r.per_label) // warnings and failures even with --quiet, which hides progress only
    for(const auto& w : l.result.warnings)
      std::cerr << "warning: label " << l.label << ": " << w << "\n";
  for(const auto& f : failures)
    std::cerr << "FAILED: " << f << "\n";
  if(!opt.quiet) {
    std::cerr << r.per_label.size() << " label(s): " << r.per_label.size() - failures.size() << " simplified and verified\n";
    std::cerr << "wrote:";
    for(const auto& f : written)
      std::cerr << " " << f;
    std::cerr << "\n";
  }
  return failures.empty() ? 0 : 3;
}

// Ctrl-C, kill, a closed terminal: the outputs being written go (they are
// staged under temporary names, see Staged_file), then the signal ends the
// program as it would have.
extern "C" void remove_outputs_and_end(int signal)
{
  TS::remove_staged_files();
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

} // namespace

int main(int argc, char** argv)
{
  for(int s : {SIGINT, SIGTERM, SIGHUP})
    std::signal(s, remove_outputs_and_end);
  Options opt;
  CLI::App app{description, "topo_simplify"};
  if(const int code = parse_command_line(argc, argv, opt, app); code >= 0)
    return code;
  const Stopwatch total;
  const Say say = [&](const std::string& line) {
    if(opt.quiet)
      return;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%7.2f s", total.seconds());
    std::cerr << "[" << buf << "] " << line << "\n";
  };
  try {
    complete_and_check(opt, opt.input.empty());
    if(!opt.labels.empty())
      return run_label_map(opt, say, total);
    Run run = run_pipeline(opt, app, say);
    const std::vector<std::string> written = write_outputs(opt, run);
    if(opt.analyze)
      print_persistence_summary(run.result);
    const std::vector<std::string> failures = TS::failures_of(run.result, !opt.analyze, run.voxels);
    if(!opt.report.empty() || !opt.html.empty()) {
      const json report = make_report(opt, run, failures, total.seconds());
      if(!opt.report.empty())
        write_report(opt.report, report);
      if(!opt.html.empty()) {
        TS::Html_report_options page;
        page.title = "Topological simplification of " + (run.demo ? std::string("the demo volume") : opt.input);
        TS::write_html_report(opt.html, report, run.result.mesh, diagram_svg(opt, run), page);
      }
    }
    if(!opt.quiet) {
      say("write: " + std::to_string(written.size()) + " file(s)");
      print_summary(opt, run, written);
    }
    print_problems(run.result, failures); // --quiet hides progress only
    return failures.empty() ? 0 : 3;
  } catch(const TS::Invalid_input& e) {
    std::string what = e.what();
    const std::string prefix = "Topological_simplification: ";
    if(what.compare(0, prefix.size(), prefix) == 0)
      what = what.substr(prefix.size());
    std::cerr << "topo_simplify: " << what << "\n";
    return 2;
  } catch(const std::bad_alloc&) {
    std::cerr << "topo_simplify: not enough memory for " << (opt.input.empty() ? "the demo" : opt.input) << "\n";
    return 2;
  }
}
