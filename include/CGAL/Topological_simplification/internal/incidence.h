// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The two directions in which the algorithms walk a complex: down to the
// facets of a cell or up to its co-facets. A reduction of the anti-transposed
// matrix, the background side of a collapse and the dual union-find are the
// same walks with the direction flipped, so they take it as a template flag.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_INCIDENCE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_INCIDENCE_H

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Calls `f(cell)` for each co-facet of `c` when `Cofacets`, else for each facet.
template <bool Cofacets, class Complex, class F>
void for_each_incident(const Complex& K, typename Complex::Cell c, F&& f)
{
  if constexpr(Cofacets)
    K.for_each_cofacet(c, f);
  else
    K.for_each_facet(c, f);
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_INCIDENCE_H
