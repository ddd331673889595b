// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The smoothing stage of Step 3: the cuts and fills of a contoured mesh, and
// a ring of faces around them, are faired (Taubin's lambda|mu smoothing),
// every other vertex keeps its exact position, and the mesh still bounds the
// same cells of the complex with the same topology.
//
// Why the result stays honest: a contoured vertex lies on an edge of the
// refined complex R, between an inside and an outside vertex of R (its
// track, recorded by the contourer). Each smoothing step moves a vertex only
// along its own track, strictly inside it, and a polygon centre to the mean
// of its polygon. So every triangle stays in the convex cell of R it was made
// in, no vertex of R changes side, and two triangles can only come to meet
// inside one cell of the complex: the guard tests each moved triangle
// against the triangles of its own cell (the exact predicate of the mesh
// checks), and rejects moves that flip or flatten a triangle. Connectivity
// never changes, so the mesh stays closed and manifold; an embedded surface
// with the same patch in every cell bounds a solid that retracts onto the
// same inside subcomplex (the argument at the top of
// contour_cubical_shape.h), hence the same Betti numbers. The pipeline
// checks the whole mesh afterwards all the same, and puts the vertices back
// if a check fails.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_SMOOTH_CHANGED_REGIONS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_SMOOTH_CHANGED_REGIONS_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/internal/changed_region_smoother.h>

#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Options of `smooth_changed_regions()` (and of the shape pipelines, whose
/// Step 3 smooths by default).
struct Smoothing_options
{
  bool enabled = true;        ///< the pipelines smooth (the tool's `--no-smoothing` turns it off)
  unsigned ring = 3;          ///< vertex rings around the faces of cuts and fills that are smoothed too
  unsigned iterations = 5;    ///< passes over the movable vertices (each tries again only where something moved)
  double step = 0.5;          ///< the weight of the Laplacian in a trial move (in (0, 1])
  /// A vertex stays at least this fraction of its track from either end
  /// (unless it was nearer already): a bridge or a filled slab stays at
  /// least about half a grid step thick. In [0, 0.5).
  double margin = 0.25;
  /// Also measure the changed faces' roughness before and after
  /// (`Smoothing_statistics::changed_roughness_before`, `_after`): two walks
  /// over the changed faces, timed apart in `seconds_measuring`.
  bool measure_roughness = false;
};

/// \ingroup PkgTopologicalSimplificationShapes
/// What `smooth_changed_regions()` did.
struct Smoothing_statistics
{
  bool ran = false;                 ///< smoothing was on and the mesh had cuts or fills
  bool reverted = false;            ///< the pipeline put every vertex back: a check failed after smoothing
  std::size_t changed_faces = 0;    ///< faces labelled cut or filled
  std::size_t region_vertices = 0;  ///< vertices of those faces and of `ring` rings around them
  std::size_t movable_vertices = 0; ///< of those, vertices free to move (on a track, or polygon centres, and not beside the border of a simplicial complex)
  std::size_t moved_vertices = 0;   ///< vertices that ended elsewhere than they started
  std::size_t rejected_moves = 0;   ///< vertex moves the guard undid (a triangle would flip, flatten or meet another)
  std::size_t guard_tests = 0;      ///< triangle pairs tested by the guard
  double changed_roughness_before = 0; ///< with `measure_roughness`: the mean angle (degrees) between adjacent face normals on the changed faces, before
  double changed_roughness_after = 0;  ///< the same after (see `mesh_roughness()`)
  double seconds_measuring = 0;        ///< the time those two measures took
  double largest_move = 0;          ///< the longest distance a vertex moved, in the mesh's units
  /// Moved vertices found off their track or nearer one of its ends than the
  /// margin allows, counted after smoothing: 0 (so the mesh still bounds the
  /// same cells; the report says so).
  std::size_t off_track_vertices = 0;
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Smooths the faces labelled cut or filled (face property `f:label`) of a
/// mesh made by `contour_cubical_shape()` or `contour_simplicial_shape()`,
/// and `options.ring` vertex rings around them, given the tracks that
/// contouring recorded: `options.iterations` passes over the vertices that
/// may move; each tries the normal component of its uniform Laplacian
/// (weight `step`, then half, then a quarter) along its track, within
/// `margin`, and keeps the first trial that lowers the sum of the angles
/// between adjacent face normals around it and that the guard explained at
/// the top of this header accepts. Vertices outside the region, or without
/// a track, never move, bit for bit.
///
/// \param mesh a contoured mesh with its `f:label`
/// \param tracks what its contouring recorded (in the mesh's coordinates)
/// \param options ring, iterations, step, margin
/// \param moved_from when not null, receives each moved vertex with its position before
/// \throws Invalid_input when `f:label` is missing, the tracks name vertices or faces the
///         mesh does not have, or an option is out of range.
template <class Point>
Smoothing_statistics
smooth_changed_regions(CGAL::Surface_mesh<Point>& mesh, const Contour_tracks& tracks,
                       const Smoothing_options& options = Smoothing_options(),
                       std::vector<std::pair<typename CGAL::Surface_mesh<Point>::Vertex_index, Point>>* moved_from =
                         nullptr)
{
  const std::string who = "smooth_changed_regions: ";
  if(!(options.step > 0 && options.step <= 1))
    throw Invalid_input(who + "step must lie in (0, 1]");
  if(!(options.margin >= 0 && options.margin < 0.5))
    throw Invalid_input(who + "margin must lie in [0, 0.5)");
  internal::Changed_region_smoother<Point> smoother(mesh, tracks, options.ring, options.margin, who);
  Smoothing_statistics s;
  s.ran = true;
  smoother.find_region();
  s.changed_faces = smoother.changed_faces();
  s.region_vertices = smoother.region_vertices();
  const auto measure = [&](double& degrees) {
    if(!options.measure_roughness)
      return;
    const auto start = std::chrono::steady_clock::now();
    degrees = smoother.changed_roughness();
    s.seconds_measuring += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  measure(s.changed_roughness_before);
  for(unsigned i = 0; i < options.iterations; ++i)
    smoother.step(options.step);
  measure(s.changed_roughness_after);
  s.movable_vertices = smoother.movable_vertices(); // after the passes, which find some fixed
  s.moved_vertices = smoother.moved_vertices(moved_from, s.largest_move, s.off_track_vertices);
  s.rejected_moves = smoother.rejected_moves();
  s.guard_tests = smoother.guard_tests();
  return s;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_SMOOTH_CHANGED_REGIONS_H
