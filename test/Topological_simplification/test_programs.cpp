// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The command-line programs run as a user runs them: fixtures are written
// by the independent fixture writers, the programs' outputs are read back
// and compared with Betti numbers from connected components and the Euler
// characteristic; bad inputs must give exit code 2 and one line naming the
// file.

#include "support/betti_oracles.h"
#include "support/png_oracle.h"
#include "support/volume_fixtures.h"

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_simplification;


namespace {

struct Run
{
  int exit_code = -1;
  std::string out, err;
};

// Runs `command` with stdout and stderr captured.
Run run(const std::string& command, const std::string& dir)
{
  const std::string out = dir + "/stdout.txt", err = dir + "/stderr.txt";
  const int status = std::system((command + " > " + out + " 2> " + err + " < /dev/null").c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = fixtures::read_file(out);
  r.err = fixtures::read_file(err);
  return r;
}

std::size_t count_lines(const std::string& s)
{
  std::size_t n = 0;
  for(char c : s)
    n += c == '\n';
  return n;
}

std::vector<std::string> split(const std::string& line, char sep)
{
  std::vector<std::string> parts;
  std::stringstream ss(line);
  std::string part;
  while(std::getline(ss, part, sep))
    parts.push_back(part);
  if(!line.empty() && line.back() == sep)
    parts.emplace_back();
  return parts;
}

// Betti numbers of the lower-star shape of `values` on a grid, by the oracle.
template <int D>
std::vector<std::size_t> oracle_betti(const typename TS::Cubical_complex<D>::Coordinates& size,
                                      const std::vector<double>& values, double iso, TS::Inside inside)
{
  const TS::Cubical_complex<D> K(size);
  const auto F = TS::make_lower_star_filtration(K, values, iso, inside);
  return toposimp_test::betti_by_components_and_euler(K, [&](std::uint64_t c) { return F.is_negative(c); });
}

std::vector<double> quantized(std::size_t n, std::mt19937_64& rng)
{
  std::uniform_int_distribution<int> q(-4, 4);
  std::vector<double> v(n);
  for(double& x : v)
    x = 0.25 * q(rng);
  return v;
}

const std::string exe = TOPOSIMP_PERSISTENCE_DIAGRAM_EXE;

// Whether the tools were built with TetGen (the tetrahedral mesh route).
#ifdef CGAL_TOPOLOGICAL_SIMPLIFICATION_LINKED_WITH_TETGEN
constexpr bool built_with_tetgen = true;
#else
constexpr bool built_with_tetgen = false;
#endif

} // namespace

TEST_CASE("persistence_diagram: active pairs are the Betti numbers of the shape", "[programs]")
{
  const std::string dir = fixtures::scratch_dir("pd");
  std::mt19937_64 rng(31);
  for(int t = 0; t < 6; ++t) {
    const bool three = t % 2 == 0;
    const std::uint64_t nx = 9 + t, ny = 8, nz = three ? 7 : 1;
    const std::vector<double> values = quantized(nx * ny * nz, rng);
    const double iso = t < 2 ? 0.0 : 0.3;
    const bool above = t >= 4;
    // C order, shape (Z, Y, X) or (Y, X): x varies fastest.
    const std::vector<std::uint64_t> shape = three ? std::vector<std::uint64_t>{nz, ny, nx}
                                                   : std::vector<std::uint64_t>{ny, nx};
    const std::string input = dir + "/field" + std::to_string(t) + ".npy";
    fixtures::write_file(input, fixtures::npy_file(1, "<f8", false, shape,
                                                   fixtures::encode(fixtures::Kind::float64, values, false)));
    std::string command = exe + " " + input + " --pairs " + dir + "/p.csv --summary " + dir + "/s.json --diagram " +
                          dir + "/d.svg";
    if(iso != 0)
      command += " --iso 0.3";
    if(above)
      command += " --inside above";
    const Run r = run(command, dir);
    INFO(command << "\n" << r.err);
    REQUIRE(r.exit_code == 0);
    const TS::Inside inside = above ? TS::Inside::above : TS::Inside::below;
    const std::vector<std::size_t> expected =
      three ? oracle_betti<3>({nx, ny, nz}, values, iso, inside) : oracle_betti<2>({nx, ny}, values, iso, inside);

    // CSV: header, then rows; the active rows per dimension are the Betti numbers.
    std::ifstream csv(dir + "/p.csv");
    std::string line;
    REQUIRE(std::getline(csv, line));
    CHECK(line == "dim,birth,death,birth_cell,death_cell,active");
    std::vector<std::size_t> active(expected.size(), 0);
    std::size_t rows = 0, essential = 0;
    while(std::getline(csv, line)) {
      const auto f = split(line, ',');
      REQUIRE(f.size() == 6);
      const int dim = std::stoi(f[0]);
      const double birth = std::stod(f[1]);
      REQUIRE(dim >= 0);
      REQUIRE(std::size_t(dim) < expected.size());
      if(f[2] == "inf") {
        ++essential;
        CHECK(f[4].empty());
      } else {
        CHECK(std::stod(f[2]) > birth); // only pairs of positive persistence are listed
      }
      // Times are value - iso (or iso - value): quarter steps shifted by iso.
      const double v = above ? iso - birth : birth + iso;
      CHECK(std::abs(v * 4 - std::round(v * 4)) < 1e-9);
      const bool is_active = f[5] == "1";
      CHECK(is_active == (birth < 0 && (f[2] == "inf" || std::stod(f[2]) >= 0)));
      active[std::size_t(dim)] += is_active;
      ++rows;
    }
    CHECK(active == expected);
    CHECK(essential == 1);
    CHECK(rows > 0);
    // Summary and diagram.
    const std::string summary = fixtures::read_file(dir + "/s.json");
    std::string betti = "\"betti\": [";
    for(std::size_t k = 0; k < expected.size(); ++k)
      betti += std::string(k ? "," : "") + "\n    " + std::to_string(expected[k]);
    CHECK_THAT(summary, Catch::Contains(betti));
    CHECK_THAT(summary, Catch::Contains("\"peak_memory_bytes\""));
    const std::string svg = fixtures::read_file(dir + "/d.svg");
    CHECK_THAT(svg, Catch::StartsWith("<?xml") || Catch::StartsWith("<svg"));
    CHECK_THAT(svg, Catch::Contains("</svg>"));
    // The same field as a headerless RAW file (big-endian float64): the same Betti numbers.
    if(t < 2) {
      const std::string raw = dir + "/field" + std::to_string(t) + ".raw";
      fixtures::write_file(raw, fixtures::encode(fixtures::Kind::float64, values, true));
      const std::string raw_command = exe + " " + raw + " --raw-dims " + std::to_string(nx) + "," +
                                      std::to_string(ny) + "," + std::to_string(nz) +
                                      " --raw-type float64 --raw-endian big --summary " + dir + "/r.json";
      const Run rr = run(raw_command, dir);
      INFO(raw_command << "\n" << rr.err);
      REQUIRE(rr.exit_code == 0);
      CHECK_THAT(fixtures::read_file(dir + "/r.json"), Catch::Contains(betti));
      // Without its dimensions a RAW file is refused in one line naming it.
      const Run missing = run(exe + " " + raw, dir);
      CHECK(missing.exit_code == 2);
      CHECK(count_lines(missing.err) == 1);
      CHECK_THAT(missing.err, Catch::Contains("field" + std::to_string(t) + ".raw"));
    }
  }
}

TEST_CASE("persistence_diagram: bad input exits 2 with one line naming the file", "[programs][errors]")
{
  const std::string dir = fixtures::scratch_dir("pd_bad");
  const std::vector<double> values(4 * 3 * 2, 1.0);
  const std::string good = fixtures::npy_file(1, "<f8", false, {2, 3, 4}, fixtures::encode(fixtures::Kind::float64, values, false));
  std::string nan_data = fixtures::encode(fixtures::Kind::float64, values, false);
  const double nan = std::nan("");
  std::memcpy(&nan_data[8 * 5], &nan, 8);
  const std::vector<std::pair<std::string, std::string>> cases = {
    {"truncated.npy", good.substr(0, good.size() - 5)},
    {"garbled.npy", std::string("\x93NUMPY\x01\x00\x10\x00{'descr': <<<>>>", 24) + std::string(40, '\x7f')},
    {"complex.npy", fixtures::npy_file(1, "<c16", false, {2, 3, 4}, std::string(2 * 3 * 4 * 16, '\0'))},
    {"rank1.npy", fixtures::npy_file(1, "<f8", false, {24}, fixtures::encode(fixtures::Kind::float64, values, false))},
    {"rank4.npy", fixtures::npy_file(1, "<f8", false, {2, 3, 2, 2}, fixtures::encode(fixtures::Kind::float64, values, false))},
    {"nan.npy", fixtures::npy_file(1, "<f8", false, {2, 3, 4}, nan_data)},
    {"empty.npy", ""},
  };
  for(const auto& c : cases) {
    const std::string path = dir + "/" + c.first;
    fixtures::write_file(path, c.second);
    const Run r = run(exe + " " + path, dir);
    INFO(c.first << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(count_lines(r.err) == 1);
    CHECK_THAT(r.err, Catch::Contains(c.first));
  }
  const Run missing = run(exe + " " + dir + "/missing.npy", dir);
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Catch::Contains("missing.npy"));
  fixtures::write_file(dir + "/good.npy", good);
  for(const std::string& options : {std::string("--inside sideways"), std::string("--iso abc"), std::string("--bogus")}) {
    const Run r = run(exe + " " + dir + "/good.npy " + options, dir);
    INFO(options << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(count_lines(r.err) == 1);
  }
  const Run unwritable = run(exe + " " + dir + "/good.npy --pairs /nonexistent/dir/p.csv", dir);
  CHECK(unwritable.exit_code == 2);
  CHECK_THAT(unwritable.err, Catch::Contains("/nonexistent/dir/p.csv"));
  const Run help = run(exe + " --help", dir);
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::Contains("--diagram"));
}

// ===================================================================== topo_simplify

namespace {

const std::string tool = TOPOSIMP_TOPO_SIMPLIFY_EXE;

// A mesh read back from an OFF file by a parser of its own, with its
// components (through shared vertices) and Euler characteristic per component.
struct Off_mesh
{
  std::size_t vertices = 0, faces = 0;
  std::vector<long long> euler; // per component
};

Off_mesh read_off(const std::string& path)
{
  std::ifstream in(path);
  std::string magic;
  in >> magic;
  REQUIRE(magic == "OFF");
  std::size_t nv = 0, nf = 0, ne = 0;
  in >> nv >> nf >> ne;
  for(std::size_t i = 0; i < nv; ++i) {
    double x, y, z;
    in >> x >> y >> z;
  }
  std::vector<std::array<std::size_t, 3>> tris(nf);
  for(auto& t : tris) {
    std::size_t k;
    in >> k;
    REQUIRE(k == 3);
    in >> t[0] >> t[1] >> t[2];
    std::string rest;
    std::getline(in, rest); // colours, if any
  }
  REQUIRE(in);
  toposimp_test::Union_find uf(nv);
  std::set<std::pair<std::size_t, std::size_t>> edges;
  for(const auto& t : tris)
    for(int i = 0; i < 3; ++i) {
      const std::size_t a = t[std::size_t(i)], b = t[std::size_t((i + 1) % 3)];
      edges.emplace(std::min(a, b), std::max(a, b));
      uf.unite(a, b);
    }
  std::map<std::size_t, long long> chi;
  std::vector<bool> used(nv, false);
  for(const auto& t : tris)
    for(std::size_t v : t)
      used[v] = true;
  for(std::size_t v = 0; v < nv; ++v)
    if(used[v])
      chi[uf.find(v)] += 1;
  for(const auto& e : edges)
    chi[uf.find(e.first)] -= 1;
  for(const auto& t : tris)
    chi[uf.find(t[0])] += 1;
  Off_mesh m;
  m.vertices = nv;
  m.faces = nf;
  for(const auto& c : chi)
    m.euler.push_back(c.second);
  return m;
}

// Synthetic volumes of known topology with noise, as float32 .npy (C order,
// x fastest): f < 0 inside.
std::vector<double> synthetic(const std::string& kind, std::uint64_t n, std::mt19937_64& rng)
{
  std::uniform_real_distribution<double> u(-1, 1);
  const std::size_t m = n / 3 + 2;
  std::vector<double> noise(m * m * m);
  for(double& x : noise)
    x = u(rng);
  std::vector<double> v(n * n * n);
  const double h = 2.0 / double(n - 1);
  for(std::uint64_t k = 0; k < n; ++k)
    for(std::uint64_t j = 0; j < n; ++j)
      for(std::uint64_t i = 0; i < n; ++i) {
        const double x = -1 + double(i) * h, y = -1 + double(j) * h, z = -1 + double(k) * h;
        double d = 1e9;
        if(kind == "chain") { // three tori side by side, overlapping: genus 3
          for(double cx : {-0.55, 0.0, 0.55})
            d = std::min(d, std::hypot(std::hypot(x - cx, y) - 0.28, z) - 0.1);
        } else if(kind == "cheese") { // a ball with four voids
          d = std::hypot(std::hypot(x, y), z) - 0.8;
          for(double c : {-0.4, 0.4})
            for(double c2 : {-0.3, 0.3})
              d = std::max(d, 0.15 - std::hypot(std::hypot(x - c, y - c2), z));
        } else { // pretzel: a slab with three holes, genus 3
          d = std::max({std::abs(x) - 0.85, std::abs(y) - 0.4, std::abs(z) - 0.2});
          for(double c : {-0.5, 0.0, 0.5})
            d = std::max(d, 0.15 - std::hypot(x - c, y));
        }
        d += 0.05 * noise[std::size_t(i / 3 + m * (j / 3 + m * (k / 3)))];
        v[std::size_t(i + n * (j + n * k))] = d;
      }
  return v;
}

// An n^3 float32 .npy of `values` (x fastest), the tool's volume input.
void write_cube_npy(const std::string& path, std::uint64_t n, const std::vector<double>& values)
{
  fixtures::write_file(path, fixtures::npy_file(1, "<f4", false, {n, n, n},
                                                fixtures::encode(fixtures::Kind::float32, values, false)));
}

} // namespace

TEST_CASE("topo_simplify end to end: synthetic shapes with noise reach their target", "[programs][tool]")
{
  const std::string dir = fixtures::scratch_dir("tool");
  std::mt19937_64 rng(44);
  struct Case
  {
    std::string kind, target;
    std::size_t b0, b1, b2;
  };
  const Case cases[] = {{"chain", "1,3,0", 1, 3, 0}, {"chain", "1,0,0", 1, 0, 0}, {"cheese", "1,0,4", 1, 0, 4},
                        {"cheese", "1,0,1", 1, 0, 1}, {"pretzel", "1,3,0", 1, 3, 0}, {"pretzel", "1,1,0", 1, 1, 0}};
  for(const Case& c : cases) {
    const std::uint64_t n = 40;
    const std::vector<double> values = synthetic(c.kind, n, rng);
    const std::string input = dir + "/" + c.kind + ".npy";
    write_cube_npy(input, n, values);
    const std::string out = dir + "/" + c.kind + ".off", report = dir + "/" + c.kind + ".json";
    const Run r = run(tool + " " + input + " --target " + c.target + " -o " + out + " --report " + report, dir);
    INFO(c.kind << " " << c.target << ":\n" << r.err);
    REQUIRE(r.exit_code == 0);
    // Independent count on the mesh read back from disk: components are the
    // shells (outer ones plus voids), sum of genera the handles.
    const Off_mesh mesh = read_off(out);
    CHECK(mesh.euler.size() == c.b0 + c.b2);
    long long genus = 0;
    for(long long chi : mesh.euler) {
      CHECK(chi % 2 == 0);
      genus += (2 - chi) / 2;
    }
    CHECK(genus == static_cast<long long>(c.b1));
    const std::string rep = fixtures::read_file(report);
    for(const char* key : {"\"input\"", "\"cells\"", "\"betti\"", "\"target\"", "\"achieved\"", "\"maximal\": true",
                           "\"iterations\"", "\"cuts\"", "\"fills\"", "\"mesh\"", "\"vertices\"", "\"faces\"",
                           "\"closed\": true", "\"manifold\": true", "\"self_intersections\": 0", "\"timings\"",
                           "\"peak_memory_bytes\"", "\"iteration_reports\"", "\"from_betti_numbers\"",
                           "\"skeletons\""})
      CHECK_THAT(rep, Catch::Contains(key));
    // Smoothed by default, every moved vertex on its cell edge.
    CHECK_THAT(rep, Catch::Contains("\"smoothing\"") && Catch::Contains("\"moved_vertices_off_their_cell_edges\": 0"));
  }
  // --no-smoothing: the same faces, the vertices as contoured, no smoothing in the report.
  const std::string input = dir + "/chain.npy", plain = dir + "/plain.off", smooth = dir + "/chain.off";
  const Run r = run(tool + " " + input + " --target 1,0,0 --no-smoothing -o " + plain + " --report " + dir + "/plain.json",
                    dir);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(fixtures::read_file(dir + "/plain.json"), !Catch::Contains("\"smoothing\""));
  const Run s = run(tool + " " + input + " --target 1,0,0 -o " + smooth, dir);
  REQUIRE(s.exit_code == 0);
  std::istringstream a(fixtures::read_file(plain)), b(fixtures::read_file(smooth));
  std::string la, lb;
  std::size_t lines = 0, differ = 0;
  std::getline(a, la), std::getline(b, lb); // OFF
  std::getline(a, la), std::getline(b, lb); // counts
  CHECK(la == lb);
  const std::size_t vertices = std::stoul(la);
  while(std::getline(a, la) && std::getline(b, lb)) {
    differ += la != lb;
    CHECK((lines < vertices || la == lb)); // faces the same
    ++lines;
  }
  CHECK(differ > 0);
}

TEST_CASE("topo_simplify: analysis, demo, failed targets and bad input", "[programs][tool][errors]")
{
  const std::string dir = fixtures::scratch_dir("tool_bad");
  std::mt19937_64 rng(45);
  const std::uint64_t n = 24;
  const std::vector<double> values = synthetic("chain", n, rng);
  const std::string good = dir + "/chain.npy";
  write_cube_npy(good, n, values);
  SECTION("--analyze prints the input's Betti numbers, writes diagram and pairs")
  {
    const Run r = run(tool + " " + good + " --analyze --diagram " + dir + "/d.svg --pairs " + dir + "/p.csv", dir);
    INFO(r.err);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("b0 = "));
    CHECK_THAT(fixtures::read_file(dir + "/d.svg"), Catch::Contains("</svg>"));
    CHECK_THAT(fixtures::read_file(dir + "/p.csv"), Catch::StartsWith("dim,birth,death,active"));
  }
  SECTION("the demo writes into the current folder and says where")
  {
    const Run r = run("cd " + dir + " && " + tool + " --quiet", dir);
    CHECK(r.exit_code == 0);
    CHECK(std::filesystem::exists(dir + "/topo_simplify_demo.ply"));
    CHECK(std::filesystem::exists(dir + "/topo_simplify_demo_report.json"));
    // The picture and the page: a PNG that libpng reads, of four 400-pixel
    // views with the mesh in them, and the page with its canvas and data.
    const auto figure = toposimp_test::decode_png(dir + "/topo_simplify_demo.png");
    INFO(figure.message);
    REQUIRE(figure.ok);
    CHECK(figure.width == 800);
    CHECK(figure.height == 800);
    std::size_t drawn = 0;
    for(std::size_t i = 0; i < figure.rgb.size(); i += 3)
      drawn += toposimp_test::classify_pixel(&figure.rgb[i]) != toposimp_test::Pixel_class::background;
    CHECK(drawn > 800 * 800 / 20);
    CHECK(drawn < 800 * 800 / 2);
    const std::string page = fixtures::read_file(dir + "/topo_simplify_demo_report.html");
    CHECK_THAT(page, Catch::Contains("<canvas id=\"view\""));
    CHECK_THAT(page, Catch::Contains("Target reached, output verified."));
    CHECK_THAT(page, Catch::Contains("id=\"mesh-triangles\""));
    CHECK_THAT(fixtures::read_file(dir + "/topo_simplify_demo_report.json"),
               Catch::Contains("\"figure\": \"topo_simplify_demo.png\""));
    const Run v = run("cd " + dir + " && " + tool, dir);
    CHECK_THAT(v.err, Catch::Contains("wrote:"));
    CHECK_THAT(v.err, Catch::Contains("current folder"));
  }
  SECTION("an infeasible target: exit 3, outputs still written, the report says why")
  {
    const Run r = run(tool + " " + good + " --target 0,1,0 -o " + dir + "/x.ply --report " + dir + "/x.json", dir);
    CHECK(r.exit_code == 3);
    CHECK(std::filesystem::exists(dir + "/x.ply"));
    CHECK_THAT(fixtures::read_file(dir + "/x.json"), Catch::Contains("\"success\": false"));
  }
  SECTION("a target above the input's Betti numbers: exit 3 and why, even with --quiet")
  {
    // Regression: an all-outside volume asked for one component exited 0
    // with an empty mesh, and --quiet hid the only sign, a warning.
    const std::vector<double> outside(std::size_t(n * n * n), 0.0); // an empty mask
    const std::string empty = dir + "/outside.npy";
    write_cube_npy(empty, n, outside);
    const Run r = run(tool + " " + empty + " --target 1,0,0 -q -o " + dir + "/e.ply --report " + dir + "/e.json", dir);
    INFO(r.err);
    CHECK(r.exit_code == 3);
    CHECK_THAT(r.err, Catch::Contains("warning: target b0"));
    CHECK_THAT(r.err, Catch::Contains("FAILED: target not reachable as asked"));
    CHECK(count_lines(r.err) == 2); // progress stays hidden
    const std::string report = fixtures::read_file(dir + "/e.json");
    CHECK_THAT(report, Catch::Contains("\"success\": false"));
    CHECK_THAT(report, Catch::Contains("not reachable as asked"));
    // Kept features that the input has: a success, quiet.
    const Run fine = run(tool + " " + good + " --target 1,0,0 -q -o " + dir + "/f.ply", dir);
    CHECK(fine.exit_code == 0);
    CHECK(fine.err.empty());
  }
  SECTION("bad input and usage: exit 2 and one line")
  {
    fixtures::write_file(dir + "/trunc.npy", fixtures::read_file(good).substr(0, 500));
    fixtures::write_file(dir + "/garbage.nrrd", std::string(300, '\x01'));
    const std::vector<std::string> commands = {
      tool + " " + dir + "/missing.npy -o " + dir + "/o.ply --target 1,0,0",
      tool + " " + dir + "/trunc.npy -o " + dir + "/o.ply --target 1,0,0",
      tool + " " + dir + "/garbage.nrrd -o " + dir + "/o.ply --target 1,0,0",
      tool + " " + good + " -o " + dir + "/o.xyz --target 1,0,0",
      tool + " " + good + " -o " + dir + "/o.ply --target 1,x,0",
      tool + " " + good + " -o " + dir + "/o.ply --target 1,0",
      tool + " " + good + " -o " + dir + "/o.ply --target 1,0,0 --keep-percent 5",
      tool + " " + good + " -o " + dir + "/o.ply --keep-percent 150",
      tool + " " + good + " -o " + dir + "/o.ply --target 1,0,0 --measure fastest",
      tool + " " + good + " -o " + dir + "/o.ply --target 1,0,0 --iso nan",
      tool + " " + good + " --target 1,0,0",
      tool + " " + good + " -o " + dir + "/o.ply",
      tool + " " + good + " -o /nonexistent/dir/o.ply --target 1,0,0",
      tool + " " + dir + "/raw.raw -o " + dir + "/o.ply --target 1,0,0",
      tool + " " + dir + "/raw.raw --raw-dims 4,4 --raw-type uint8 -o " + dir + "/o.ply --target 1,0,0",
      tool + " " + good + " -o " + dir + "/o.ply --target 1,0,0 --max-memory 5X",
      tool + " " + good + " -o " + dir + "/o.ply --target 1,0,0 --max-memory -1G",
      tool + " " + good + " -o " + dir + "/o.ply --target 1,0,0 --figure " + dir + "/f.jpg",
      tool + " " + good + " --analyze --figure " + dir + "/f.png",
      tool + " " + good + " -o " + dir + "/o.ply --target 1,0,0 --figure /nonexistent/dir/f.png",
      tool + " " + good + " -o " + dir + "/o.ply --target 1,0,0 --html /nonexistent/dir/r.html",
      tool + " --bogus"};
    fixtures::write_file(dir + "/raw.raw", std::string(64, '\0'));
    for(const auto& c : commands) {
      const Run r = run(c, dir);
      INFO(c << "\n" << r.err);
      CHECK(r.exit_code == 2);
      CHECK(count_lines(r.err) == 1);
    }
    // A volume whose estimated peak exceeds --max-memory: exit 2 before allocating, naming the
    // file, the estimate and a grid that would fit; nothing written.
    const Run big = run(tool + " " + good + " -q -o " + dir + "/big.ply --target 1,0,0 --max-memory 64K", dir);
    INFO(big.err);
    CHECK(big.exit_code == 2);
    CHECK(count_lines(big.err) == 1);
    CHECK_THAT(big.err, Catch::Contains(good + ": this volume needs about"));
    CHECK_THAT(big.err, Catch::Contains("0.1 MB allowed; the largest grid of this kind that would fit is about"));
    CHECK(!std::filesystem::exists(dir + "/big.ply"));
    const Run enough = run(tool + " " + good + " -q -o " + dir + "/big.ply --target 1,0,0 --max-memory 2G", dir);
    CHECK(enough.exit_code == 0);
    const Run help = run(tool + " --help", dir);
    CHECK(help.exit_code == 0);
    for(const char* opt : {"--max-memory", "--target", "--keep-persistence", "--keep-percent", "--iso", "--inside", "--measure",
                           "--max-iterations", "--report", "--diagram", "--pairs", "--quiet", "--analyze", "--figure",
                           "--html", "Examples"})
      CHECK_THAT(help.out, Catch::Contains(opt));
  }
}

