// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 3 (contouring of cubical shapes), mesh checks and mesh writers.
// Every contoured mesh must pass all checks, and the Betti numbers of the
// solid it bounds (computed from the mesh only) must equal those of the shape
// complex computed independently (components + Euler characteristic, or
// brute-force Z/2 ranks on small grids). Written files are read back with
// the small parsers below and compared by counts and Euler characteristic.

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/filtration/Shape_cells.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/shapes/contour_cubical_shape.h>
#include <CGAL/Topological_simplification/shapes/io/write_mesh.h>
#include <CGAL/Topological_simplification/shapes/mesh_checks.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <support/betti_oracles.h>
#include <support/mesh_oracles.h>
#include <support/z2_homology.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Complex = TS::Cubical_complex<3>;
using Filt = TS::Filtration<std::uint32_t>;

namespace {

struct Volume
{
  Complex K;
  std::vector<double> values;
};

Volume make_volume(std::uint64_t nx, std::uint64_t ny, std::uint64_t nz,
                   const std::function<double(double, double, double)>& f)
{
  Volume v{Complex({nx, ny, nz}), {}};
  v.values.resize(std::size_t(v.K.number_of_vertices()));
  for(std::uint64_t k = 0; k < nz; ++k)
    for(std::uint64_t j = 0; j < ny; ++j)
      for(std::uint64_t i = 0; i < nx; ++i)
        v.values[std::size_t(i + nx * (j + ny * k))] = f(double(i), double(j), double(k));
  return v;
}

std::vector<std::size_t> shape_betti(const Complex& K, const Filt& F)
{
  return toposimp_test::betti_by_components_and_euler(K, [&](std::uint64_t c) { return F.is_negative(std::size_t(c)); });
}

std::array<std::size_t, 3> as3(const std::vector<std::size_t>& b)
{
  return {{b[0], b[1], b[2]}};
}

// Contours, checks, and compares with the shape complex's Betti numbers.
TS::Mesh_check_report contour_and_check(const Complex& K, const Filt& F, const std::vector<double>& values,
                                        Mesh& mesh, const TS::Contouring_options& options = TS::Contouring_options())
{
  const auto stats = TS::contour_cubical_shape(K, F, values, mesh, options);
  CHECK(stats.rejected_faces == 0);
  const auto report = TS::check_mesh(mesh);
  INFO(report.to_string());
  CHECK(report.valid());
  const auto expected = as3(shape_betti(K, F));
  if(F.number_of_negative_cells() == 0)
    CHECK(mesh.number_of_faces() == 0);
  else
    CHECK(report.betti == expected);
  return report;
}

// The star of cell c inside the shape: c and its co-faces that are negative.
std::vector<std::uint64_t> star_in_shape(const Complex& K, const Filt& F, std::uint64_t c)
{
  std::set<std::uint64_t> seen{c};
  std::vector<std::uint64_t> todo{c};
  while(!todo.empty()) {
    const auto x = todo.back();
    todo.pop_back();
    K.for_each_cofacet(x, [&](std::uint64_t y) {
      if(F.is_negative(std::size_t(y)) && seen.insert(y).second)
        todo.push_back(y);
    });
  }
  return {seen.begin(), seen.end()};
}

// The closure of cell c outside the shape: c and its positive faces.
std::vector<std::uint64_t> closure_outside(const Complex& K, const Filt& F, std::uint64_t c)
{
  std::set<std::uint64_t> seen{c};
  std::vector<std::uint64_t> todo{c};
  while(!todo.empty()) {
    const auto x = todo.back();
    todo.pop_back();
    K.for_each_facet(x, [&](std::uint64_t y) {
      if(!F.is_negative(std::size_t(y)) && seen.insert(y).second)
        todo.push_back(y);
    });
  }
  return {seen.begin(), seen.end()};
}

const std::vector<std::uint64_t> no_cells;

void cut(const Complex& K, Filt& F, std::uint64_t c, std::vector<std::uint64_t>* record = nullptr)
{
  const auto cells = star_in_shape(K, F, c);
  F.migrate(no_cells, cells);
  if(record)
    record->insert(record->end(), cells.begin(), cells.end());
}

void fill(const Complex& K, Filt& F, std::uint64_t c, std::vector<std::uint64_t>* record = nullptr)
{
  const auto cells = closure_outside(K, F, c);
  F.migrate(cells, no_cells);
  if(record)
    record->insert(record->end(), cells.begin(), cells.end());
}

double sq(double x) { return x * x; }

// Distance to a circle of radius R in the plane z = cz, centred at (cx, cy, cz), axis z.
double torus(double x, double y, double z, double cx, double cy, double cz, double R, double r)
{
  const double d = std::sqrt(sq(x - cx) + sq(y - cy)) - R;
  return std::sqrt(d * d + sq(z - cz)) - r;
}

// The same torus with axis y (for chaining).
double torus_y(double x, double y, double z, double cx, double cy, double cz, double R, double r)
{
  const double d = std::sqrt(sq(x - cx) + sq(z - cz)) - R;
  return std::sqrt(d * d + sq(y - cy)) - r;
}

} // namespace

