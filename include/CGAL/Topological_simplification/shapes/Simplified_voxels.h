// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The simplified shape of a volume as voxels, what simplify_volume() gives
// in its result when asked (`Shape_simplification_options::voxels`), and
// the volume to write of it.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_SIMPLIFIED_VOXELS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_SIMPLIFIED_VOXELS_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// The simplified shape of a volume as voxels (`Volume_simplification_result::voxels`).
struct Simplified_voxels
{
  /// How the voxels were obtained.
  enum class Grid
  {
    none,   ///< not computed
    input,  ///< on the input grid, with the input's frame
    doubled ///< one voxel per cell of the padded grid's complex, spacing halved (see `origin_offset`)
  };
  Grid grid = Grid::none;                        ///< which grid
  int dimension = 3;                             ///< of the grid: 3, or 4 for a 4D volume
  std::array<std::uint64_t, 4> size{{0, 0, 0, 1}}; ///< voxels per axis (1 beyond `dimension`)
  /// The position of voxel (0,0,0) in input voxel units: 0 on the input grid
  /// and on a doubled grid that holds the input's voxels, -1 when the
  /// doubled grid also holds the padding (a fill went beyond the border).
  double origin_offset = 0;
  std::vector<std::uint8_t> inside;              ///< 1 in the simplified shape, x fastest
  /// Per voxel: 0 unchanged, 1 cut (left the shape), 2 filled (joined it).
  std::vector<std::uint8_t> changes;
  std::size_t voxels_cut = 0;                    ///< voxels with change 1
  std::size_t voxels_filled = 0;                 ///< voxels with change 2
  /// Cells where the input-grid voxels of the simplified shape and the
  /// shape differ, before any voxel changed: with 6-connectivity cells
  /// outside it with all their vertices in it, with 26 cells of it on none
  /// of its cubes.
  std::size_t extra_cells = 0;
  /// Voxels changed so that extra cells go: removed with 6-connectivity,
  /// added with 26.
  std::size_t voxels_settled = 0;
  /// Voxels changed the other way beside a settled one, where its change
  /// alone would have broken (or joined) a one-voxel curve or sheet: the
  /// shape runs through them instead (a detour).
  std::size_t voxels_detoured = 0;
  /// b0 ... b(dimension - 1), counted from `inside` (`voxel_betti_numbers()` in 3D)
  std::vector<std::size_t> betti;
  bool matches = false;                          ///< `betti` equals the simplified shape's
  /// The attempts, in order, e.g. "input grid: 12 extra cells", "removed 5 voxels: (1, 1, 0)".
  std::vector<std::string> attempts;

  /// `size[0] * size[1] * size[2] * size[3]`.
  std::uint64_t number_of_voxels() const { return size[0] * size[1] * size[2] * size[3]; }
};

namespace internal {

// Sets `changes`, `voxels_cut` and `voxels_filled` of r against the voxels
// before the run: before(x) for voxel x = (x0, x1, x2, x3) of r's grid.
template <class Before>
void count_voxel_changes(Simplified_voxels& r, const Before& before)
{
  r.changes.assign(r.inside.size(), 0);
  r.voxels_cut = r.voxels_filled = 0;
  std::size_t v = 0;
  std::array<std::uint64_t, 4> x{{0, 0, 0, 0}};
  for(x[3] = 0; x[3] < r.size[3]; ++x[3])
    for(x[2] = 0; x[2] < r.size[2]; ++x[2])
      for(x[1] = 0; x[1] < r.size[1]; ++x[1])
        for(x[0] = 0; x[0] < r.size[0]; ++x[0], ++v) {
          const bool in_before = before(static_cast<const std::array<std::uint64_t, 4>&>(x)), after = r.inside[v] != 0;
          if(in_before != after) {
            r.changes[v] = after ? 2 : 1;
            ++(after ? r.voxels_filled : r.voxels_cut);
          }
        }
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// The volume to write for `voxels` of a run on `input`: its values
/// (`inside`, or `changes` when `changes` is true) as uint8 samples in the
/// input's frame. On the input grid that is the input's origin, spacing,
/// direction and NIfTI metadata (without its value scaling); on the doubled
/// grid the spacing is halved, the origin moves by `origin_offset` input
/// voxels and the NIfTI metadata is dropped (its matrices are the input
/// grid's), so the writer derives qform and sform from the frame.
inline Scalar_volume simplified_voxel_volume(const Scalar_volume& input, const Simplified_voxels& voxels,
                                             bool changes = false)
{
  if(voxels.dimension != 3)
    throw Invalid_input("simplified_voxel_volume: the voxels are " + std::to_string(voxels.dimension) +
                        "D, a Scalar_volume is 3D");
  Scalar_volume out;
  out.dimension = 3;
  out.size = {{voxels.size[0], voxels.size[1], voxels.size[2]}};
  out.direction = input.direction;
  out.spacing = input.spacing;
  out.origin = input.origin;
  const bool doubled = voxels.grid == Simplified_voxels::Grid::doubled;
  if(doubled) {
    std::array<double, 3> first = input.origin; // voxel (0,0,0), in the index frame
    for(std::size_t a = 0; a < 3; ++a) {
      first[a] += voxels.origin_offset * input.spacing[a];
      out.spacing[a] = input.spacing[a] / 2;
    }
    out.origin = input.world_point(first);
  } else if(input.nifti) {
    out.nifti = input.nifti;
    out.nifti->scl_slope = out.nifti->scl_inter = 0;
  }
  const std::vector<std::uint8_t>& v = changes ? voxels.changes : voxels.inside;
  out.values.assign(v.begin(), v.end());
  out.source_type = "uint8";
  return out;
}

/// \ingroup PkgTopologicalSimplificationShapes
/// The label map to write when the shape was the voxels of `label` in
/// `labels` and `voxels` are on the input grid: the input's values and frame,
/// with the cut voxels set to 0 (background) and the filled ones to `label`.
/// \throws Invalid_input when `voxels` are not on the grid of `labels`.
inline Scalar_volume simplified_label_volume(const Scalar_volume& labels, const Simplified_voxels& voxels, double label)
{
  if(voxels.grid != Simplified_voxels::Grid::input || voxels.dimension != 3 || voxels.size[0] != labels.size[0] ||
     voxels.size[1] != labels.size[1] || voxels.size[2] != labels.size[2] ||
     voxels.changes.size() != labels.values.size())
    throw Invalid_input("simplified_label_volume: the voxels are not on the label map's grid");
  Scalar_volume out = labels;
  for(std::size_t v = 0; v < out.values.size(); ++v)
    if(voxels.changes[v] != 0)
      out.values[v] = voxels.changes[v] == 1 ? 0.0 : label;
  return out;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_SIMPLIFIED_VOXELS_H