TEST_CASE("topo_simplify: a mesh input (torus .off) simplified to a ball", "[programs][tool][mesh]")
{
  const std::string dir = fixtures::scratch_dir("tool_mesh");
  // An analytic torus (R 2, r 0.75), written as OFF.
  const int n = 48, m = 24;
  const double pi = 3.14159265358979323846;
  std::ostringstream off;
  off << "OFF\n" << n * m << " " << 2 * n * m << " 0\n";
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      const double u = 2 * pi * i / n, v = 2 * pi * j / m;
      off << (2 + 0.75 * std::cos(v)) * std::cos(u) << " " << (2 + 0.75 * std::cos(v)) * std::sin(u) << " "
          << 0.75 * std::sin(v) << "\n";
    }
  auto id = [&](int i, int j) { return ((i + n) % n) * m + (j + m) % m; };
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j)
      off << "3 " << id(i, j) << " " << id(i + 1, j) << " " << id(i + 1, j + 1) << "\n3 " << id(i, j) << " "
          << id(i + 1, j + 1) << " " << id(i, j + 1) << "\n";
  const std::string input = dir + "/torus.off", out = dir + "/ball.off", report = dir + "/torus.json";
  fixtures::write_file(input, off.str());
  const Run r = run(tool + " " + input + " --target 1,0,0 --resolution 48 --complex cubical -o " + out +
                      " --report " + report,
                    dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Off_mesh mesh = read_off(out);
  REQUIRE(mesh.euler.size() == 1);
  CHECK(mesh.euler[0] == 2);
  const std::string rep = fixtures::read_file(report);
  CHECK_THAT(rep, Catch::Contains("\"mesh_input\""));
  CHECK_THAT(rep, Catch::Contains("\"closed_components\": 1"));
  // Mesh-only and volume-only options are refused with exit code 2.
  const Run iso = run(tool + " " + input + " --iso 1 --target 1,0,0 -o " + out, dir);
  CHECK(iso.exit_code == 2);
  const Run bad = run(tool + " " + dir + "/missing.stl --target 1,0,0 -o " + out, dir);
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("missing.stl"));
}

