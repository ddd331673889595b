// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The vocabulary that every shape pipeline shares (simplify_volume() on
// grids, simplify_tetrahedral_shape() on tetrahedra, simplify_mesh() on
// triangle soups): where the shape is in a scalar field (Level_set, only for
// the pipelines that take a field), what to do with it (options), and what
// came out (the result with its mesh, checks and timed phases).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_SHAPE_SIMPLIFICATION_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_SHAPE_SIMPLIFICATION_H

#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/shapes/Contouring_options.h>
#include <CGAL/Topological_simplification/shapes/Simplified_voxels.h>
#include <CGAL/Topological_simplification/shapes/mesh_checks.h>
#include <CGAL/Topological_simplification/shapes/smooth_changed_regions.h>
#include <CGAL/Topological_simplification/simplification/Simplification_result.h>
#include <CGAL/Topological_simplification/simplification/Target.h>
#include <CGAL/Topological_simplification/simplification/geometric_measures.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// The geometric measures selectable at run time (the tool's `--measure`).
enum class Measure_kind
{
  time,        ///< `Time_measure`, the paper's default
  size,        ///< `Size_measure`
  prefer_cut,  ///< `Prefer_cut_measure`
  prefer_fill  ///< `Prefer_fill_measure`
};

/// \ingroup PkgTopologicalSimplificationShapes
/// The measure named `name` in the spelling of the tool (`--measure`) and of the Python
/// package: `time`, `size`, `prefer-cut`, `prefer-fill`; `std::nullopt` for anything else.
inline std::optional<Measure_kind> measure_kind_from_name(const std::string& name)
{
  if(name == "time")
    return Measure_kind::time;
  if(name == "size")
    return Measure_kind::size;
  if(name == "prefer-cut")
    return Measure_kind::prefer_cut;
  if(name == "prefer-fill")
    return Measure_kind::prefer_fill;
  return std::nullopt;
}

/// \ingroup PkgTopologicalSimplificationShapes
/// The connectivity of the inside voxels of a volume; the background takes
/// the other one.
enum class Connectivity
{
  /// Voxels are the vertices of the grid, a cell is in the shape when all its
  /// vertices are inside (the lower-star filtration, or V-construction): the
  /// inside voxels are 6-connected (face neighbours), the background
  /// 26-connected.
  six,
  /// Voxels are closed cubes of the grid of voxel corners, a cell is in the
  /// shape when one of the cubes containing it is inside (the top-cell
  /// filtration, or T-construction): the inside voxels are 26-connected
  /// (face, edge and corner neighbours), the background 6-connected.
  twenty_six
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Where the shape is in a scalar field given per vertex: the side `inside`
/// of the level `iso`. Its filtration is the lower-star filtration of
/// `value - iso` (or `iso - value`), so the shape's cells are those whose
/// vertices are all inside; on a grid, that is the topology of the inside
/// voxels with 6-connectivity. `simplify_volume()` and
/// `voxel_betti_numbers()` also take 26-connectivity (`connectivity`), the
/// top-cell filtration of closed voxel cubes. Taken only by the pipelines
/// of a field (`simplify_volume()`, `simplify_tetrahedral_shape()`).
struct Level_set
{
  double iso = 0;                ///< the level
  Inside inside = Inside::below; ///< which side of `iso` is the shape
  /// Of the inside voxels, for volumes; `simplify_tetrahedral_shape()`
  /// refuses `twenty_six`, a notion of grids.
  Connectivity connectivity = Connectivity::six;

  /// `value - iso`, or `iso - value` with `Inside::above`: the time of a
  /// sample in Step 1, negative inside.
  double signed_value(double value) const { return inside == Inside::below ? value - iso : iso - value; }
  /// Whether a sample of this value is in the shape.
  bool contains(double value) const { return signed_value(value) < 0; }
};

/// \ingroup PkgTopologicalSimplificationShapes
/// What a shape pipeline does: Step 2 towards `target`, then Step 3 and the
/// checks of the mesh.
struct Shape_simplification_options
{
  Target target;                              ///< what to keep (default: everything)
  Measure_kind measure = Measure_kind::time;  ///< cost of cuts and fills
  /// When set, the cost of cuts and fills instead of `measure`: a measure chosen at run time
  /// (a script's), given each candidate with its cells as cell ids of the pipeline's complex.
  /// Finite and >= 0, as every measure.
  std::function<double(const Candidate<std::uint64_t>&)> custom_measure;
  std::size_t max_iterations = 1000;          ///< of Algorithm 1
  bool simplify = true;                       ///< false: only the input's persistence (analysis)
  bool contour = true;                        ///< extract and check the mesh
  /// Step 3 smooths the cuts and fills of the mesh and a ring around them
  /// (`smooth_changed_regions()`); `smoothing.enabled = false` keeps the
  /// contour as made.
  Smoothing_options smoothing;
  /// `simplify_volume()` only: also give the simplified shape as voxels
  /// (`Volume_simplification_result::voxels`), counted and checked.
  bool voxels = false;
  /// Called with a line of progress at the end of each phase.
  std::function<void(const std::string&)> progress;
  /// Cells that no cut or fill may change, by cell id of the pipeline's
  /// complex (empty: none); see `Simplification_parameters::protected_cells()`.
  std::function<bool(std::uint64_t)> protected_cells;
  /// `simplify_volume()` only: the voxels that no cut or fill may change
  /// (nonzero), one per voxel of the volume, x fastest (empty: none). Every
  /// cell that has a protected voxel (a vertex with 6-connectivity, a cube
  /// around it with 26) is protected, except, with 26, the faces that an
  /// outside protected cube shares with inside cubes (they may be cut with
  /// those).
  std::vector<std::uint8_t> protected_voxels;
  /// `simplify_volume()` only: the most memory the call may add, in bytes. Before
  /// allocating, it estimates its peak (`estimate_simplify_volume_memory()`) and throws
  /// `Insufficient_memory` when the estimate exceeds this, or with 0 (the default) the
  /// memory available (`available_memory_bytes()`; no check where that is unknown).
  /// `std::numeric_limits<std::uint64_t>::max()`: no check.
  std::uint64_t max_memory_bytes = 0;
};

/// \ingroup PkgTopologicalSimplificationShapes
/// One timed phase of a pipeline.
struct Pipeline_phase
{
  std::string name; ///< e.g. "filtration", "simplification", "contouring", "checks"
  double seconds;   ///< wall-clock time
  /// The process's peak resident memory at the phase's end (0 where the system does not
  /// say): where it is higher than at the previous phase's end, this phase set a new peak.
  std::uint64_t peak_resident_bytes = 0;
};

/// \ingroup PkgTopologicalSimplificationShapes
/// What `estimate_simplify_volume_memory()` counted and concluded.
struct Memory_estimate
{
  std::uint64_t cells = 0;              ///< cells of the padded doubled grid
  std::int64_t euler_characteristic = 0; ///< of the shape, under the level set's connectivity (3D only; 0 in 4D)
  bool double_times = false;            ///< some time value - iso is not exactly a float (4D: assumed)
  std::uint64_t bytes = 0;              ///< the estimated peak the call adds to the memory in use
};

/// \ingroup PkgTopologicalSimplificationShapes
/// What a shape pipeline returns.
struct Shape_simplification_result
{
  /// The mesh point type: EPICK points.
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  /// The output mesh type.
  using Mesh = CGAL::Surface_mesh<Point>;

