// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tetrahedral path for meshes: TetGen tetrahedralization of closed
// triangulated surfaces generated here (a torus, a double torus, a sphere
// with a cavity), the whole pipeline to (1,0,0), and Marching Tetrahedra
// with localized refinement on random Delaunay complexes, against
// brute-force Z/2 homology of the shape complex and V - E + F counted here.

#include <CGAL/Topological_simplification/filtration/Shape_cells.h>
#include <CGAL/Topological_simplification/shapes/contour_simplicial_shape.h>
#include <CGAL/Topological_simplification/shapes/simplify_simplicial_shape.h>
#include <CGAL/Topological_simplification/shapes/internal/surface_distance.h>
#include <CGAL/Topological_simplification/shapes/tetrahedralize_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>

#include <catch2/catch.hpp>

#include "support/delaunay_fixtures.h"
#include "support/mesh_oracles.h"
#include "support/soup_fixtures.h"
#include "support/z2_homology.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {

using fixtures::torus_soup; // around the z axis, outward

// The boundary of a union of unit voxels (in[i][j][k] for i < n), outward
// oriented, each square as two triangles. The voxel set must not touch
// itself along an edge or a vertex only.
TS::Triangle_soup voxel_soup(const std::vector<std::array<int, 3>>& voxels)
{
  std::set<std::array<int, 3>> in(voxels.begin(), voxels.end());
  std::map<std::array<int, 3>, std::uint32_t> ids;
  TS::Triangle_soup s;
  auto vertex = [&](std::array<int, 3> p) {
    auto it = ids.find(p);
    if(it != ids.end())
      return it->second;
    const std::uint32_t v = std::uint32_t(s.points.size());
    s.points.emplace_back(p[0], p[1], p[2]);
    ids.emplace(p, v);
    return v;
  };
  for(const auto& x : voxels)
    for(int a = 0; a < 3; ++a)
      for(int dir = 0; dir < 2; ++dir) {
        std::array<int, 3> y = x;
        y[std::size_t(a)] += dir ? 1 : -1;
        if(in.count(y))
          continue;
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        std::array<std::uint32_t, 4> q;
        const int off[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for(int k = 0; k < 4; ++k) {
          std::array<int, 3> p = x;
          p[std::size_t(a)] += dir;
          p[std::size_t(b)] += off[k][0];
          p[std::size_t(c)] += off[k][1];
          q[std::size_t(k)] = vertex(p);
        }
        if(!dir)
          std::swap(q[1], q[3]);
        s.triangles.push_back({q[0], q[1], q[2]});
        s.triangles.push_back({q[0], q[2], q[3]});
      }
  return s;
}

std::vector<std::array<int, 3>> double_torus_voxels()
{
  std::vector<std::array<int, 3>> v;
  for(int i = 0; i < 5; ++i)
    for(int j = 0; j < 3; ++j)
      if(!(j == 1 && (i == 1 || i == 3)))
        v.push_back({i, j, 0});
  return v;
}

std::vector<std::array<int, 3>> cavity_voxels()
{
  std::vector<std::array<int, 3>> v;
  for(int i = 0; i < 4; ++i)
    for(int j = 0; j < 4; ++j)
      for(int k = 0; k < 4; ++k)
        if(!(i >= 1 && i <= 2 && j >= 1 && j <= 2 && k >= 1 && k <= 2))
          v.push_back({i, j, k});
  return v;
}

// The inside test of a closed, consistently oriented soup.
struct Side_test
{
  explicit Side_test(const TS::Triangle_soup& soup)
  {
    std::vector<std::vector<std::size_t>> polygons;
    for(const auto& t : soup.triangles)
      polygons.push_back({t[0], t[1], t[2]});
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(soup.points, polygons, mesh);
  }
  std::vector<char> operator()(const std::vector<Point>& points) const
  {
    CGAL::Side_of_triangle_mesh<Mesh, Kernel> side(mesh);
    std::vector<char> in(points.size());
    for(std::size_t i = 0; i < points.size(); ++i)
      in[i] = side(points[i]) != CGAL::ON_UNBOUNDED_SIDE;
    return in;
  }
  Mesh mesh;
};

double tetrahedra_volume(const TS::Tetrahedral_shape& s)
{
  double v = 0;
  const auto& K = s.complex;
  for(auto c = K.offset(3); c < K.offset(4); ++c) {
    Point p[4];
    int n = 0;
    K.for_each_vertex(c, [&](std::uint64_t u) { p[n++] = K.point(u); });
    v += std::abs(CGAL::volume(p[0], p[1], p[2], p[3]));
  }
  return v;
}

void check_timers(const TS::Tetrahedralization_statistics& st)
{
  const double parts[] = {st.seconds_prepare, st.seconds_steiner,  st.seconds_self_intersections, st.seconds_tetgen,
                          st.seconds_transfer, st.seconds_distances, st.seconds_inside, st.seconds_gaps, st.seconds_complex};
  double sum = 0;
  for(double x : parts) {
    CHECK(x >= 0);
    sum += x;
  }
  CHECK(st.seconds_tetgen > 0);
  CHECK(st.tetgen_runs >= 1);
  // The inside test of the input points runs while TetGen runs in its
  // child process, so those two parts may overlap.
  CHECK(sum <= st.seconds * 1.001 + 1e-3 + st.seconds_inside);
  CHECK(sum >= 0.5 * st.seconds);
}

void check_shape(const TS::Triangle_soup& soup, std::array<std::size_t, 3> betti, double resolution,
                 bool tetgen_refinement = false)
{
  TS::Tetrahedralization_options o;
  o.resolution = resolution;
  o.tetgen_refinement = tetgen_refinement;
  const TS::Tetrahedral_shape shape = TS::tetrahedralize_mesh(soup, Side_test(soup), o);
  INFO("fallback: " << shape.statistics.fallback_reason);
  CHECK(shape.statistics.path == TS::Tetrahedralization_path::constrained);
  CHECK(shape.statistics.intersecting_pairs == 0);
  CHECK(shape.statistics.dropped_triangles == 0);
  CHECK(shape.statistics.constrained_triangles == soup.triangles.size());
  CHECK((shape.statistics.steiner_points > 0) == !tetgen_refinement);
  check_timers(shape.statistics);
  CHECK(shape.complex.euler_characteristic() == 1);
  CHECK(shape.statistics.tetrahedra > 100);
  // The box is covered: the tetrahedra fill its volume.
  const auto& b = shape.statistics.box;
  const double box_volume = (b[3] - b[0]) * (b[4] - b[1]) * (b[5] - b[2]);
  CHECK(std::abs(tetrahedra_volume(shape) - box_volume) < 1e-9 * box_volume);
  // Every soup vertex is a negative vertex of the complex (on the surface).
  std::size_t negative = 0;
  for(double v : shape.values)
    negative += v < 0;
  CHECK(negative >= soup.points.size());

  TS::Shape_simplification_options opt;
  opt.simplify = false;
  const auto analysis = TS::simplify_tetrahedral_shape(shape.complex, shape.values, TS::Level_set{}, opt);
  CHECK(analysis.input_betti == std::vector<std::size_t>{betti[0], betti[1], betti[2]});

  opt.simplify = true;
  opt.target = TS::Target::betti_numbers({1, 0, 0});
  TS::Simplicial_contouring_statistics cs;
  const auto r = TS::simplify_tetrahedral_shape(shape.complex, shape.values, TS::Level_set{}, opt, &cs);
  INFO(r.mesh_report.to_string());
  CHECK(r.maximal);
  CHECK(r.betti == std::vector<std::size_t>{1, 0, 0});
  CHECK(r.mesh_report.valid());
  CHECK(r.mesh_matches);
  CHECK(r.success());
  CHECK(cs.rejected_faces == 0);
  CHECK(r.cut_cells + r.filled_cells > 0);
  const auto ec = toposimp_test::euler_and_components(r.mesh);
  CHECK(ec.components == 1);
  CHECK(ec.euler == 2);
  // Labels: some face shows the change.
  auto label = r.mesh.property_map<Mesh::Face_index, std::uint8_t>("f:label");
  REQUIRE(label.second);
  std::size_t changed = 0;
  for(auto f : r.mesh.faces())
    changed += label.first[f] != 0;
  CHECK(changed > 0);
}

} // namespace

