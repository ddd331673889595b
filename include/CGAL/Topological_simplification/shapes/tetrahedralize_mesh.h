// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 1 for meshes, the tetrahedral path: a triangle soup becomes a
// tetrahedralized box (a ball, as the algorithms require) with one value per
// vertex, negative inside the solid.
//
// Method. The soup's points are welded (equal coordinates become one point)
// and its triangles, minus the degenerate ones, are the constrained facets of
// a PLC inside its bounding box enlarged by a margin (8 corners, 6 square
// facets). Pairs of triangles that intersect other than in a shared edge or
// vertex are found first (bounding-box filter and exact predicates) and
// those triangles are left out of the constraints (they still count for the
// distances and the inside test), so that TetGen gets a PLC it accepts.
//
// Sizes. What matters for the topology of the shape complex (the cells whose
// vertices are all inside) is that cells outside the solid have a vertex
// outside, so vertices are needed off the surface near it; far from it
// tetrahedra can be large. By default the vertices off the surface are
// graded Steiner points given to TetGen with the PLC: the leaf centers of an
// octree over the box whose cells are split while closer to the surface
// than their diagonal, down to a size h = longest side / `resolution` (and
// at most `far_size_factor` h anywhere). TetGen then only builds the
// constrained Delaunay tetrahedralization (-p, without quality refinement,
// which costs several times more): first without splitting the surface
// (-Y), then with. Options select TetGen's quality refinement instead (-q
// radius-edge bound, -m point size h at the soup's points, -a bound from
// the far size), or a uniform volume bound from h.
//
// When TetGen still fails (in library mode it throws an int, and version 1.5
// then crashes freeing its memory twice, so on POSIX systems TetGen runs in a
// forked child process that sends the mesh back through a pipe), all points
// and the box are tetrahedralized without constraints (Delaunay), and the
// result says which path was taken and why. Values: the unsigned distance to
// the soup (AABB tree of its triangles; 0 at the soup's points), negated
// where the caller's inside test says inside (asked only for the vertices
// off the surface), minus a small offset so that vertices on the surface are
// inside.
//
// Cost: the self-intersection search, the octree (one distance query per
// cell, on two threads), TetGen's, one distance query per vertex TetGen adds, the inside test of the input
// points off the surface (while TetGen's child process computes) and of
// the points TetGen adds, then the gap refinement (on a closed soup one sort of the
// faces for the regions and distance queries at the samples of simplices
// outside; otherwise one inside query per sample not certified by a
// vertex's distance, one call per dimension and round, see
// internal/gap_refinement.h); the statistics time each of these sub-phases.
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
#include <CGAL/Topological_simplification/internal/side_by_side.h>
#include <CGAL/Topological_simplification/shapes/internal/gap_refinement.h>
#include <CGAL/Topological_simplification/shapes/internal/surface_distance.h>
#include <CGAL/Topological_simplification/shapes/io/Triangle_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <tetgen.h>

