// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The smoothing of Step 3 (smooth_changed_regions()), against oracles of
// its own: the same run without smoothing (connectivity, and every vertex
// beyond the ring bit for bit), CGAL's Side_of_triangle_mesh (every grid
// sample keeps its side: the mesh still bounds the same cells), CGAL's
// self-intersection test, V - E + F and components counted here, and the
// mean angle between adjacent face normals (it must drop).

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/shapes/contour_cubical_shape.h>
#include <CGAL/Topological_simplification/shapes/mesh_roughness.h>
#include <CGAL/Topological_simplification/shapes/simplify_simplicial_shape.h>
#include <CGAL/Topological_simplification/shapes/simplify_volume.h>
#include <CGAL/Topological_simplification/shapes/smooth_changed_regions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include "support/delaunay_fixtures.h"
#include "support/mesh_oracles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

// A solid torus (around z, radii 10 and 3.5) and a ball of radius 2.5 apart,
// as a signed distance with a little noise, on an n^3 grid: Betti (2,1,0).
TS::Scalar_volume torus_and_ball(std::uint64_t n)
{
  TS::Scalar_volume v;
  v.dimension = 3;
  v.size = {n, n, n};
  v.source_type = "float64";
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-0.15, 0.15);
  const double c = 0.5 * double(n - 1);
  for(std::uint64_t k = 0; k < n; ++k)
    for(std::uint64_t j = 0; j < n; ++j)
      for(std::uint64_t i = 0; i < n; ++i) {
        const double x = double(i) - c, y = double(j) - c, z = double(k) - c;
        const double torus = std::hypot(std::hypot(x, y) - 10, z) - 3.5;
        const double ball = std::sqrt((x - 13) * (x - 13) + (y - 13) * (y - 13) + (z - 12) * (z - 12)) - 2.5;
        v.values.push_back(std::min(torus, ball) + noise(rng));
      }
  return v;
}

// The vertex distance (in edges) from the vertices of faces labelled cut or filled.
std::vector<std::size_t> rings_from_changes(const Mesh& m)
{
  const auto label = m.property_map<Mesh::Face_index, std::uint8_t>("f:label");
  REQUIRE(label.second);
  const std::size_t far = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> d(m.number_of_vertices(), far);
  std::vector<Mesh::Vertex_index> queue;
  for(auto f : m.faces())
    if(label.first[f] != 0)
      for(auto v : CGAL::vertices_around_face(m.halfedge(f), m))
        if(d[std::size_t(v)] == far) {
          d[std::size_t(v)] = 0;
          queue.push_back(v);
        }
  for(std::size_t q = 0; q < queue.size(); ++q)
    for(auto w : CGAL::vertices_around_target(m.halfedge(queue[q]), m))
      if(d[std::size_t(w)] == far) {
        d[std::size_t(w)] = d[std::size_t(queue[q])] + 1;
        queue.push_back(w);
      }
  return d;
}

// Same connectivity, and every vertex farther than `ring` from a change at
// the same point, bit for bit; returns how many vertices moved.
std::size_t check_moves_stay_in_ring(const Mesh& before, const Mesh& after, unsigned ring)
{
  REQUIRE(before.number_of_vertices() == after.number_of_vertices());
  REQUIRE(before.number_of_faces() == after.number_of_faces());
  for(auto f : before.faces()) {
    auto a = CGAL::vertices_around_face(before.halfedge(f), before).begin();
    auto b = CGAL::vertices_around_face(after.halfedge(f), after).begin();
    for(int i = 0; i < 3; ++i, ++a, ++b)
      REQUIRE(*a == *b);
  }
  const std::vector<std::size_t> d = rings_from_changes(before);
  std::size_t moved = 0, moved_outside = 0;
  for(auto v : before.vertices()) {
    const bool same = before.point(v).x() == after.point(v).x() && before.point(v).y() == after.point(v).y() &&
                      before.point(v).z() == after.point(v).z();
    moved += !same;
    moved_outside += !same && d[std::size_t(v)] > ring;
  }
  CHECK(moved_outside == 0);
  return moved;
}

// Every point keeps its side, and none is on either surface.
void check_same_sides(const Mesh& before, const Mesh& after, const std::vector<Point>& points)
{
  CGAL::Side_of_triangle_mesh<Mesh, Kernel> side_before(before), side_after(after);
  std::size_t differ = 0, on = 0, inside = 0;
  for(const Point& p : points) {
    const CGAL::Bounded_side a = side_before(p), b = side_after(p);
    differ += a != b;
    on += a == CGAL::ON_BOUNDARY || b == CGAL::ON_BOUNDARY;
    inside += a == CGAL::ON_BOUNDED_SIDE;
  }
  CHECK(differ == 0);
  CHECK(on == 0);
  CHECK(inside > 0);
}