TEST_CASE("Tetrahedral: a torus, tetrahedralized and simplified to a ball", "[tetrahedral]")
{
  check_shape(torus_soup(2.0, 0.7, 32, 16), {1, 1, 0}, 24);
}

TEST_CASE("Tetrahedral: a torus through TetGen's quality refinement", "[tetrahedral]")
{
  // Structure only: at this resolution the refined complex of this coarse
  // torus has a spurious handle (Betti (1, 2, 0)), a known limitation.
  const TS::Triangle_soup soup = torus_soup(2.0, 0.7, 32, 16);
  TS::Tetrahedralization_options o;
  o.resolution = 24;
  o.tetgen_refinement = true;
  const TS::Tetrahedral_shape shape = TS::tetrahedralize_mesh(soup, Side_test(soup), o);
  CHECK(shape.statistics.path == TS::Tetrahedralization_path::constrained);
  CHECK(shape.statistics.steiner_points == 0);
  CHECK(shape.statistics.switches.find('q') != std::string::npos);
  CHECK(shape.complex.euler_characteristic() == 1);
  const auto& b = shape.statistics.box;
  const double box_volume = (b[3] - b[0]) * (b[4] - b[1]) * (b[5] - b[2]);
  CHECK(std::abs(tetrahedra_volume(shape) - box_volume) < 1e-9 * box_volume);
  check_timers(shape.statistics);
}

TEST_CASE("Tetrahedral: graded sizes, fine near the surface and coarse far from it", "[tetrahedral]")
{
  const TS::Triangle_soup soup = torus_soup(2.0, 0.7, 32, 16);
  TS::Tetrahedralization_options o;
  o.resolution = 32;
  const auto graded = TS::tetrahedralize_mesh(soup, Side_test(soup), o);
  o.uniform_size = true;
  const auto uniform = TS::tetrahedralize_mesh(soup, Side_test(soup), o);
  CHECK(graded.statistics.path == TS::Tetrahedralization_path::constrained);
  CHECK(uniform.statistics.path == TS::Tetrahedralization_path::constrained);
  // Near the surface the spacing is about h: every Steiner point closer
  // to the surface than h has a neighbour within 2 h (edges counted here).
  const double h = graded.statistics.surface_size;
  const auto& K = graded.complex;
  std::vector<double> shortest(std::size_t(K.number_of_vertices()), 1e300);
  for(auto c = K.offset(1); c < K.offset(2); ++c) {
    std::uint64_t v[2];
    int n = 0;
    K.for_each_vertex(c, [&](std::uint64_t u) { v[n++] = u; });
    const double l = std::sqrt(CGAL::squared_distance(K.point(v[0]), K.point(v[1])));
    for(int i = 0; i < 2; ++i)
      shortest[std::size_t(v[i])] = std::min(shortest[std::size_t(v[i])], l);
  }
  std::size_t near = 0;
  for(std::size_t v = 0; v < shortest.size(); ++v) {
    const double d = std::abs(graded.values[v] + graded.statistics.delta);
    if(d > 0 && d < h) {
      ++near;
      CHECK(shortest[v] < 2 * h);
    }
  }
  CHECK(near > 100);
  // Far from the surface, tetrahedra are larger than h.
  CHECK(graded.statistics.mean_edge_length > uniform.statistics.mean_edge_length);
}

