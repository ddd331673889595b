// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A triangle soup, as the mesh readers return it and as the mesh pipelines
// (signed distance grid, TetGen tetrahedralization) take it: points and
// triangles of point indices, with no connectivity assumed.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_TRIANGLE_SOUP_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_TRIANGLE_SOUP_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Points and triangles of point indices. Nothing is assumed of the
/// triangles: they may be open, non-manifold, self-intersecting or
/// inconsistently oriented; each index is below `points.size()`.
struct Triangle_soup
{
  /// The point type: EPICK points.
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  /// A triangle: three indices into `points`.
  using Triangle = std::array<std::uint32_t, 3>;

  std::vector<Point> points;       ///< the vertices
  std::vector<Triangle> triangles; ///< the faces
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_TRIANGLE_SOUP_H