// ---------------------------------------------------------------------------
// Mesh inputs through simplify_mesh(): both complexes, the shared data
// (tag [data], skipped when the folder is absent), noise recovery, a sweep
// of the noisy files for crashes and hangs, bad options.

namespace {

const std::string data_dir = TOPOSIMP_SHARED_DATA_DIR;

bool have_data()
{
  std::error_code ec;
  return std::filesystem::is_directory(data_dir + "/meshes/closed", ec);
}

// An independent count on an OFF file read back from disk: V - E + F over
// the vertices used by faces and the distinct undirected edges, and the
// connected components of the faces (union-find on faces sharing a vertex).
struct Off_count
{
  bool ok = false;
  long long vertices = 0, edges = 0, faces = 0, components = 0;
  long long euler() const { return vertices - edges + faces; }
};

Off_count count_off(const std::string& path)
{
  Off_count c;
  std::ifstream in(path);
  std::string magic;
  long long nv = 0, nf = 0, ne = 0;
  if(!(in >> magic >> nv >> nf >> ne) || magic != "OFF" || nv < 0 || nf < 0)
    return c;
  std::string line;
  std::getline(in, line);
  for(long long i = 0; i < nv; ++i)
    if(!std::getline(in, line))
      return c;
  std::vector<long long> parent(static_cast<std::size_t>(nf));
  for(long long f = 0; f < nf; ++f)
    parent[std::size_t(f)] = f;
  auto find = [&](long long x) {
    while(parent[std::size_t(x)] != x)
      x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
    return x;
  };
  std::vector<long long> first_face(std::size_t(nv), -1);
  std::set<std::pair<long long, long long>> edges;
  for(long long f = 0; f < nf; ++f) {
    if(!std::getline(in, line))
      return c;
    std::istringstream ls(line);
    long long k = 0;
    ls >> k;
    if(k < 3)
      return c;
    std::vector<long long> v(static_cast<std::size_t>(k));
    for(auto& x : v)
      if(!(ls >> x) || x < 0 || x >= nv)
        return c;
    for(std::size_t i = 0; i < v.size(); ++i) {
      const long long a = v[i], b = v[(i + 1) % v.size()];
      edges.insert({std::min(a, b), std::max(a, b)});
      if(first_face[std::size_t(a)] < 0)
        first_face[std::size_t(a)] = f;
      else
        parent[std::size_t(find(f))] = find(first_face[std::size_t(a)]);
    }
  }
  for(long long v = 0; v < nv; ++v)
    c.vertices += first_face[std::size_t(v)] >= 0;
  c.edges = static_cast<long long>(edges.size());
  c.faces = nf;
  for(long long f = 0; f < nf; ++f)
    c.components += find(f) == f;
  c.ok = true;
  return c;
}

// "b0 = 1; ..." lines of --analyze on stdout.
std::vector<long long> analyzed_betti(const std::string& out)
{
  std::vector<long long> b(3, -1);
  std::istringstream ss(out);
  std::string line;
  while(std::getline(ss, line))
    for(int k = 0; k < 3; ++k) {
      const std::string key = "b" + std::to_string(k) + " = ";
      if(line.compare(0, key.size(), key) == 0)
        b[std::size_t(k)] = std::stoll(line.substr(key.size()));
    }
  return b;
}

struct Known_mesh
{
  const char* file;
  long long b0, b1, b2;
  int cubical_resolution, tetrahedral_resolution;
};

// Resolutions are the lowest that resolve each solid with some margin on
// this machine (measured): plate_holes' small holes and fixed_top's thin
// parts need 64 grid cells. The tetrahedral complex resolves these at 16
// (fertility's self-intersecting triangles are left out of the constraints
// and its regions are blocked there).
const Known_mesh fast_meshes[] = {
  {"torus.off", 1, 1, 0, 48, 16},       {"eight.off", 1, 2, 0, 48, 16},
  {"knot.off", 1, 1, 0, 48, 16},        {"mushroom.off", 1, 0, 0, 48, 16},
  {"pinion.off", 1, 1, 0, 48, 16},      {"plate_holes.STL", 1, 5, 0, 64, 16},
  {"gear_quads.obj", 1, 1, 0, 48, 16},   {"thepart_degenerated.off", 1, 2, 0, 48, 16},
  {"fertility_polygonal_binary.off", 1, 4, 0, 48, 16},
};
// Larger meshes: the tetrahedral complex resolves them at 32 (a few seconds
// each, with the gap refinement; 1002_tray_bottom's genus 23 too). A cubical
// resolution 0: the grid does not resolve the solid at any practical
// resolution (neptune's trident is thinner than a cell of a 128 grid and
// falls apart), so only the tetrahedral complex is asked.
const Known_mesh slow_meshes[] = {
  {"kitten_nf20k.off", 1, 1, 0, 48, 32},
  {"fertility.off", 1, 4, 0, 48, 32},
  {"fixed_top.ply", 1, 7, 0, 64, 32},
  {"rockerArm_polygonal.obj", 1, 1, 0, 48, 32},
  {"neptune.off", 1, 3, 0, 0, 16},
};

void check_analysis(const Known_mesh& m, const std::string& complex, const std::string& dir)
{
  const int res = complex == "cubical" ? m.cubical_resolution : m.tetrahedral_resolution;
  const std::string report = dir + "/analysis.json";
  const std::string command = "timeout 300 " + tool + " " + data_dir + "/meshes/closed/" + m.file +
                              " --analyze -q --complex " + complex + " --resolution " + std::to_string(res) +
                              " --report " + report;
  const Run r = run(command, dir);
  INFO(command << "\n" << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(analyzed_betti(r.out) == std::vector<long long>{m.b0, m.b1, m.b2});
  const std::string rep = fixtures::read_file(report);
  CHECK_THAT(rep, Catch::Contains("\"mesh_input\""));
  CHECK_THAT(rep, Catch::Contains("\"complex\": \"" + complex + "\""));
  CHECK_THAT(rep, Catch::Contains(complex == "cubical" ? "\"grid\"" : "\"tetrahedralization\""));
}

// A closed quad mesh of a torus (R, r) around the z axis, appended to an OFF body.
struct Soup_writer
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<int, 3>> triangles;
  void grid(int n, int m, const std::function<std::array<double, 3>(double, double)>& f, bool wrap_v)
  {
    const int base = int(points.size());
    const int rows = wrap_v ? m : m + 1;
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < rows; ++j)
        points.push_back(f(double(i) / n, double(j) / m));
    auto id = [&](int i, int j) { return base + ((i + n) % n) * rows + (wrap_v ? (j + m) % m : j); };
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < m; ++j) {
        triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
  }
  std::string off() const
  {
    std::ostringstream s;
    s << std::setprecision(17) << "OFF\n" << points.size() << " " << triangles.size() << " 0\n";
    for(const auto& p : points)
      s << p[0] << " " << p[1] << " " << p[2] << "\n";
    for(const auto& t : triangles)
      s << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
    return s.str();
  }
};