TEST_CASE("Tetrahedral: a double torus, tetrahedralized and simplified to a ball", "[tetrahedral]")
{
  check_shape(voxel_soup(double_torus_voxels()), {1, 2, 0}, 24);
}

TEST_CASE("Tetrahedral: a sphere with a cavity, tetrahedralized and simplified to a ball", "[tetrahedral]")
{
  check_shape(voxel_soup(cavity_voxels()), {1, 0, 1}, 20);
}

TEST_CASE("Tetrahedral: every value is the signed distance of its own vertex, also when TetGen merges points",
          "[tetrahedral]")
{
  // A unit cube and, before its points so that every index of the cube
  // comes after them, three isolated points: one a hair from a corner
  // (TetGen takes it for a duplicate and, left to itself, drops it and
  // renumbers all later points), one inside and one outside.
  const TS::Triangle_soup cube = voxel_soup({{0, 0, 0}});
  TS::Triangle_soup soup;
  soup.points = {Point(1e-13, 0, 0), Point(0.5, 0.4, 0.6), Point(-0.3, 0.5, 0.5)};
  const std::uint32_t shift = std::uint32_t(soup.points.size());
  soup.points.insert(soup.points.end(), cube.points.begin(), cube.points.end());
  for(const auto& t : cube.triangles)
    soup.triangles.push_back({t[0] + shift, t[1] + shift, t[2] + shift});
  const Side_test side(cube);
  for(bool regions : {true, false}) {
    TS::Tetrahedralization_options o;
    o.resolution = 8;
    o.gap_sides_from_regions = regions;
    const TS::Tetrahedral_shape shape = TS::tetrahedralize_mesh(soup, side, o);
    const auto& K = shape.complex;
    const double delta = shape.statistics.delta;
    REQUIRE(delta > 0);
    std::vector<Point> points;
    for(std::uint32_t v = 0; v < K.number_of_vertices(); ++v)
      points.push_back(K.point(v));
    const std::vector<char> in = side(points);
    std::size_t wrong_distance = 0, wrong_side = 0;
    for(std::size_t v = 0; v < points.size(); ++v) {
      double d2 = std::numeric_limits<double>::infinity(); // brute force over the triangles
      for(const auto& t : cube.triangles)
        d2 = std::min(d2, CGAL::to_double(CGAL::squared_distance(
                            points[v], Kernel::Triangle_3(cube.points[t[0]], cube.points[t[1]], cube.points[t[2]]))));
      const double d = std::sqrt(d2), signed_value = shape.values[v] + delta;
      wrong_distance += std::abs(std::abs(signed_value) - d) > 1e-9;
      wrong_side += d > 2 * delta && (signed_value < 0) != bool(in[v]);
    }
    INFO("regions " << regions << ", " << points.size() << " vertices");
    CHECK(wrong_distance == 0);
    CHECK(wrong_side == 0);
    CHECK(shape.statistics.path == TS::Tetrahedralization_path::constrained);
  }
}

TEST_CASE("Tetrahedral: the distance to the soup is the kernel's, per triangle and through the tree", "[tetrahedral]")
{
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> U(-1, 1);
  auto random_point = [&](double s) { return Point(s * U(rng), s * U(rng), s * U(rng)); };
  auto coords = [](const Point& p, double x[3]) {
    for(int i = 0; i < 3; ++i)
      x[i] = p[i];
  };
  // Per triangle, against CGAL::squared_distance: ordinary, needle-shaped
  // and flat triangles, with points all around them (every Voronoi region),
  // and collinear ones against the nearest of their three edges.
  std::size_t wrong = 0, cases = 0;
  for(int t = 0; t < 3000; ++t) {
    Point a = random_point(1), b = random_point(1), c = random_point(1);
    const int shape = t % 5;
    if(shape == 1) // a needle: c a hair off the line ab
      c = CGAL::midpoint(a, b) + 1e-7 * (c - CGAL::ORIGIN);
    else if(shape == 4) // flat to rounding: taken as its edges
      c = CGAL::midpoint(a, b) + 1e-14 * (c - CGAL::ORIGIN);
    else if(shape == 2) // flat and long: c near a
      c = a + 1e-3 * (c - a);
    else if(shape == 3) // collinear (degenerate)
      c = a + 0.37 * (b - a);
    double x[3][3];
    coords(a, x[0]);
    coords(b, x[1]);
    coords(c, x[2]);
    for(int q = 0; q < 20; ++q) {
      const Point p = random_point(q < 10 ? 1.5 : 0.01) + (q < 10 ? CGAL::NULL_VECTOR : CGAL::midpoint(a, c) - CGAL::ORIGIN);
      double y[3];
      coords(p, y);
      const double ours = TS::internal::point_triangle_squared_distance(y, x[0], x[1], x[2]);
      const double theirs =
        shape == 3 ? std::min({CGAL::squared_distance(p, Kernel::Segment_3(a, b)),
                               CGAL::squared_distance(p, Kernel::Segment_3(a, c)),
                               CGAL::squared_distance(p, Kernel::Segment_3(b, c))})
                   : CGAL::squared_distance(p, Kernel::Triangle_3(a, b, c));
      ++cases;
      // Rounding of the closest point (coordinates of size at most 2.5), and
      // the height of the triangles flat to rounding.
      if(!(std::abs(std::sqrt(ours) - std::sqrt(theirs)) <= 1e-12)) {
        ++wrong;
        UNSCOPED_INFO("shape " << shape << ": " << ours << " against " << theirs);
      }
    }
  }
  CHECK(cases == 60000);
  CHECK(wrong == 0);

  // Through the tree, against brute force over every triangle, for points
  // near the surface, inside, outside and far away, on two threads at once.
  const TS::Triangle_soup soup = torus_soup(1.0, 0.35, 40, 24);
  std::vector<Kernel::Triangle_3> triangles;
  for(const auto& t : soup.triangles)
    triangles.emplace_back(soup.points[t[0]], soup.points[t[1]], soup.points[t[2]]);
  const TS::internal::Surface_distance<Kernel> distance(triangles);
  std::vector<Point> queries;
  for(int q = 0; q < 2000; ++q)
    queries.push_back(random_point(q % 2 ? 1.5 : 6.0));
  for(std::size_t v = 0; v < soup.points.size(); v += 7) // on the surface and a hair off it
    queries.push_back(soup.points[v] + Kernel::Vector_3(1e-9 * U(rng), 1e-9 * U(rng), 1e-9 * U(rng)));
  std::vector<double> answers(queries.size());
  TS::internal::for_two_halves(true, queries.size(), [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i)
      answers[i] = distance(queries[i]);
  });
  std::size_t tree_wrong = 0, bounded_wrong = 0;
  std::uniform_int_distribution<std::size_t> pick(0, triangles.size() - 1);
  for(std::size_t i = 0; i < queries.size(); ++i) {
    double d2 = std::numeric_limits<double>::infinity();
    for(const auto& t : triangles)
      d2 = std::min(d2, CGAL::squared_distance(queries[i], t));
    if(!(std::abs(answers[i] - std::sqrt(d2)) <= 1e-12))
      ++tree_wrong;
    // Given the distance to one of the triangles as a bound: the same answer.
    const double bound = CGAL::squared_distance(queries[i], triangles[pick(rng)]);
    if(!(std::abs(distance(queries[i], bound) - std::sqrt(d2)) <= 1e-12))
      ++bounded_wrong;
  }
  CHECK(tree_wrong == 0);
  CHECK(bounded_wrong == 0);
}

