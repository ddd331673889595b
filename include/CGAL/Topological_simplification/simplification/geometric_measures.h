// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Geometric measures: the cost of a candidate cut or fill (Section 5.4 and
// Figure 14). The selection keeps as many candidates as possible and, among
// such selections, the one of least total cost. A measure is any callable
// taking a `Candidate` and returning a finite non-negative cost.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_GEOMETRIC_MEASURES_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_GEOMETRIC_MEASURES_H

#include <cmath>
#include <cstddef>
#include <type_traits>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationSimplification
/// Whether a candidate removes cells from the shape or adds cells to it.
enum class Candidate_kind
{
  cut, ///< cells of the shape that become outside
  fill ///< outside cells that become shape
};

/// \ingroup PkgTopologicalSimplificationSimplification
/// What a measure sees of a candidate.
template <class Index>
struct Candidate
{
  Candidate_kind kind;      ///< cut or fill
  int dimension;            ///< dimension of the pair it removes (of its birth cell)
  Index birth;              ///< the pair's birth cell
  Index death;              ///< the pair's death cell (the maximum of `Index` for an essential class)
  double birth_time;        ///< f(birth) < 0
  double death_time;        ///< f(death) > 0, or +infinity
  const Index* cells_begin; ///< the cells that would change side
  const Index* cells_end;   ///< end of the cells

  /// The number of cells.
  std::size_t size() const { return std::size_t(cells_end - cells_begin); }
  /// The first cell.
  const Index* begin() const { return cells_begin; }
  /// Past the last cell.
  const Index* end() const { return cells_end; }
};

/// \ingroup PkgTopologicalSimplificationSimplification
/// The paper's default: |f(b)| for a cut, |f(d)| for a fill, i.e. how far
/// from the iso level the filtration had to reach to create the feature
/// (cut) or to kill it (fill); among equal times, the smaller candidate.
/// Equal times are the rule, not the exception, in a binary mask's distance
/// filtration (every one-voxel speck is born at -h/2, every outside voxel
/// beside the shape is at +h/2, so a fill running along the surface costs
/// what a one-voxel cut costs) and common in integer volumes; there the
/// paper's measure leaves the choice to chance. The cost is |f| (1 + 2^-32
/// cells), which orders candidates of different times as |f| does (up to a
/// relative 2^-12 for a million cells).
struct Time_measure
{
  /// The cost of `c`.
  template <class Index>
  double operator()(const Candidate<Index>& c) const
  {
    const double t = std::abs(c.kind == Candidate_kind::cut ? c.birth_time : c.death_time);
    return t * (1 + 0x1p-32 * double(c.size()));
  }
};

/// \ingroup PkgTopologicalSimplificationSimplification
/// The number of cells that change side: the least change of volume.
struct Size_measure
{
  /// The cost of `c`.
  template <class Index>
  double operator()(const Candidate<Index>& c) const
  {
    return double(c.size());
  }
};

/// \ingroup PkgTopologicalSimplificationSimplification
/// Prefers one kind of candidate: the other kind costs more than all
/// candidates of the preferred kind together, so it is chosen only where the
/// preferred one is missing or conflicts; ties are broken by `Base`.
template <Candidate_kind Preferred, class Base = Time_measure>
struct Prefer_measure
{
  Base base; ///< the measure within each kind
  /// The kind that gets the penalty.
  static constexpr Candidate_kind penalized =
    Preferred == Candidate_kind::cut ? Candidate_kind::fill : Candidate_kind::cut;
  /// The cost of `c`.
  template <class Index>
  double operator()(const Candidate<Index>& c) const
  {
    return base(c);
  }
};

/// \ingroup PkgTopologicalSimplificationSimplification
/// Cuts rather than fills (Figure 14 d).
using Prefer_cut_measure = Prefer_measure<Candidate_kind::cut>;
/// \ingroup PkgTopologicalSimplificationSimplification
/// Fills rather than cuts (Figure 14 e, Figure 15 c).
using Prefer_fill_measure = Prefer_measure<Candidate_kind::fill>;

namespace internal {

// Measures that penalize a kind: the penalty is added by the selection,
// where the costs of all candidates are known.
template <class M, class = void>
struct has_penalized_kind : std::false_type {};
template <class M>
struct has_penalized_kind<M, std::void_t<decltype(M::penalized)>> : std::true_type {};

} // namespace internal

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_GEOMETRIC_MEASURES_H