const double pi = 3.14159265358979323846;

void add_torus(Soup_writer& w, double R, double r)
{
  w.grid(48, 24, [=](double u, double v) {
    const double a = 2 * pi * u, b = 2 * pi * v;
    return std::array<double, 3>{(R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b)};
  }, true);
}

// A sphere (UV, poles collapsed to rings of repeated points: the repair welds them).
void add_sphere(Soup_writer& w, double cx, double cy, double cz, double r)
{
  w.grid(16, 8, [=](double u, double v) {
    const double a = 2 * pi * u, b = pi * v;
    const double sb = v <= 0 || v >= 1 ? 0.0 : std::sin(b); // exact poles, welded by the repair
    return std::array<double, 3>{cx + r * sb * std::cos(a), cy + r * sb * std::sin(a), cz + r * std::cos(b)};
  }, false);
}

// A closed tube (capsule) of radius r along the segment p-q.
void add_tube(Soup_writer& w, std::array<double, 3> p, std::array<double, 3> q, double r)
{
  const std::array<double, 3> d{q[0] - p[0], q[1] - p[1], q[2] - p[2]};
  const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const std::array<double, 3> e{d[0] / len, d[1] / len, d[2] / len};
  // Two unit vectors orthogonal to e.
  std::array<double, 3> a = std::abs(e[2]) < 0.9 ? std::array<double, 3>{0, 0, 1} : std::array<double, 3>{1, 0, 0};
  const double dot = a[0] * e[0] + a[1] * e[1] + a[2] * e[2];
  a = {a[0] - dot * e[0], a[1] - dot * e[1], a[2] - dot * e[2]};
  const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  a = {a[0] / na, a[1] / na, a[2] / na};
  const std::array<double, 3> b{e[1] * a[2] - e[2] * a[1], e[2] * a[0] - e[0] * a[2], e[0] * a[1] - e[1] * a[0]};
  // Capsule: parameter v in [0, 1] runs over cap, cylinder, cap.
  w.grid(16, 24, [=](double u, double v) {
    const double t = 2 * pi * u;
    double along, rad;
    if(v < 0.25) { // first cap: angle 0..pi/2
      const double s = v / 0.25 * pi / 2;
      along = -r * std::cos(s);
      rad = r * std::sin(s);
    } else if(v > 0.75) {
      const double s = (1 - v) / 0.25 * pi / 2;
      along = len + r * std::cos(s);
      rad = r * std::sin(s);
    } else {
      along = (v - 0.25) / 0.5 * len;
      rad = r;
    }
    std::array<double, 3> x;
    for(int k = 0; k < 3; ++k)
      x[std::size_t(k)] = p[std::size_t(k)] + along * e[std::size_t(k)] +
                          rad * (std::cos(t) * a[std::size_t(k)] + std::sin(t) * b[std::size_t(k)]);
    return x;
  }, false);
}