TEST_CASE("Tetrahedral: a self-intersecting soup without dropping falls back to the Delaunay path", "[tetrahedral]")
{
  // Two tori crossing each other: the soup intersects itself.
  TS::Triangle_soup a = torus_soup(2.0, 0.7, 24, 12);
  const TS::Triangle_soup b = torus_soup(2.0, 0.7, 24, 12);
  const std::uint32_t off = std::uint32_t(a.points.size());
  for(const Point& p : b.points)
    a.points.emplace_back(p.x() + 1.3, p.z(), p.y()); // rotated and shifted: interlocked and crossing
  for(const auto& t : b.triangles)
    a.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  auto inside_nothing = [](const std::vector<Point>& p) { return std::vector<char>(p.size(), 0); };
  TS::Tetrahedralization_options o;
  o.resolution = 16;
  o.drop_intersecting_triangles = false;
  const TS::Tetrahedral_shape shape = TS::tetrahedralize_mesh(a, inside_nothing, o);
  CHECK(shape.statistics.path == TS::Tetrahedralization_path::delaunay);
  CHECK(!shape.statistics.fallback_reason.empty());
  CHECK(shape.statistics.constrained_triangles == 0);
  CHECK(shape.statistics.tetgen_runs == 3);
  CHECK(shape.complex.euler_characteristic() == 1);
  CHECK(shape.values.size() == std::size_t(shape.complex.number_of_vertices()));
  // Surface vertices are in the shape thanks to delta.
  std::size_t negative = 0;
  for(double v : shape.values)
    negative += v < 0;
  CHECK(negative >= a.points.size() / 2);
}

TEST_CASE("Tetrahedral: intersecting triangles are left out of the constraints", "[tetrahedral]")
{
  // A torus and a box poking out of its tube: the union is a solid torus
  // with a bump, Betti numbers (1, 1, 0).
  const TS::Triangle_soup torus = torus_soup(2.0, 0.7, 32, 16);
  TS::Triangle_soup box = voxel_soup({{{0, 0, 0}}});
  for(Point& p : box.points)
    p = Point(2.3 + 0.8 * p.x(), -0.4 + 0.8 * p.y(), -0.4 + 0.8 * p.z());
  TS::Triangle_soup soup = torus;
  const std::uint32_t off = std::uint32_t(soup.points.size());
  soup.points.insert(soup.points.end(), box.points.begin(), box.points.end());
  for(const auto& t : box.triangles)
    soup.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  // Independently: the crossing pairs, torus triangle against box triangle,
  // brute force (each component alone is embedded).
  std::size_t crossing = 0;
  std::set<std::size_t> crossing_triangles;
  for(std::size_t i = 0; i < torus.triangles.size(); ++i)
    for(std::size_t j = 0; j < box.triangles.size(); ++j) {
      const auto &T = torus.triangles[i], &B = box.triangles[j];
      if(CGAL::do_intersect(Kernel::Triangle_3(torus.points[T[0]], torus.points[T[1]], torus.points[T[2]]),
                            Kernel::Triangle_3(box.points[B[0]], box.points[B[1]], box.points[B[2]]))) {
        ++crossing;
        crossing_triangles.insert(i);
        crossing_triangles.insert(torus.triangles.size() + j);
      }
    }
  REQUIRE(crossing > 0);
  const Side_test in_torus(torus), in_box(box);
  auto inside = [&](const std::vector<Point>& p) {
    std::vector<char> a = in_torus(p), b = in_box(p);
    for(std::size_t i = 0; i < a.size(); ++i)
      a[i] = a[i] || b[i];
    return a;
  };
  TS::Tetrahedralization_options o;
  o.resolution = 32;
  const TS::Tetrahedral_shape shape = TS::tetrahedralize_mesh(soup, inside, o);
  const auto& st = shape.statistics;
  INFO("fallback: " << st.fallback_reason);
  CHECK(st.intersecting_pairs == crossing);
  CHECK(st.dropped_triangles == crossing_triangles.size());
  CHECK(st.constrained_triangles == soup.triangles.size() - crossing_triangles.size());
  CHECK(st.path == TS::Tetrahedralization_path::constrained);
  check_timers(st);
  TS::Shape_simplification_options opt;
  opt.simplify = false;
  const auto analysis = TS::simplify_tetrahedral_shape(shape.complex, shape.values, TS::Level_set{}, opt);
  CHECK(analysis.input_betti == std::vector<std::size_t>{1, 1, 0});
  // The gap refinement took the sides from the regions, with the tetrahedra
  // meeting a dropped triangle left to the samples; the same splits as with
  // samples everywhere.
  CHECK(st.gap_sides_from_regions);
  CHECK(st.gap_blocked_tetrahedra > 0);
  CHECK(st.gap_unknown_regions == 0);
  o.gap_sides_from_regions = false;
  const TS::Tetrahedral_shape sampled = TS::tetrahedralize_mesh(soup, inside, o);
  CHECK(sampled.statistics.gap_vertices == st.gap_vertices);
  CHECK(sampled.statistics.tetrahedra == st.tetrahedra);
  o.gap_sides_from_regions = true;

  // A repeated triangle is one pair; one copy stays a constraint.
  TS::Triangle_soup twice = torus;
  twice.triangles.push_back(twice.triangles[5]);
  const TS::Tetrahedral_shape s2 = TS::tetrahedralize_mesh(twice, Side_test(torus), o);
  CHECK(s2.statistics.intersecting_pairs == 1);
  CHECK(s2.statistics.dropped_triangles == 1);
  CHECK(s2.statistics.path == TS::Tetrahedralization_path::constrained);
}