TEST_CASE("generated Marching Cubes table: loops cover every crossed edge once", "[contouring]")
{
  const auto& table = TS::internal::cube_configurations();
  std::size_t coned = 0;
  for(unsigned m = 0; m < 256; ++m) {
    std::vector<int> count(12, 0);
    for(const auto& loop : table[m].loops) {
      CHECK(loop.size() >= 3);
      for(int e : loop)
        ++count[std::size_t(e)];
    }
    for(int e = 0; e < 12; ++e) {
      const int a = TS::internal::Cube_topology::edge_corner[e][0], b = TS::internal::Cube_topology::edge_corner[e][1];
      const bool crossed = ((m >> a) & 1u) != ((m >> b) & 1u);
      CHECK(count[std::size_t(e)] == (crossed ? 1 : 0));
    }
    if(!table[m].needs_cone)
      CHECK(table[m].loops.size() <= 2); // one disk, or two opposite corners
    coned += table[m].needs_cone;
  }
  // 2 x 3 configurations with 2 corners diagonal on a face and nothing else,
  // ... : the exact count is a property of the rule; it must include the rings.
  for(unsigned c = 0; c < 4; ++c)
    CHECK(table[255u ^ ((1u << c) | (1u << (7 - c)))].needs_cone);
  CHECK(!table[1].needs_cone);
  CHECK(!table[0x81].needs_cone); // opposite corners: two separate triangles
  CHECK(table[0x81].loops.size() == 2);
  CHECK(coned > 4);
}

TEST_CASE("contouring smooth shapes of known topology", "[contouring]")
{
  struct Case
  {
    const char* name;
    std::uint64_t n;
    std::function<double(double, double, double)> f;
    std::array<std::size_t, 3> betti;
  };
  const std::vector<Case> cases = {
    {"ball", 14, [](double x, double y, double z) { return std::sqrt(sq(x - 6.5) + sq(y - 6.3) + sq(z - 6.6)) - 4.7; },
     {{1, 0, 0}}},
    {"solid torus", 20,
     [](double x, double y, double z) { return torus(x, y, z, 9.6, 9.4, 9.5, 5.2, 2.1); }, {{1, 1, 0}}},
    {"two chained tori", 26,
     [](double x, double y, double z) {
       return std::min(torus(x, y, z, 9.3, 12.4, 12.6, 5.0, 1.7), torus_y(x, y, z, 14.5, 12.4, 12.6, 5.0, 1.7));
     },
     {{2, 2, 0}}},
    {"ball with a void", 18,
     [](double x, double y, double z) {
       const double d = std::sqrt(sq(x - 8.4) + sq(y - 8.6) + sq(z - 8.5));
       return std::max(d - 6.8, 3.1 - d);
     },
     {{1, 0, 1}}},
    {"ball with a toroidal void", 24,
     [](double x, double y, double z) {
       const double d = std::sqrt(sq(x - 11.4) + sq(y - 11.6) + sq(z - 11.5));
       return std::max(d - 10.2, -torus(x, y, z, 11.4, 11.6, 11.5, 5.3, 1.9));
     },
     {{1, 1, 1}}},
  };
  for(const auto& c : cases) {
    SECTION(c.name)
    {
      const Volume v = make_volume(c.n, c.n, c.n, c.f);
      const Filt F = TS::make_lower_star_filtration(v.K, v.values);
      REQUIRE(as3(shape_betti(v.K, F)) == c.betti);
      Mesh mesh;
      const auto report = contour_and_check(v.K, F, v.values, mesh);
      CHECK(report.betti == c.betti);
      // Where nothing was refined, vertices are plain MC positions: every
      // vertex is within one cell of the zero set.
      for(auto vtx : mesh.vertices()) {
        const auto& p = mesh.point(vtx);
        CHECK(std::abs(c.f(p.x(), p.y(), p.z())) < 1.0);
      }
    }
  }
}

TEST_CASE("Swiss cheese: a box with random spherical holes and random blobs", "[contouring]")
{
  std::mt19937 rng(7);
  for(int t = 0; t < 4; ++t) {
    std::uniform_real_distribution<double> pos(3.0, 17.0), rad(1.0, 2.6);
    std::vector<std::array<double, 4>> holes, blobs;
    for(int i = 0; i < 9; ++i)
      holes.push_back({{pos(rng), pos(rng), pos(rng), rad(rng)}});
    for(int i = 0; i < 4; ++i)
      blobs.push_back({{pos(rng), pos(rng), pos(rng), rad(rng)}});
    const Volume v = make_volume(21, 21, 21, [&](double x, double y, double z) {
      double f = std::max({std::abs(x - 10) - 7.3, std::abs(y - 10) - 7.2, std::abs(z - 10) - 7.1});
      for(const auto& h : holes)
        f = std::max(f, h[3] - std::sqrt(sq(x - h[0]) + sq(y - h[1]) + sq(z - h[2])));
      for(const auto& b : blobs)
        f = std::min(f, std::sqrt(sq(x - b[0]) + sq(y - b[1]) + sq(z - b[2])) - b[3] * 0.6);
      return f;
    });
    const Filt F = TS::make_lower_star_filtration(v.K, v.values);
    Mesh mesh;
    contour_and_check(v.K, F, v.values, mesh);
  }
}

TEST_CASE("a shape touching the grid border is closed", "[contouring]")
{
  const Volume v = make_volume(8, 9, 7, [](double x, double y, double z) {
    return std::sqrt(sq(x - 3.5) + sq(y - 4.1) + sq(z - 3.2)) - 5.0;
  });
  const Filt F = TS::make_lower_star_filtration(v.K, v.values);
  Mesh mesh;
  const auto report = contour_and_check(v.K, F, v.values, mesh);
  CHECK(report.betti == (std::array<std::size_t, 3>{{1, 0, 0}}));
  // The whole grid inside.
  const Volume w = make_volume(3, 4, 2, [](double, double, double) { return -1.0; });
  const Filt G = TS::make_lower_star_filtration(w.K, w.values);
  Mesh all;
  contour_and_check(w.K, G, {}, all);
  // Empty shape: empty mesh.
  const Volume e = make_volume(4, 4, 4, [](double, double, double) { return 1.0; });
  Mesh none;
  TS::contour_cubical_shape(e.K, TS::make_lower_star_filtration(e.K, e.values), e.values, none);
  CHECK(none.number_of_faces() == 0);
}