std::string noisy_torus_off()
{
  Soup_writer w;
  add_torus(w, 2, 0.75);
  // Two thin handles across the hole, their ends buried in the tube (the
  // soup self-intersects there), and three specks off the torus.
  add_tube(w, {-2.2, 0, 0.35}, {2.2, 0, 0.35}, 0.14);
  add_tube(w, {0, -2.2, -0.35}, {0, 2.2, -0.35}, 0.14);
  add_sphere(w, 0, 0, 1.6, 0.2);
  add_sphere(w, 3.4, 0, 0, 0.2);
  add_sphere(w, -1.2, 2.4, 1.0, 0.2);
  return w.off();
}

} // namespace

TEST_CASE("topo_simplify: the closed data meshes' solid Betti numbers through both complexes",
          "[programs][tool][mesh][data]")
{
  if(!have_data())
    SUCCEED("shared data folder absent: skipped");
  else {
    const std::string dir = fixtures::scratch_dir("tool_mesh_analyze");
    for(const Known_mesh& m : fast_meshes)
      for(const std::string complex : {"cubical", "tetrahedral"})
        if(complex == "cubical" || built_with_tetgen)
          check_analysis(m, complex, dir);
    for(const Known_mesh& m : slow_meshes)
      if(m.cubical_resolution > 0)
        check_analysis(m, "cubical", dir);
  }
}

