// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters of simplify(), in CGAL's chaining style:
//   CGAL::parameters::geometric_measure(m).maximum_number_of_iterations(k)
// CGAL 5.5's own parameter list is closed to packages outside CGAL, so this
// package defines its own chain; its free functions live in CGAL::parameters
// next to CGAL's, and start a chain of this package's parameters only.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_PARAMETERS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_PARAMETERS_H

#include <CGAL/Topological_simplification/simplification/geometric_measures.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

namespace CGAL {
namespace Topological_simplification {

namespace internal {
// Default visitor and progress callback: do nothing.
struct Ignore
{
  template <class... A>
  void operator()(const A&...) const {}
};

// Default of protected_cells(): no cell is protected. simplify() recognizes
// the type at compile time and then does no protection work at all.
struct No_protected_cells
{
  bool operator()(std::uint64_t) const { return false; }
};
} // namespace internal

/// \ingroup PkgTopologicalSimplificationSimplification
/// Where the skeletons of the iterations after the first are collapsed
/// (see `Simplification_parameters::partial_skeletons()`).
enum class Partial_skeletons
{
  automatic, ///< near the minor pairs when few are left and the complex is large enough for it to pay (default)
  always,    ///< near the minor pairs in every iteration after the first, regions as large as needed
  never      ///< the full collapses in every iteration, as in the paper
};

/// \ingroup PkgTopologicalSimplificationSimplification
/// The parameters of `simplify()`. Build them with the functions of
/// `CGAL::parameters` and chain further ones with the members.
///
/// \tparam Measure   a geometric measure (`Time_measure` by default)
/// \tparam Visitor   called as `visitor(report, filtration)` after each iteration's migration
/// \tparam Progress  called as `progress(message)` at the start of each phase
/// \tparam Input     called as `input(persistence)` with the `Persistence` of the input filtration
/// \tparam Protected called as `is_protected(cell)` with a cell id (`std::uint64_t`): true if no cut or fill may
///                   change the cell
template <class Measure = Time_measure, class Visitor = internal::Ignore, class Progress = internal::Ignore,
          class Input = internal::Ignore, class Protected = internal::No_protected_cells>
struct Simplification_parameters
{
  Measure measure{};                      ///< cost of a cut or a fill
  Visitor visitor{};                      ///< per-iteration callback
  Progress progress{};                    ///< phase messages
  std::size_t max_iterations = 1000;      ///< Algorithm 1 stops after this many iterations
  bool validate_input = true;             ///< check the input filtration first (O(cells * facets))
  Input input{};                          ///< sees the input's persistence (first iteration)
  bool final_persistence = false;         ///< end with a persistence of the result instead of the Betti check
  std::size_t threads = 0;                ///< 0: two on large complexes when the machine has them; else this many
  Partial_skeletons partial = Partial_skeletons::automatic; ///< skeletons of the later iterations
  Protected is_protected{};               ///< cells that no cut or fill may change

