// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Algorithm 1 of the paper on any CellComplex: persistence -> major and minor
// active pairs -> skeletons that protect the (co-)generators of the active
// pairs -> cuts and fills of the minor pairs -> conflict graph -> minimum
// cut -> migration, until no minor pair is left or none has a cut or a fill.
// simplify() reads its parameters and runs internal::Simplifier, whose
// steps are those (internal/simplifier.h).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_H

#include <CGAL/Topological_simplification/complexes/cell_complex_traits.h>
#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/simplification/Simplification_result.h>
#include <CGAL/Topological_simplification/simplification/Target.h>
#include <CGAL/Topological_simplification/simplification/internal/simplifier.h>
#include <CGAL/Topological_simplification/simplification/parameters.h>

#include <utility>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationSimplification
/// Simplifies the filtration `filtration` of `complex` so that its shape
/// {f < 0} keeps exactly the features chosen by `target` (Algorithm 1).
///
/// \param complex a model of `CellComplex` with trivial topology
/// \param filtration a filtration of `complex`; its shape is the set of cells of negative time
/// \param target what to keep in each dimension
/// \param np parameters built with `CGAL::parameters::geometric_measure()`,
///        `maximum_number_of_iterations()`, `iteration_visitor()`, `progress_callback()`,
///        `input_persistence_callback()`, `number_of_threads()`, `partial_skeletons()`,
///        `protected_cells()` (cells that no cut or fill may change; pairs it
///        leaves without either are listed in the result's `blocked_pairs`).
/// \throws Invalid_input when the filtration is not one of the complex, or
///         the measure returns a negative or non-finite cost.
template <class Complex, class Index, class NP = Simplification_parameters<>>
Simplification_result<Index> simplify(const Complex& complex, const Filtration<Index>& filtration,
                                      const Target& target, const NP& np = NP())
{
  return simplify(complex, Filtration<Index>(filtration), target, np);
}

/// \ingroup PkgTopologicalSimplificationSimplification
/// The same as the overload above, with a filtration that the caller no
/// longer needs: it becomes the result's filtration without a copy (one
/// filtration in memory instead of two).
template <class Complex, class Index, class NP = Simplification_parameters<>>
Simplification_result<Index> simplify(const Complex& complex, Filtration<Index>&& filtration, const Target& target,
                                      const NP& np = NP())
{
  check_cell_complex<Complex>();
  return internal::Simplifier<Complex, Index, NP>(complex, std::move(filtration), target, np)();
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_H