std::vector<Point> grid_points(std::uint64_t n, double origin = 0)
{
  std::vector<Point> p;
  for(std::uint64_t k = 0; k < n; ++k)
    for(std::uint64_t j = 0; j < n; ++j)
      for(std::uint64_t i = 0; i < n; ++i)
        p.emplace_back(origin + double(i), origin + double(j), origin + double(k));
  return p;
}

// A smooth random field (24 plane waves) on an n^3 grid: many components and handles.
TS::Scalar_volume wave_noise(std::uint64_t n, unsigned seed)
{
  TS::Scalar_volume v;
  v.dimension = 3;
  v.size = {n, n, n};
  v.source_type = "float64";
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> phase(0, 6.283), frequency(0.3, 0.9);
  std::vector<std::array<double, 4>> waves(24);
  for(auto& w : waves)
    w = {frequency(rng), frequency(rng), frequency(rng), phase(rng)};
  for(std::uint64_t k = 0; k < n; ++k)
    for(std::uint64_t j = 0; j < n; ++j)
      for(std::uint64_t i = 0; i < n; ++i) {
        double f = 0;
        for(const auto& w : waves)
          f += std::sin(w[0] * double(i) + w[1] * double(j) + w[2] * double(k) + w[3]);
        v.values.push_back(f);
      }
  return v;
}

// Twice the area over the sum of the squared edges, and the normal.
std::pair<double, std::array<double, 3>> face_shape(const Mesh& m, Mesh::Face_index f)
{
  std::array<Point, 3> p;
  int i = 0;
  for(auto v : CGAL::vertices_around_face(m.halfedge(f), m))
    p[std::size_t(i++)] = m.point(v);
  const Kernel::Vector_3 n = CGAL::cross_product(p[1] - p[0], p[2] - p[0]);
  const double edges = (p[1] - p[0]).squared_length() + (p[2] - p[1]).squared_length() + (p[0] - p[2]).squared_length();
  return {std::sqrt(n.squared_length()) / edges, {n.x(), n.y(), n.z()}};
}

} // namespace

TEST_CASE("Smoothing: on a noisy field the guard keeps every triangle's side and shape", "[smoothing]")
{
  const TS::Scalar_volume v = wave_noise(24, 2);
  TS::Shape_simplification_options opt;
  opt.target = TS::Target::betti_numbers({1, 0, 0});
  opt.smoothing.enabled = false;
  const auto plain = TS::simplify_volume(v, TS::Level_set{0, TS::Inside::below}, opt);
  opt.smoothing.enabled = true;
  const auto smooth = TS::simplify_volume(v, TS::Level_set{0, TS::Inside::below}, opt);
  REQUIRE(plain.mesh_matches);
  INFO(smooth.mesh_report.to_string());
  CHECK(smooth.mesh_matches);
  CHECK(!smooth.smoothing.reverted);
  CHECK(smooth.smoothing.rejected_moves > 0); // this field needs the guard
  CHECK(check_moves_stay_in_ring(plain.mesh, smooth.mesh, opt.smoothing.ring) == smooth.smoothing.moved_vertices);
  // No triangle turned over or got flatter than the guard allows (0.01, or as flat as it was).
  std::size_t flipped = 0, flattened = 0;
  for(auto f : plain.mesh.faces()) {
    const auto a = face_shape(plain.mesh, f), b = face_shape(smooth.mesh, f);
    flipped += a.second[0] * b.second[0] + a.second[1] * b.second[1] + a.second[2] * b.second[2] <= 0;
    flattened += b.first < std::min(a.first, 0.01) * (1 - 1e-9);
  }
  CHECK(flipped == 0);
  CHECK(flattened == 0);
  CHECK(!PMP::does_self_intersect(smooth.mesh));
  check_same_sides(plain.mesh, smooth.mesh, grid_points(24));
}