TEST_CASE("topo_simplify: the larger closed data meshes through the tetrahedral complex",
          "[programs][tool][mesh][data]")
{
  if(!have_data() || !built_with_tetgen)
    SUCCEED("shared data folder absent, or no TetGen: skipped");
  else {
    const std::string dir = fixtures::scratch_dir("tool_mesh_analyze_larger");
    for(const Known_mesh& m : slow_meshes)
      check_analysis(m, "tetrahedral", dir);
    check_analysis({"1002_tray_bottom.STL", 1, 23, 0, 128, 32}, "tetrahedral", dir);
    // The two speed-benchmark statues at the default resolution: lucy has
    // slots about 1/1000 of its height wide, which a bridge across once
    // turned into a handle.
    check_analysis({"lucy.ply", 1, 0, 0, 0, 64}, "tetrahedral", dir);
    check_analysis({"horse.ply", 1, 0, 0, 0, 64}, "tetrahedral", dir);
  }
}

TEST_CASE("topo_simplify: data meshes simplified to genus 0, checked on the file", "[programs][tool][mesh][data]")
{
  if(!have_data())
    SUCCEED("shared data folder absent: skipped");
  else {
    const std::string dir = fixtures::scratch_dir("tool_mesh_genus0");
    // 1002_tray_bottom (genus 23) has its own case below.
    const std::pair<const char*, const char*> cases[] = {{"eight.off", "tetrahedral --resolution 16"},
                                                         {"fertility.off", "cubical --resolution 48"},
                                                         {"plate_holes.STL", "cubical --resolution 64"},
                                                         {"fixed_top.ply", "cubical --resolution 64"}};
    for(const auto& c : cases) {
      if(!built_with_tetgen && std::string(c.second).rfind("tetrahedral", 0) == 0)
        continue;
      const std::string out = dir + "/ball.off", report = dir + "/ball.json";
      std::filesystem::remove(out);
      const std::string command = "timeout 300 " + tool + " " + data_dir + "/meshes/closed/" + c.first +
                                  " --target 1,0,0 -q --complex " + c.second + " -o " + out + " --report " + report;
      const Run r = run(command, dir);
      INFO(command << "\n" << r.err);
      REQUIRE(r.exit_code == 0);
      const Off_count k = count_off(out);
      REQUIRE(k.ok);
      CHECK(k.faces > 0);
      CHECK(k.euler() == 2);
      CHECK(k.components == 1);
      CHECK_THAT(fixtures::read_file(report), Catch::Contains("\"success\": true"));
    }
  }
}