  /// Replaces the geometric measure.
  template <class M>
  Simplification_parameters<M, Visitor, Progress, Input, Protected> geometric_measure(const M& m) const
  {
    return {m, visitor, progress, max_iterations, validate_input, input, final_persistence, threads, partial,
            is_protected};
  }
  /// Sets the maximum number of iterations of Algorithm 1 (at least 1).
  Simplification_parameters maximum_number_of_iterations(std::size_t k) const
  {
    return with(&Simplification_parameters::max_iterations, k);
  }
  /// Sets the per-iteration visitor.
  template <class V>
  Simplification_parameters<Measure, V, Progress, Input, Protected> iteration_visitor(const V& v) const
  {
    return {measure, v, progress, max_iterations, validate_input, input, final_persistence, threads, partial,
            is_protected};
  }
  /// Sets the progress callback.
  template <class P>
  Simplification_parameters<Measure, Visitor, P, Input, Protected> progress_callback(const P& p) const
  {
    return {measure, visitor, p, max_iterations, validate_input, input, final_persistence, threads, partial,
            is_protected};
  }
  /// Sets a callback called once as `c(persistence)` with the
  /// `Persistence` (pairs, generators, co-generators) of the input
  /// filtration that the first iteration computes, so that a caller who
  /// also needs the input's diagram or Betti numbers does not compute them
  /// a second time. The reference is valid during the call only.
  template <class C>
  Simplification_parameters<Measure, Visitor, Progress, C, Protected> input_persistence_callback(const C& c) const
  {
    return {measure, visitor, progress, max_iterations, validate_input, c, final_persistence, threads, partial,
            is_protected};
  }
  /// Whether to validate the input filtration against the complex first.
  Simplification_parameters validate_input_filtration(bool b) const
  {
    return with(&Simplification_parameters::validate_input, b);
  }
  /// How Algorithm 1 learns that no minor pair is left after a migration.
  /// By default (false), on complexes of dimension 1 to 3 it counts the
  /// Betti numbers of the new shape exactly (union-find and Euler
  /// characteristic) and stops when they are those of the target; when
  /// true, it computes the persistence of the new filtration, as the paper
  /// does. Both end with the same filtration.
  Simplification_parameters final_persistence_check(bool b) const
  {
    return with(&Simplification_parameters::final_persistence, b);
  }
  /// How many threads the phases that have a second one use (persistence:
  /// apparent pairs and dimension 0 beside dimension n-1, co-generators
  /// beside generators; skeletons: the background
  /// side beside the shape side): 0 (default) for two on a machine that has
  /// them when the complex has 2^20 cells or more, 1 for one. The result is
  /// the same, bit for bit, whatever the number.
  Simplification_parameters number_of_threads(std::size_t k) const
  {
    return with(&Simplification_parameters::threads, k);
  }
  /// Where the skeletons of the iterations after the first are collapsed.
  /// After a migration only the few minor pairs that the selection could
  /// not take are left; a collapse restricted to regions around their
  /// birth and death cells, grown until each has a cut or a fill, gives
  /// cuts and fills for which Proposition 5.1 holds as for the full
  /// collapse, at a fraction of its cost. When a region would grow past an
  /// eighth of the cells (`automatic` only) or already holds every cell its
  /// seeds reach, with a pair still without both, the full collapses
  /// decide, so that a result reported not maximal always comes from the
  /// full skeletons. The cuts
  /// and fills, and so the result, may differ from those of `never`.
  Simplification_parameters partial_skeletons(Partial_skeletons mode) const
  {
    return with(&Simplification_parameters::partial, mode);
  }
  /// Sets the cells that no cut or fill may change: `predicate(cell)`,
  /// called once per cell with the cell's id in the complex as a
  /// `std::uint64_t`, returns true for a protected cell. A protected cell
  /// stays on its side of the shape: the skeletons never collapse it, so the
  /// generating sets go around it, and a pair whose birth (death) cell is
  /// protected has no cut (fill). A minor pair left with neither is kept,
  /// listed in `Simplification_result::blocked_pairs`, and the result is not
  /// maximal. Without this parameter no protection work is done at all.
  template <class C>
  Simplification_parameters<Measure, Visitor, Progress, Input, C> protected_cells(const C& predicate) const
  {
    return {measure, visitor, progress, max_iterations, validate_input, input, final_persistence, threads, partial,
            predicate};
  }

private:
  // A copy with `member` set to `value`.
  template <class T>
  Simplification_parameters with(T Simplification_parameters::*member, T value) const
  {
    Simplification_parameters p = *this;
    p.*member = value;
    return p;
  }
};

} // namespace Topological_simplification

namespace parameters {

/// \ingroup PkgTopologicalSimplificationSimplification
/// Starts a parameter chain of `Topological_simplification::simplify()` with a geometric measure.
template <class M>
Topological_simplification::Simplification_parameters<M> geometric_measure(const M& m)
{
  return Topological_simplification::Simplification_parameters<>().geometric_measure(m);
}
/// \ingroup PkgTopologicalSimplificationSimplification
/// Starts a parameter chain with the maximum number of iterations.
inline Topological_simplification::Simplification_parameters<> maximum_number_of_iterations(std::size_t k)
{
  return Topological_simplification::Simplification_parameters<>().maximum_number_of_iterations(k);
}
/// \ingroup PkgTopologicalSimplificationSimplification
/// Starts a parameter chain with a per-iteration visitor.
template <class V>
Topological_simplification::Simplification_parameters<Topological_simplification::Time_measure, V>
iteration_visitor(const V& v)
{
  return Topological_simplification::Simplification_parameters<>().iteration_visitor(v);
}
/// \ingroup PkgTopologicalSimplificationSimplification
/// Starts a parameter chain with a progress callback.
template <class P>
Topological_simplification::Simplification_parameters<Topological_simplification::Time_measure,
                                                      Topological_simplification::internal::Ignore, P>
progress_callback(const P& p)
{
  return Topological_simplification::Simplification_parameters<>().progress_callback(p);
}

/// \ingroup PkgTopologicalSimplificationSimplification
/// Starts a parameter chain with a callback that sees the input's persistence.
template <class C>
Topological_simplification::Simplification_parameters<Topological_simplification::Time_measure,
                                                      Topological_simplification::internal::Ignore,
                                                      Topological_simplification::internal::Ignore, C>
input_persistence_callback(const C& c)
{
  return Topological_simplification::Simplification_parameters<>().input_persistence_callback(c);
}

/// \ingroup PkgTopologicalSimplificationSimplification
/// Starts a parameter chain saying whether to validate the input filtration.
inline Topological_simplification::Simplification_parameters<> validate_input_filtration(bool b)
{
  return Topological_simplification::Simplification_parameters<>().validate_input_filtration(b);
}

/// \ingroup PkgTopologicalSimplificationSimplification
/// Starts a parameter chain saying whether Algorithm 1 ends with a persistence computation.
inline Topological_simplification::Simplification_parameters<> final_persistence_check(bool b)
{
  return Topological_simplification::Simplification_parameters<>().final_persistence_check(b);
}

/// \ingroup PkgTopologicalSimplificationSimplification
/// Starts a parameter chain with the number of threads.
inline Topological_simplification::Simplification_parameters<> number_of_threads(std::size_t k)
{
  return Topological_simplification::Simplification_parameters<>().number_of_threads(k);
}

/// \ingroup PkgTopologicalSimplificationSimplification
/// Starts a parameter chain saying where later iterations collapse their skeletons.
inline Topological_simplification::Simplification_parameters<>
partial_skeletons(Topological_simplification::Partial_skeletons mode)
{
  return Topological_simplification::Simplification_parameters<>().partial_skeletons(mode);
}

/// \ingroup PkgTopologicalSimplificationSimplification
/// Starts a parameter chain with the cells that no cut or fill may change.
template <class C>
Topological_simplification::Simplification_parameters<
  Topological_simplification::Time_measure, Topological_simplification::internal::Ignore,
  Topological_simplification::internal::Ignore, Topological_simplification::internal::Ignore, C>
protected_cells(const C& predicate)
{
  return Topological_simplification::Simplification_parameters<>().protected_cells(predicate);
}

} // namespace parameters
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_PARAMETERS_H