TEST_CASE("random fields on small grids", "[contouring]")
{
  std::mt19937 rng(2026);
  std::size_t cases = 0, zbrute = 0;
  const auto start = std::chrono::steady_clock::now();
  for(int t = 0; t < 240; ++t) {
    std::uniform_int_distribution<int> dim(2, t < 120 ? 7 : 12);
    const std::uint64_t nx = std::uint64_t(dim(rng)), ny = std::uint64_t(dim(rng)), nz = std::uint64_t(dim(rng));
    Volume v{Complex({nx, ny, nz}), {}};
    v.values.resize(std::size_t(v.K.number_of_vertices()));
    const int mode = t % 3;
    std::uniform_int_distribution<int> q(-2, 2);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for(auto& x : v.values)
      x = mode == 0 ? double(q(rng)) : u(rng) + (mode == 2 ? 0.3 : 0.0); // quantized (with zeros) or continuous
    const bool pad = t % 4 == 1;
    if(pad) // a padded variant: outside layer on the border
      for(std::uint64_t k = 0; k < nz; ++k)
        for(std::uint64_t j = 0; j < ny; ++j)
          for(std::uint64_t i = 0; i < nx; ++i)
            if(i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1)
              v.values[std::size_t(i + nx * (j + ny * k))] = 1.0;
    const Filt F = TS::make_lower_star_filtration(v.K, v.values);
    Mesh mesh;
    INFO("case " << t << " grid " << nx << "x" << ny << "x" << nz);
    contour_and_check(v.K, F, t % 5 == 0 ? std::vector<double>() : v.values, mesh);
    if(v.K.number_of_cells() < 1500) {
      const auto z = toposimp_test::z2_betti_numbers(v.K, [&](std::uint64_t c) { return F.is_negative(std::size_t(c)); });
      CHECK(std::vector<std::size_t>(z.begin(), z.begin() + 3) == shape_betti(v.K, F));
      ++zbrute;
    }
    ++cases;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WARN("random fields: " << cases << " cases (" << zbrute << " also by brute-force ranks) in " << seconds << " s");
  CHECK(cases == 240);
}

TEST_CASE("nontrivial cells: cut square, cut cube, cut edge", "[contouring]")
{
  SECTION("a cut square through a slab makes a hole")
  {
    // A slab 1 cell thick, 3x3 cells wide; cutting its middle square gives a
    // ring (b1 = 1); the square's vertices stay negative.
    const Volume v = make_volume(7, 7, 4, [](double x, double y, double z) {
      return (x >= 1 && x <= 4 && y >= 1 && y <= 4 && z >= 1 && z <= 2) ? -1.0 : 1.0;
    });
    Filt F = TS::make_lower_star_filtration(v.K, v.values);
    REQUIRE(as3(shape_betti(v.K, F)) == (std::array<std::size_t, 3>{{1, 0, 0}}));
    // The middle square of the slab's bottom face z = 1: x in [2,3], y in [2,3].
    const std::uint64_t sq = v.K.cell({5, 5, 2});
    REQUIRE(v.K.cell_dimension(sq) == 2);
    // Cut the square and the cube above it: a hole through the slab.
    std::vector<std::uint64_t> cuts;
    cut(v.K, F, sq, &cuts);
    const std::uint64_t top = v.K.cell({5, 5, 4});
    cut(v.K, F, top, &cuts);
    REQUIRE(as3(shape_betti(v.K, F)) == (std::array<std::size_t, 3>{{1, 1, 0}}));
    Mesh mesh;
    TS::Contouring_options opt;
    opt.cut_cells = std::move(cuts);
    const auto report = contour_and_check(v.K, F, v.values, mesh, opt);
    CHECK(report.betti == (std::array<std::size_t, 3>{{1, 1, 0}}));
    auto label = mesh.property_map<Mesh::Face_index, std::uint8_t>("f:label");
    REQUIRE(label.second);
    std::size_t cut_faces = 0;
    for(auto f : mesh.faces())
      cut_faces += label.first[f] == 1;
    CHECK(cut_faces > 0);
    CHECK(cut_faces < mesh.number_of_faces());
  }
  SECTION("cutting the interior cube of a 3x3x3 block leaves a one-cube void")
  {
    const Volume v = make_volume(6, 6, 6, [](double x, double y, double z) {
      return (x >= 1 && x <= 4 && y >= 1 && y <= 4 && z >= 1 && z <= 4) ? -1.0 : 1.0;
    });
    Filt F = TS::make_lower_star_filtration(v.K, v.values);
    const std::uint64_t centre = v.K.cell({5, 5, 5});
    REQUIRE(v.K.cell_dimension(centre) == 3);
    cut(v.K, F, centre);
    REQUIRE(as3(shape_betti(v.K, F)) == (std::array<std::size_t, 3>{{1, 0, 1}}));
    Mesh mesh;
    const auto report = contour_and_check(v.K, F, v.values, mesh);
    CHECK(report.betti == (std::array<std::size_t, 3>{{1, 0, 1}}));
    CHECK(report.components == 2);
  }
  SECTION("cutting an edge of a thin ring, and of a block")
  {
    // A square ring of unit-width edges in a plane: cutting one of its edges
    // breaks the loop (b1 1 -> 0).
    const Volume v = make_volume(6, 6, 3, [](double x, double y, double z) {
      const bool ring = z == 1 && x >= 1 && x <= 4 && y >= 1 && y <= 4 && (x == 1 || x == 4 || y == 1 || y == 4);
      return ring ? -1.0 : 1.0;
    });
    Filt F = TS::make_lower_star_filtration(v.K, v.values);
    REQUIRE(as3(shape_betti(v.K, F)) == (std::array<std::size_t, 3>{{1, 1, 0}}));
    const std::uint64_t e = v.K.cell({2 * 2 + 1, 2, 2}); // edge (2,1,1)-(3,1,1)
    REQUIRE(v.K.cell_dimension(e) == 1);
    cut(v.K, F, e);
    REQUIRE(as3(shape_betti(v.K, F)) == (std::array<std::size_t, 3>{{1, 0, 0}}));
    Mesh mesh;
    contour_and_check(v.K, F, v.values, mesh);
    // An edge inside a solid block: cutting its star carves a tunnel-free
    // cavity? No: the star of an interior edge is the edge, 4 squares and 4
    // cubes, leaving a void.
    const Volume b = make_volume(6, 6, 6, [](double x, double y, double z) {
      return (x >= 1 && x <= 4 && y >= 1 && y <= 4 && z >= 1 && z <= 4) ? -1.0 : 1.0;
    });
    Filt G = TS::make_lower_star_filtration(b.K, b.values);
    cut(b.K, G, b.K.cell({5, 4, 4}));
    REQUIRE(as3(shape_betti(b.K, G)) == (std::array<std::size_t, 3>{{1, 0, 1}}));
    Mesh mesh2;
    contour_and_check(b.K, G, b.values, mesh2);
  }
}

TEST_CASE("random cuts and fills (nontrivial cells everywhere)", "[contouring]")
{
  std::mt19937 rng(99);
  std::size_t total_nontrivial = 0;
  for(int t = 0; t < 120; ++t) {
    std::uniform_int_distribution<int> dim(3, 9);
    const std::uint64_t nx = std::uint64_t(dim(rng)), ny = std::uint64_t(dim(rng)), nz = std::uint64_t(dim(rng));
    Volume v{Complex({nx, ny, nz}), {}};
    v.values.resize(std::size_t(v.K.number_of_vertices()));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double bias = (t % 3) * 0.4 - 0.2;
    for(auto& x : v.values)
      x = u(rng) - bias;
    Filt F = TS::make_lower_star_filtration(v.K, v.values);
    std::uniform_int_distribution<std::uint64_t> cell(0, v.K.number_of_cells() - 1);
    std::vector<std::uint64_t> cuts, fills;
    for(int r = 0; r < 6; ++r) {
      // A random negative cell of dimension >= 1 to cut, a random positive cell to fill.
      for(int tries = 0; tries < 50; ++tries) {
        const std::uint64_t c = cell(rng);
        if(F.is_negative(std::size_t(c)) && v.K.cell_dimension(c) >= (r % 2 ? 1 : 2)) {
          cut(v.K, F, c, &cuts);
          break;
        }
      }
      for(int tries = 0; tries < 50; ++tries) {
        const std::uint64_t c = cell(rng);
        if(!F.is_negative(std::size_t(c)) && (r % 3 != 0 || v.K.cell_dimension(c) == 3)) {
          fill(v.K, F, c, &fills);
          break;
        }
      }
    }
    REQUIRE(F.is_valid(v.K));
    Mesh mesh;
    TS::Contouring_options opt;
    opt.cut_cells = std::move(cuts);
    opt.filled_cells = std::move(fills);
    INFO("case " << t);
    const auto stats = TS::contour_cubical_shape(v.K, F, v.values, mesh, opt);
    total_nontrivial += stats.nontrivial_cells;
    const auto report = TS::check_mesh(mesh);
    INFO(report.to_string());
    CHECK(stats.rejected_faces == 0);
    CHECK(report.valid());
    CHECK(report.betti == as3(shape_betti(v.K, F)));
    // The shape's cells alone (what the pipelines keep once the filtration
    // is freed) give the same mesh, point for point.
    Mesh from_bits;
    const TS::Shape_cells shape(F);
    for(std::uint64_t c = 0; c < v.K.number_of_cells(); ++c)
      REQUIRE(shape.is_negative(std::size_t(c)) == F.is_negative(std::size_t(c)));
    TS::contour_cubical_shape(v.K, shape, v.values, from_bits, opt);
    CHECK(toposimp_test::same_mesh_point_for_point(mesh, from_bits));
  }
  CHECK(total_nontrivial > 50);
}

TEST_CASE("fill labels", "[contouring]")
{
  // Two balls joined by a filled bridge of cells.
  const Volume v = make_volume(16, 9, 9, [](double x, double y, double z) {
    return std::min(std::sqrt(sq(x - 3.6) + sq(y - 4.2) + sq(z - 4.1)) - 2.6,
                    std::sqrt(sq(x - 11.4) + sq(y - 4.2) + sq(z - 4.1)) - 2.6);
  });
  Filt F = TS::make_lower_star_filtration(v.K, v.values);
  REQUIRE(as3(shape_betti(v.K, F)) == (std::array<std::size_t, 3>{{2, 0, 0}}));
  std::vector<std::uint64_t> fills;
  for(std::uint64_t x = 2 * 5; x <= 2 * 10; ++x) // the edges and vertices of y = 4, z = 4 from x = 5 to 10
    if(!F.is_negative(std::size_t(v.K.cell({x, 8, 8}))))
      fill(v.K, F, v.K.cell({x, 8, 8}), &fills);
  REQUIRE(as3(shape_betti(v.K, F)) == (std::array<std::size_t, 3>{{1, 0, 0}}));
  TS::Contouring_options opt;
  opt.filled_cells = std::move(fills);
  Mesh mesh;
  contour_and_check(v.K, F, v.values, mesh, opt);
  auto label = mesh.property_map<Mesh::Face_index, std::uint8_t>("f:label").first;
  std::size_t filled = 0;
  for(auto f : mesh.faces())
    filled += label[f] == 2;
  CHECK(filled > 0);
}

TEST_CASE("mesh checks report failures and solid Betti numbers", "[mesh]")
{
  const Volume v = make_volume(20, 20, 20, [](double x, double y, double z) { return torus(x, y, z, 9.6, 9.4, 9.5, 5.2, 2.1); });
  const Filt F = TS::make_lower_star_filtration(v.K, v.values);
  Mesh torus_mesh;
  TS::contour_cubical_shape(v.K, F, v.values, torus_mesh);
  const auto good = TS::check_mesh(torus_mesh);
  CHECK(good.valid());
  CHECK(good.betti == (std::array<std::size_t, 3>{{1, 1, 0}}));
  CHECK(good.shells.size() == 1);
  CHECK(good.shells[0].genus == 1);
  CHECK(good.to_json().find("\"betti\": [1, 1, 0]") != std::string::npos);
  CHECK(CGAL::Polygon_mesh_processing::is_outward_oriented(torus_mesh));

  SECTION("reversed orientation")
  {
    Mesh m = torus_mesh;
    CGAL::Polygon_mesh_processing::reverse_face_orientations(m);
    const auto r = TS::check_mesh(m);
    CHECK(!r.oriented_outward);
    CHECK(!r.valid());
    CHECK(r.failures().find("oriented") != std::string::npos);
  }
  SECTION("a hole")
  {
    Mesh m = torus_mesh;
    CGAL::Euler::remove_face(m.halfedge(*m.faces().begin()), m);
    const auto r = TS::check_mesh(m);
    CHECK(!r.closed);
    CHECK(r.border_edges == 3);
    CHECK(!r.betti_valid);
    CHECK(r.to_json().find("\"betti\": null") != std::string::npos);
  }
  SECTION("self-intersection: two overlapping copies")
  {
    Mesh m = torus_mesh;
    Mesh shifted = torus_mesh;
    for(auto vtx : shifted.vertices()) {
      const auto p = shifted.point(vtx);
      shifted.point(vtx) = Point(p.x() + 0.7, p.y() + 0.3, p.z());
    }
    m.join(shifted);
    const auto r = TS::check_mesh(m);
    CHECK(!r.self_intersection_free);
    CHECK(r.self_intersecting_pairs > 0);
    CHECK(!r.valid());
  }
  SECTION("a toroidal void inside a ball: b1 = 1 from the inner shell")
  {
    const Volume w = make_volume(24, 24, 24, [](double x, double y, double z) {
      const double d = std::sqrt(sq(x - 11.4) + sq(y - 11.6) + sq(z - 11.5));
      return std::max(d - 10.2, -torus(x, y, z, 11.4, 11.6, 11.5, 5.3, 1.9));
    });
    Mesh m;
    TS::contour_cubical_shape(w.K, TS::make_lower_star_filtration(w.K, w.values), w.values, m);
    const auto r = TS::check_mesh(m);
    CHECK(r.valid());
    CHECK(r.betti == (std::array<std::size_t, 3>{{1, 1, 1}}));
    std::size_t inner = 0;
    for(const auto& s : r.shells)
      if(!s.outer) {
        ++inner;
        CHECK(s.genus == 1);
        CHECK(s.signed_volume < 0);
      }
    CHECK(inner == 1);
  }
  SECTION("nested: a ball in a void in a ball")
  {
    const Volume w = make_volume(20, 20, 20, [](double x, double y, double z) {
      const double d = std::sqrt(sq(x - 9.4) + sq(y - 9.6) + sq(z - 9.5));
      return std::min(std::max(d - 8.6, 5.7 - d), d - 2.8);
    });
    Mesh m;
    TS::contour_cubical_shape(w.K, TS::make_lower_star_filtration(w.K, w.values), w.values, m);
    const auto r = TS::check_mesh(m);
    CHECK(r.valid());
    CHECK(r.betti == (std::array<std::size_t, 3>{{2, 0, 1}}));
  }
}

namespace {

// The oracle: CGAL's own global box intersection and predicates.
std::size_t pmp_self_intersections(const Mesh& m)
{
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(m, std::back_inserter(pairs));
  return pairs.size();
}

// Checks the grid count against PMP, counted and stopping at the first.
void compare_with_pmp(const Mesh& m, bool expect_grid = true)
{
  TS::internal::Self_intersection_statistics st;
  const std::size_t ours = TS::internal::count_self_intersections(m, false, &st);
  INFO(m.number_of_faces() << " faces, " << st.candidate_pairs << " candidate pairs, " << st.exact_pairs
                           << " exact, fallback " << st.fallback);
  CHECK(ours == pmp_self_intersections(m));
  CHECK(TS::internal::count_self_intersections(m, true) ==
        (CGAL::Polygon_mesh_processing::does_self_intersect(m) ? 1u : 0u));
  // Any number of threads: the same count and statistics.
  for(std::size_t threads : {1, 2, 3, 7}) {
    TS::internal::Self_intersection_statistics t;
    CHECK(TS::internal::count_self_intersections(m, false, &t, threads) == ours);
    CHECK(t.candidate_pairs == st.candidate_pairs);
    CHECK(t.exact_pairs == st.exact_pairs);
    CHECK(TS::internal::count_self_intersections(m, true, nullptr, threads) == (ours > 0 ? 1u : 0u));
  }
  if(expect_grid)
    CHECK(!st.fallback);
  const auto r = TS::check_mesh(m);
  CHECK(r.self_intersecting_pairs == ours);
  CHECK(r.self_intersection_free == (ours == 0));
}

Mesh::Vertex_index add_point(Mesh& m, double x, double y, double z) { return m.add_vertex(Point(x, y, z)); }

} // namespace

TEST_CASE("self-intersections: the grid count equals PMP::self_intersections", "[mesh]")
{
  std::mt19937 rng(12345);
  SECTION("random faces on a small lattice: shared and coincident vertices, coplanar overlaps, folds")
  {
    for(int trial = 0; trial < 60; ++trial) {
      Mesh m;
      std::uniform_int_distribution<int> coord(0, 3 + trial % 4);
      const int nv = 6 + trial % 30;
      std::vector<Mesh::Vertex_index> v;
      for(int i = 0; i < nv; ++i)
        v.push_back(add_point(m, coord(rng) * 0.5, coord(rng) * 0.5, trial % 3 == 0 ? 0.0 : coord(rng) * 0.5));
      // Duplicated positions: touching without sharing the vertex.
      for(int i = 0; i < nv / 4; ++i) {
        const Point p = m.point(v[std::size_t(i)]); // a copy: add_vertex may reallocate
        v.push_back(m.add_vertex(p));
      }
      std::uniform_int_distribution<std::size_t> pick(0, v.size() - 1);
      for(int f = 0; f < 4 * nv; ++f) {
        const auto a = v[pick(rng)], b = v[pick(rng)], c = v[pick(rng)];
        if(a != b && b != c && a != c)
          m.add_face(a, b, c); // null_face (ignored) when not manifold
      }
      compare_with_pmp(m);
    }
  }
  SECTION("contoured meshes with random vertices moved")
  {
    const Volume v = make_volume(14, 14, 14, [](double x, double y, double z) { return torus(x, y, z, 6.6, 6.4, 6.5, 3.9, 1.6); });
    Mesh base;
    TS::contour_cubical_shape(v.K, TS::make_lower_star_filtration(v.K, v.values), v.values, base);
    compare_with_pmp(base);
    std::vector<Mesh::Vertex_index> verts(base.vertices().begin(), base.vertices().end());
    std::uniform_int_distribution<std::size_t> pick(0, verts.size() - 1);
    std::uniform_real_distribution<double> shift(-1.5, 1.5);
    for(int trial = 0; trial < 12; ++trial) {
      Mesh m = base;
      for(int k = 0; k < 1 + trial * 3; ++k) {
        const auto x = verts[pick(rng)];
        const Point p = m.point(x);
        // Half of the moves onto lattice points: exact coplanarities.
        m.point(x) = trial % 2 ? Point(std::round(p.x()), std::round(p.y()), p.z())
                               : Point(p.x() + shift(rng), p.y() + shift(rng), p.z() + shift(rng));
      }
      compare_with_pmp(m);
    }
  }
  SECTION("flat grids of triangles: coplanar neighbours, a far-away crossing, a vertex touching a face")
  {
    Mesh m;
    const int n = 30;
    std::vector<Mesh::Vertex_index> v;
    for(int j = 0; j <= n; ++j)
      for(int i = 0; i <= n; ++i)
        v.push_back(add_point(m, i, j, 0));
    auto at = [&](int i, int j) { return v[std::size_t(i + (n + 1) * j)]; };
    for(int j = 0; j < n; ++j)
      for(int i = 0; i < n; ++i) {
        m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
        m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      }
    compare_with_pmp(m);
    CHECK(pmp_self_intersections(m) == 0);
    SECTION("two crossing triangles far from the grid")
    {
      m.add_face(add_point(m, 100, 100, 100), add_point(m, 102, 100, 100), add_point(m, 101, 102, 100));
      m.add_face(add_point(m, 101, 101, 99), add_point(m, 101, 101, 101), add_point(m, 101, 103, 100.5));
      compare_with_pmp(m);
      CHECK(pmp_self_intersections(m) == 1);
    }
    SECTION("a triangle whose vertex touches the grid without sharing a vertex")
    {
      m.add_face(add_point(m, 7.25, 3.5, 0), add_point(m, 8, 4, 3), add_point(m, 7, 5, 3));
      compare_with_pmp(m);
      CHECK(pmp_self_intersections(m) == 1);
    }
    SECTION("a coplanar triangle overlapping the grid")
    {
      m.add_face(add_point(m, 10.5, 10.25, 0), add_point(m, 12.5, 10.25, 0), add_point(m, 11.5, 12.5, 0));
      compare_with_pmp(m);
      CHECK(pmp_self_intersections(m) > 1);
    }
    SECTION("a coplanar fold along a shared edge, and a degenerate face")
    {
      const auto h = m.halfedge(at(n, 0), at(n, 1)); // a border edge
      REQUIRE(h != Mesh::null_halfedge());
      const auto x = add_point(m, n - 0.5, 0.75, 0); // folds back onto the grid
      const bool border_first = m.is_border(h);
      m.add_face(border_first ? at(n, 0) : at(n, 1), border_first ? x : at(n, 0), border_first ? at(n, 1) : x);
      m.add_face(add_point(m, 50, 50, 50), add_point(m, 51, 51, 51), add_point(m, 52, 52, 52));
      compare_with_pmp(m);
      CHECK(pmp_self_intersections(m) >= 2);
    }
  }
  SECTION("faces of very unequal sizes")
  {
    Mesh m;
    for(int i = 0; i < 200; ++i)
      m.add_face(add_point(m, i, 0, 0), add_point(m, i + 0.5, 0.01, 0), add_point(m, i, 0.5, 0.25));
    m.add_face(add_point(m, -1000, -1000, 0.1), add_point(m, 1000, -1000, 0.1), add_point(m, 0, 1000, 0.1));
    compare_with_pmp(m);
    CHECK(pmp_self_intersections(m) == 200);
  }
  SECTION("a crowded cluster falls back to PMP, with the same count")
  {
    Mesh m;
    std::uniform_real_distribution<double> jitter(0, 0.01);
    for(int i = 0; i < 2000; ++i)
      m.add_face(add_point(m, jitter(rng), jitter(rng), jitter(rng)), add_point(m, jitter(rng), jitter(rng), jitter(rng)),
                 add_point(m, jitter(rng), jitter(rng), jitter(rng)));
    for(int i = 1; i <= 10; ++i)
      m.add_face(add_point(m, 10 * i, 0, 0), add_point(m, 10 * i + 1, 0, 0), add_point(m, 10 * i, 1, 0));
    TS::internal::Self_intersection_statistics st;
    CHECK(TS::internal::count_self_intersections(m, false, &st) == pmp_self_intersections(m));
    CHECK(st.fallback);
  }
}

// ---- independent readers for the written files -------------------------

namespace {

struct Soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> faces;
  std::vector<int> labels;
};

template <class T>
T get_le(std::istream& in)
{
  unsigned char b[sizeof(T)];
  in.read(reinterpret_cast<char*>(b), sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T)); // test hosts are little-endian
  return v;
}