#if defined(__unix__) || defined(__APPLE__)
#include <cerrno>
#include <csignal>
#include <poll.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Options of `tetrahedralize_mesh()`.
struct Tetrahedralization_options
{
  /// Number of tetrahedron edge lengths along the longest side of the
  /// enlarged box near the surface (at least 1): h = longest side /
  /// `resolution` is the spacing of the vertices off the surface near it
  /// (graded Steiner points, see the top of this header), so that gaps and
  /// features of the solid wider than about h are resolved; the spacing
  /// doubles away from the surface up to `far_size_factor` times h. With
  /// `tetgen_refinement`, h is TetGen's point size (-m) at the soup's points
  /// instead, and with `uniform_size` every tetrahedron is bounded by the
  /// volume of a regular tetrahedron of edge h.
  double resolution = 64;
  /// Far from the surface, tetrahedron edges are about `far_size_factor`
  /// times h (see `resolution`; at least 1, and at most the longest side of
  /// the box).
  double far_size_factor = 8;
  /// Instead of the graded Steiner points, TetGen's quality refinement (-q
  /// radius-edge bound, -m point sizes, -a volume bound from
  /// `far_size_factor`): better-shaped tetrahedra, several times slower.
  bool tetgen_refinement = false;
  /// TetGen's quality refinement with every tetrahedron bounded by the
  /// volume of a regular tetrahedron of edge h (see `resolution`), the same
  /// near and far from the surface: many more tetrahedra, for comparisons.
  bool uniform_size = false;
  /// The box is the bounding box of the soup enlarged on every side by this
  /// fraction of its longest side (> 0).
  double margin = 0.1;
  /// TetGen's radius-edge ratio bound (-q) with `tetgen_refinement` or
  /// `uniform_size`; at least 1.1 (TetGen may not terminate below about 1.0).
  double radius_edge_ratio = 1.414;
  /// Seconds after which a TetGen run is stopped and counts as failed (then
  /// the next path is tried); TetGen can loop for ever on some inputs. Only
  /// where TetGen runs in a child process (POSIX); > 0.
  double tetgen_time_limit = 600;
  /// TetGen's mesh optimization level (-O, 0 to 10: flips and vertex
  /// smoothing that improve the dihedral angles); 2, TetGen's own default,
  /// by default. The shape's topology does not need it, and 0 saves 15 to
  /// 25 % of TetGen's time on the benchmark meshes, but the Marching
  /// Tetrahedra surface of the worse-shaped tetrahedra can then intersect
  /// itself (seen on a torus), so 0 suits an analysis only.
  int tetgen_optimization = 2;
  /// The offset subtracted from every value so that vertices on the surface
  /// are inside; negative (default) for `delta_fraction` times the mean edge
  /// length of the tetrahedralization.
  double delta = -1;
  /// See `delta` (> 0).
  double delta_fraction = 1e-2;
  /// Look for pairs of triangles that intersect other than in a shared edge
  /// or vertex and leave them out of the constraints (TetGen rejects a
  /// self-intersecting PLC). When false, a self-intersecting soup goes to
  /// the Delaunay fallback.
  bool drop_intersecting_triangles = true;
  /// Skip the constrained tetrahedralization and use the Delaunay fallback
  /// directly (for tests and comparisons).
  bool force_delaunay = false;
  /// Gap refinement (default on): after the values, every edge, then
  /// triangle, then tetrahedron whose vertices are all inside (negative) is
  /// tested at sample points strictly inside it (edges: at 1/2, 1/4 and 3/4;
  /// triangles and tetrahedra: the centroid), with one call of the inside test per dimension and
  /// round; samples within a vertex's distance to the soup of that vertex
  /// are inside without asking. Where a sample is outside, it becomes a new
  /// vertex (value: its distance to the soup, minus `delta`) and every
  /// tetrahedron containing the simplex is star-subdivided from it (an edge
  /// splits each of its tetrahedra into two, a triangle into three, a
  /// tetrahedron into four), so that gaps and slots narrower than the
  /// spacing are not closed by simplices spanning them. A sample the inside
  /// test puts outside but closer than 2 `delta` to the soup is ambiguous
  /// (on the surface) and does not cause a split; on a side known from the
  /// regions (see `gap_sides_from_regions`) a sample splits when it is
  /// farther than `delta`, so that only slots narrower than 2 `delta`, which
  /// the offset closes anyway, are closed; a split that would make a
  /// tetrahedron flat or inverted (exact orientation) is skipped. The dual
  /// case, simplices with all vertices outside that cross the solid, is not
  /// refined: on the constrained path the soup's triangles are faces of the
  /// complex and the tetrahedra inside the solid have all their vertices
  /// inside, so the solid is always covered.
  bool refine_gaps = true;
  /// With the gap refinement, take the side of a simplex from the regions
  /// of the constrained tetrahedralization (default) where the soup allows
  /// it: TetGen kept every constrained triangle as a face (-Y) and the soup
  /// is closed (every edge in an even number of triangles). Two tetrahedra
  /// sharing a face that is not a soup triangle are then on the same side,
  /// a region's side is read from the inside verdicts of its vertices off
  /// the surface (which must agree; otherwise the region stays unknown),
  /// and the tetrahedra meeting a triangle left out of the constraints stay
  /// unknown. Samples of simplices on a known side need no inside query.
  /// When false, or where a side is unknown, every sample is asked.
  bool gap_sides_from_regions = true;
  /// With the gap refinement, where a simplex's side is not known from the
  /// regions and the soup is a closed oriented surface (every edge used as
  /// often in one direction as in the other, as after
  /// `repair_triangle_soup()` on a closed soup, self-intersecting or not):
  /// a sample joined by a segment that meets no triangle of the soup to a
  /// vertex of the tetrahedron examined whose side is clear (inside and off
  /// the surface, or outside) is on that vertex's side without asking the
  /// inside test (an AABB tree query instead of, near the surface, a costly
  /// winding number). This assumes what every solid
  /// bounded by such a surface satisfies: the inside test is constant on
  /// each component of space minus the soup (generalized winding numbers
  /// and ray parity are). When false, those samples are asked.
  bool gap_sides_from_segments = true;
  /// Rounds of the gap refinement per dimension (at least 1): a round after
  /// the first only retries the simplices whose split was skipped, since
  /// every simplex a split creates has the new (outside) vertex.
  int gap_rounds = 3;
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Which tetrahedralization `tetrahedralize_mesh()` built.
enum class Tetrahedralization_path
{
  constrained, ///< TetGen with the soup's triangles (those kept) as constrained facets
  delaunay     ///< TetGen without constraints (the soup's points and the box)
};

/// \ingroup PkgTopologicalSimplificationShapes
/// What `tetrahedralize_mesh()` did, with the time of every sub-phase
/// (wall-clock seconds).
struct Tetrahedralization_statistics
{
  std::size_t vertices = 0;                ///< vertices of the complex
  std::size_t tetrahedra = 0;              ///< tetrahedra of the complex
  std::size_t input_points = 0;            ///< distinct points of the soup (after welding equal coordinates)
  std::size_t input_triangles = 0;         ///< non-degenerate soup triangles (facets and distance primitives)
  std::size_t intersecting_pairs = 0;      ///< pairs of those triangles meeting other than in a shared edge or vertex (duplicates included)
  std::size_t dropped_triangles = 0;       ///< triangles left out of the constraints because of those pairs
  std::size_t constrained_triangles = 0;   ///< triangles given to TetGen as facets (0 on the Delaunay path)
  std::size_t steiner_points = 0;          ///< graded Steiner points given to TetGen (0 with TetGen's refinement)
  std::size_t tetgen_runs = 0;             ///< TetGen runs, failed ones included
  double seconds = 0;                      ///< wall-clock time, all included
  double seconds_prepare = 0;              ///< checks, welding, the box, degenerate triangles, the AABB tree
  double seconds_steiner = 0;              ///< the graded Steiner points (octree and their distances)
  double seconds_self_intersections = 0;   ///< the search for intersecting triangle pairs
  double seconds_tetgen = 0;               ///< inside TetGen (all runs, measured in the child process)
  double seconds_transfer = 0;             ///< fork, sending the mesh back and waiting (all runs), less the inside test run meanwhile
  double seconds_distances = 0;            ///< distance queries for the vertices TetGen added, and the values
  double seconds_inside = 0;               ///< the caller's inside test (on the vertices off the surface; for the input points while TetGen runs in its child process)
  double seconds_gaps = 0;                 ///< the gap refinement (see `Tetrahedralization_options::refine_gaps`)
  double seconds_complex = 0;              ///< building the Simplicial_complex and its Euler check
  /// Gap refinement: `gap_splits[d - 1][r]` simplices of dimension d (1, 2, 3) split in round r.
  std::array<std::vector<std::size_t>, 3> gap_splits;
  /// Gap refinement: simplices of dimension d with all vertices inside examined, over all rounds (index d - 1).
  std::array<std::size_t, 3> gap_candidates{{0, 0, 0}};
  /// Gap refinement: simplices of dimension d with an outside sample left unsplit at the end (index d - 1).
  std::array<std::size_t, 3> gap_skipped{{0, 0, 0}};
  std::size_t gap_inside_queries = 0;      ///< gap refinement: sample points given to the inside test
  /// Gap refinement: whether samples could be settled by segments (see
  /// `Tetrahedralization_options::gap_sides_from_segments`: asked for, and the soup is closed and oriented).
  bool gap_sides_from_segments = false;
  std::size_t gap_inside_by_segments = 0;  ///< gap refinement: samples whose side a segment to a vertex gave, not asked
  std::size_t gap_vertices = 0;            ///< gap refinement: vertices added (one per split)
  /// Gap refinement: whether the sides of the tetrahedra came from the regions of the constrained
  /// tetrahedralization (closed soup, all its triangles faces), so that samples needed no inside query.
  bool gap_sides_from_regions = false;
  std::size_t gap_regions = 0;             ///< gap refinement: regions of the tetrahedralization bounded by the soup
  std::size_t gap_unknown_regions = 0;     ///< gap refinement: regions whose side stayed unknown (their samples are asked)
  std::size_t gap_blocked_tetrahedra = 0;  ///< gap refinement: tetrahedra meeting a triangle left out of the constraints (their samples are asked)
  Tetrahedralization_path path = Tetrahedralization_path::constrained; ///< the path taken
  std::string fallback_reason;             ///< why the Delaunay path was taken (empty otherwise)
  std::string switches;                    ///< the TetGen switches of the run kept (`r...`: the Delaunay path refines a plain `Q` run with them)
  double delta = 0;                        ///< the offset subtracted from the values
  double mean_edge_length = 0;             ///< of the tetrahedralization
  double surface_size = 0;                 ///< h, the spacing near the surface (see `Tetrahedralization_options::resolution`)
  std::array<double, 6> box{{0, 0, 0, 0, 0, 0}}; ///< the enlarged box: xmin, ymin, zmin, xmax, ymax, zmax
};

/// \ingroup PkgTopologicalSimplificationShapes
/// A tetrahedralized box with a value per vertex: the input of
/// `simplify_tetrahedral_shape()`.
struct Tetrahedral_shape
{
  /// The point type: EPICK points.
  using Point = Triangle_soup::Point;
  /// The complex type.
  using Complex = Simplicial_complex<Point>;