TEST_CASE("Smoothing: a volume's cuts and fills get smoother, the rest stays bit for bit", "[smoothing]")
{
  const std::uint64_t n = 36;
  const TS::Scalar_volume v = torus_and_ball(n);
  TS::Shape_simplification_options opt;
  opt.target = TS::Target::betti_numbers({1, 0, 0});
  opt.smoothing.enabled = false;
  const auto plain = TS::simplify_volume(v, TS::Level_set{0, TS::Inside::below}, opt);
  opt.smoothing.enabled = true;
  opt.smoothing.measure_roughness = true;
  const auto smooth = TS::simplify_volume(v, TS::Level_set{0, TS::Inside::below}, opt);
  REQUIRE(plain.input_betti == std::vector<std::size_t>{2, 1, 0});
  REQUIRE(plain.mesh_matches);
  CHECK(!plain.smoothing.ran);
  INFO(smooth.mesh_report.to_string());
  CHECK(smooth.mesh_matches);
  CHECK(smooth.betti == std::vector<std::size_t>{1, 0, 0});
  const TS::Smoothing_statistics& s = smooth.smoothing;
  CHECK(s.ran);
  CHECK(!s.reverted);
  CHECK(s.changed_faces > 0);
  CHECK(s.movable_vertices <= s.region_vertices);
  CHECK(s.moved_vertices > 20);
  CHECK(s.largest_move < 1.0); // along one grid edge at most
  CHECK(s.off_track_vertices == 0);

  // Only the region moved, and the connectivity is the contour's.
  CHECK(check_moves_stay_in_ring(plain.mesh, smooth.mesh, opt.smoothing.ring) == s.moved_vertices);
  // The same solid, by counts made here and by CGAL.
  CHECK(toposimp_test::counts_fit_solid(toposimp_test::euler_and_components(smooth.mesh), {1, 0, 0}));
  CHECK(!PMP::does_self_intersect(smooth.mesh));
  // Every sample keeps its side: the mesh bounds the same cells.
  check_same_sides(plain.mesh, smooth.mesh, grid_points(n));
  // Smoother where it changed; the statistics measure the same faces.
  const TS::Mesh_roughness r0 = TS::mesh_roughness(plain.mesh), r1 = TS::mesh_roughness(smooth.mesh);
  INFO("changed " << r0.changed_degrees << " -> " << r1.changed_degrees);
  CHECK(r1.changed_degrees < 0.97 * r0.changed_degrees);
  CHECK(r1.unchanged_degrees <= r0.unchanged_degrees + 1e-9);
  CHECK(s.changed_roughness_before == Approx(r0.changed_degrees).epsilon(1e-9));
  CHECK(s.changed_roughness_after == Approx(r1.changed_degrees).epsilon(1e-9));
}

TEST_CASE("Smoothing: a staircase ball slides along its grid edges, off their ends by the margin", "[smoothing]")
{
  // A binary ball: every crossing halfway, the roughest contour there is.
  const std::uint64_t n = 20;
  TS::Cubical_complex<3> K({n, n, n});
  std::vector<double> values(std::size_t(K.number_of_vertices()));
  for(std::uint64_t k = 0; k < n; ++k)
    for(std::uint64_t j = 0; j < n; ++j)
      for(std::uint64_t i = 0; i < n; ++i) {
        const double x = double(i) - 9.5, y = double(j) - 9.3, z = double(k) - 9.6;
        values[std::size_t(i + n * (j + n * k))] = std::sqrt(x * x + y * y + z * z) < 6.3 ? -1.0 : 1.0;
      }
  const auto F = TS::make_lower_star_filtration<std::uint32_t>(K, values);
  // Every cell labelled filled: the whole surface is the region.
  TS::Contouring_options copt;
  for(std::uint64_t c = 0; c < K.number_of_cells(); ++c)
    if(F.is_negative(std::size_t(c)))
      copt.filled_cells.push_back(c);
  Mesh before, mesh;
  TS::Contour_tracks tracks;
  TS::contour_cubical_shape(K, F, values, before, copt);
  TS::contour_cubical_shape(K, F, values, mesh, copt, &tracks);
  REQUIRE(toposimp_test::same_mesh_point_for_point(before, mesh)); // recording changes nothing
  REQUIRE(!tracks.tracks.empty());
  TS::Smoothing_options o;
  o.measure_roughness = true;
  std::vector<std::pair<Mesh::Vertex_index, Point>> moved_from;
  const TS::Smoothing_statistics s = TS::smooth_changed_regions(mesh, tracks, o, &moved_from);
  CHECK(s.moved_vertices == moved_from.size());
  CHECK(s.moved_vertices > mesh.number_of_vertices() / 4);
  INFO("roughness " << s.changed_roughness_before << " -> " << s.changed_roughness_after);
  CHECK(s.changed_roughness_after < 0.8 * s.changed_roughness_before);
  // Each moved vertex is on its segment, at least `margin` of it from either end.
  for(const auto& m : moved_from) {
    const TS::Contour_tracks::Track* t = tracks.track(std::uint32_t(m.first));
    REQUIRE(t);
    REQUIRE(t->kind != TS::Vertex_track::fixed);
    if(t->kind == TS::Vertex_track::polygon_centre)
      continue;
    const Point& p = mesh.point(m.first);
    const double d[3] = {t->to[0] - t->from[0], t->to[1] - t->from[1], t->to[2] - t->from[2]};
    const double w[3] = {p.x() - t->from[0], p.y() - t->from[1], p.z() - t->from[2]};
    const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const double s_along = (w[0] * d[0] + w[1] * d[1] + w[2] * d[2]) / dd;
    const double off[3] = {w[0] - s_along * d[0], w[1] - s_along * d[1], w[2] - s_along * d[2]};
    CHECK(std::sqrt(off[0] * off[0] + off[1] * off[1] + off[2] * off[2]) < 1e-12 * std::sqrt(dd) + 1e-12);
    CHECK(s_along >= o.margin - 1e-12);
    CHECK(s_along <= 1 - o.margin + 1e-12);
  }
  CHECK(toposimp_test::counts_fit_solid(toposimp_test::euler_and_components(mesh), {1, 0, 0}));
  CHECK(!PMP::does_self_intersect(mesh));
  check_same_sides(before, mesh, grid_points(n));
  const TS::Mesh_check_report report = TS::check_mesh(mesh);
  INFO(report.to_string());
  CHECK(report.valid());
}