Soup read_off(const std::string& path)
{
  std::ifstream in(path);
  std::string magic;
  std::size_t nv, nf, ne;
  in >> magic >> nv >> nf >> ne;
  REQUIRE(magic == "OFF");
  Soup s;
  s.points.resize(nv);
  for(auto& p : s.points)
    in >> p[0] >> p[1] >> p[2];
  for(std::size_t i = 0; i < nf; ++i) {
    std::size_t k;
    std::array<std::size_t, 3> f;
    int r, g, b;
    in >> k >> f[0] >> f[1] >> f[2] >> r >> g >> b;
    REQUIRE(k == 3);
    s.faces.push_back(f);
    s.labels.push_back(r == 220 ? 1 : b == 215 ? 2 : 0);
  }
  REQUIRE(bool(in));
  return s;
}

Soup read_obj(const std::string& path)
{
  std::ifstream in(path);
  Soup s;
  std::string line;
  while(std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if(tag == "v") {
      std::array<double, 3> p;
      ls >> p[0] >> p[1] >> p[2];
      s.points.push_back(p);
    } else if(tag == "f") {
      std::array<std::size_t, 3> f;
      ls >> f[0] >> f[1] >> f[2];
      for(auto& x : f)
        --x;
      s.faces.push_back(f);
      s.labels.push_back(0);
    }
  }
  return s;
}

