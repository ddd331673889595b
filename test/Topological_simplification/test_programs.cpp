// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The command-line programs run as a user runs them: fixtures are written
// by the independent fixture writers, the programs' outputs are read back
// and compared with Betti numbers from connected components and the Euler
// characteristic; bad inputs must give exit code 2 and one line naming the
// file.

#include "support/betti_oracles.h"
#include "support/volume_fixtures.h"

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <cstdlib>
#include <cstring>
#include <fstream>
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
    fixtures::write_file(input, fixtures::npy_file(1, "<f4", false, {n, n, n},
                                                   fixtures::encode(fixtures::Kind::float32, values, false)));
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
                           "\"peak_memory_bytes\""})
      CHECK_THAT(rep, Catch::Contains(key));
  }
}

TEST_CASE("topo_simplify: analysis, demo, failed targets and bad input", "[programs][tool][errors]")
{
  const std::string dir = fixtures::scratch_dir("tool_bad");
  std::mt19937_64 rng(45);
  const std::uint64_t n = 24;
  const std::vector<double> values = synthetic("chain", n, rng);
  const std::string good = dir + "/chain.npy";
  fixtures::write_file(good, fixtures::npy_file(1, "<f4", false, {n, n, n},
                                                fixtures::encode(fixtures::Kind::float32, values, false)));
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
      tool + " --bogus"};
    fixtures::write_file(dir + "/raw.raw", std::string(64, '\0'));
    for(const auto& c : commands) {
      const Run r = run(c, dir);
      INFO(c << "\n" << r.err);
      CHECK(r.exit_code == 2);
      CHECK(count_lines(r.err) == 1);
    }
    const Run help = run(tool + " --help", dir);
    CHECK(help.exit_code == 0);
    for(const char* opt : {"--target", "--keep-persistence", "--keep-percent", "--iso", "--inside", "--measure",
                           "--max-iterations", "--report", "--diagram", "--pairs", "--quiet", "--analyze", "Examples"})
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
