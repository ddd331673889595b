// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Betti numbers of the voxels a level set selects in a volume, under
// either connectivity: the voxels of the level set, counted by
// voxel_topology.h; and of a voxel grid of any dimension (4D grids by
// persistence of their cubical complex).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_VOXEL_BETTI_NUMBERS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_VOXEL_BETTI_NUMBERS_H

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/filtration/top_cell_filtration.h>
#include <CGAL/Topological_simplification/persistence/Persistence.h>
#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/voxel_topology.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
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

namespace internal {

// b0 ... b(D-1) of the voxels `inside` (1 in) of a grid of `size`, axis 0
// fastest, beyond the border background: voxels joined through faces
// (`cubes` false: the full subcomplex of the grid's vertices, 6-connectivity
// in 3D, 8 in 4D) or as closed cubes (26, 80 in 4D). 3D by
// voxel_betti_numbers() (Euler characteristic and components); other
// dimensions by the persistence of the cubical complex of the grid (its
// vertices or its top cells the voxels), 0 inside and 1 outside.
template <int D>
std::vector<std::size_t> voxel_grid_betti_numbers(const std::vector<std::uint8_t>& inside,
                                                  const std::array<std::uint64_t, std::size_t(D)>& size, bool cubes)
{
  if constexpr(D == 3) {
    const std::array<std::size_t, 3> b = voxel_betti_numbers(inside, size, cubes ? 26 : 6);
    return {b[0], b[1], b[2]};
  } else {
    typename Cubical_complex<D>::Coordinates counts;
    std::uint64_t cells = 1;
    for(std::size_t a = 0; a < std::size_t(D); ++a) {
      counts[a] = size[a] + (cubes ? 1 : 0);
      cells *= 2 * counts[a] - 1;
    }
    const Cubical_complex<D> K(counts);
    const std::vector<double> values(inside.begin(), inside.end());
    std::vector<std::size_t> betti;
    const auto count = [&](auto index) {
      using Index = decltype(index);
      const Filtration<Index> F = cubes ? make_top_cell_filtration<Index>(K, values, 0.5, Inside::above)
                                        : make_lower_star_filtration<Index>(K, values, 0.5, Inside::above);
      Persistence_options o;
      o.generators = o.cogenerators = false;
      betti = Persistence<Cubical_complex<D>, Index>(K, F, o).betti_numbers();
    };
    if(cells < std::uint64_t(std::numeric_limits<std::uint32_t>::max()))
      count(std::uint32_t());
    else
      count(std::uint64_t());
    betti.resize(std::size_t(D)); // b_D of a subcomplex of a box is 0
    return betti;
  }
}

} // namespace internal

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_VOXEL_BETTI_NUMBERS_H