Soup read_ply(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::getline(in, line);
  REQUIRE(line == "ply");
  bool binary = false;
  std::size_t nv = 0, nf = 0;
  std::vector<std::string> face_props;
  std::string current;
  while(std::getline(in, line) && line != "end_header") {
    std::istringstream ls(line);
    std::string w;
    ls >> w;
    if(w == "format") {
      ls >> w;
      binary = w == "binary_little_endian";
    } else if(w == "element") {
      ls >> current;
      (current == "vertex" ? nv : nf) = [&] { std::size_t n; ls >> n; return n; }();
    } else if(w == "property" && current == "face") {
      std::string t, name;
      ls >> t;
      if(t == "list") {
        ls >> t >> t;
      }
      ls >> name;
      face_props.push_back(name);
    }
  }
  REQUIRE(face_props == (std::vector<std::string>{"vertex_indices", "red", "green", "blue", "label"}));
  Soup s;
  s.points.resize(nv);
  for(auto& p : s.points)
    for(auto& x : p)
      x = binary ? get_le<double>(in) : [&] { double d; in >> d; return d; }();
  for(std::size_t i = 0; i < nf; ++i) {
    std::array<std::size_t, 3> f;
    int label;
    if(binary) {
      REQUIRE(get_le<std::uint8_t>(in) == 3);
      for(auto& x : f)
        x = std::size_t(get_le<std::int32_t>(in));
      get_le<std::uint8_t>(in);
      get_le<std::uint8_t>(in);
      get_le<std::uint8_t>(in);
      label = get_le<std::uint8_t>(in);
    } else {
      int k, r, g, b;
      in >> k >> f[0] >> f[1] >> f[2] >> r >> g >> b >> label;
      REQUIRE(k == 3);
    }
    s.faces.push_back(f);
    s.labels.push_back(label);
  }
  REQUIRE(bool(in));
  return s;
}

