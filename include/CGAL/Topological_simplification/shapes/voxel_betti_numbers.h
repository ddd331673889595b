// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Betti numbers of the voxels a level set selects in a volume, under
// either connectivity: the voxels of the level set, counted by
// voxel_topology.h.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_VOXEL_BETTI_NUMBERS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_VOXEL_BETTI_NUMBERS_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/voxel_topology.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// The Betti numbers (b_0, b_1, b_2) of the voxels of `volume` on the side
/// `level_set.inside` of `level_set.iso` (strictly), with
/// `level_set.connectivity` (the background takes the other one): the
/// topology of the shape that `simplify_volume()` starts from. A 2D volume
/// is one layer of voxels (b_2 = 0; 6 is then 4-connectivity, 26 is 8).
/// Linear time; one byte per voxel and two union-finds.
/// \throws Invalid_input when the volume is empty or the iso value is not
///         finite.
inline std::array<std::size_t, 3> voxel_betti_numbers(const Scalar_volume& volume, const Level_set& level_set)
{
  const std::string who = "voxel_betti_numbers: ";
  if(volume.size[0] == 0 || volume.size[1] == 0 || volume.size[2] == 0 ||
     volume.values.size() != volume.size[0] * volume.size[1] * volume.size[2])
    throw Invalid_input(who + "the volume has no voxels or a number of values that is not its size");
  if(!std::isfinite(level_set.iso))
    throw Invalid_input(who + "the iso value is not finite");
  std::vector<std::uint8_t> inside(volume.values.size());
  for(std::size_t v = 0; v < inside.size(); ++v) {
    const double x = volume.values[v];
    inside[v] = level_set.contains(x) ? 1 : 0;
  }
  return voxel_betti_numbers(inside, volume.size, level_set.connectivity == Connectivity::six ? 6 : 26);
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_VOXEL_BETTI_NUMBERS_H