  /// Assembles a shape.
  Tetrahedral_shape(Complex c, std::vector<double> v, Tetrahedralization_statistics s)
    : complex(std::move(c)), values(std::move(v)), statistics(std::move(s))
  {}

  Complex complex;                          ///< the 3D complex (all faces), a triangulated ball
  std::vector<double> values;               ///< one per vertex, negative inside
  Tetrahedralization_statistics statistics; ///< what was done
};

namespace internal {

// The origin of a point that TetGen added (not an input point).
constexpr std::uint32_t added_point = std::numeric_limits<std::uint32_t>::max();

// Raw output of one TetGen run.
struct Tetgen_mesh
{
  std::vector<double> xyz;               // 3 per point
  std::vector<std::uint32_t> tetrahedra; // 4 per tetrahedron
  std::vector<std::uint32_t> origin;     // per point: its index among the input points, or added_point
  double tetgen_seconds = 0;             // inside tetrahedralize()
};

// One TetGen input: points (3 coordinates each, the 8 box corners last),
// a size per point (-m) or none, the constrained triangles.
struct Tetgen_input
{
  std::vector<double> xyz;
  std::vector<double> sizes; // empty, or one per point
  std::vector<Triangle_soup::Triangle> triangles;
  std::array<std::uint32_t, 8> corner{{0, 0, 0, 0, 0, 0, 0, 0}};
};

inline void set_point_sizes(tetgenio& io, const std::vector<double>& sizes, double other)
{
  if(sizes.empty() || io.numberofpoints <= 0)
    return;
  delete[] io.pointmtrlist;
  io.numberofpointmtrs = 1;
  io.pointmtrlist = new REAL[std::size_t(io.numberofpoints)];
  for(std::size_t i = 0; i < std::size_t(io.numberofpoints); ++i)
    io.pointmtrlist[i] = i < sizes.size() ? sizes[i] : other;
}

// Runs TetGen in this process; returns an empty string on success, else why
// it failed.
inline std::string run_tetgen_here(const Tetgen_input& input, const std::string& switches, Tetgen_mesh& result)
{
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = int(input.xyz.size() / 3);
  in.pointlist = new REAL[input.xyz.size()];
  std::copy(input.xyz.begin(), input.xyz.end(), in.pointlist);
  const double far = input.sizes.empty() ? 0 : *std::max_element(input.sizes.begin(), input.sizes.end());
  set_point_sizes(in, input.sizes, far);
  const bool plc = switches.find('p') != std::string::npos;
  if(plc) {
    // The six sides of the box (corner bit a set: maximum along axis a) and the triangles.
    static const int side[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    in.numberoffacets = int(6 + input.triangles.size());
    in.facetlist = new tetgenio::facet[std::size_t(in.numberoffacets)];
    in.facetmarkerlist = new int[std::size_t(in.numberoffacets)];
    for(int f = 0; f < in.numberoffacets; ++f) {
      tetgenio::facet& F = in.facetlist[f];
      tetgenio::init(&F);
      F.numberofpolygons = 1;
      F.polygonlist = new tetgenio::polygon[1];
      tetgenio::polygon& P = F.polygonlist[0];
      tetgenio::init(&P);
      const bool box = f < 6;
      P.numberofvertices = box ? 4 : 3;
      P.vertexlist = new int[std::size_t(P.numberofvertices)];
      for(int q = 0; q < P.numberofvertices; ++q)
        P.vertexlist[q] = box ? int(input.corner[std::size_t(side[f][q])])
                              : int(input.triangles[std::size_t(f - 6)][std::size_t(q)]);
      in.facetmarkerlist[f] = box ? 1 : 2;
    }
  }
  // -J: no jettison. TetGen would otherwise drop the points it finds
  // duplicate or unused and renumber the others, and the input points must
  // keep their indices (their distances and inside verdicts are known).
  std::vector<char> sw(switches.begin(), switches.end());
  sw.push_back('J');
  sw.push_back('\0');
  tetgenio delaunay;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    if(plc) {
      tetrahedralize(sw.data(), &in, &out);
    } else { // Delaunay, then its quality refinement (-r) if asked
      char plain[] = "QJ";
      if(switches.find('r') == std::string::npos) {
        tetrahedralize(plain, &in, &out);
      } else {
        tetrahedralize(plain, &in, &delaunay);
        set_point_sizes(delaunay, input.sizes, far);
        tetrahedralize(sw.data(), &delaunay, &out);
      }
    }
  } catch(int code) {
    return "TetGen failed with code " + std::to_string(code) +
           (code == 3 ? " (self-intersecting or overlapping facets)" : code == 1 ? " (out of memory)" : "");
  } catch(const std::exception& e) {
    return std::string("TetGen failed: ") + e.what();
  }
  result.tetgen_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if(out.numberoftetrahedra <= 0 || out.numberofcorners < 4)
    return "TetGen produced no tetrahedra";
  // Only the points of some tetrahedron are kept (TetGen lists unused and
  // duplicate input points too), renumbered in their order.
  const std::uint32_t unused = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> id(std::size_t(out.numberofpoints), unused);
  result.xyz.clear();
  result.origin.clear();
  result.xyz.reserve(3 * std::size_t(out.numberofpoints));
  result.tetrahedra.resize(4 * std::size_t(out.numberoftetrahedra));
  const int nc = out.numberofcorners;
  for(int t = 0; t < out.numberoftetrahedra; ++t)
    for(int q = 0; q < 4; ++q) {
      const int v = out.tetrahedronlist[std::size_t(t) * std::size_t(nc) + std::size_t(q)] - out.firstnumber;
      if(v < 0 || v >= out.numberofpoints)
        return "TetGen returned a tetrahedron with an invalid vertex";
      if(id[std::size_t(v)] == unused) {
        id[std::size_t(v)] = std::uint32_t(result.xyz.size() / 3);
        // An input point keeps its index (-J) and its coordinates; anything
        // else counts as a point TetGen added.
        const bool input_point = v < in.numberofpoints && std::equal(out.pointlist + 3 * std::size_t(v),
                                                                     out.pointlist + 3 * std::size_t(v) + 3,
                                                                     in.pointlist + 3 * std::size_t(v));
        result.origin.push_back(input_point ? std::uint32_t(v) : added_point);
        result.xyz.insert(result.xyz.end(), out.pointlist + 3 * std::size_t(v), out.pointlist + 3 * std::size_t(v) + 3);
      }
      result.tetrahedra[4 * std::size_t(t) + std::size_t(q)] = id[std::size_t(v)];
    }
  return std::string();
}

#if defined(__unix__) || defined(__APPLE__)
// Writes or reads all of a buffer through a pipe.
inline bool write_all(int fd, const void* data, std::size_t n)
{
  const char* p = static_cast<const char*>(data);
  while(n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if(w < 0 && errno == EINTR)
      continue;
    if(w <= 0)
      return false;
    p += w;
    n -= std::size_t(w);
  }
  return true;
}

// Reads n bytes unless the deadline passes first (then sets timed_out).
inline bool read_all(int fd, void* data, std::size_t n, std::chrono::steady_clock::time_point deadline,
                     bool& timed_out)
{
  char* p = static_cast<char*>(data);
  while(n > 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if(left.count() <= 0) {
      timed_out = true;
      return false;
    }
    pollfd pfd{fd, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, int(std::min<long long>(left.count(), 1000)));
    if(ready < 0 && errno == EINTR)
      continue;
    if(ready < 0)
      return false;
    if(ready == 0)
      continue; // re-check the deadline
    const ssize_t r = ::read(fd, p, n);
    if(r < 0 && errno == EINTR)
      continue;
    if(r <= 0)
      return false;
    p += r;
    n -= std::size_t(r);
  }
  return true;
}
#endif

// Runs TetGen in a child process where fork() is available: TetGen 1.5
// frees its memory twice when it gives up in library mode (terminatetetgen
// frees it, then the destructor does), which crashes the process, so a
// failure must not happen in ours. The child sends the mesh through a pipe.
// TetGen can also loop for ever on some inputs (seen with its quality
// refinement): the child is killed after `time_limit` seconds, not counting
// `while_waiting()`, which this process runs (on this thread, after the
// fork) while the child computes; where there is no child it runs first.
template <class WhileWaiting>
std::string run_tetgen(const Tetgen_input& input, const std::string& switches, Tetgen_mesh& result,
                       double time_limit, WhileWaiting&& while_waiting)
{
#if defined(__unix__) || defined(__APPLE__)
  int fd[2];
  if(::pipe(fd) != 0) {
    while_waiting();
    return run_tetgen_here(input, switches, result);
  }
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if(pid < 0) {
    ::close(fd[0]);
    ::close(fd[1]);
    while_waiting();
    return run_tetgen_here(input, switches, result);
  }
  if(pid == 0) { // the child: default signal handling, run, send, exit
    ::close(fd[0]);
    for(int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL})
      std::signal(sig, SIG_DFL);
    std::string error;
    try {
      error = run_tetgen_here(input, switches, result);
    } catch(...) {
      error = "TetGen failed (exception)";
    }
    if(!error.empty()) {
      result.xyz.clear();
      result.tetrahedra.clear();
      result.origin.clear();
    }
    const std::uint64_t head[3] = {std::uint64_t(error.size()), std::uint64_t(result.xyz.size()),
                                   std::uint64_t(result.tetrahedra.size())};
    bool ok = write_all(fd[1], head, sizeof(head)) && write_all(fd[1], &result.tetgen_seconds, sizeof(double)) &&
              write_all(fd[1], error.data(), error.size());
    if(ok && error.empty())
      ok = write_all(fd[1], result.xyz.data(), result.xyz.size() * sizeof(double)) &&
           write_all(fd[1], result.tetrahedra.data(), result.tetrahedra.size() * sizeof(std::uint32_t)) &&
           write_all(fd[1], result.origin.data(), result.origin.size() * sizeof(std::uint32_t));
    ::close(fd[1]);
    ::_exit(ok ? 0 : 1);
  }
  ::close(fd[1]);
  const auto started = std::chrono::steady_clock::now();
  try {
    while_waiting();
  } catch(...) {
    ::close(fd[0]);
    ::kill(pid, SIGKILL);
    int status = 0;
    while(::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    throw;
  }
  const auto waited = std::chrono::steady_clock::now() - started;
  const auto deadline = started + waited +
                        std::chrono::milliseconds(static_cast<long long>(std::min(time_limit, 1e9) * 1000));
  bool timed_out = false;
  std::uint64_t head[3] = {0, 0, 0};
  std::string error;
  bool ok = read_all(fd[0], head, sizeof(head), deadline, timed_out) &&
            read_all(fd[0], &result.tetgen_seconds, sizeof(double), deadline, timed_out) &&
            head[0] < (std::uint64_t(1) << 20) && head[1] < (std::uint64_t(1) << 36) &&
            head[2] < (std::uint64_t(1) << 36);
  if(ok) {
    error.resize(std::size_t(head[0]));
    ok = read_all(fd[0], &error[0], error.size(), deadline, timed_out);
  }
  if(ok && error.empty()) {
    result.xyz.resize(std::size_t(head[1]));
    result.tetrahedra.resize(std::size_t(head[2]));
    result.origin.resize(std::size_t(head[1] / 3));
    ok = head[1] % 3 == 0 &&
         read_all(fd[0], result.xyz.data(), result.xyz.size() * sizeof(double), deadline, timed_out) &&
         read_all(fd[0], result.tetrahedra.data(), result.tetrahedra.size() * sizeof(std::uint32_t), deadline,
                  timed_out) &&
         read_all(fd[0], result.origin.data(), result.origin.size() * sizeof(std::uint32_t), deadline, timed_out);
  }
  ::close(fd[0]);
  if(timed_out)
    ::kill(pid, SIGKILL);
  int status = 0;
  while(::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if(timed_out)
    {
    char limit[32];
    std::snprintf(limit, sizeof(limit), "%g", time_limit);
    return std::string("TetGen did not finish within ") + limit + " s (stopped)";
  }
  if(WIFSIGNALED(status))
    return "TetGen gave up and crashed (signal " + std::to_string(WTERMSIG(status)) +
           "; it rejects self-intersecting or degenerate facets)";
  if(!ok)
    return "TetGen's process ended without a mesh";
  return error;
#else
  (void)time_limit;
  while_waiting();
  return run_tetgen_here(input, switches, result);
#endif
}

// Marks the triangles that meet another one other than in a shared edge or
// vertex (of the welded indices), and counts such pairs: bounding boxes
// first, then exact predicates. A triangle repeated (same three vertices)
// counts as a pair, of which only the later one is marked.
template <class K>
std::size_t mark_intersecting_triangles(const std::vector<typename K::Point_3>& points,
                                        const std::vector<Triangle_soup::Triangle>& triangles,
                                        std::vector<char>& marked)
{
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
  using Point = typename K::Point_3;
  using Segment = typename K::Segment_3;
  using Triangle = typename K::Triangle_3;
  marked.assign(triangles.size(), 0);
  std::vector<Box> boxes;
  boxes.reserve(triangles.size());
  for(std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& T = triangles[t];
    boxes.emplace_back(points[T[0]].bbox() + points[T[1]].bbox() + points[T[2]].bbox(), t);
  }
  std::size_t pairs = 0;
  auto test = [&](const Box& A, const Box& B) {
    std::size_t a = A.info(), b = B.info();
    if(a > b)
      std::swap(a, b);
    const auto &S = triangles[a], &T = triangles[b];
    int shared = 0, sa[3] = {-1, -1, -1}; // sa[i]: the position in T of S[i], or -1
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        if(S[std::size_t(i)] == T[std::size_t(j)]) {
          sa[i] = j;
          ++shared;
        }
    bool meet = false;
    const Point &p0 = points[S[0]], &p1 = points[S[1]], &p2 = points[S[2]];
    const Point &q0 = points[T[0]], &q1 = points[T[1]], &q2 = points[T[2]];
    if(shared == 3) {
      ++pairs;
      marked[b] = 1; // a repeated triangle: one copy stays a constraint
      return;
    } else if(shared == 0) {
      meet = CGAL::do_intersect(Triangle(p0, p1, p2), Triangle(q0, q1, q2));
    } else if(shared == 1) {
      // The edge of each opposite to the shared vertex against the other.
      int i = 0;
      while(sa[i] < 0)
        ++i;
      const int j = sa[i];
      const Point& s1 = points[S[std::size_t((i + 1) % 3)]];
      const Point& s2 = points[S[std::size_t((i + 2) % 3)]];
      const Point& t1 = points[T[std::size_t((j + 1) % 3)]];
      const Point& t2 = points[T[std::size_t((j + 2) % 3)]];
      meet = CGAL::do_intersect(Segment(s1, s2), Triangle(q0, q1, q2)) ||
             CGAL::do_intersect(Segment(t1, t2), Triangle(p0, p1, p2));
    } else { // a shared edge: they overlap when coplanar on the same side of it
      int i = 0;
      while(sa[i] >= 0)
        ++i; // the vertex of S off the edge
      const Point& u = points[S[std::size_t((i + 1) % 3)]];
      const Point& v = points[S[std::size_t((i + 2) % 3)]];
      const Point& r = points[S[std::size_t(i)]];
      int j = 0;
      while(j == sa[(i + 1) % 3] || j == sa[(i + 2) % 3])
        ++j; // the vertex of T off the edge
      const Point& w = points[T[std::size_t(j)]];
      meet = CGAL::coplanar(u, v, r, w) && CGAL::coplanar_orientation(u, v, r, w) == CGAL::POSITIVE;
    }
    if(meet) {
      ++pairs;
      marked[a] = marked[b] = 1;
    }
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), test);
  return pairs;
}

// Graded Steiner points: an octree over the box, whose cells are split while
// their center is closer to the surface than their diagonal and they are
// larger than h (and always while larger than `far_edge`); the centers of
// the leaves (slightly perturbed, inside the box, at least 0.3 h from the
// surface) are the points, with their distance to the surface.
//
// The octree is built level by level so that the distance queries of a
// level (and those of the points) run on two threads when there are many;
// the leaves are then visited in a fixed depth-first order (last root and
// last child first), which fixes the order of the points and of the
// perturbations whatever the threads. `distance` is called concurrently.
template <class Distance>
void graded_points(const double lo[3], const double hi[3], double h, double far_edge, const Distance& distance,
                   std::vector<double>& xyz, std::vector<double>& dist)
{
  struct Cell
  {
    double c[3];
    double s;
    double d;                  // distance of the center to the surface
    std::uint32_t children;    // index of the first of 8 children, 0 for a leaf
  };
  std::vector<Cell> cells;
  std::size_t n[3];
  for(int a = 0; a < 3; ++a)
    n[a] = std::max<std::size_t>(1, std::size_t(std::ceil((hi[a] - lo[a]) / far_edge - 1e-9)));
  for(std::size_t i = 0; i < n[0]; ++i)
    for(std::size_t j = 0; j < n[1]; ++j)
      for(std::size_t k = 0; k < n[2]; ++k)
        cells.push_back(Cell{{lo[0] + (double(i) + 0.5) * far_edge, lo[1] + (double(j) + 0.5) * far_edge,
                              lo[2] + (double(k) + 0.5) * far_edge},
                             far_edge, 0, 0});
  const std::size_t roots = cells.size();
  const double root3 = std::sqrt(3.0);
  auto split = [&](const Cell& cell) { return cell.s > 1.5 * h && cell.d < root3 * cell.s; };
  for(std::size_t begin = 0, end = cells.size(); begin < end; begin = end, end = cells.size()) {
    for_two_halves(use_second_thread(end - begin, 0, 4096), end - begin, [&](std::size_t b, std::size_t e) {
      for(std::size_t i = begin + b; i < begin + e; ++i)
        cells[i].d = distance(cells[i].c[0], cells[i].c[1], cells[i].c[2]);
    });
    for(std::size_t i = begin; i < end; ++i) {
      if(!split(cells[i]))
        continue;
      if(cells.size() + 8 >= std::size_t(std::numeric_limits<std::uint32_t>::max()))
        throw Invalid_input("tetrahedralize_mesh: too many octree cells for the Steiner points; lower the resolution");
      cells[i].children = std::uint32_t(cells.size());
      const Cell parent = cells[i];
      const double q = parent.s / 4;
      for(int o = 0; o < 8; ++o)
        cells.push_back(Cell{{parent.c[0] + ((o & 1) ? q : -q), parent.c[1] + ((o & 2) ? q : -q),
                              parent.c[2] + ((o & 4) ? q : -q)},
                             parent.s / 2, 0, 0});
    }
  }
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  auto jitter = [&state]() { // in [-0.5, 0.5), deterministic
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) / double(std::uint64_t(1) << 53) - 0.5;
  };
  const std::size_t first = xyz.size() / 3;
  std::vector<std::uint32_t> stack;
  for(std::size_t r = 0; r < roots; ++r)
    stack.push_back(std::uint32_t(r));
  while(!stack.empty()) {
    const Cell& cell = cells[stack.back()];
    stack.pop_back();
    if(cell.children != 0) {
      for(std::uint32_t o = 0; o < 8; ++o)
        stack.push_back(cell.children + o);
      continue;
    }
    if(cell.d < 0.3 * h)
      continue;
    double p[3];
    bool in = true;
    for(int a = 0; a < 3; ++a) {
      p[a] = cell.c[a] + 0.1 * cell.s * jitter();
      in = in && p[a] > lo[a] + 0.05 * h && p[a] < hi[a] - 0.05 * h;
    }
    if(in)
      xyz.insert(xyz.end(), p, p + 3);
  }
  const std::size_t added = xyz.size() / 3 - first;
  dist.resize(dist.size() + added);
  double* out = dist.data() + dist.size() - added;
  const double* at = xyz.data() + 3 * first;
  for_two_halves(use_second_thread(added, 0, 4096), added, [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i)
      out[i] = distance(at[3 * i], at[3 * i + 1], at[3 * i + 2]);
  });
}

