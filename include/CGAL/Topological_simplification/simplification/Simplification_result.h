// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What simplify() returns: the simplified filtration, every cell that was
// cut or filled with the pair and iteration it came from, a report per
// iteration, and the outcome (Betti numbers before, targeted and after;
// whether the result is maximal, and why not).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFICATION_RESULT_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFICATION_RESULT_H

#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/simplification/geometric_measures.h>

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationSimplification
/// A cell that changed side, and why.
template <class Index>
struct Changed_cell
{
  Index cell;              ///< the cell
  Candidate_kind kind;     ///< cut (left the shape) or fill (joined it)
  int dimension;           ///< dimension of the removed pair
  Index birth;             ///< birth cell of the removed pair
  Index death;             ///< its death cell (the maximum of `Index` for an essential class)
  std::size_t iteration;   ///< 1-based iteration of Algorithm 1
};

/// \ingroup PkgTopologicalSimplificationSimplification
/// A minor pair that protected cells kept (see
/// `Simplification_parameters::protected_cells()`): in the last iteration it
/// had no cut and no fill, and without the protection it would have had
/// the ones marked here.
template <class Index>
struct Blocked_pair
{
  int dimension;          ///< of the feature
  Index birth;            ///< birth cell
  Index death;            ///< death cell (the maximum of `Index` for an essential class)
  double birth_time;      ///< time of the birth cell
  double death_time;      ///< time of the death cell (infinity for an essential class)
  bool cut_blocked;       ///< the pair had a cut, which the protection forbade
  bool fill_blocked;      ///< the pair had a fill, which the protection forbade
};

/// \ingroup PkgTopologicalSimplificationSimplification
/// One iteration of Algorithm 1.
template <class Index>
struct Iteration_report
{
  std::size_t iteration = 0;                      ///< 1-based
  std::vector<std::size_t> active;               ///< active pairs per dimension at the start of the iteration
  std::vector<std::size_t> major;                ///< major (kept) pairs per dimension
  std::vector<std::size_t> minor;                ///< minor pairs per dimension (to remove)
  std::vector<std::pair<Index, Index>> major_pairs; ///< (birth, death) of the major pairs, all dimensions
  std::size_t candidate_cuts = 0;                ///< minor pairs with a cut
  std::size_t candidate_fills = 0;               ///< minor pairs with a fill
  std::size_t conflicts = 0;                     ///< edges of the conflict graph
  std::size_t selected_cuts = 0;                 ///< cuts chosen by the minimum cut
  std::size_t selected_fills = 0;                ///< fills chosen by the minimum cut
  std::size_t cells_cut = 0;                     ///< cells migrated out of the shape
  std::size_t cells_filled = 0;                  ///< cells migrated into the shape
  std::int64_t flow = 0;                         ///< value of the maximum flows (scaled integer weights)
  /// The counts of this record come from the exact Betti numbers of the
  /// shape, not from a persistence computation: the last record, when the
  /// check after the previous migration found the target reached. Then
  /// `active` and `major` are those Betti numbers, `minor` is zero and
  /// `major_pairs` are the major pairs of the previous iteration, which
  /// Proposition 5.1 keeps.
  bool from_betti_numbers = false;
  /// The skeletons were collapsed only near the birth and death cells of
  /// the minor pairs (few are left after the first iteration), which gave
  /// every minor pair a cut or a fill; otherwise they are the full collapses.
  bool partial_skeletons = false;
  /// The persistence skipped dimension 0: the previous iteration took every
  /// minor 0-pair and the target keeps at most one component, so
  /// (Proposition 5.1) the shape is connected or empty and its one active
  /// 0-pair is the essential class; the exact Betti numbers at the end check it.
  bool skipped_dimension_0 = false;
  /// time of persistence and (co-)generators, with the skeletons' set-up
  /// when it ran on the persistence's idle thread (with two threads)
  double seconds_persistence = 0;
  double seconds_skeletons = 0;                  ///< time of the two skeletons (the collapses)
  double seconds_candidates = 0;                 ///< time of the cuts and fills
  double seconds_selection = 0;                  ///< time of the conflict graph and the minimum cut
  double seconds_migration = 0;                  ///< time of the migration
  double seconds_betti_check = 0;                ///< time of the exact Betti numbers after the migration

