// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Betti numbers of the voxels a level set selects in a volume, under
// either connectivity: the filtration of Step 1 of simplify_volume() on the
// same padded grid, and the shape's Betti numbers by two union-finds and an
// Euler characteristic (persistence/internal/shape_betti_numbers.h), with
// persistence as the fallback.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_VOXEL_BETTI_NUMBERS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_VOXEL_BETTI_NUMBERS_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>
#include <CGAL/Topological_simplification/persistence/Persistence.h>
#include <CGAL/Topological_simplification/persistence/internal/shape_betti_numbers.h>
#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/internal/level_set_filtration.h>
#include <CGAL/Topological_simplification/shapes/internal/shape_pipeline.h>
#include <CGAL/Topological_simplification/shapes/internal/volume_grid.h>
#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// The Betti numbers (b_0, b_1, b_2) of the voxels of `volume` on the side
/// `level_set.inside` of `level_set.iso`, with `level_set.connectivity`
/// (the background takes the other one): the topology of the shape that
/// `simplify_volume()` starts from. A 2D volume is one layer of voxels
/// (b_2 = 0; 6 is then 4-connectivity, 26 is 8). Linear time and memory in
/// the voxels; two threads on large volumes.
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
  const internal::Volume_grid grid = internal::volume_grid(volume, level_set);
  std::vector<std::size_t> b;
  internal::with_index_type(std::uint64_t(grid.K.number_of_cells()), [&](auto index_tag) {
    using Index = decltype(index_tag);
    const Filtration<Index> F = internal::level_set_filtration<Index>(grid.K, grid.values, level_set);
    if(!internal::shape_betti_numbers(grid.K, F, b, internal::use_second_thread(grid.K.number_of_cells()))) {
      Persistence_options no_generators;
      no_generators.generators = no_generators.cogenerators = false;
      b = Persistence<Cubical_complex<3>, Index>(grid.K, F, no_generators).betti_numbers();
    }
  });
  b.resize(3);
  return {{b[0], b[1], b[2]}};
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_VOXEL_BETTI_NUMBERS_H