// 1002_tray_bottom (genus 23): the tetrahedral complex at 32 resolves it;
// the grid needs 128 cells.
TEST_CASE("topo_simplify: 1002_tray_bottom simplified to genus 0", "[programs][tool][mesh][data]")
{
  if(!have_data())
    SUCCEED("shared data folder absent: skipped");
  else {
    const std::string dir = fixtures::scratch_dir("tool_mesh_tray");
    const std::string out = dir + "/ball.off";
    const std::string command = "timeout 600 " + tool + " " + data_dir +
                                "/meshes/closed/1002_tray_bottom.STL --target 1,0,0 -q --resolution 32 -o " + out;
    const Run r = run(command, dir);
    INFO(command << "\n" << r.err);
    REQUIRE(r.exit_code == 0);
    const Off_count c = count_off(out);
    REQUIRE(c.ok);
    CHECK(c.euler() == 2);
    CHECK(c.components == 1);
  }
}

void check_noise_recovery(const std::string& complex)
{
  // One folder per complex: CTest runs the two cases in parallel.
  const std::string dir = fixtures::scratch_dir("tool_mesh_noise_" + complex.substr(0, complex.find(' ')));
  const std::string input = dir + "/noisy_torus.off";
  fixtures::write_file(input, noisy_torus_off());
  {
    const std::string out = dir + "/clean.off", report = dir + "/clean.json";
    std::filesystem::remove(out);
    const std::string command = "timeout 300 " + tool + " " + input + " --target 1,1,0 --complex " + complex + " -o " + out +
                                " --report " + report;
    const Run r = run(command, dir);
    INFO(command << "\n" << r.err);
    REQUIRE(r.exit_code == 0);
    // The noise was seen: 1 + 3 specks components, 1 + 2 handles.
    CHECK_THAT(r.err, Catch::Contains("input Betti numbers (4, 3, 0)"));
    const Off_count k = count_off(out);
    REQUIRE(k.ok);
    CHECK(k.euler() == 0);
    CHECK(k.components == 1);
  }
}

TEST_CASE("topo_simplify: a torus with handles and specks in the soup is recovered", "[programs][tool][mesh]")
{
  check_noise_recovery("cubical --resolution 64");
}

// The same soup is self-intersecting (the tubes' ends are buried in the
// torus): the intersecting triangles are left out of TetGen's constraints.
// At 48 tetrahedron edges the specks and handles are all resolved.
TEST_CASE("topo_simplify: the noisy torus through the tetrahedral complex", "[programs][tool][mesh]")
{
  if(built_with_tetgen)
    check_noise_recovery("tetrahedral --resolution 48");
}

void sweep(const std::string& complex, const std::set<std::string>& excluded)
{
  const std::string dir = fixtures::scratch_dir("tool_mesh_sweep");
  std::vector<std::string> files;
  for(const char* sub : {"/meshes/noisy", "/meshes/thingi10k"})
    for(const auto& e : std::filesystem::directory_iterator(data_dir + sub))
      if(!excluded.count(e.path().filename().string()))
        files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() + excluded.size() >= 25);
  std::map<int, int> codes;
  for(const auto& f : files) {
    // timeout exits 124 on a hang; a crash shows as 128 + signal.
    const std::string command =
      "timeout 120 " + tool + " " + f + " --target 1,0,0 -q --complex " + complex + " -o " + dir + "/o.off";
    const Run r = run(command, dir);
    INFO(command << "\n" << r.err);
    CHECK((r.exit_code == 0 || r.exit_code == 2 || r.exit_code == 3));
    if(r.exit_code == 2)
      CHECK(count_lines(r.err) == 1);
    ++codes[r.exit_code];
  }
  INFO("exit 0: " << codes[0] << ", 2: " << codes[2] << ", 3: " << codes[3]);
  CHECK(codes[0] > 0);
}

TEST_CASE("topo_simplify: every noisy and Thingi10K data file ends with 0, 2 or 3, never a crash or hang",
          "[programs][tool][mesh][data]")
{
  if(!have_data())
    SUCCEED("shared data folder absent: skipped");
  else
    sweep("cubical --resolution 24", {});
}

// The default complex on the same files (under a second each here).
TEST_CASE("topo_simplify: the noisy and Thingi10K files through the tetrahedral complex",
          "[programs][tool][mesh][data]")
{
  if(!have_data() || !built_with_tetgen)
    SUCCEED("shared data folder absent, or no TetGen: skipped");
  else
    sweep("tetrahedral --resolution 12", {});
}