inline std::string format_number(double x)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.10g", x);
  return buffer;
}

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
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = Triangle_soup::Point;
  using Clock = std::chrono::steady_clock;
  const auto t_start = Clock::now();
  auto t_phase = t_start;
  auto lap = [&t_phase]() {
    const auto now = Clock::now();
    const double s = std::chrono::duration<double>(now - t_phase).count();
    t_phase = now;
    return s;
  };
  const std::string who = "tetrahedralize_mesh: ";
  if(!(options.resolution >= 1) || !std::isfinite(options.resolution))
    throw Invalid_input(who + "resolution must be a finite number >= 1");
  if(!(options.far_size_factor >= 1) || !std::isfinite(options.far_size_factor))
    throw Invalid_input(who + "far_size_factor must be a finite number >= 1");
  if(!(options.margin > 0) || !std::isfinite(options.margin))
    throw Invalid_input(who + "margin must be a finite number > 0");
  if(!(options.radius_edge_ratio >= 1.1) || !std::isfinite(options.radius_edge_ratio))
    throw Invalid_input(who + "radius_edge_ratio must be a finite number >= 1.1");
  if(!(options.tetgen_time_limit > 0))
    throw Invalid_input(who + "tetgen_time_limit must be > 0 (seconds)");
  if(options.tetgen_optimization < 0 || options.tetgen_optimization > 10)
    throw Invalid_input(who + "tetgen_optimization must be a level from 0 to 10, not " +
                        std::to_string(options.tetgen_optimization));
  if(!(options.delta_fraction > 0) || !std::isfinite(options.delta_fraction))
    throw Invalid_input(who + "delta_fraction must be a finite number > 0");
  if(!std::isfinite(options.delta))
    throw Invalid_input(who + "delta must be finite");
  if(options.gap_rounds < 1)
    throw Invalid_input(who + "gap_rounds must be at least 1");
  if(soup.points.empty() || soup.triangles.empty())
    throw Invalid_input(who + "the triangle soup is empty");
  if(soup.points.size() >= std::size_t(1) << 30)
    throw Invalid_input(who + "the soup has too many points for TetGen (" + std::to_string(soup.points.size()) + ")");

  // Bounding box and the enlarged box.
  double lo[3], hi[3];
  for(int a = 0; a < 3; ++a) {
    lo[a] = std::numeric_limits<double>::infinity();
    hi[a] = -lo[a];
  }
  for(std::size_t i = 0; i < soup.points.size(); ++i) {
    const Point& p = soup.points[i];
    for(int a = 0; a < 3; ++a) {
      const double x = CGAL::to_double(p[a]);
      if(!std::isfinite(x))
        throw Invalid_input(who + "point " + std::to_string(i) + " of the soup is not finite");
      lo[a] = std::min(lo[a], x);
      hi[a] = std::max(hi[a], x);
    }
  }
  double longest = 0;
  for(int a = 0; a < 3; ++a)
    longest = std::max(longest, hi[a] - lo[a]);
  if(!(longest > 0))
    throw Invalid_input(who + "all points of the soup coincide");
  Tetrahedralization_statistics stats;
  for(int a = 0; a < 3; ++a) {
    lo[a] -= options.margin * longest;
    hi[a] += options.margin * longest;
    stats.box[std::size_t(a)] = lo[a];
    stats.box[std::size_t(a) + 3] = hi[a];
  }
  const double box_longest = longest * (1 + 2 * options.margin);

  // Welding: points with equal coordinates become one (TetGen would merge
  // them anyway, and the intersection search compares indices).
  std::vector<std::uint32_t> weld(soup.points.size());
  std::vector<Point> points;
  {
    std::vector<std::uint32_t> order(soup.points.size());
    for(std::size_t i = 0; i < order.size(); ++i)
      order[i] = std::uint32_t(i);
    std::sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) {
      return soup.points[i] < soup.points[j] || (soup.points[i] == soup.points[j] && i < j);
    });
    std::vector<std::uint32_t> first(soup.points.size());
    for(std::size_t k = 0; k < order.size(); ++k)
      first[order[k]] = (k > 0 && soup.points[order[k]] == soup.points[order[k - 1]]) ? first[order[k - 1]] : order[k];
    std::vector<std::uint32_t> id(soup.points.size(), std::numeric_limits<std::uint32_t>::max());
    for(std::size_t i = 0; i < soup.points.size(); ++i) {
      if(first[i] == i) {
        id[i] = std::uint32_t(points.size());
        points.push_back(soup.points[i]);
      }
    }
    for(std::size_t i = 0; i < soup.points.size(); ++i)
      weld[i] = id[first[i]];
  }
  stats.input_points = points.size();

  // Non-degenerate triangles (the facets and the distance primitives).
  std::vector<Triangle_soup::Triangle> triangles;
  std::vector<K::Triangle_3> primitives;
  triangles.reserve(soup.triangles.size());
  primitives.reserve(soup.triangles.size());
  for(std::size_t t = 0; t < soup.triangles.size(); ++t) {
    const auto& T = soup.triangles[t];
    for(int q = 0; q < 3; ++q)
      if(std::size_t(T[std::size_t(q)]) >= soup.points.size())
        throw Invalid_input(who + "triangle " + std::to_string(t) + " has vertex " + std::to_string(T[std::size_t(q)]) +
                            ", out of range: the soup has " + std::to_string(soup.points.size()) + " points");
    const Triangle_soup::Triangle W{{weld[T[0]], weld[T[1]], weld[T[2]]}};
    const Point &p = points[W[0]], &q = points[W[1]], &r = points[W[2]];
    if(CGAL::collinear(p, q, r))
      continue;
    triangles.push_back(W);
    primitives.emplace_back(p, q, r);
  }
  if(triangles.empty())
    throw Invalid_input(who + "every triangle of the soup is degenerate");
  stats.input_triangles = triangles.size();

  // The distances to the soup: an AABB tree of its triangles.
  const internal::Surface_distance<K> soup_distance(primitives);
  auto distance = [&soup_distance](double x, double y, double z) { return soup_distance(Point(x, y, z)); };
  stats.seconds_prepare = lap();

  // TetGen input: the welded points, the 8 box corners, then the graded
  // Steiner points; their distances (0 on the triangles).
  internal::Tetgen_input input;
  std::vector<double> known; // distance of every TetGen input point
  input.xyz.reserve(3 * (points.size() + 8));
  for(const Point& p : points)
    for(int a = 0; a < 3; ++a)
      input.xyz.push_back(CGAL::to_double(p[a]));
  {
    std::vector<char> on(points.size(), 0);
    for(const auto& T : triangles)
      on[T[0]] = on[T[1]] = on[T[2]] = 1;
    known.resize(points.size());
    for(std::size_t i = 0; i < points.size(); ++i)
      known[i] = on[i] ? 0.0 : soup_distance(points[i]);
  }
  for(std::uint32_t c = 0; c < 8; ++c) {
    input.corner[c] = std::uint32_t(input.xyz.size() / 3);
    double q[3];
    for(int a = 0; a < 3; ++a)
      input.xyz.push_back(q[a] = (c >> a & 1u) ? hi[a] : lo[a]);
    known.push_back(distance(q[0], q[1], q[2]));
  }
  const double h = box_longest / options.resolution;
  stats.surface_size = h;
  const double far_edge = options.uniform_size ? h : std::min(box_longest, options.far_size_factor * h);
  const bool refine = options.uniform_size || options.tetgen_refinement;
  std::string quality = "Q";
  if(refine) {
    const double max_volume = far_edge * far_edge * far_edge / (6 * std::sqrt(2.0));
    quality = "q" + internal::format_number(options.radius_edge_ratio) + "a" + internal::format_number(max_volume);
    if(!options.uniform_size) {
      // Point sizes (-m): h on the surface, the far edge at the corners.
      quality += "m";
      input.sizes.assign(points.size() + 8, h);
      for(std::size_t c = 0; c < 8; ++c)
        input.sizes[points.size() + c] = far_edge;
    }
    quality += "Q";
  } else {
    internal::graded_points(lo, hi, h, far_edge, distance, input.xyz, known);
    stats.steiner_points = input.xyz.size() / 3 - points.size() - 8;
  }
  quality += "O" + std::to_string(options.tetgen_optimization);
  if(input.xyz.size() / 3 >= std::size_t(1) << 31)
    throw Invalid_input(who + "too many points for TetGen; lower the resolution");
  stats.seconds_steiner = lap();

  // Constraints: the triangles, less those meeting another one.
  if(options.drop_intersecting_triangles && !options.force_delaunay) {
    std::vector<char> marked;
    stats.intersecting_pairs = internal::mark_intersecting_triangles<K>(points, triangles, marked);
    input.triangles.reserve(triangles.size());
    for(std::size_t t = 0; t < triangles.size(); ++t)
      if(!marked[t])
        input.triangles.push_back(triangles[t]);
    stats.dropped_triangles = triangles.size() - input.triangles.size();
  } else {
    input.triangles = triangles;
  }
  stats.seconds_self_intersections = lap();

  // While the first TetGen run computes (in its child process), the inside
  // test of the input points off the surface: they stay vertices, so only
  // the points TetGen adds are left for afterwards.
  const char not_asked = 2;
  std::vector<char> input_inside; // per TetGen input point: 0, 1 or not_asked
  auto inside_of_input_points = [&]() {
    if(!input_inside.empty())
      return;
    const auto t0 = Clock::now();
    std::vector<Point> asked;
    input_inside.assign(known.size(), not_asked);
    for(std::size_t i = 0; i < known.size(); ++i)
      if(known[i] > 0)
        asked.emplace_back(input.xyz[3 * i], input.xyz[3 * i + 1], input.xyz[3 * i + 2]);
    const std::vector<char> answers = internal::ask_inside(inside, asked, who);
    for(std::size_t i = 0, j = 0; i < known.size(); ++i)
      if(known[i] > 0)
        input_inside[i] = answers[j++] ? 1 : 0;
    stats.seconds_inside += std::chrono::duration<double>(Clock::now() - t0).count();
  };
  internal::Tetgen_mesh mesh;
  auto run = [&](const std::string& switches) {
    const auto t0 = Clock::now();
    const double inside_before = stats.seconds_inside;
    mesh.tetgen_seconds = 0;
    const std::string e =
      internal::run_tetgen(input, switches, mesh, options.tetgen_time_limit, inside_of_input_points);
    ++stats.tetgen_runs;
    const double all = std::chrono::duration<double>(Clock::now() - t0).count() - (stats.seconds_inside - inside_before);
    stats.seconds_tetgen += mesh.tetgen_seconds;
    stats.seconds_transfer += std::max(0.0, all - mesh.tetgen_seconds);
    return e;
  };
  // Constrained: first without splitting the surface (-Y), where TetGen 1.5
  // fails less often, then with.
  std::string error = "forced by the options";
  if(!options.force_delaunay) {
    stats.constrained_triangles = input.triangles.size();
    for(const std::string first : {"pY", "p"}) {
      stats.switches = first + quality;
      const std::string e = run(stats.switches);
      if(e.empty()) {
        error.clear();
        break;
      }
      error = (error == "forced by the options" ? "" : error + "; ") + "-" + first + ": " + e;
    }
  }
  if(!error.empty()) {
    stats.path = Tetrahedralization_path::delaunay;
    stats.fallback_reason = error;
    stats.constrained_triangles = 0;
    stats.switches = refine ? "r" + quality : "Q";
    const std::string second = run(stats.switches);
    if(!second.empty())
      throw Invalid_input(who + "the constrained tetrahedralization failed (" + error +
                          ") and so did the Delaunay fallback (" + second + ")");
  }
  lap();
  const std::size_t nv = mesh.xyz.size() / 3;
  if(mesh.tetrahedra.empty() || mesh.tetrahedra.size() % 4 != 0 || mesh.origin.size() != nv ||
     *std::max_element(mesh.tetrahedra.begin(), mesh.tetrahedra.end()) >= nv)
    throw Invalid_input(who + "TetGen returned an inconsistent mesh");
  std::vector<Point> vertices;
  vertices.reserve(nv);
  for(std::size_t v = 0; v < nv; ++v)
    vertices.emplace_back(mesh.xyz[3 * v], mesh.xyz[3 * v + 1], mesh.xyz[3 * v + 2]);
  std::vector<double>().swap(mesh.xyz);
  stats.seconds_transfer += lap();

  // Values: distances (known for the input points), then the inside test on
  // the vertices off the surface (done already for the input points).
  std::vector<double> values(nv);
  std::vector<Point> off;
  std::vector<std::uint32_t> off_id;
  std::vector<char> in;              // per vertex of `off`
  std::vector<Point> added;          // off the surface, added by TetGen
  std::vector<std::uint32_t> added_at; // their positions in `off`
  for(std::size_t v = 0; v < nv; ++v) {
    const std::size_t o = mesh.origin[v];
    values[v] = o < known.size() ? known[o] : soup_distance(vertices[v]);
    if(values[v] > 0) {
      const bool verdict = o < input_inside.size() && input_inside[o] != not_asked;
      if(!verdict) {
        added.push_back(vertices[v]);
        added_at.push_back(std::uint32_t(off.size()));
      }
      in.push_back(verdict ? input_inside[o] : 0);
      off.push_back(vertices[v]);
      off_id.push_back(std::uint32_t(v));
    }
  }
  stats.seconds_distances = lap();
  if(!added.empty()) {
    const std::vector<char> answers = internal::ask_inside(inside, added, who);
    for(std::size_t i = 0; i < added.size(); ++i)
      in[added_at[i]] = answers[i] ? 1 : 0;
  }
  stats.seconds_inside += lap();
  double edge_sum = 0;
  static const int edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for(std::size_t t = 0; t < mesh.tetrahedra.size(); t += 4)
    for(const auto& e : edge)
      edge_sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(vertices[mesh.tetrahedra[t + std::size_t(e[0])]],
                                                                   vertices[mesh.tetrahedra[t + std::size_t(e[1])]])));
  stats.mean_edge_length = edge_sum / double(6 * (mesh.tetrahedra.size() / 4));
  stats.delta = options.delta >= 0 ? options.delta : options.delta_fraction * stats.mean_edge_length;
  for(std::size_t i = 0; i < off.size(); ++i)
    if(in[i])
      values[off_id[i]] = -values[off_id[i]];
  for(double& x : values)
    x -= stats.delta;
  stats.seconds_distances += lap();

  if(options.refine_gaps) {
    const std::size_t before = vertices.size();
    // The soup's triangles in TetGen's vertex ids: the surface that bounds
    // the regions, when TetGen kept the constrained ones unsplit (-Y); the
    // dropped ones block the tetrahedra they meet.
    std::vector<internal::Vertex_triple> surface, dropped;
    std::vector<signed char> tet_side;
    if(options.gap_sides_from_regions && stats.path == Tetrahedralization_path::constrained &&
       stats.switches.compare(0, 2, "pY") == 0) {
      const std::uint32_t unset = std::numeric_limits<std::uint32_t>::max();
      std::vector<std::uint32_t> vertex_of(points.size(), unset);
      for(std::size_t v = 0; v < nv; ++v)
        if(mesh.origin[v] < points.size())
          vertex_of[mesh.origin[v]] = std::uint32_t(v);
      bool all = true;
      auto to_tetgen = [&](const std::vector<Triangle_soup::Triangle>& from, std::vector<internal::Vertex_triple>& to) {
        for(const auto& T : from) {
          const std::uint32_t a = vertex_of[T[0]], b = vertex_of[T[1]], c = vertex_of[T[2]];
          if(a == unset || b == unset || c == unset)
            all = false;
          else
            to.push_back(internal::sorted_triple(a, b, c));
        }
        std::sort(to.begin(), to.end());
        to.erase(std::unique(to.begin(), to.end()), to.end());
      };
      to_tetgen(input.triangles, surface);
      to_tetgen(triangles, dropped);
      {
        std::vector<internal::Vertex_triple> rest;
        std::set_difference(dropped.begin(), dropped.end(), surface.begin(), surface.end(), std::back_inserter(rest));
        dropped.swap(rest);
      }
      if(all) {
        std::vector<signed char> vertex_side(nv, internal::side_unknown);
        for(std::size_t i = 0; i < off.size(); ++i) {
          // Only vertices clearly off the surface vote (values are +-distance - delta).
          const double dist = in[i] ? -values[off_id[i]] - stats.delta : values[off_id[i]] + stats.delta;
          if(dist > stats.delta)
            vertex_side[off_id[i]] = in[i] ? internal::side_inside : internal::side_outside;
        }
        internal::Region_summary regions;
        tet_side =
          internal::tetrahedron_sides(vertices, mesh.tetrahedra, surface, dropped, vertex_side, inside, regions, who);
        stats.gap_regions = regions.regions;
        stats.gap_unknown_regions = regions.unknown_regions;
        stats.gap_blocked_tetrahedra = regions.blocked_tetrahedra;
        stats.gap_inside_queries += regions.inside_queries;
      }
    }
    stats.gap_sides_from_regions = !tet_side.empty();
    auto point_distance = [&soup_distance](const Point& p, double bound) { return soup_distance(p, bound); };
    // The balance of edge directions is taken over the tree's triangles: a
    // soup with a degenerate triangle (left out) may fail it, and then
    // every such sample is asked, as without the option.
    stats.gap_sides_from_segments = options.gap_sides_from_segments && internal::is_oriented_closed_surface(triangles);
    auto misses_soup = [&soup_distance](const Point& a, const Point& b) {
      return !soup_distance.tree().do_intersect(K::Segment_3(a, b));
    };
    internal::refine_gaps(vertices, values, mesh.tetrahedra, tet_side, surface, inside, point_distance,
                          stats.gap_sides_from_segments, misses_soup,
                          stats.delta, 2 * stats.delta, stats.delta, options.gap_rounds, stats, who);
    stats.gap_vertices = vertices.size() - before;
  }
  stats.seconds_gaps = lap();

  Simplex_array tets{3, std::move(mesh.tetrahedra)};
  Simplicial_complex<Point> complex(std::vector<Simplex_array>{std::move(tets)}, std::move(vertices));
  const long long chi = complex.euler_characteristic();
  if(chi != 1)
    throw Invalid_input(who + "the tetrahedralization is not a ball (Euler characteristic " + std::to_string(chi) +
                        ", expected 1)");
  stats.vertices = std::size_t(complex.number_of_vertices());
  stats.tetrahedra = std::size_t(complex.number_of_cells(3));
  stats.seconds_complex = lap();
  stats.seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
  return Tetrahedral_shape(std::move(complex), std::move(values), std::move(stats));
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_TETRAHEDRALIZE_MESH_H
