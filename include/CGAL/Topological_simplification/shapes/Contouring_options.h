// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What both contourings of Step 3 (contour_cubical_shape() on grids,
// contour_simplicial_shape() on tetrahedra) take and report: the placement
// of crossings, the cut/fill label source, the face labels of the output,
// and the counts of what was done, in cells of the complex.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_CONTOURING_OPTIONS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_CONTOURING_OPTIONS_H

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// The values of the face property `f:label` of a contoured mesh.
enum class Change_label : std::uint8_t
{
  unchanged = 0, ///< the surface there comes from cells left alone
  cut = 1,       ///< the surface there bounds cells that were cut (left the shape)
  filled = 2     ///< the surface there bounds cells that were filled (joined the shape)
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Where a vertex of a contoured mesh may go without changing which cells of
/// the complex the mesh bounds (`Contour_tracks`).
enum class Vertex_track : std::uint8_t
{
  fixed = 0,       ///< may not move (a crossing beyond the border of a simplicial complex)
  on_segment = 1,  ///< may slide strictly inside its segment, an edge of the refined complex from an
                   ///< inside vertex to an outside one
  polygon_centre = 2 ///< the centre of a fanned polygon: the mean of its neighbours, which span the polygon
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Options of `contour_cubical_shape()` and `contour_simplicial_shape()`.
struct Contouring_options
{
  /// Crossings on the edges of refined cells lie at this fraction of the way
  /// from the inside vertex to the centre (in (0,1)).
  double refined_crossing = 0.5;
  /// Interpolated crossings are clamped into [e, 1 - e] along their edge so
  /// that no two mesh vertices coincide (in (0, 0.5)).
  double minimum_edge_fraction = 1e-3;
  /// Cut/fill label source: cell ids (of the complex) that were cut and that
  /// were filled, in any order; for example the `cell` members of
  /// `Simplification_result::cut_cells` and `filled_cells`. A triangle lying
  /// in the top cell Q (a grid cube, a tetrahedron) gets label `filled` when
  /// a face of Q was filled, otherwise `cut` when one was cut, otherwise
  /// `unchanged`. The labels are written to the face property `f:label`
  /// (`std::uint8_t`), which is always added (all 0 when both lists are
  /// empty).
  std::vector<std::uint64_t> cut_cells;
  /// Cells that were filled (see `cut_cells`).
  std::vector<std::uint64_t> filled_cells;
  /// With a `Contour_tracks` output: the grid cubes within this many cubes
  /// of a cut or fill whose vertices and faces get tracks (cubical
  /// contouring only; a simplicial one records all). Smoothing `ring`
  /// vertex rings needs `ring + 1`.
  std::size_t track_margin = 4;
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Where the vertices of a contoured mesh may move without changing which
/// cells of the complex it bounds, and in which cell each face lies: what
/// `smooth_changed_regions()` needs, recorded by `contour_cubical_shape()`
/// and `contour_simplicial_shape()` when given one. Sparse: only vertices
/// and faces near cuts and fills (`Contouring_options::track_margin`), in
/// the mesh's coordinates (a volume pipeline maps them to the world frame
/// with the mesh).
struct Contour_tracks
{
  /// The segment a vertex may slide in (open: strictly inside it).
  struct Track
  {
    std::uint32_t vertex;          ///< the vertex index in the mesh
    Vertex_track kind;             ///< on a segment, or a polygon centre (then `from` = `to` = its position)
    std::array<double, 3> from;    ///< the inside end (a vertex of the refined complex inside the shape)
    std::array<double, 3> to;      ///< the outside end
  };
  /// The cell of the complex a face lies in.
  struct Face_cell
  {
    std::uint32_t face;            ///< the face index in the mesh
    std::uint64_t cell;            ///< a key of its grid cube or tetrahedron, or `virtual_cell`
  };
  /// The cell of the faces beyond the border of a simplicial complex (coned to a virtual vertex).
  static constexpr std::uint64_t virtual_cell = std::numeric_limits<std::uint64_t>::max();

  std::vector<Track> tracks;       ///< by increasing vertex
  std::vector<Face_cell> cells;    ///< by increasing face; the faces of one cell are consecutive

  /// The track of vertex `v`, or null.
  const Track* track(std::uint32_t v) const
  {
    auto it = std::lower_bound(tracks.begin(), tracks.end(), v,
                               [](const Track& t, std::uint32_t x) { return t.vertex < x; });
    return it != tracks.end() && it->vertex == v ? &*it : nullptr;
  }
};

/// \ingroup PkgTopologicalSimplificationShapes
/// What a contouring did, counted in top cells of the complex (cubes of a
/// grid, tetrahedra of a simplicial complex).
struct Contouring_statistics
{
  std::size_t cells_visited = 0;    ///< top cells with at least one inside vertex
  std::size_t table_cells = 0;      ///< of those, contoured directly (Marching Cubes table, Marching Tetrahedra)
  std::size_t refined_cells = 0;    ///< of those, refined first (coned from their centre)
  /// Positive cells with only negative vertices: per cube they refine on a
  /// grid, distinct cells on a simplicial complex.
  std::size_t nontrivial_cells = 0;
  std::size_t vertices = 0;         ///< vertices of the output
  std::size_t faces = 0;            ///< triangles of the output
  std::size_t rejected_faces = 0;   ///< faces `Surface_mesh::add_face` refused (0 unless there is a bug)
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_CONTOURING_OPTIONS_H