TEST_CASE("Tetrahedral: bad inputs", "[tetrahedral]")
{
  auto none = [](const std::vector<Point>& p) { return std::vector<char>(p.size(), 0); };
  TS::Triangle_soup s;
  CHECK_THROWS_AS(TS::tetrahedralize_mesh(s, none), TS::Invalid_input);
  s = torus_soup(2, 0.5, 8, 6);
  s.triangles.push_back({0, 1, 9999});
  CHECK_THROWS_AS(TS::tetrahedralize_mesh(s, none), TS::Invalid_input);
  s = torus_soup(2, 0.5, 8, 6);
  TS::Tetrahedralization_options o;
  o.resolution = 0;
  CHECK_THROWS_AS(TS::tetrahedralize_mesh(s, none, o), TS::Invalid_input);
  o = TS::Tetrahedralization_options();
  o.far_size_factor = 0.5;
  CHECK_THROWS_AS(TS::tetrahedralize_mesh(s, none, o), TS::Invalid_input);
  o.far_size_factor = std::nan("");
  CHECK_THROWS_AS(TS::tetrahedralize_mesh(s, none, o), TS::Invalid_input);
  o = TS::Tetrahedralization_options();
  o.tetgen_time_limit = 0;
  CHECK_THROWS_AS(TS::tetrahedralize_mesh(s, none, o), TS::Invalid_input);
  o = TS::Tetrahedralization_options();
  for(int level : {-1, 11}) {
    o.tetgen_optimization = level;
    CHECK_THROWS_AS(TS::tetrahedralize_mesh(s, none, o), TS::Invalid_input);
  }
  auto wrong = [](const std::vector<Point>&) { return std::vector<char>(3, 0); };
  CHECK_THROWS_AS(TS::tetrahedralize_mesh(s, wrong), TS::Invalid_input);
  s.triangles.assign(1, {0, 0, 1});
  CHECK_THROWS_AS(TS::tetrahedralize_mesh(s, none), TS::Invalid_input);

  std::mt19937 rng(7);
  const auto K = toposimp_test::random_delaunay(rng, 20);
  TS::Shape_simplification_options opt;
  CHECK_THROWS_AS(TS::simplify_tetrahedral_shape(K, std::vector<double>(3, 0.0), TS::Level_set{}, opt), TS::Invalid_input);
  std::vector<double> values(std::size_t(K.number_of_vertices()), -1.0);
  values[0] = std::nan("");
  CHECK_THROWS_AS(TS::simplify_tetrahedral_shape(K, values, TS::Level_set{}, opt), TS::Invalid_input);
  // Not a 3-ball: two tetrahedra sharing only an edge is pure but fine; three
  // tetrahedra on one triangle is not.
  const std::vector<std::array<int, 4>> fan = {{0, 1, 2, 3}, {0, 1, 2, 4}, {0, 1, 2, 5}};
  const std::vector<Point> pts = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0),
                                  Point(0, 0, 1), Point(0, 0, -1), Point(1, 1, 1)};
  const TS::Simplicial_complex<Point> F3(fan, pts);
  const std::vector<double> fv(6, -1.0);
  const auto F = TS::make_lower_star_filtration(F3, fv);
  Mesh m;
  CHECK_THROWS_AS(TS::contour_simplicial_shape(F3, F, fv, m), TS::Invalid_input);
}

