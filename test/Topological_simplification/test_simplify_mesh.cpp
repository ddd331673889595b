// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// simplify_mesh(): a triangle soup through both complexes. The oracle is the
// construction: an analytic torus (Betti numbers (1, 1, 0)), optionally with
// a disjoint sphere, and the output mesh's Euler characteristic and
// components counted here from its faces. Also simplify_volume() in a rotated
// or left-handed frame.

#include <CGAL/Topological_simplification/shapes/simplify_mesh.h>

#include <catch2/catch.hpp>

#include "support/mesh_oracles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace TS = CGAL::Topological_simplification;

namespace {

const double pi = 3.14159265358979323846;

void add_torus(TS::Triangle_soup& s, double cx, double R, double r, int n, int m)
{
  const std::uint32_t base = std::uint32_t(s.points.size());
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      const double a = 2 * pi * i / n, b = 2 * pi * j / m;
      s.points.emplace_back(cx + (R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a),
                            r * std::sin(b));
    }
  auto id = [&](int i, int j) { return base + std::uint32_t(((i + n) % n) * m + (j + m) % m); };
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      s.triangles.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      s.triangles.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
}

bool has_phase(const TS::Mesh_simplification_result& r, const std::string& name)
{
  for(const auto& p : r.phases)
    if(p.name == name)
      return true;
  return false;
}

} // namespace

TEST_CASE("simplify_mesh: a torus soup through both complexes", "[mesh][simplify_mesh]")
{
  TS::Triangle_soup soup;
  add_torus(soup, 0, 2, 0.75, 40, 20);
  std::vector<TS::Mesh_complex> complexes{TS::Mesh_complex::cubical};
  if(TS::has_tetrahedral_mesh_route())
    complexes.push_back(TS::Mesh_complex::tetrahedral);
  for(TS::Mesh_complex c : complexes) {
    INFO(TS::to_string(c));
    TS::Mesh_simplification_options o;
    o.complex = c;
    o.resolution = c == TS::Mesh_complex::cubical ? 40 : 14;
    std::vector<std::string> lines;
    o.simplification.progress = [&](const std::string& l) { lines.push_back(l); };
    o.simplification.simplify = false;
    const TS::Mesh_simplification_result a = TS::simplify_mesh(soup, o);
    CHECK(a.complex == c);
    CHECK(a.resolution == o.resolution);
    CHECK(a.simplification.input_betti == std::vector<std::size_t>{1, 1, 0});
    CHECK(a.repair.closed_components == 1);
    CHECK(has_phase(a, "repair"));
    CHECK(has_phase(a, "winding number"));
    CHECK(has_phase(a, c == TS::Mesh_complex::cubical ? "signed distance" : "tetrahedralization"));
    CHECK(has_phase(a, "persistence"));
    CHECK(lines.size() >= a.phases.size());
    if(c == TS::Mesh_complex::cubical) {
      CHECK(a.grid[0] > 40);
      CHECK(a.signed_distance.inside_points > 0);
      CHECK(a.tetrahedralization.tetrahedra == 0);
    } else {
      CHECK(a.tetrahedralization.tetrahedra > 0);
      CHECK(a.tetrahedralization.path == TS::Tetrahedralization_path::constrained);
      CHECK(a.grid[0] == 0);
    }

    o.simplification.simplify = true;
    o.simplification.target = TS::Target::betti_numbers({1, 0, 0});
    const TS::Mesh_simplification_result s = TS::simplify_mesh(soup, o);
    CHECK(s.success());
    CHECK(s.simplification.betti == std::vector<std::size_t>{1, 0, 0});
    const auto ec = toposimp_test::euler_and_components(s.simplification.mesh);
    CHECK(ec.euler == 2);
    CHECK(ec.components == 1);
  }
}

TEST_CASE("simplify_mesh: defaults and bad options", "[mesh][simplify_mesh][errors]")
{
  CHECK(TS::default_mesh_resolution(TS::Mesh_complex::tetrahedral) == 64);
  CHECK(TS::default_mesh_resolution(TS::Mesh_complex::cubical) == 128);
  CHECK(TS::Mesh_simplification_options().complex == TS::default_mesh_complex());
  CHECK(TS::default_mesh_complex() ==
        (TS::has_tetrahedral_mesh_route() ? TS::Mesh_complex::tetrahedral : TS::Mesh_complex::cubical));
  TS::Triangle_soup soup;
  add_torus(soup, 0, 2, 0.75, 12, 6);
  if(!TS::has_tetrahedral_mesh_route()) { // a build without TetGen says so
    TS::Mesh_simplification_options o;
    o.complex = TS::Mesh_complex::tetrahedral;
    CHECK_THROWS_WITH(TS::simplify_mesh(soup, o), Catch::Contains("without TetGen"));
  }
  auto fails = [&](TS::Mesh_complex c, double res, double beta) {
    TS::Mesh_simplification_options o;
    o.complex = c;
    o.resolution = res;
    o.beta = beta;
    o.simplification.simplify = false;
    CHECK_THROWS_AS(TS::simplify_mesh(soup, o), TS::Invalid_input);
  };
  fails(TS::Mesh_complex::cubical, 1, 2);
  fails(TS::Mesh_complex::cubical, 10.5, 2);
  fails(TS::Mesh_complex::cubical, 5000, 2);
  fails(TS::Mesh_complex::tetrahedral, -1, 2);
  fails(TS::Mesh_complex::tetrahedral, 0.5, 2);
  fails(TS::Mesh_complex::tetrahedral, std::nan(""), 2);
  fails(TS::Mesh_complex::cubical, 16, 0);
  TS::Mesh_simplification_options o;
  CHECK_THROWS_AS(TS::simplify_mesh(TS::Triangle_soup(), o), TS::Invalid_input);
  // Only degenerate triangles: nothing left after the repair.
  TS::Triangle_soup flat;
  flat.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.triangles = {{{0, 1, 2}}};
  CHECK_THROWS_AS(TS::simplify_mesh(flat, o), TS::Invalid_input);
}

