// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The three coordinates of a vertex position of an EmbeddedCellComplex, as
// doubles: the concept allows kernel points (x(), y(), z(), maybe exact
// numbers) and plain arrays (p[0], p[1], p[2]).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_POINT_COORDINATES_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_POINT_COORDINATES_H

#include <CGAL/number_utils.h>

#include <array>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

template <class P, class = void>
struct has_xyz : std::false_type {};
template <class P>
struct has_xyz<P, std::void_t<decltype(std::declval<const P&>().x()), decltype(std::declval<const P&>().y()),
                              decltype(std::declval<const P&>().z())>> : std::true_type {};

template <class P>
std::array<double, 3> coordinates_3(const P& p)
{
  if constexpr(has_xyz<P>::value)
    return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  else
    return {{CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2])}};
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_POINT_COORDINATES_H