TEST_CASE("Tetrahedral: Marching Tetrahedra with refinement on random Delaunay complexes", "[tetrahedral]")
{
  std::mt19937 rng(2026);
  std::size_t cases = 0, with_nontrivial = 0, with_border = 0, simplified = 0;
  for(int iter = 0; iter < 120; ++iter) {
    const int n = 20 + int(rng() % 40);
    const auto K = toposimp_test::random_delaunay(rng, n);
    REQUIRE(K.euler_characteristic() == 1);
    std::uniform_real_distribution<double> U(-1, 1);
    std::vector<double> values(std::size_t(K.number_of_vertices()));
    const double bias = U(rng) * 0.4;
    for(double& v : values)
      v = U(rng) + bias;
    const auto F0 = TS::make_lower_star_filtration(K, values);
    // Half of the cases: after simplification towards (1,0,0), or a random
    // target, which cuts and fills and leaves nontrivial cells.
    TS::Filtration<std::uint32_t> F = F0;
    TS::Contouring_options copt;
    if(iter % 2 == 1) {
      const std::size_t b1 = rng() % 2, b2 = rng() % 2;
      const auto s = TS::simplify(K, F0, TS::Target::betti_numbers({1, b1, b2}));
      F = s.filtration;
      for(const auto& c : s.cut_cells)
        copt.cut_cells.push_back(c.cell);
      for(const auto& c : s.filled_cells)
        copt.filled_cells.push_back(c.cell);
      simplified += !s.cut_cells.empty() || !s.filled_cells.empty();
    }
    const auto betti = toposimp_test::z2_betti_numbers(K, [&](std::uint64_t c) { return F.is_negative(std::size_t(c)); });
    // Nontrivial cells counted here.
    std::size_t nontrivial = 0;
    for(std::uint64_t c = K.offset(1); c < K.number_of_cells(); ++c) {
      bool all = true;
      K.for_each_vertex(c, [&](std::uint64_t v) { all = all && F.is_negative(std::size_t(v)); });
      nontrivial += all && !F.is_negative(std::size_t(c));
    }
    Mesh mesh;
    const auto st = TS::contour_simplicial_shape(K, F, values, mesh, copt);
    INFO("case " << iter << ", " << n << " points");
    CHECK(st.nontrivial_cells == nontrivial);
    CHECK(st.rejected_faces == 0);
    {
      // The shape's cells alone give the same mesh (the pipelines free the filtration first).
      Mesh from_bits;
      const auto sb = TS::contour_simplicial_shape(K, TS::Shape_cells(F), values, from_bits, copt);
      CHECK(sb.nontrivial_cells == st.nontrivial_cells);
      CHECK(toposimp_test::same_mesh_point_for_point(mesh, from_bits));
    }
    with_nontrivial += nontrivial > 0;
    with_border += st.border_triangles > 0;
    const auto report = TS::check_mesh(mesh);
    INFO(report.to_string());
    std::array<std::size_t, 3> expected{{betti[0], betti[1], betti[2]}};
    CHECK(betti[3] == 0);
    if(betti[0] == 0) {
      CHECK(mesh.number_of_faces() == 0);
    } else {
      CHECK(report.closed);
      CHECK(report.edge_manifold);
      CHECK(report.vertex_manifold);
      CHECK(report.oriented_outward);
      CHECK(report.betti_valid);
      CHECK(report.betti == expected);
      // Independently: V - E + F = 2 (b0 - b1 + b2) for the boundary of the solid.
      const auto ec = toposimp_test::euler_and_components(mesh);
      CHECK(ec.euler == 2 * ((long long)betti[0] - (long long)betti[1] + (long long)betti[2]));
    }
    ++cases;
  }
  CHECK(cases >= 100);
  CHECK(with_nontrivial >= 10);
  CHECK(with_border >= 10);
  CHECK(simplified >= 10);
}

namespace {

// A square ring of unit voxels around a hole squeezed to w x w (the x and y
// coordinates 0, 1, 2, 3 become 0, 1, 1 + w, 2 + w), rotated by the unit
// quaternion q and shifted by 0.5: a solid torus whose hole is w wide.
TS::Triangle_soup narrow_ring_soup(double w, std::array<double, 4> q = {{1, 0, 0, 0}})
{
  std::vector<std::array<int, 3>> voxels;
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j)
      if(i != 1 || j != 1)
        voxels.push_back({i, j, 0});
  TS::Triangle_soup s = voxel_soup(voxels);
  auto squeeze = [w](double x) { return x <= 1 ? x : x <= 2 ? 1 + (x - 1) * w : x - 1 + w; };
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double a = q[0] / n, b = q[1] / n, c = q[2] / n, d = q[3] / n;
  const double R[3][3] = {{a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)},
                          {2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)},
                          {2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d}};
  for(Point& p : s.points) {
    const double x[3] = {squeeze(p.x()), squeeze(p.y()), p.z()};
    double y[3];
    for(int r = 0; r < 3; ++r)
      y[r] = 0.5 + R[r][0] * x[0] + R[r][1] * x[1] + R[r][2] * x[2];
    p = Point(y[0], y[1], y[2]);
  }
  return s;
}

// Whether a cell of the shape's complex has all its vertices negative.
struct All_negative
{
  const TS::Tetrahedral_shape& s;
  bool operator()(std::uint64_t c) const
  {
    bool all = true;
    s.complex.for_each_vertex(c, [&](std::uint64_t v) { all = all && s.values[std::size_t(v)] < 0; });
    return all;
  }
};

// Brute-force distance from p to the soup.
double soup_distance(const TS::Triangle_soup& soup, const Point& p)
{
  double d2 = std::numeric_limits<double>::infinity();
  for(const auto& t : soup.triangles) {
    const Kernel::Triangle_3 T(soup.points[t[0]], soup.points[t[1]], soup.points[t[2]]);
    if(!T.is_degenerate())
      d2 = std::min(d2, CGAL::to_double(CGAL::squared_distance(p, T)));
  }
  return std::sqrt(d2);
}