Soup read_stl(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  char header[80];
  in.read(header, 80);
  const std::uint32_t n = get_le<std::uint32_t>(in);
  Soup s;
  std::map<std::array<float, 3>, std::size_t> index; // merge corners by exact coordinates
  for(std::uint32_t i = 0; i < n; ++i) {
    for(int k = 0; k < 3; ++k)
      get_le<float>(in);
    std::array<std::size_t, 3> f;
    for(auto& x : f) {
      std::array<float, 3> p;
      for(auto& c : p)
        c = get_le<float>(in);
      auto it = index.emplace(p, s.points.size());
      if(it.second)
        s.points.push_back({{double(p[0]), double(p[1]), double(p[2])}});
      x = it.first->second;
    }
    s.faces.push_back(f);
    s.labels.push_back(int(get_le<std::uint16_t>(in)));
  }
  REQUIRE(bool(in));
  return s;
}

// (V, E, F, components) of a soup.
std::array<long long, 4> soup_counts(const Soup& s)
{
  std::set<std::pair<std::size_t, std::size_t>> edges;
  toposimp_test::Union_find uf(s.points.size());
  std::set<std::size_t> used;
  for(const auto& f : s.faces)
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = f[std::size_t(k)], b = f[std::size_t((k + 1) % 3)];
      edges.insert({std::min(a, b), std::max(a, b)});
      uf.unite(a, b);
      used.insert(a);
    }
  std::set<std::size_t> roots;
  for(std::size_t v : used)
    roots.insert(uf.find(v));
  return {{(long long)used.size(), (long long)edges.size(), (long long)s.faces.size(), (long long)roots.size()}};
}

