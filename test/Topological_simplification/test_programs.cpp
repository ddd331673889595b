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

#include <cmath>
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