TEST_CASE("Smoothing: a tetrahedral shape on a Delaunay complex", "[smoothing]")
{
  // A solid torus in a jittered point grid: the Delaunay complex of 9^3 points.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  std::vector<Point> points;
  for(int k = 0; k < 11; ++k)
    for(int j = 0; j < 11; ++j)
      for(int i = 0; i < 11; ++i)
        points.emplace_back(i + jitter(rng), j + jitter(rng), k + jitter(rng));
  const auto K = toposimp_test::delaunay_complex(points);
  std::vector<double> values;
  for(const Point& p : points)
    values.push_back(std::hypot(std::hypot(p.x() - 5, p.y() - 5) - 3, p.z() - 5) - 1.3);
  TS::Shape_simplification_options opt;
  opt.target = TS::Target::betti_numbers({1, 0, 0});
  opt.smoothing.enabled = false;
  const auto plain = TS::simplify_tetrahedral_shape(K, values, TS::Level_set{}, opt);
  opt.smoothing.enabled = true;
  const auto smooth = TS::simplify_tetrahedral_shape(K, values, TS::Level_set{}, opt);
  REQUIRE(plain.input_betti == std::vector<std::size_t>{1, 1, 0});
  REQUIRE(plain.mesh_matches);
  INFO(smooth.mesh_report.to_string());
  CHECK(smooth.mesh_matches);
  CHECK(smooth.smoothing.ran);
  CHECK(!smooth.smoothing.reverted);
  CHECK(smooth.smoothing.moved_vertices > 0);
  CHECK(check_moves_stay_in_ring(plain.mesh, smooth.mesh, opt.smoothing.ring) == smooth.smoothing.moved_vertices);
  CHECK(!PMP::does_self_intersect(smooth.mesh));
  CHECK(toposimp_test::counts_fit_solid(toposimp_test::euler_and_components(smooth.mesh), {1, 0, 0}));
  check_same_sides(plain.mesh, smooth.mesh, points);
}

TEST_CASE("Smoothing: bad input", "[smoothing]")
{
  TS::Cubical_complex<3> K({6, 6, 6});
  std::vector<double> values(std::size_t(K.number_of_vertices()), 1.0);
  values[std::size_t(2 + 6 * (2 + 6 * 2))] = -1;
  const auto F = TS::make_lower_star_filtration<std::uint32_t>(K, values);
  TS::Contouring_options copt;
  copt.filled_cells.push_back(K.vertex_cell(2 + 6 * (2 + 6 * 2)));
  Mesh mesh;
  TS::Contour_tracks tracks;
  TS::contour_cubical_shape(K, F, values, mesh, copt, &tracks);
  REQUIRE(!tracks.tracks.empty());
  TS::Smoothing_options o;
  o.step = 0;
  CHECK_THROWS_AS(TS::smooth_changed_regions(mesh, tracks, o), TS::Invalid_input);
  o = TS::Smoothing_options();
  o.margin = 0.5;
  CHECK_THROWS_AS(TS::smooth_changed_regions(mesh, tracks, o), TS::Invalid_input);
  TS::Contour_tracks wrong = tracks;
  wrong.tracks.back().vertex = 1000000;
  CHECK_THROWS_AS(TS::smooth_changed_regions(mesh, wrong, TS::Smoothing_options()), TS::Invalid_input);
  Mesh unlabelled = mesh;
  auto label = unlabelled.property_map<Mesh::Face_index, std::uint8_t>("f:label").first;
  unlabelled.remove_property_map(label);
  CHECK_THROWS_AS(TS::smooth_changed_regions(unlabelled, tracks, TS::Smoothing_options()), TS::Invalid_input);
  // Without tracks nothing may move.
  const Mesh copy = mesh;
  const auto s = TS::smooth_changed_regions(mesh, TS::Contour_tracks(), TS::Smoothing_options());
  CHECK(s.movable_vertices == 0);
  CHECK(toposimp_test::same_mesh_point_for_point(copy, mesh));
}