std::string temp_dir()
{
  char tmpl[] = "/tmp/toposimp_contour_XXXXXX";
  const char* d = mkdtemp(tmpl);
  REQUIRE(d != nullptr);
  return d;
}

} // namespace

TEST_CASE("mesh writers: OFF, OBJ, PLY binary and ASCII, STL; read back", "[mesh]")
{
  // Two chained tori with a cut: labels present, 2 components.
  const Volume v = make_volume(26, 26, 26, [](double x, double y, double z) {
    return std::min(torus(x, y, z, 9.3, 12.4, 12.6, 5.0, 1.7), torus_y(x, y, z, 14.5, 12.4, 12.6, 5.0, 1.7));
  });
  Filt F = TS::make_lower_star_filtration(v.K, v.values);
  // Cut a square of the first torus's tube (at its far side, x small).
  std::vector<std::uint64_t> cuts;
  for(std::uint64_t c = 0; c < v.K.number_of_cells() && cuts.empty(); ++c) {
    const auto x = v.K.coordinates(c);
    if(x[0] == 8 && v.K.cell_dimension(c) == 2 && (x[0] % 2 == 0) && F.is_negative(std::size_t(c)))
      cut(v.K, F, c, &cuts);
  }
  Mesh mesh;
  TS::Contouring_options opt;
  opt.cut_cells = std::move(cuts);
  const auto report = contour_and_check(v.K, F, v.values, mesh, opt);
  REQUIRE(report.valid());
  const long long V = (long long)mesh.number_of_vertices(), E = (long long)mesh.number_of_edges(),
                  Fc = (long long)mesh.number_of_faces();
  auto label = mesh.property_map<Mesh::Face_index, std::uint8_t>("f:label").first;
  std::size_t labelled = 0;
  for(auto f : mesh.faces())
    labelled += label[f] != 0;
  CHECK(labelled > 0);

  const std::string dir = temp_dir();
  struct Format
  {
    std::string file;
    bool binary;
    std::function<Soup(const std::string&)> read;
    bool has_labels;
  };
  const std::vector<Format> formats = {{"m.off", false, read_off, true},  {"m.OBJ", false, read_obj, false},
                                       {"m.ply", true, read_ply, true},   {"a.ply", false, read_ply, true},
                                       {"m.stl", true, read_stl, true}};
  for(const auto& fmt : formats) {
    INFO(fmt.file);
    const std::string path = dir + "/" + fmt.file;
    TS::Mesh_writer_options wo;
    wo.ply_binary = fmt.binary;
    TS::write_mesh(path, mesh, wo);
    const Soup s = fmt.read(path);
    const auto counts = soup_counts(s);
    CHECK(counts[0] == V);
    CHECK(counts[1] == E);
    CHECK(counts[2] == Fc);
    CHECK(counts[0] - counts[1] + counts[2] == V - E + Fc);
    CHECK(counts[3] == (long long)report.components);
    if(fmt.has_labels) {
      std::size_t l = 0;
      for(int x : s.labels)
        l += x != 0;
      CHECK(l == labelled);
    }
    std::remove(path.c_str());
  }
  // Also CGAL's own reader on the binary PLY.
  {
    const std::string path = dir + "/c.ply";
    TS::write_mesh(path, mesh);
    Mesh back;
    REQUIRE(CGAL::IO::read_polygon_mesh(path, back));
    CHECK((long long)back.number_of_faces() == Fc);
    CHECK((long long)back.number_of_vertices() == V);
    std::remove(path.c_str());
  }
  CHECK_THROWS_WITH(TS::write_mesh(dir + "/m.xyz", mesh), Catch::Contains("unknown extension '.xyz'"));
  CHECK_THROWS_WITH(TS::write_mesh(dir + "/noext", mesh), Catch::Contains("unknown extension"));
  CHECK_THROWS_WITH(TS::write_mesh("/nonexistent_dir_toposimp/m.off", mesh), Catch::Contains("cannot open"));
  rmdir(dir.c_str());
}

TEST_CASE("contouring rejects mismatched inputs", "[contouring]")
{
  const Volume v = make_volume(4, 4, 4, [](double x, double, double) { return x - 1.5; });
  const Filt F = TS::make_lower_star_filtration(v.K, v.values);
  Mesh mesh;
  CHECK_THROWS_AS(TS::contour_cubical_shape(v.K, F, std::vector<double>(3, 0.0), mesh), TS::Invalid_input);
  const Complex other({5, 4, 4});
  CHECK_THROWS_AS(TS::contour_cubical_shape(other, F, {}, mesh), TS::Invalid_input);
  TS::Contouring_options opt;
  opt.cut_cells = {v.K.number_of_cells()};
  CHECK_THROWS_AS(TS::contour_cubical_shape(v.K, F, v.values, mesh, opt), TS::Invalid_input);
  // The shape's cells have no times: the values must be given, for this grid.
  const TS::Shape_cells shape(F);
  CHECK_THROWS_AS(TS::contour_cubical_shape(v.K, shape, {}, mesh), TS::Invalid_input);
  CHECK_THROWS_AS(TS::contour_cubical_shape(other, shape, v.values, mesh), TS::Invalid_input);
}