TEST_CASE("topo_simplify: bad mesh options exit 2 with one line naming the option or file",
          "[programs][tool][mesh][errors]")
{
  const std::string dir = fixtures::scratch_dir("tool_mesh_bad");
  Soup_writer w;
  add_torus(w, 2, 0.75);
  const std::string good = dir + "/torus.off";
  fixtures::write_file(good, w.off());
  fixtures::write_file(dir + "/garbage.off", "OFF\n3 1 0\n0 0 0\n1 zz 0\n");
  fixtures::write_file(dir + "/range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  fixtures::write_file(dir + "/flat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n");
  fixtures::write_file(dir + "/vol.npy", fixtures::npy_file(1, "<f8", false, {4, 4, 4},
                                                            fixtures::encode(fixtures::Kind::float64,
                                                                             std::vector<double>(64, 1.0), false)));
  const std::string o = " -o " + dir + "/o.off --target 1,0,0";
  const std::pair<std::string, std::string> cases[] = {
    {tool + " " + good + " --resolution 0" + o, "--resolution"},
    {tool + " " + good + " --resolution 1" + o, "--resolution"},
    {tool + " " + good + " --resolution many" + o, "--resolution"},
    {tool + " " + good + " --complex foo" + o, "--complex"},
    {tool + " " + dir + "/missing.ply" + o, "missing.ply"},
    {tool + " " + dir + "/garbage.off" + o, "garbage.off"},
    {tool + " " + dir + "/range.off" + o, "range.off"},
    {tool + " " + dir + "/flat.off -q" + o, "flat.off"},
    {tool + " " + dir + "/vol.npy --complex cubical" + o, "--complex"},
    {tool + " " + good + " --inside above" + o, "--inside"},
  };
  for(const auto& c : cases) {
    const Run r = run(c.first, dir);
    INFO(c.first << "\n" << r.err);
    CHECK(r.exit_code == 2);
    CHECK(count_lines(r.err) == 1);
    CHECK_THAT(r.err, Catch::Contains(c.second));
  }
  const Run help = run(tool + " --help", dir);
  CHECK(help.exit_code == 0);
  for(const char* s : {"--complex", "--resolution", "tetrahedral", "cubical", ".stl --target 1,0,0"})
    CHECK_THAT(help.out, Catch::Contains(s));
}

// With TetGen the tetrahedral complex is the default for meshes; without,
// the cubical one is, and asking for the tetrahedral one is a clear error.
TEST_CASE("topo_simplify: the default mesh complex, with and without TetGen", "[programs][tool][mesh][tetgen]")
{
  const std::string dir = fixtures::scratch_dir("tool_mesh_tetgen");
  Soup_writer w;
  add_torus(w, 2, 0.75);
  const std::string torus = dir + "/torus.off", report = dir + "/torus.json";
  fixtures::write_file(torus, w.off());
  const Run analysis = run(tool + " " + torus + " --analyze -q --resolution 24 --report " + report, dir);
  INFO(analysis.err);
  REQUIRE(analysis.exit_code == 0);
  const std::string rep = fixtures::read_file(report);
  CHECK_THAT(rep, Catch::Contains(built_with_tetgen ? "\"complex\": \"tetrahedral\"" : "\"complex\": \"cubical\""));
  CHECK(analyzed_betti(analysis.out) == std::vector<long long>{1, 1, 0});
  if(!built_with_tetgen) {
    const Run r = run(tool + " " + torus + " --complex tetrahedral --target 1,0,0 -o " + dir + "/o.off", dir);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK(count_lines(r.err) == 1);
    CHECK_THAT(r.err, Catch::Contains("--complex tetrahedral") && Catch::Contains("TetGen"));
  }
}

namespace {

// A report without what varies from run to run: the "seconds" and
// "timings" objects and the peak memory.
std::string without_times(const std::string& report)
{
  std::istringstream in(report);
  std::string out, line;
  int skipping = 0; // brace depth inside a skipped object
  while(std::getline(in, line)) {
    if(skipping == 0 && (line.find("\"seconds\": {") != std::string::npos ||
                         line.find("\"timings\": {") != std::string::npos)) {
      skipping = 1;
      continue;
    }
    if(skipping > 0) {
      skipping += int(std::count(line.begin(), line.end(), '{')) - int(std::count(line.begin(), line.end(), '}'));
      continue;
    }
    if(line.find("\"peak_memory_bytes\"") == std::string::npos && line.find("_seconds\"") == std::string::npos &&
       line.find("\"seconds_") == std::string::npos)
      out += line + "\n";
  }
  return out;
}

} // namespace

TEST_CASE("topo_simplify: byte-identical meshes, volumes and reports on 1 and 2 threads", "[programs][tool]")
{
  const std::string dir = fixtures::scratch_dir("tool_threads");
  std::mt19937_64 rng(7);
  const std::uint64_t n = 48;
  write_cube_npy(dir + "/pretzel.npy", n, synthetic("pretzel", n, rng));
  fixtures::write_file(dir + "/torus.off", noisy_torus_off());
  const struct
  {
    std::string input, options, outputs;
  } runs[] = {{"pretzel.npy", "--target 1,0,0", "out.ply out.nii.gz changes.nrrd"},
              {"torus.off", "--target 1,1,0 --complex cubical --resolution 40", "out.ply"}};
  for(const auto& c : runs) {
    std::map<std::string, std::string> first;
    for(const char* threads : {"1", "2"}) {
      const std::string sub = dir + "/t" + threads;
      std::filesystem::create_directories(sub);
      std::string command = "cd " + sub + " && TOPOSIMP_THREADS=" + threads + " " + tool + " ../" + c.input + " " +
                            c.options + " -q --report report.json";
      std::istringstream outs(c.outputs);
      std::vector<std::string> files{"report.json"};
      for(std::string f; outs >> f;) {
        command += (f.rfind("changes", 0) == 0 ? " --changes " : " -o ") + f;
        files.push_back(f);
      }
      const Run r = run(command, sub);
      INFO(command << "\n" << r.err);
      REQUIRE(r.exit_code == 0);
      for(const std::string& f : files) {
        std::string bytes = fixtures::read_file(sub + "/" + f);
        REQUIRE(!bytes.empty());
        if(f == "report.json")
          bytes = without_times(bytes);
        if(first.count(f) == 0)
          first[f] = bytes;
        else
          CHECK((bytes == first[f] ? "same" : "DIFFERENT: " + c.input + " " + f) == std::string("same"));
      }
    }
  }
}

TEST_CASE("topo_simplify: an interrupted run leaves the old outputs or complete ones, no partial file",
          "[programs][tool]")
{
  // SIGTERM and SIGINT at times spread over a run, the write phase
  // included: each output is then byte for byte the old file or the one a
  // full run writes, and no temporary file stays.
  const std::string dir = fixtures::scratch_dir("tool_interrupted");
  std::mt19937_64 rng(11);
  const std::uint64_t n = 96;
  write_cube_npy(dir + "/chain.npy", n, synthetic("chain", n, rng));
  const std::vector<std::string> outputs = {"m.off", "m.ply", "v.nii", "v.tif", "report.json"};
  const std::string command = tool + " ../chain.npy --target 1,0,0 -o m.off -o m.ply -o v.nii -o v.tif "
                                     "--report report.json";
  // Two full runs; the kill times come from the faster one, since a run
  // slowed by a busy machine (CTest runs tests side by side) would put
  // every kill after the end of the later, faster runs.
  double seconds = 0, writing = 0;
  std::map<std::string, std::string> complete;
  for(int round = 0; round < 2; ++round) {
    const std::string full = dir + "/full" + std::to_string(round);
    std::filesystem::create_directories(full);
    const auto start = std::chrono::steady_clock::now();
    const Run first = run("cd " + full + " && " + command, full);
    REQUIRE(first.exit_code == 0);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // When the writing begins: the time stamp of the progress line before it.
    const std::size_t checks = first.err.find("] checks:");
    REQUIRE(checks != std::string::npos);
    if(round == 0 || s < seconds) {
      seconds = s;
      writing = std::stod(first.err.substr(first.err.rfind('[', checks) + 1));
    }
    for(const auto& f : outputs) {
      const std::string bytes = fixtures::read_file(full + "/" + f);
      if(round == 0)
        complete[f] = bytes;
      else if(f != "report.json")
        CHECK(bytes == complete[f]);
    }
  }
  const int kills = 10;
  int interrupted = 0;
  for(int k = 0; k < kills; ++k) {
    const std::string sub = dir + "/k" + std::to_string(k);
    std::filesystem::remove_all(sub);
    std::filesystem::create_directories(sub);
    for(const auto& f : outputs)
      fixtures::write_file(sub + "/" + f, "old " + f + "\n");
    // Spread from well before the writing to the end of the run.
    const double at = 0.5 * writing + (seconds - 0.5 * writing) * (k + 0.5) / kills;
    char delay[32];
    std::snprintf(delay, sizeof delay, "%.3f", at);
    const char* signal = k % 2 ? "INT" : "TERM";
    const Run r = run("cd " + sub + " && timeout -s " + std::string(signal) + " " + delay + " " + command + " -q", sub);
    INFO("signal " << signal << " after " << delay << " s of " << seconds << " s, exit " << r.exit_code << "\n"
                   << r.err);
    interrupted += r.exit_code == 124;
    CHECK((r.exit_code == 0 || r.exit_code == 124));
    for(const auto& f : outputs) {
      const std::string bytes = fixtures::read_file(sub + "/" + f);
      const bool old = bytes == "old " + f + "\n";
      const bool whole = f == "report.json" ? without_times(bytes) == without_times(complete[f]) : bytes == complete[f];
      CHECK(((old || whole) ? "old or complete" : "PARTIAL " + f) == std::string("old or complete"));
    }
    for(const auto& e : std::filesystem::directory_iterator(sub))
      CHECK(e.path().filename().string().find(".part") == std::string::npos);
  }
  CHECK(interrupted > 0); // some runs were cut short
}