TEST_CASE("signed_distance_volume with a shared winding number equals the plain call", "[mesh][simplify_mesh]")
{
  TS::Triangle_soup soup;
  add_torus(soup, 0, 2, 0.75, 16, 8);
  TS::Signed_distance_options o;
  o.resolution = 16;
  const TS::Fast_winding_number w(soup, o.beta);
  const TS::Scalar_volume a = TS::signed_distance_volume(soup, o);
  const TS::Scalar_volume b = TS::signed_distance_volume(soup, w, o);
  CHECK(a.size == b.size);
  CHECK(a.values == b.values);
}

// simplify_volume() in a rotated or left-handed frame: the mesh is the one of
// the axis-aligned volume moved by origin + D (p - origin), vertex for
// vertex, and still faces outwards. Oracles: the map computed here, and the
// signed volume (divergence theorem) of each mesh.
TEST_CASE("simplify_volume: the mesh is in the volume's world frame", "[mesh][simplify_volume]")
{
  TS::Scalar_volume v;
  v.size = {{26, 22, 18}};
  v.spacing = {{0.5, 0.55, 0.6}};
  v.origin = {{-6.5, -6, -5}};
  v.values.resize(std::size_t(v.number_of_voxels()));
  for(std::uint64_t k = 0; k < v.size[2]; ++k)
    for(std::uint64_t j = 0; j < v.size[1]; ++j)
      for(std::uint64_t i = 0; i < v.size[0]; ++i) {
        const double x = v.origin[0] + double(i) * v.spacing[0], y = v.origin[1] + double(j) * v.spacing[1],
                     z = v.origin[2] + double(k) * v.spacing[2];
        const double q = std::sqrt(x * x + y * y) - 3.2;
        v.values[v.index(i, j, k)] = std::sqrt(q * q + z * z) - 1.3; // a solid torus
      }
  auto signed_volume = [](const TS::Shape_simplification_result::Mesh& m) {
    double s = 0;
    for(auto f : m.faces()) {
      std::vector<TS::Shape_simplification_result::Point> p;
      for(auto h : CGAL::halfedges_around_face(m.halfedge(f), m))
        p.push_back(m.point(m.target(h)));
      for(std::size_t i = 1; i + 1 < p.size(); ++i)
        s += CGAL::determinant(p[0] - CGAL::ORIGIN, p[i] - CGAL::ORIGIN, p[i + 1] - CGAL::ORIGIN) / 6;
    }
    return s;
  };
  TS::Shape_simplification_options o;
  o.target = TS::Target::betti_numbers({1, 0, 0});
  const auto plain = TS::simplify_volume(v, TS::Level_set{}, o);
  REQUIRE(plain.success());
  const double plain_volume = signed_volume(plain.mesh);
  CHECK(plain_volume > 0);
  const double c = std::cos(0.7), s = std::sin(0.7);
  // Row-major, columns = axis directions: a rotation about (1,1,1)-ish axes,
  // and the same with two columns swapped (determinant -1).
  const std::array<double, 9> rotation{{c, -s, 0, s * c, c * c, -s, s * s, s * c, c}};
  const std::array<double, 9> left{{rotation[1], rotation[0], rotation[2], rotation[4], rotation[3], rotation[5],
                                    rotation[7], rotation[6], rotation[8]}};
  for(const auto& D : {rotation, left}) {
    TS::Scalar_volume w = v;
    w.direction = D;
    const auto r = TS::simplify_volume(w, TS::Level_set{}, o);
    CHECK(r.success());
    CHECK(r.mesh_report.oriented_outward);
    CHECK(r.betti == plain.betti);
    REQUIRE(r.mesh.number_of_vertices() == plain.mesh.number_of_vertices());
    REQUIRE(r.mesh.number_of_faces() == plain.mesh.number_of_faces());
    double worst = 0;
    for(auto x : plain.mesh.vertices()) {
      const auto& p = plain.mesh.point(x);
      const double d[3] = {p.x() - v.origin[0], p.y() - v.origin[1], p.z() - v.origin[2]};
      const auto& q = r.mesh.point(x);
      const double e[3] = {q.x(), q.y(), q.z()};
      for(std::size_t row = 0; row < 3; ++row)
        worst = std::max(worst, std::fabs(e[row] - (v.origin[row] + D[3 * row] * d[0] + D[3 * row + 1] * d[1] +
                                                     D[3 * row + 2] * d[2])));
    }
    CHECK(worst < 1e-12);
    // A rigid motion or a reflection keeps the enclosed volume; the faces still face outwards.
    CHECK(signed_volume(r.mesh) == Approx(plain_volume).epsilon(1e-9));
  }
}