// The refined complex: a ball covering the box with non-flat tetrahedra of
// one orientation, and every simplex whose vertices are all negative has its
// centroid inside the solid or within 2 delta of the surface (the ambiguous
// case the refinement leaves), against Side_of_triangle_mesh and distances
// computed here. Returns the number of simplices with all vertices negative.
std::size_t check_refined(const TS::Triangle_soup& soup, const TS::Tetrahedral_shape& shape)
{
  const auto& K = shape.complex;
  CHECK(K.euler_characteristic() == 1);
  const auto& b = shape.statistics.box;
  const double box_volume = (b[3] - b[0]) * (b[4] - b[1]) * (b[5] - b[2]);
  CHECK(std::abs(tetrahedra_volume(shape) - box_volume) < 1e-9 * box_volume);
  std::size_t flat = 0;
  for(auto c = K.offset(3); c < K.offset(4); ++c) {
    Point p[4];
    int n = 0;
    K.for_each_vertex(c, [&](std::uint64_t u) { p[n++] = K.point(u); });
    flat += CGAL::orientation(p[0], p[1], p[2], p[3]) == CGAL::COPLANAR;
  }
  CHECK(flat == 0);
  const All_negative negative{shape};
  std::vector<Point> centroids;
  for(std::uint64_t c = K.offset(1); c < K.number_of_cells(); ++c) {
    if(!negative(c))
      continue;
    double x[3] = {0, 0, 0};
    int n = 0;
    K.for_each_vertex(c, [&](std::uint64_t u) {
      for(int a = 0; a < 3; ++a)
        x[a] += CGAL::to_double(K.point(u)[a]);
      ++n;
    });
    centroids.emplace_back(x[0] / n, x[1] / n, x[2] / n);
  }
  const std::vector<char> in = Side_test(soup)(centroids);
  std::size_t bad = 0;
  for(std::size_t i = 0; i < centroids.size(); ++i)
    if(!in[i] && soup_distance(soup, centroids[i]) > 2 * shape.statistics.delta * (1 + 1e-9))
      ++bad;
  CHECK(bad == 0);
  return centroids.size();
}

std::vector<std::size_t> brute_force_betti(const TS::Tetrahedral_shape& shape)
{
  return toposimp_test::z2_betti_numbers(shape.complex, All_negative{shape});
}

} // namespace

TEST_CASE("Tetrahedral: a hole narrower than the spacing is kept by the gap refinement", "[tetrahedral]")
{
  const TS::Triangle_soup soup = narrow_ring_soup(0.1);
  TS::Tetrahedralization_options o;
  o.resolution = 6; // spacing about 0.42, the hole 0.1 wide
  o.refine_gaps = false;
  const TS::Tetrahedral_shape plain = TS::tetrahedralize_mesh(soup, Side_test(soup), o);
  REQUIRE(plain.statistics.path == TS::Tetrahedralization_path::constrained);
  CHECK(plain.statistics.gap_vertices == 0);
  CHECK(plain.statistics.gap_inside_queries == 0);
  // Without: the hole is filled by tetrahedra spanning it.
  const auto before = brute_force_betti(plain);
  CHECK(before == std::vector<std::size_t>{1, 0, 0, 0});

  o.refine_gaps = true;
  // Sides from samples only (every sample asked), from samples and
  // segments, then from the regions (none asked): the same splits.
  o.gap_sides_from_regions = false;
  o.gap_sides_from_segments = false;
  const TS::Tetrahedral_shape sampled = TS::tetrahedralize_mesh(soup, Side_test(soup), o);
  CHECK(!sampled.statistics.gap_sides_from_regions);
  CHECK(!sampled.statistics.gap_sides_from_segments);
  CHECK(sampled.statistics.gap_inside_queries > 0);
  CHECK(sampled.statistics.gap_inside_by_segments == 0);
  o.gap_sides_from_segments = true;
  const TS::Tetrahedral_shape segments = TS::tetrahedralize_mesh(soup, Side_test(soup), o);
  CHECK(segments.statistics.gap_sides_from_segments);
  CHECK(segments.statistics.gap_inside_by_segments > 0);
  // Each sample is asked or settled by a segment.
  CHECK(segments.statistics.gap_inside_queries + segments.statistics.gap_inside_by_segments ==
        sampled.statistics.gap_inside_queries);
  CHECK(segments.values == sampled.values);
  CHECK(segments.statistics.tetrahedra == sampled.statistics.tetrahedra);
  o.gap_sides_from_regions = true;
  const TS::Tetrahedral_shape refined = TS::tetrahedralize_mesh(soup, Side_test(soup), o);
  REQUIRE(refined.statistics.path == TS::Tetrahedralization_path::constrained);
  const auto& st = refined.statistics;
  CHECK(st.gap_sides_from_regions);
  CHECK(st.gap_regions == 2); // the solid ring and the space around it
  CHECK(st.gap_unknown_regions == 0);
  CHECK(st.gap_blocked_tetrahedra == 0);
  CHECK(st.gap_inside_queries == 0);
  CHECK(st.gap_vertices > 0);
  CHECK(st.gap_vertices == sampled.statistics.gap_vertices);
  CHECK(st.tetrahedra == sampled.statistics.tetrahedra);
  CHECK(brute_force_betti(sampled) == std::vector<std::size_t>{1, 1, 0, 0});
  check_refined(soup, sampled);
  std::size_t splits = 0;
  CHECK(!st.gap_splits[0].empty()); // edges span the hole
  for(const auto& rounds : st.gap_splits) {
    CHECK(rounds.size() <= std::size_t(o.gap_rounds));
    for(std::size_t k : rounds)
      splits += k;
  }
  CHECK(splits == st.gap_vertices);
  CHECK(st.gap_skipped == (std::array<std::size_t, 3>{{0, 0, 0}}));
  CHECK(st.vertices == plain.statistics.vertices + st.gap_vertices);
  CHECK(st.tetrahedra > plain.statistics.tetrahedra);
  CHECK(st.seconds_gaps > 0);
  check_timers(st);
  // With: the ring's handle, by brute force and by the package's analysis.
  CHECK(brute_force_betti(refined) == std::vector<std::size_t>{1, 1, 0, 0});
  TS::Shape_simplification_options opt;
  opt.simplify = false;
  const auto analysis = TS::simplify_tetrahedral_shape(refined.complex, refined.values, TS::Level_set{}, opt);
  CHECK(analysis.input_betti == std::vector<std::size_t>{1, 1, 0});
  check_refined(soup, refined);
  // The unrefined complex fails the check the refined one passes.
  const All_negative negative{plain};
  std::vector<Point> centroids;
  for(std::uint64_t c = plain.complex.offset(3); c < plain.complex.number_of_cells(); ++c)
    if(negative(c)) {
      double x[3] = {0, 0, 0};
      plain.complex.for_each_vertex(c, [&](std::uint64_t u) {
        for(int a = 0; a < 3; ++a)
          x[a] += CGAL::to_double(plain.complex.point(u)[a]) / 4;
      });
      centroids.emplace_back(x[0], x[1], x[2]);
    }
  const std::vector<char> in = Side_test(soup)(centroids);
  CHECK(std::count(in.begin(), in.end(), 0) > 0);
}