  Iteration_report() = default;
  /// The same record with cell ids of another index type (the death cell of
  /// an essential class stays the maximum of the index type). Every member
  /// above is copied here.
  template <class Other>
  explicit Iteration_report(const Iteration_report<Other>& o)
    : iteration(o.iteration), active(o.active), major(o.major), minor(o.minor), candidate_cuts(o.candidate_cuts),
      candidate_fills(o.candidate_fills), conflicts(o.conflicts), selected_cuts(o.selected_cuts),
      selected_fills(o.selected_fills), cells_cut(o.cells_cut), cells_filled(o.cells_filled), flow(o.flow),
      from_betti_numbers(o.from_betti_numbers), partial_skeletons(o.partial_skeletons),
      skipped_dimension_0(o.skipped_dimension_0), seconds_persistence(o.seconds_persistence),
      seconds_skeletons(o.seconds_skeletons), seconds_candidates(o.seconds_candidates),
      seconds_selection(o.seconds_selection), seconds_migration(o.seconds_migration),
      seconds_betti_check(o.seconds_betti_check)
  {
    auto id = [](Other c) {
      return c == std::numeric_limits<Other>::max() ? std::numeric_limits<Index>::max() : Index(c);
    };
    major_pairs.reserve(o.major_pairs.size());
    for(const auto& bd : o.major_pairs)
      major_pairs.emplace_back(id(bd.first), id(bd.second));
  }
};

/// \ingroup PkgTopologicalSimplificationSimplification
/// The outcome of `simplify()`.
template <class Index>
struct Simplification_result
{
  Filtration<Index> filtration;                 ///< the simplified filtration (pi', f')
  std::vector<Changed_cell<Index>> cut_cells;   ///< cells removed from the shape
  std::vector<Changed_cell<Index>> filled_cells; ///< cells added to the shape
  std::vector<Iteration_report<Index>> iterations; ///< one per iteration, including the last one that found nothing to do
  std::vector<std::size_t> input_betti;         ///< Betti numbers of the input shape
  std::vector<std::size_t> target_betti;        ///< the number of features the target keeps, per dimension (after clamping)
  std::vector<std::size_t> betti;               ///< Betti numbers of the simplified shape (persistence or exact count)
  bool maximal = false;                         ///< no minor pair is left: `betti == target_betti`
  std::string reason;                           ///< why the result is not maximal (empty when it is)
  std::vector<std::string> warnings;            ///< e.g. a target above the input's Betti number, clamped
  /// A Betti number asked for was above the input's and was lowered to it
  /// (`warnings` says which): the result cannot be what was asked.
  bool target_clamped = false;
  std::vector<Blocked_pair<Index>> blocked_pairs; ///< minor pairs that protected cells kept (then not maximal)
  double seconds = 0;                           ///< total time

  /// A few lines for people: the Betti numbers of the input, the target and
  /// the result, how many cells were cut and filled in how many iterations,
  /// the warnings, and why the result is not maximal when it is not.
  std::string summary() const
  {
    auto betti_line = [](const char* what, const std::vector<std::size_t>& b) {
      std::string names, values;
      for(std::size_t k = 0; k < b.size(); ++k) {
        names += (k ? ", b" : "b") + std::to_string(k);
        values += (k ? ", " : "") + std::to_string(b[k]);
      }
      return std::string(what) + " (" + names + ") = (" + values + ")\n";
    };
    std::string out = betti_line("input  ", input_betti) + betti_line("target ", target_betti) +
                      betti_line("result ", betti);
    out += std::to_string(cut_cells.size()) + " cells cut, " + std::to_string(filled_cells.size()) + " filled, in " +
           std::to_string(iterations.size()) + " iteration(s)\n";
    for(const std::string& w : warnings)
      out += "warning: " + w + "\n";
    if(!maximal)
      out += "not maximal: " + reason + "\n";
    return out;
  }
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFICATION_RESULT_H
