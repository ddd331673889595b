// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 3 through the EmbeddedCellComplex concept: CGAL triangulations
// (Delaunay, plain and regular Triangulation_3 through
// Triangulation_3_complex) and a model that offers nothing but the concept
// (its facets and vertices reported in another order) give verified
// meshes. The oracles are independent of the contouring: the Betti numbers
// of the simplified shape counted by components and the Euler
// characteristic (support/betti_oracles.h), and the output mesh's own
// Euler characteristic and components (support/mesh_oracles.h), which must
// fit a solid with those Betti numbers.

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/complexes/Simplicial_complex.h>
#include <CGAL/Topological_simplification/complexes/Triangulation_3_complex.h>
#include <CGAL/Topological_simplification/shapes/contour_simplicial_shape.h>
#include <CGAL/Topological_simplification/shapes/simplify_simplicial_shape.h>
#include <CGAL/Topological_simplification/simplification/simplify.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Triangulation_3.h>

#include <catch2/catch.hpp>

#include "support/betti_oracles.h"
#include "support/mesh_oracles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = TS::Shape_simplification_result::Mesh;

namespace {

std::vector<Point> random_points(std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Point> p;
  for(std::size_t i = 0; i < n; ++i)
    p.emplace_back(u(rng), u(rng), u(rng));
  return p;
}

// A solid torus around the z axis with ripples that make spurious handles,
// bubbles and specks, at the vertices of K (negative inside).
template <class Complex>
std::vector<double> torus_field(const Complex& K)
{
  std::vector<double> f(std::size_t(K.number_of_vertices()));
  for(std::size_t v = 0; v < f.size(); ++v) {
    const auto c = TS::internal::coordinates_3(K.point(typename Complex::Cell(v)));
    const double ring = std::hypot(std::hypot(c[0], c[1]) - 0.55, c[2]) - 0.25;
    f[v] = ring + 0.09 * std::sin(11 * c[0] + 2) * std::sin(13 * c[1] + 1) * std::sin(12 * c[2] + 3);
  }
  return f;
}

// Step 2 to `target`, then the contouring of the result; checks the mesh
// against the oracles and returns it.
template <class Complex>
Mesh simplify_and_contour(const Complex& K, const std::vector<double>& field, const std::vector<std::size_t>& target)
{
  const auto F = TS::make_lower_star_filtration(K, field);
  const auto s = TS::simplify(K, F, TS::Target::betti_numbers(target));
  REQUIRE(s.maximal);
  REQUIRE(s.target_betti == target); // the input has the features the target keeps (none clamped)
  const auto& G = s.filtration;
  const std::vector<std::size_t> oracle =
    toposimp_test::betti_by_components_and_euler(K, [&](typename Complex::Cell c) { return G.is_negative(c); });
  CHECK(oracle == target);
  TS::Contouring_options copt;
  for(const auto& c : s.cut_cells)
    copt.cut_cells.push_back(std::uint64_t(c.cell));
  for(const auto& c : s.filled_cells)
    copt.filled_cells.push_back(std::uint64_t(c.cell));
  Mesh mesh;
  const TS::Simplicial_contouring_statistics st = TS::contour_simplicial_shape(K, G, field, mesh, copt);
  CHECK(st.rejected_faces == 0);
  CHECK(st.cells_visited == st.table_cells + st.refined_cells);
  const TS::Mesh_check_report checks = TS::check_mesh(mesh);
  INFO(checks.to_string());
  CHECK(checks.closed);
  CHECK(checks.edge_manifold);
  CHECK(checks.vertex_manifold);
  CHECK(checks.oriented_outward);
  CHECK(checks.self_intersecting_pairs == 0);
  const auto counts = toposimp_test::euler_and_components(mesh);
  INFO("mesh Euler characteristic " << counts.euler << ", components " << counts.components);
  CHECK(toposimp_test::counts_fit_solid(counts, oracle));
  return mesh;
}

// A model of EmbeddedCellComplex that forwards the concept's members only,
// with facets and vertices reported in reverse order: the contouring may
// rely on nothing else.
using Explicit_complex = TS::Simplicial_complex<Point>;

class Reversed_complex
{
public:
  using Cell = Explicit_complex::Cell;
  using Point = Explicit_complex::Point;
  explicit Reversed_complex(const Explicit_complex& K) : K_(K) {}
  int dimension() const { return K_.dimension(); }
  Cell number_of_cells() const { return K_.number_of_cells(); }
  Cell number_of_vertices() const { return K_.number_of_vertices(); }
  int cell_dimension(Cell c) const { return K_.cell_dimension(c); }
  Cell vertex_cell(Cell v) const { return K_.vertex_cell(v); }
  Point point(Cell v) const { return K_.point(v); }
  template <class F>
  void for_each_facet(Cell c, F&& f) const
  {
    reversed([&](auto g) { K_.for_each_facet(c, g); }, f);
  }
  template <class F>
  void for_each_cofacet(Cell c, F&& f) const
  {
    K_.for_each_cofacet(c, f);
  }
  template <class F>
  void for_each_vertex(Cell c, F&& f) const
  {
    reversed([&](auto g) { K_.for_each_vertex(c, g); }, f);
  }

private:
  template <class Enumerate, class F>
  static void reversed(Enumerate enumerate, F& f)
  {
    Cell cells[8];
    int n = 0;
    enumerate([&](Cell x) { cells[n++] = x; });
    while(n > 0)
      f(cells[--n]);
  }