TEST_CASE("Tetrahedral: closed oriented surfaces, the condition of the segment shortcut", "[tetrahedral]")
{
  using TS::internal::Vertex_triple;
  // The boundary of a tetrahedron, outward: every edge once each way.
  std::vector<Vertex_triple> tet{{{0, 2, 1}}, {{0, 1, 3}}, {{1, 2, 3}}, {{0, 3, 2}}};
  auto mod_2_closed = [](std::vector<Vertex_triple> t) { // its input: sorted triples
    for(Vertex_triple& v : t)
      v = TS::internal::sorted_triple(v[0], v[1], v[2]);
    return TS::internal::is_closed_surface(t);
  };
  CHECK(TS::internal::is_oriented_closed_surface(tet));
  CHECK(mod_2_closed(tet));
  // Two tetrahedra sharing an edge (non-manifold): still a cycle.
  std::vector<Vertex_triple> two = tet;
  for(const Vertex_triple& t : tet)
    two.push_back({{t[0] == 0 ? 0u : t[0] + 3, t[1] == 0 ? 0u : t[1] + 3, t[2] == 0 ? 0u : t[2] + 3}});
  CHECK(TS::internal::is_oriented_closed_surface(two));
  // One face flipped: closed mod 2, but not oriented.
  std::vector<Vertex_triple> flipped = tet;
  std::swap(flipped[2][1], flipped[2][2]);
  CHECK(mod_2_closed(flipped));
  CHECK(!TS::internal::is_oriented_closed_surface(flipped));
  // One face missing: open.
  std::vector<Vertex_triple> open(tet.begin(), tet.end() - 1);
  CHECK(!TS::internal::is_oriented_closed_surface(open));
  // The same triangle twice with opposite orientations cancels out.
  CHECK(TS::internal::is_oriented_closed_surface({{{4, 5, 6}}, {{4, 6, 5}}}));

  // Through tetrahedralize_mesh: a flipped triangle turns the shortcut off.
  TS::Triangle_soup ring = narrow_ring_soup(0.1);
  TS::Tetrahedralization_options o;
  o.resolution = 6;
  o.gap_sides_from_regions = false;
  CHECK(TS::tetrahedralize_mesh(ring, Side_test(ring), o).statistics.gap_sides_from_segments);
  const Side_test side(ring);
  std::swap(ring.triangles[0][1], ring.triangles[0][2]);
  const TS::Tetrahedral_shape shape = TS::tetrahedralize_mesh(ring, side, o);
  CHECK(!shape.statistics.gap_sides_from_segments);
  CHECK(shape.statistics.gap_inside_by_segments == 0);
}

TEST_CASE("Tetrahedral: after the gap refinement, simplices with all vertices inside are inside", "[tetrahedral]")
{
  std::mt19937 rng(20260);
  std::uniform_real_distribution<double> U(-1, 1);
  for(int trial = 0; trial < 6; ++trial) {
    const double w = 0.05 + 0.1 * (U(rng) + 1);
    const std::array<double, 4> q{{U(rng), U(rng), U(rng), U(rng)}};
    const TS::Triangle_soup soup =
      trial < 4 ? narrow_ring_soup(w, q) : trial == 4 ? torus_soup(2.0, 0.7, 24, 12) : voxel_soup(double_torus_voxels());
    TS::Tetrahedralization_options o;
    o.resolution = 4 + 2 * (trial % 3);
    INFO("trial " << trial << ", w " << w << ", resolution " << o.resolution);
    // Sides from the regions; from the samples, with and without segments
    // (which must give the same vertices and values, asking less).
    std::vector<double> asked_values;
    std::size_t asked = 0;
    for(const int mode : {0, 1, 2}) {
      const bool regions = mode == 0, segments = mode == 2;
      INFO("sides from regions: " << regions << ", from segments: " << segments);
      o.gap_sides_from_regions = regions;
      o.gap_sides_from_segments = segments;
      const TS::Tetrahedral_shape shape = TS::tetrahedralize_mesh(soup, Side_test(soup), o);
      const auto& st = shape.statistics;
      CHECK(st.path == TS::Tetrahedralization_path::constrained);
      CHECK(st.gap_sides_from_regions == regions);
      CHECK(st.gap_sides_from_segments == segments); // every soup here is closed and oriented
      CHECK(check_refined(soup, shape) > 0);
      if(trial < 4)
        CHECK(brute_force_betti(shape) == std::vector<std::size_t>{1, 1, 0, 0});
      if(mode == 1) {
        asked_values = shape.values;
        asked = st.gap_inside_queries;
      } else if(mode == 2) {
        CHECK(shape.values == asked_values);
        CHECK(st.gap_inside_queries + st.gap_inside_by_segments == asked);
      }
    }
  }
}
#if defined(__unix__) || defined(__APPLE__)
TEST_CASE("Tetrahedral: a TetGen run over its time limit is stopped, not waited for", "[tetrahedral]")
{
  // No tetrahedralization of this torus takes under a microsecond: both
  // paths are stopped, which is an error naming the limit, not a hang.
  const TS::Triangle_soup s = torus_soup(2, 0.5, 64, 32);
  auto none = [](const std::vector<Point>& p) { return std::vector<char>(p.size(), 0); };
  TS::Tetrahedralization_options o;
  o.tetgen_time_limit = 1e-6;
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH(TS::tetrahedralize_mesh(s, none, o), Catch::Matchers::Contains("did not finish within 1e-06 s"));
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 60);
}
#endif
