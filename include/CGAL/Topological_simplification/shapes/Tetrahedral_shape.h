// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The types of the tetrahedral path from a mesh: the options and statistics
// of `tetrahedralize_mesh()` and the shape it returns. They need no TetGen,
// so that code which only names them (the options and results of
// `simplify_mesh()`) compiles without it; `tetrahedralize_mesh()` itself is
// in tetrahedralize_mesh.h.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_TETRAHEDRAL_SHAPE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_TETRAHEDRAL_SHAPE_H

#include <CGAL/Topological_simplification/complexes/Simplicial_complex.h>
#include <CGAL/Topological_simplification/shapes/io/Triangle_soup.h>

#include <array>
#include <cstddef>
#include <string>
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
  /// (graded Steiner points, see the top of tetrahedralize_mesh.h), so that gaps and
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

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_TETRAHEDRAL_SHAPE_H
