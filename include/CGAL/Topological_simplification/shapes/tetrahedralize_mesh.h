// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 1 for meshes, the tetrahedral path: a triangle soup becomes a
// tetrahedralized box (a ball, as the algorithms require) with one value per
// vertex, negative inside the solid. The types (options, statistics, the
// shape) are in Tetrahedral_shape.h; this header and
// internal/tetgen_process.h are the ones that need TetGen.
//
// Method. The soup's points are welded (equal coordinates become one point)
// and its triangles, minus the degenerate ones, are the constrained facets of
// a PLC inside its bounding box enlarged by a margin (8 corners, 6 square
// facets). Pairs of triangles that intersect other than in a shared edge or
// vertex are found first (bounding-box filter and the triangle-pair
// predicate, internal/self_intersections.h) and those triangles are left out
// of the constraints (they still count for the distances and the inside
// test), so that TetGen gets a PLC it accepts.
//
// Sizes. By default the vertices off the surface are graded Steiner points
// given to TetGen with the PLC (internal/steiner_points.h), down to a size
// h = longest side / `resolution` near the surface (and at most
// `far_size_factor` h anywhere). TetGen then only builds the constrained
// Delaunay tetrahedralization (-p, without quality refinement, which costs
// several times more): first without splitting the surface (-Y), then with.
// Options select TetGen's quality refinement instead (-q radius-edge bound,
// -m point size h at the soup's points, -a bound from the far size), or a
// uniform volume bound from h.
//
// When TetGen still fails (it runs in a child process where it can crash or
// be stopped, internal/tetgen_process.h), all points and the box are
// tetrahedralized without constraints (Delaunay), and the result says which
// path was taken and why. Values: the unsigned distance to the soup (AABB
// tree of its triangles; 0 at the soup's points), negated where the caller's
// inside test says inside (asked only for the vertices off the surface),
// minus a small offset so that vertices on the surface are inside.
//
// Cost: the self-intersection search, the octree (one distance query per
// cell, on two threads), TetGen's, one distance query per vertex TetGen
// adds, the inside test of the input points off the surface (while TetGen's
// child process computes) and of the points TetGen adds, then the gap
// refinement (on a closed soup one sort of the faces for the regions and
// distance queries at the samples of simplices outside; otherwise one inside
// query per sample not certified by a vertex's distance, one call per
// dimension and round, see internal/gap_refinement.h); the statistics time
// each of these sub-phases.
//
// Gaps. A simplex whose vertices are all inside is in the shape (lower-star
// filtration) even when it spans a gap or slot of the solid narrower than
// the spacing, which closes holes. So, unless switched off
// (`Tetrahedralization_options::refine_gaps`), such edges, then triangles,
// then tetrahedra are tested (by the regions of the tetrahedralization where
// the soup is closed, at sample points otherwise) and star-subdivided at an
// outside sample, which becomes a vertex with a positive value; all this on
// the flat tetrahedron array, before the complex is built.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_TETRAHEDRALIZE_MESH_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_TETRAHEDRALIZE_MESH_H

#include <CGAL/Topological_simplification/complexes/Simplicial_complex.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/internal/phase_clock.h>
#include <CGAL/Topological_simplification/shapes/Tetrahedral_shape.h>
#include <CGAL/Topological_simplification/shapes/internal/gap_refinement.h>
#include <CGAL/Topological_simplification/shapes/internal/self_intersections.h>
#include <CGAL/Topological_simplification/shapes/internal/steiner_points.h>
#include <CGAL/Topological_simplification/shapes/internal/surface_distance.h>
#include <CGAL/Topological_simplification/shapes/internal/tetgen_process.h>
#include <CGAL/Topological_simplification/shapes/internal/tetrahedron_sides.h>
#include <CGAL/Topological_simplification/shapes/io/Triangle_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {

// The steps of `tetrahedralize_mesh()` (see the top of this header), in the
// order of operator(); each reads what the previous ones left in the members.
template <class InsideTest>
class Mesh_tetrahedralizer
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = Triangle_soup::Point;