  const Explicit_complex& K_;
};

} // namespace

TEST_CASE("Step 3: a Delaunay_triangulation_3 gives a verified mesh", "[contouring][simplicial]")
{
  using DT = CGAL::Delaunay_triangulation_3<Kernel>;
  const std::vector<Point> pts = random_points(6000, 3);
  const DT dt(pts.begin(), pts.end());
  const TS::Triangulation_3_complex<DT> K(dt);
  const std::vector<double> field = torus_field(K);
  simplify_and_contour(K, field, {1, 1, 0});
  simplify_and_contour(K, field, {1, 0, 0});

  // The same through the whole pipeline, which checks its own mesh.
  TS::Shape_simplification_options opt;
  opt.target = TS::Target::betti_numbers({1, 1, 0});
  TS::Simplicial_contouring_statistics st;
  const auto r = TS::simplify_tetrahedral_shape(K, field, TS::Level_set{}, opt, &st);
  INFO(r.mesh_report.to_string());
  CHECK(r.success());
  CHECK(r.contoured);
  CHECK(r.betti == std::vector<std::size_t>{1, 1, 0});
  CHECK(r.contouring.faces == st.faces);
  CHECK(toposimp_test::counts_fit_solid(toposimp_test::euler_and_components(r.mesh), r.betti));
  bool has_changes = false;
  auto label = r.mesh.property_map<Mesh::Face_index, std::uint8_t>("f:label");
  REQUIRE(label.second);
  for(auto f : r.mesh.faces())
    has_changes = has_changes || label.first[f] != 0;
  CHECK(has_changes == (r.cut_cells + r.filled_cells > 0));
}

TEST_CASE("Step 3: a plain and a regular Triangulation_3 give verified meshes", "[contouring][simplicial]")
{
  const std::vector<Point> pts = random_points(8000, 5);
  using T3 = CGAL::Triangulation_3<Kernel>;
  const T3 t(pts.begin(), pts.end());
  const TS::Triangulation_3_complex<T3> K(t);
  // Its long edges across the ring's hole (a triangulation by insertion is
  // not Delaunay) fill the hole in the lower-star shape: only (1, 0, 0) is a
  // target for sure.
  simplify_and_contour(K, torus_field(K), {1, 0, 0});

  using RT = CGAL::Regular_triangulation_3<Kernel>;
  std::vector<RT::Weighted_point> weighted;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> w(0, 0.001);
  for(const Point& p : pts)
    weighted.emplace_back(p, w(rng));
  const RT rt(weighted.begin(), weighted.end());
  const TS::Triangulation_3_complex<RT> R(rt);
  simplify_and_contour(R, torus_field(R), {1, 1, 0});
}

TEST_CASE("Step 3 needs only the concept: facets and vertices in another order", "[contouring][simplicial]")
{
  using DT = CGAL::Delaunay_triangulation_3<Kernel>;
  const std::vector<Point> pts = random_points(3000, 7);
  const DT dt(pts.begin(), pts.end());
  const TS::Triangulation_3_complex<DT> T(dt);
  // The same tetrahedra in an explicit complex, and that complex seen through the concept alone.
  std::vector<std::array<std::uint32_t, 4>> tets;
  std::vector<Point> points;
  for(TS::Triangulation_3_complex<DT>::Cell v = 0; v < T.number_of_vertices(); ++v)
    points.push_back(T.point(v));
  for(TS::Triangulation_3_complex<DT>::Cell c = 0; c < T.number_of_cells(); ++c)
    if(T.cell_dimension(c) == 3) {
      std::array<std::uint32_t, 4> t;
      int n = 0;
      T.for_each_vertex(c, [&](auto v) { t[std::size_t(n++)] = std::uint32_t(v); });
      tets.push_back(t);
    }
  const TS::Simplicial_complex<Point> S(tets, points);
  const Reversed_complex R(S);
  STATIC_REQUIRE(TS::is_embedded_cell_complex<Reversed_complex>::value);
  const std::vector<double> field = torus_field(S);
  const Mesh a = simplify_and_contour(S, field, {1, 1, 0});
  const Mesh b = simplify_and_contour(R, field, {1, 1, 0});
  // The same simplified shape, so the same crossings: as many vertices and faces.
  CHECK(a.number_of_vertices() == b.number_of_vertices());
  CHECK(a.number_of_faces() == b.number_of_faces());
}

TEST_CASE("Step 3 on tetrahedra refuses a complex that is not simplicial", "[contouring][simplicial][errors]")
{
  const TS::Cubical_complex<3> grid({4, 4, 4});
  std::vector<double> values(64, 1.0);
  values[21] = -1;
  const auto F = TS::make_lower_star_filtration(grid, values);
  Mesh mesh;
  try {
    TS::contour_simplicial_shape(grid, F, values, mesh);
    FAIL("no exception");
  } catch(const TS::Invalid_input& e) {
    CHECK(std::string(e.what()).find("must be simplicial") != std::string::npos);
  }
}
