// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 1 of the shape pipelines: the filtration a Level_set asks for, the
// lower-star one of per-vertex values (6-connectivity) or, on cubical grids,
// the top-cell one of per-voxel values (26-connectivity).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_LEVEL_SET_FILTRATION_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_LEVEL_SET_FILTRATION_H

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/filtration/top_cell_filtration.h>
#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>

#include <type_traits>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

template <class Complex>
struct is_cubical_grid : std::false_type {};
template <int D>
struct is_cubical_grid<Cubical_complex<D>> : std::true_type {};

// `values` are per vertex for Connectivity::six, per top cell for
// twenty_six, which only grids have.
template <class Index, class Complex>
Filtration<Index> level_set_filtration(const Complex& K, const std::vector<double>& values, const Level_set& level_set)
{
  if(level_set.connectivity == Connectivity::six)
    return make_lower_star_filtration<Index>(K, values, level_set.iso, level_set.inside);
  if constexpr(is_cubical_grid<Complex>::value)
    return make_top_cell_filtration<Index>(K, values, level_set.iso, level_set.inside);
  else
    throw Invalid_input("Level_set::connectivity: twenty_six needs a cubical grid (closed voxel cubes)");
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_LEVEL_SET_FILTRATION_H