public:
  Mesh_tetrahedralizer(const Triangle_soup& soup, InsideTest& inside, const Tetrahedralization_options& options)
    : soup_(soup), inside_(inside), options_(options)
  {}

  Tetrahedral_shape operator()()
  {
    check_options();
    enlarge_box();
    keep_triangles(weld_points());
    stats_.seconds_prepare = clock_.lap();
    add_input_points();
    set_sizes_or_steiner_points();
    stats_.seconds_steiner = clock_.lap();
    choose_constraints();
    stats_.seconds_self_intersections = clock_.lap();
    tetrahedralize();
    clock_.lap(); // the runs timed themselves (run())
    take_vertices();
    stats_.seconds_transfer += clock_.lap();
    compute_values();
    if(options_.refine_gaps)
      refine();
    stats_.seconds_gaps = clock_.lap();
    return make_shape();
  }

private:
  void check_options() const
  {
    const Tetrahedralization_options& o = options_;
    if(!(o.resolution >= 1) || !std::isfinite(o.resolution))
      throw Invalid_input(who_ + "resolution must be a finite number >= 1");
    if(!(o.far_size_factor >= 1) || !std::isfinite(o.far_size_factor))
      throw Invalid_input(who_ + "far_size_factor must be a finite number >= 1");
    if(!(o.margin > 0) || !std::isfinite(o.margin))
      throw Invalid_input(who_ + "margin must be a finite number > 0");
    if(!(o.radius_edge_ratio >= 1.1) || !std::isfinite(o.radius_edge_ratio))
      throw Invalid_input(who_ + "radius_edge_ratio must be a finite number >= 1.1");
    if(!(o.tetgen_time_limit > 0))
      throw Invalid_input(who_ + "tetgen_time_limit must be > 0 (seconds)");
    if(o.tetgen_optimization < 0 || o.tetgen_optimization > 10)
      throw Invalid_input(who_ + "tetgen_optimization must be a level from 0 to 10, not " +
                          std::to_string(o.tetgen_optimization));
    if(!(o.delta_fraction > 0) || !std::isfinite(o.delta_fraction))
      throw Invalid_input(who_ + "delta_fraction must be a finite number > 0");
    if(!std::isfinite(o.delta))
      throw Invalid_input(who_ + "delta must be finite");
    if(o.gap_rounds < 1)
      throw Invalid_input(who_ + "gap_rounds must be at least 1");
    if(soup_.points.empty() || soup_.triangles.empty())
      throw Invalid_input(who_ + "the triangle soup is empty");
    if(soup_.points.size() >= std::size_t(1) << 30)
      throw Invalid_input(who_ + "the soup has too many points for TetGen (" + std::to_string(soup_.points.size()) +
                          ")");
  }

  // The bounding box of the soup, enlarged by the margin.
  void enlarge_box()
  {
    for(int a = 0; a < 3; ++a) {
      lo_[a] = std::numeric_limits<double>::infinity();
      hi_[a] = -lo_[a];
    }
    for(std::size_t i = 0; i < soup_.points.size(); ++i) {
      const Point& p = soup_.points[i];
      for(int a = 0; a < 3; ++a) {
        const double x = CGAL::to_double(p[a]);
        if(!std::isfinite(x))
          throw Invalid_input(who_ + "point " + std::to_string(i) + " of the soup is not finite");
        lo_[a] = std::min(lo_[a], x);
        hi_[a] = std::max(hi_[a], x);
      }
    }
    double longest = 0;
    for(int a = 0; a < 3; ++a)
      longest = std::max(longest, hi_[a] - lo_[a]);
    if(!(longest > 0))
      throw Invalid_input(who_ + "all points of the soup coincide");
    for(int a = 0; a < 3; ++a) {
      lo_[a] -= options_.margin * longest;
      hi_[a] += options_.margin * longest;
      stats_.box[std::size_t(a)] = lo_[a];
      stats_.box[std::size_t(a) + 3] = hi_[a];
    }
    box_longest_ = longest * (1 + 2 * options_.margin);
  }

  // Points with equal coordinates become one (TetGen would merge them
  // anyway, and the intersection search compares indices): the distinct
  // points in `points_`, and the index among them of every soup point.
  std::vector<std::uint32_t> weld_points()
  {
    const std::vector<Point>& sp = soup_.points;
    std::vector<std::uint32_t> order(sp.size());
    for(std::size_t i = 0; i < order.size(); ++i)
      order[i] = std::uint32_t(i);
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t i, std::uint32_t j) { return sp[i] < sp[j] || (sp[i] == sp[j] && i < j); });
    std::vector<std::uint32_t> first(sp.size());
    for(std::size_t k = 0; k < order.size(); ++k)
      first[order[k]] = (k > 0 && sp[order[k]] == sp[order[k - 1]]) ? first[order[k - 1]] : order[k];
    std::vector<std::uint32_t> id(sp.size(), std::numeric_limits<std::uint32_t>::max());
    for(std::size_t i = 0; i < sp.size(); ++i) {
      if(first[i] == i) {
        id[i] = std::uint32_t(points_.size());
        points_.push_back(sp[i]);
      }
    }
    std::vector<std::uint32_t> weld(sp.size());
    for(std::size_t i = 0; i < sp.size(); ++i)
      weld[i] = id[first[i]];
    stats_.input_points = points_.size();
    return weld;
  }

  // The non-degenerate triangles, welded: the facets and the distance
  // primitives, whose AABB tree gives the distances to the soup.
  void keep_triangles(const std::vector<std::uint32_t>& weld)
  {
    triangles_.reserve(soup_.triangles.size());
    primitives_.reserve(soup_.triangles.size());
    for(std::size_t t = 0; t < soup_.triangles.size(); ++t) {
      const auto& T = soup_.triangles[t];
      for(int q = 0; q < 3; ++q)
        if(std::size_t(T[std::size_t(q)]) >= soup_.points.size())
          throw Invalid_input(who_ + "triangle " + std::to_string(t) + " has vertex " +
                              std::to_string(T[std::size_t(q)]) + ", out of range: the soup has " +
                              std::to_string(soup_.points.size()) + " points");
      const Triangle_soup::Triangle W{{weld[T[0]], weld[T[1]], weld[T[2]]}};
      const Point &p = points_[W[0]], &q = points_[W[1]], &r = points_[W[2]];
      if(CGAL::collinear(p, q, r))
        continue;
      triangles_.push_back(W);
      primitives_.emplace_back(p, q, r);
    }
    if(triangles_.empty())
      throw Invalid_input(who_ + "every triangle of the soup is degenerate");
    stats_.input_triangles = triangles_.size();
    distance_.emplace(primitives_);
  }

  double distance(double x, double y, double z) const { return (*distance_)(Point(x, y, z)); }

  // TetGen's input points: the welded points, then the 8 box corners, with
  // their distances (0 on the triangles) in `known_`.
  void add_input_points()
  {
    input_.xyz.reserve(3 * (points_.size() + 8));
    for(const Point& p : points_)
      for(int a = 0; a < 3; ++a)
        input_.xyz.push_back(CGAL::to_double(p[a]));
    std::vector<char> on(points_.size(), 0);
    for(const auto& T : triangles_)
      on[T[0]] = on[T[1]] = on[T[2]] = 1;
    known_.resize(points_.size());
    for(std::size_t i = 0; i < points_.size(); ++i)
      known_[i] = on[i] ? 0.0 : (*distance_)(points_[i]);
    for(std::uint32_t c = 0; c < 8; ++c) {
      input_.corner[c] = std::uint32_t(input_.xyz.size() / 3);
      double q[3];
      for(int a = 0; a < 3; ++a)
        input_.xyz.push_back(q[a] = (c >> a & 1u) ? hi_[a] : lo_[a]);
      known_.push_back(distance(q[0], q[1], q[2]));
    }
  }

  // The sizes: TetGen's quality refinement with point sizes and a volume
  // bound, or (by default) the graded Steiner points; the switches for them.
  void set_sizes_or_steiner_points()
  {
    const double h = box_longest_ / options_.resolution;
    stats_.surface_size = h;
    const double far_edge = options_.uniform_size ? h : std::min(box_longest_, options_.far_size_factor * h);
    refine_ = options_.uniform_size || options_.tetgen_refinement;
    quality_ = "Q";
    if(refine_) {
      const double max_volume = far_edge * far_edge * far_edge / (6 * std::sqrt(2.0));
      quality_ = "q" + format_tetgen_number(options_.radius_edge_ratio) + "a" + format_tetgen_number(max_volume);
      if(!options_.uniform_size) {
        // Point sizes (-m): h on the surface, the far edge at the corners.
        quality_ += "m";
        input_.sizes.assign(points_.size() + 8, h);
        for(std::size_t c = 0; c < 8; ++c)
          input_.sizes[points_.size() + c] = far_edge;
      }
      quality_ += "Q";
    } else {
      graded_points(
        lo_, hi_, h, far_edge, [this](double x, double y, double z) { return distance(x, y, z); }, input_.xyz, known_);
      stats_.steiner_points = input_.xyz.size() / 3 - points_.size() - 8;
    }
    quality_ += "O" + std::to_string(options_.tetgen_optimization);
    if(input_.xyz.size() / 3 >= std::size_t(1) << 31)
      throw Invalid_input(who_ + "too many points for TetGen; lower the resolution");
  }

  // The constraints: the triangles, less those meeting another one.
  void choose_constraints()
  {
    if(!options_.drop_intersecting_triangles || options_.force_delaunay) {
      input_.triangles = triangles_;
      return;
    }
    std::vector<char> marked;
    stats_.intersecting_pairs = mark_intersecting_triangles<K>(points_, triangles_, marked);
    input_.triangles.reserve(triangles_.size());
    for(std::size_t t = 0; t < triangles_.size(); ++t)
      if(!marked[t])
        input_.triangles.push_back(triangles_[t]);
    stats_.dropped_triangles = triangles_.size() - input_.triangles.size();
  }

  // The inside test of the input points off the surface, run while the
  // first TetGen run computes (in its child process): they stay vertices,
  // so only the points TetGen adds are left for afterwards.
  void inside_of_input_points()
  {
    if(!input_inside_.empty())
      return;
    const Phase_clock asking;
    std::vector<Point> asked;
    input_inside_.assign(known_.size(), not_asked);
    for(std::size_t i = 0; i < known_.size(); ++i)
      if(known_[i] > 0)
        asked.emplace_back(input_.xyz[3 * i], input_.xyz[3 * i + 1], input_.xyz[3 * i + 2]);
    const std::vector<char> answers = ask_inside(inside_, asked, who_);
    for(std::size_t i = 0, j = 0; i < known_.size(); ++i)
      if(known_[i] > 0)
        input_inside_[i] = answers[j++] ? 1 : 0;
    stats_.seconds_inside += asking.seconds();
  }

  // One TetGen run into `mesh_`; an empty string on success, else why not.
  std::string run(const std::string& switches)
  {
    const Phase_clock running;
    const double inside_before = stats_.seconds_inside;
    mesh_.tetgen_seconds = 0;
    const std::string e =
      run_tetgen(input_, switches, mesh_, options_.tetgen_time_limit, [this]() { inside_of_input_points(); });
    ++stats_.tetgen_runs;
    const double all = running.seconds() - (stats_.seconds_inside - inside_before);
    stats_.seconds_tetgen += mesh_.tetgen_seconds;
    stats_.seconds_transfer += std::max(0.0, all - mesh_.tetgen_seconds);
    return e;
  }

  // Constrained, first without splitting the surface (-Y), where TetGen 1.5
  // fails less often, then with; the Delaunay fallback when both fail.
  void tetrahedralize()
  {
    std::string error = "forced by the options";
    if(!options_.force_delaunay) {
      stats_.constrained_triangles = input_.triangles.size();
      for(const std::string first : {"pY", "p"}) {
        stats_.switches = first + quality_;
        const std::string e = run(stats_.switches);
        if(e.empty()) {
          error.clear();
          break;
        }
        error = (error == "forced by the options" ? "" : error + "; ") + "-" + first + ": " + e;
      }
    }
    if(error.empty())
      return;
    stats_.path = Tetrahedralization_path::delaunay;
    stats_.fallback_reason = error;
    stats_.constrained_triangles = 0;
    stats_.switches = refine_ ? "r" + quality_ : "Q";
    const std::string second = run(stats_.switches);
    if(!second.empty())
      throw Invalid_input(who_ + "the constrained tetrahedralization failed (" + error +
                          ") and so did the Delaunay fallback (" + second + ")");
  }

  void take_vertices()
  {
    const std::size_t nv = mesh_.xyz.size() / 3;
    if(mesh_.tetrahedra.empty() || mesh_.tetrahedra.size() % 4 != 0 || mesh_.origin.size() != nv ||
       *std::max_element(mesh_.tetrahedra.begin(), mesh_.tetrahedra.end()) >= nv)
      throw Invalid_input(who_ + "TetGen returned an inconsistent mesh");
    vertices_.reserve(nv);
    for(std::size_t v = 0; v < nv; ++v)
      vertices_.emplace_back(mesh_.xyz[3 * v], mesh_.xyz[3 * v + 1], mesh_.xyz[3 * v + 2]);
    std::vector<double>().swap(mesh_.xyz);
  }

  // Values: distances (known for the input points), negated where the
  // inside test says inside (asked now only for the vertices off the
  // surface that TetGen added), minus the offset delta.
  void compute_values()
  {
    const std::size_t nv = vertices_.size();
    values_.resize(nv);
    std::vector<Point> added;            // off the surface, added by TetGen
    std::vector<std::uint32_t> added_at; // their positions in `off_`
    for(std::size_t v = 0; v < nv; ++v) {
      const std::size_t o = mesh_.origin[v];
      values_[v] = o < known_.size() ? known_[o] : (*distance_)(vertices_[v]);
      if(values_[v] > 0) {
        const bool verdict = o < input_inside_.size() && input_inside_[o] != not_asked;
        if(!verdict) {
          added.push_back(vertices_[v]);
          added_at.push_back(std::uint32_t(off_.size()));
        }
        in_.push_back(verdict ? input_inside_[o] : 0);
        off_.push_back(vertices_[v]);
        off_id_.push_back(std::uint32_t(v));
      }
    }
    stats_.seconds_distances = clock_.lap();
    if(!added.empty()) {
      const std::vector<char> answers = ask_inside(inside_, added, who_);
      for(std::size_t i = 0; i < added.size(); ++i)
        in_[added_at[i]] = answers[i] ? 1 : 0;
    }
    stats_.seconds_inside += clock_.lap();
    double edge_sum = 0;
    static const int edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    const std::vector<std::uint32_t>& tets = mesh_.tetrahedra;
    for(std::size_t t = 0; t < tets.size(); t += 4)
      for(const auto& e : edge)
        edge_sum += std::sqrt(CGAL::to_double(
          CGAL::squared_distance(vertices_[tets[t + std::size_t(e[0])]], vertices_[tets[t + std::size_t(e[1])]])));
    stats_.mean_edge_length = edge_sum / double(6 * (tets.size() / 4));
    stats_.delta = options_.delta >= 0 ? options_.delta : options_.delta_fraction * stats_.mean_edge_length;
    for(std::size_t i = 0; i < off_.size(); ++i)
      if(in_[i])
        values_[off_id_[i]] = -values_[off_id_[i]];
    for(double& x : values_)
      x -= stats_.delta;
    stats_.seconds_distances += clock_.lap();
  }

  // The soup's triangles in TetGen's vertex ids (sorted, unique), given the
  // vertex of every input point: false when some vertex of them has none.
  static bool to_tetgen_ids(const std::vector<Triangle_soup::Triangle>& from,
                            const std::vector<std::uint32_t>& vertex_of, std::vector<Vertex_triple>& to)
  {
    bool all = true;
    for(const auto& T : from) {
      const std::uint32_t a = vertex_of[T[0]], b = vertex_of[T[1]], c = vertex_of[T[2]];
      if(a == unset_vertex || b == unset_vertex || c == unset_vertex)
        all = false;
      else
        to.push_back(sorted_triple(a, b, c));
    }
    std::sort(to.begin(), to.end());
    to.erase(std::unique(to.begin(), to.end()), to.end());
    return all;
  }

  // The side of every tetrahedron from the regions the soup bounds, when
  // TetGen kept the constrained triangles unsplit (-Y): `surface` those
  // triangles, in TetGen's ids. Empty where the sides are not known.
  std::vector<signed char> region_sides(std::vector<Vertex_triple>& surface)
  {
    if(!options_.gap_sides_from_regions || stats_.path != Tetrahedralization_path::constrained ||
       stats_.switches.compare(0, 2, "pY") != 0)
      return {};
    std::vector<std::uint32_t> vertex_of(points_.size(), unset_vertex);
    for(std::size_t v = 0; v < mesh_.origin.size(); ++v)
      if(mesh_.origin[v] < points_.size())
        vertex_of[mesh_.origin[v]] = std::uint32_t(v);
    // The dropped triangles block the tetrahedra they meet.
    std::vector<Vertex_triple> dropped, rest;
    const bool surface_all = to_tetgen_ids(input_.triangles, vertex_of, surface);
    const bool dropped_all = to_tetgen_ids(triangles_, vertex_of, dropped);
    std::set_difference(dropped.begin(), dropped.end(), surface.begin(), surface.end(), std::back_inserter(rest));
    dropped.swap(rest);
    std::vector<Vertex_triple>().swap(rest);
    if(!surface_all || !dropped_all)
      return {};
    // Only vertices clearly off the surface vote (values are +-distance - delta).
    std::vector<signed char> vertex_side(vertices_.size(), side_unknown);
    for(std::size_t i = 0; i < off_.size(); ++i) {
      const double dist = in_[i] ? -values_[off_id_[i]] - stats_.delta : values_[off_id_[i]] + stats_.delta;
      if(dist > stats_.delta)
        vertex_side[off_id_[i]] = in_[i] ? side_inside : side_outside;
    }
    Region_summary regions;
    std::vector<signed char> tet_side =
      tetrahedron_sides(vertices_, mesh_.tetrahedra, surface, dropped, vertex_side, inside_, regions, who_);
    stats_.gap_regions = regions.regions;
    stats_.gap_unknown_regions = regions.unknown_regions;
    stats_.gap_blocked_tetrahedra = regions.blocked_tetrahedra;
    stats_.gap_inside_queries += regions.inside_queries;
    return tet_side;
  }

  // The gap refinement (see `Tetrahedralization_options::refine_gaps`).
  void refine()
  {
    const std::size_t before = vertices_.size();
    std::vector<Vertex_triple> surface;
    std::vector<signed char> tet_side = region_sides(surface);
    stats_.gap_sides_from_regions = !tet_side.empty();
    const Surface_distance<K>& soup_distance = *distance_;
    auto point_distance = [&soup_distance](const Point& p, double bound) { return soup_distance(p, bound); };
    // The balance of edge directions is taken over the tree's triangles: a
    // soup with a degenerate triangle (left out) may fail it, and then
    // every such sample is asked, as without the option.
    stats_.gap_sides_from_segments = options_.gap_sides_from_segments && is_oriented_closed_surface(triangles_);
    auto misses_soup = [&soup_distance](const Point& a, const Point& b) {
      return !soup_distance.tree().do_intersect(K::Segment_3(a, b));
    };
    refine_gaps(vertices_, values_, mesh_.tetrahedra, tet_side, surface, inside_, point_distance,
                stats_.gap_sides_from_segments, misses_soup, stats_.delta, 2 * stats_.delta, stats_.delta,
                options_.gap_rounds, stats_, who_);
    stats_.gap_vertices = vertices_.size() - before;
  }

  // The complex, checked to be a ball.
  Tetrahedral_shape make_shape()
  {
    Simplex_array tets{3, std::move(mesh_.tetrahedra)};
    Simplicial_complex<Point> complex(std::vector<Simplex_array>{std::move(tets)}, std::move(vertices_));
    const long long chi = complex.euler_characteristic();
    if(chi != 1)
      throw Invalid_input(who_ + "the tetrahedralization is not a ball (Euler characteristic " + std::to_string(chi) +
                          ", expected 1)");
    stats_.vertices = std::size_t(complex.number_of_vertices());
    stats_.tetrahedra = std::size_t(complex.number_of_cells(3));
    stats_.seconds_complex = clock_.lap();
    stats_.seconds = clock_.total_seconds();
    return Tetrahedral_shape(std::move(complex), std::move(values_), std::move(stats_));
  }

  static constexpr char not_asked = 2; // in input_inside_: an input point on the surface
  static constexpr std::uint32_t unset_vertex = std::numeric_limits<std::uint32_t>::max();

  const Triangle_soup& soup_;
  InsideTest& inside_;
  const Tetrahedralization_options& options_;
  const std::string who_ = "tetrahedralize_mesh: ";
  Phase_clock clock_; // the sub-phases of Tetrahedralization_statistics
  Tetrahedralization_statistics stats_;
  double lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0}; // the enlarged box
  double box_longest_ = 0;                        // its longest side
  std::vector<Point> points_;                     // the soup's distinct points
  std::vector<Triangle_soup::Triangle> triangles_; // its non-degenerate triangles, in `points_`
  std::vector<K::Triangle_3> primitives_;         // the same, for the distances
  std::optional<Surface_distance<K>> distance_;   // to the soup
  Tetgen_input input_;
  std::vector<double> known_;       // distance of every TetGen input point
  bool refine_ = false;             // TetGen's quality refinement instead of the Steiner points
  std::string quality_;             // the switches after the first (-p, -pY or -r)
  std::vector<char> input_inside_;  // per TetGen input point: 0, 1 or not_asked
  Tetgen_mesh mesh_;
  std::vector<Point> vertices_;     // of the tetrahedralization
  std::vector<double> values_;      // one per vertex
  std::vector<Point> off_;          // the vertices off the surface,
  std::vector<std::uint32_t> off_id_; // their ids
  std::vector<char> in_;            // and their inside verdicts
};

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Tetrahedralizes the enlarged bounding box of `soup` with the soup's
/// triangles as constrained facets (TetGen), less those that intersect
/// another triangle, falling back to an unconstrained Delaunay
/// tetrahedralization of the soup's points and the box when TetGen rejects
/// the facets (see the top of this header), and computes the value of every
/// vertex: its distance to the soup, negated where `inside` says inside,
/// minus `delta`; then, by default, refines the simplices with all vertices
/// inside that pass outside the solid (see
/// `Tetrahedralization_options::refine_gaps`).
///
/// \tparam InsideTest a callable taking `const std::vector<Triangle_soup::Point>&`
///         and returning `std::vector<char>` of the same size (non-zero: inside
///         the solid), e.g. generalized winding numbers, or
///         `CGAL::Side_of_triangle_mesh` on a closed mesh.
/// \returns the complex (a triangulated ball: Euler characteristic 1), the
///          values and statistics, including the path taken, what was left
///          out of the constraints and the time of every sub-phase.
/// \throws Invalid_input on an empty soup, an index out of range, a
///         non-finite point, a soup without a non-degenerate triangle, bad
///         options, an inside test returning the wrong number of answers, or
///         when both tetrahedralizations fail or the result is not a ball.
template <class InsideTest>
Tetrahedral_shape tetrahedralize_mesh(const Triangle_soup& soup, InsideTest inside,
                                      const Tetrahedralization_options& options = Tetrahedralization_options())
{
  return internal::Mesh_tetrahedralizer<InsideTest>(soup, inside, options)();
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_TETRAHEDRALIZE_MESH_H