  std::uint64_t cells = 0;                     ///< cells of the complex
  std::vector<std::size_t> input_betti;        ///< Betti numbers of the input shape
  std::vector<std::size_t> target_betti;       ///< what the target keeps (after clamping)
  std::vector<std::size_t> betti;              ///< Betti numbers of the simplified shape complex
  bool maximal = false;                        ///< no minor pair left
  std::string reason;                          ///< why not maximal
  std::vector<std::string> warnings;           ///< e.g. clamped targets
  bool target_clamped = false;                 ///< a Betti number asked for was above the input's (see `warnings`)
  std::size_t iterations = 0;                  ///< of Algorithm 1 (including the final check)
  std::size_t cut_cells = 0;                   ///< cells removed from the shape
  std::size_t filled_cells = 0;                ///< cells added to the shape
  std::vector<Blocked_pair<std::uint64_t>> blocked_pairs; ///< minor pairs kept by protected cells
  std::vector<Iteration_report<std::uint64_t>> iteration_reports; ///< per iteration
  /// (dimension, birth time, death time, active) of every pair of positive
  /// persistence and every essential class of the input (for diagrams).
  std::vector<std::tuple<int, double, double, bool>> input_pairs;
  Mesh mesh;                                   ///< the output surface, with face property `f:label`
  bool contoured = false;                      ///< Step 3 ran: `mesh`, `contouring` and `mesh_report` are set
  Contouring_statistics contouring;            ///< what the contouring did
  Smoothing_statistics smoothing;              ///< what the smoothing of Step 3 did (`ran` false when off or nothing changed)
  Mesh_check_report mesh_report;               ///< the checks of the mesh
  bool mesh_matches = false;                   ///< the mesh passed every check and its solid has exactly `betti`
  std::vector<Pipeline_phase> phases;          ///< time per phase

  /// The target is reached and, when a mesh was extracted, it passed every
  /// check with the right topology.
  bool success() const { return maximal && (!contoured || mesh_matches); }
};

/// \ingroup PkgTopologicalSimplificationShapes
/// What `simplify_volume()` returns: the result of every shape pipeline and
/// the grid it ran on.
struct Volume_simplification_result : Shape_simplification_result
{
  /// Vertices per axis of the padded grid: the volume's size + 2 (the
  /// samples, 6-connectivity) or + 3 (the voxel corners, 26-connectivity); 1 beyond the
  /// volume's dimension.
  std::array<std::uint64_t, 4> grid{{0, 0, 0, 1}};
  /// The simplified shape as voxels, when `Shape_simplification_options::voxels` asked for it.
  Simplified_voxels voxels;
  /// The peak memory estimated before the run (`estimate_simplify_volume_memory()`).
  Memory_estimate memory_estimate;

  /// `Shape_simplification_result::success()`, and the voxels, when computed,
  /// have the Betti numbers of the simplified shape.
  bool success() const
  {
    return Shape_simplification_result::success() && (voxels.grid == Simplified_voxels::Grid::none || voxels.matches);
  }
};

/// \ingroup PkgTopologicalSimplificationShapes
/// \deprecated The options of `simplify_volume()` before the level set had
/// a type of its own: use `Level_set` and `Shape_simplification_options`.
struct [[deprecated("use Level_set and Shape_simplification_options")]] Volume_simplification_options
  : Shape_simplification_options
{
  double iso = 0;                ///< `Level_set::iso`
  Inside inside = Inside::below; ///< `Level_set::inside`
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_SHAPE_SIMPLIFICATION_H
