// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A filtration of a cell complex: a total order of its cells (position ->
// cell, cell -> position) and a time per cell that never decreases along the
// order. The shape is the set of cells with negative time; a time of exactly
// 0 counts as outside. Times are stored per position, in single precision
// when every time is exactly a float (integer and float32 volumes), so the
// common case costs 12 bytes per cell with 32-bit indices.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_FILTRATION_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_FILTRATION_H

#include <CGAL/Topological_simplification/complexes/cell_complex_traits.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/internal/lookahead.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {
// Whether a time survives the round trip through float: a filtration whose
// times all do keeps them as floats (4 bytes per cell instead of 8).
inline bool is_float_exact(double t) { return double(float(t)) == t; }
} // namespace internal

/// \ingroup PkgTopologicalSimplificationFiltration
/// A filter order and time function over the cells of a complex.
///
/// \tparam Index unsigned integer type of positions and stored cell ids:
///         `std::uint32_t` (default) holds up to 2^32 - 2 cells,
///         `std::uint64_t` any number.
template <class Index = std::uint32_t>
class Filtration
{
  static_assert(std::is_unsigned<Index>::value && std::is_integral<Index>::value,
                "Filtration<Index>: Index must be an unsigned integer type");

public:
  /// The unsigned index type of positions and stored cell ids.
  using Index_type = Index;

  Filtration() = default;

  /// A filtration from a user-given order (`order[p]` is the cell at position
  /// `p`) and the times of the cells at each position.
  /// \throws Invalid_input when the sizes differ, `order` is not a permutation
  ///         of `[0, order.size())`, or a time is not finite. Whether it is a
  ///         filtration of a given complex is checked by `validate()`.
  Filtration(std::vector<Index> order, const std::vector<double>& times_per_position)
    : order_(std::move(order))
  {
    if(times_per_position.size() != order_.size())
      throw Invalid_input("filtration: " + std::to_string(order_.size()) + " cells in the order but " +
                          std::to_string(times_per_position.size()) + " times");
    check_size(order_.size());
    position_.assign(order_.size(), invalid());
    for(std::size_t p = 0; p < order_.size(); ++p) {
      const Index c = order_[p];
      if(std::size_t(c) >= order_.size())
        throw Invalid_input("filtration: cell " + std::to_string(c) + " at position " + std::to_string(p) +
                            " is out of range [0, " + std::to_string(order_.size()) + ")");
      if(position_[c] != invalid())
        throw Invalid_input("filtration: cell " + std::to_string(c) + " appears twice in the order (positions " +
                            std::to_string(position_[c]) + " and " + std::to_string(p) + ")");
      position_[c] = Index(p);
    }
    for(std::size_t p = 0; p < times_per_position.size(); ++p)
      if(!std::isfinite(times_per_position[p]))
        throw Invalid_input("filtration: the time at position " + std::to_string(p) + " is not finite");
    set_times(times_per_position);
  }

  /// The number of cells.
  std::size_t size() const { return order_.size(); }
  /// The cell at position `p`.
  Index cell(std::size_t p) const { return order_[p]; }
  /// The position of cell `c`.
  Index position(std::size_t c) const { return position_[c]; }
  /// The time of the cell at position `p`.
  double time_at(std::size_t p) const { return single_ ? double(times32_[p]) : times64_[p]; }
  /// The time of cell `c`.
  double time(std::size_t c) const { return time_at(position_[c]); }
  /// The number of cells with negative time: they are the positions
  /// `[0, number_of_negative_cells())`, the shape.
  std::size_t number_of_negative_cells() const { return split_; }
  /// Whether cell `c` belongs to the shape (negative time).
  bool is_negative(std::size_t c) const { return std::size_t(position_[c]) < split_; }
  /// Whether times are stored as `float` (they are all exactly representable).
  bool stores_single_precision_times() const { return single_; }
  /// The order: `order()[p]` is the cell at position `p`.
  const std::vector<Index>& order() const { return order_; }
  /// The positions: `positions()[c]` is the position of cell `c`.
  const std::vector<Index>& positions() const { return position_; }
  /// Bytes held by the arrays of this filtration.
  std::size_t memory_bytes() const
  {
    return (order_.capacity() + position_.capacity()) * sizeof(Index) +
           times32_.capacity() * sizeof(float) + times64_.capacity() * sizeof(double);
  }

  /// An empty string when this is a filtration of `complex` — the same number
  /// of cells, every facet before its co-faces, times non-decreasing along the
  /// order — and otherwise a message naming the first violation. O(cells * facets).
  template <class Complex>
  std::string validation_error(const Complex& complex) const
  {
    check_cell_complex<Complex>();
    if(std::uint64_t(complex.number_of_cells()) != std::uint64_t(size()))
      return "the filtration has " + std::to_string(size()) + " cells but the complex has " +
             std::to_string(complex.number_of_cells());
    for(std::size_t p = 1; p < size(); ++p)
      if(time_at(p) < time_at(p - 1))
        return "time decreases along the order at position " + std::to_string(p) + " (cell " +
               std::to_string(order_[p]) + ": " + std::to_string(time_at(p)) + " after " +
               std::to_string(time_at(p - 1)) + ")";
    std::string error;
    for(std::size_t p = 0; p < size() && error.empty(); ++p) {
      const Index c = order_[p];
      complex.for_each_facet(typename Complex::Cell(c), [&](typename Complex::Cell facet) {
        if(error.empty() && std::size_t(position_[std::size_t(facet)]) > p)
          error = "facet " + std::to_string(facet) + " of cell " + std::to_string(c) + " comes after it (positions " +
                  std::to_string(position_[std::size_t(facet)]) + " > " + std::to_string(p) + ")";
      });
    }
    return error;
  }

  /// Whether this is a filtration of `complex` (see `validation_error()`).
  template <class Complex>
  bool is_valid(const Complex& complex) const
  {
    return validation_error(complex).empty();
  }

  /// \throws Invalid_input naming the first violation unless `is_valid(complex)`.
  template <class Complex>
  void validate(const Complex& complex) const
  {
    const std::string error = validation_error(complex);
    if(!error.empty())
      throw Invalid_input("invalid filtration: " + error);
  }

  /// Migration (Section 5.2 of the paper): the positive cells `fills` move to
  /// just before time 0 and the negative cells `cuts` to just after it, so the
  /// order becomes {..., s-, fills, cuts, s+, ...}, each group in its old
  /// relative order. Fills get one time in [t(s-), 0), cuts one time in
  /// [0, t(s+)], where s- and s+ are the cells that end up around them.
  /// O(|fills| log |fills| + |cuts| log |cuts| + the positions between the
  /// first moved cut and the last moved fill); no per-cell allocation.
  /// `threads`: 0 (default) for two on a machine that has them when many
  /// positions move, else as many as given (1 or 2); the result is the same.
  /// \throws Invalid_input when a fill is not positive, a cut not negative, a
  ///         cell is out of range or given twice.
  template <class FillRange, class CutRange>
  void migrate(const FillRange& fills, const CutRange& cuts, std::size_t threads = 0)
  {
    std::vector<Index> cut_pos = sorted_positions(cuts, true);
    std::vector<Index> fill_pos = sorted_positions(fills, false);
    if(cut_pos.empty() && fill_pos.empty())
      return;
    const std::size_t nc = cut_pos.size(), nf = fill_pos.size(), split = split_;
    std::vector<Index> cut_cells(nc), fill_cells(nf);
    for(std::size_t j = 0; j < nc; ++j)
      cut_cells[j] = order_[cut_pos[j]];
    for(std::size_t j = 0; j < nf; ++j)
      fill_cells[j] = order_[fill_pos[j]];

    // Compact the kept negative cells towards the front, the kept positive
    // cells towards the back, then write fills and cuts in between. The two
    // compactions write disjoint slots and the positions of disjoint cells
    // (the update of a moved cell's position is a random write, fetched a
    // few slots ahead): on two threads for large filtrations.
    constexpr std::size_t ahead = 16;
    const std::size_t lo = nc ? std::size_t(cut_pos.front()) : split;
    const std::size_t hi = nf ? std::size_t(fill_pos.back()) + 1 : split;
    internal::run_side_by_side(
      internal::use_second_thread(hi - lo, threads),
      [&]() {
        std::size_t w = lo;
        for(std::size_t p = lo, j = 0; p < split; ++p) {
          if(p + ahead < split)
            internal::prefetch_for_write(&position_[order_[p + ahead]]);
          if(j < nc && std::size_t(cut_pos[j]) == p) {
            ++j;
            continue;
          }
          move_slot(p, w++);
        }
      },
      [&]() {
        std::size_t wb = hi;
        for(std::size_t p = hi, j = nf; p-- > split;) {
          if(p >= split + ahead)
            internal::prefetch_for_write(&position_[order_[p - ahead]]);
          if(j > 0 && std::size_t(fill_pos[j - 1]) == p) {
            --j;
            continue;
          }
          move_slot(p, --wb);
        }
      });
    const std::size_t first_fill = split - nc, first_cut = first_fill + nf;
    const double fill_time = time_before_zero(first_fill);
    const double cut_time = time_after_zero(first_cut + nc);
    for(std::size_t j = 0; j < nf; ++j)
      put(first_fill + j, fill_cells[j], fill_time);
    for(std::size_t j = 0; j < nc; ++j)
      put(first_cut + j, cut_cells[j], cut_time);
    split_ = split - nc + nf;
  }

private:
  static constexpr Index invalid() { return std::numeric_limits<Index>::max(); }

  static void check_size(std::size_t n)
  {
    if(std::uint64_t(n) >= std::uint64_t(std::numeric_limits<Index>::max()))
      throw Invalid_input("filtration: " + std::to_string(n) + " cells do not fit in " +
                          std::to_string(8 * sizeof(Index)) + "-bit indices; use Filtration<std::uint64_t>");
  }

  template <class Range>
  std::vector<Index> sorted_positions(const Range& cells, bool negative) const
  {
    std::vector<Index> pos;
    pos.reserve(std::size(cells));
    for(const auto& c : cells) {
      if(std::uint64_t(c) >= std::uint64_t(size()))
        throw Invalid_input("migration: cell " + std::to_string(c) + " is out of range");
      const Index p = position_[std::size_t(c)];
      if(negative != (std::size_t(p) < split_))
        throw Invalid_input("migration: cell " + std::to_string(c) +
                            (negative ? " is cut but not negative" : " is filled but not positive"));
      pos.push_back(p);
    }
    std::sort(pos.begin(), pos.end());
    const auto dup = std::adjacent_find(pos.begin(), pos.end());
    if(dup != pos.end())
      throw Invalid_input("migration: cell " + std::to_string(order_[*dup]) + " is given twice");
    return pos;
  }

  void move_slot(std::size_t from, std::size_t to)
  {
    if(from == to)
      return;
    const Index c = order_[from];
    order_[to] = c;
    position_[c] = Index(to);
    if(single_)
      times32_[to] = times32_[from];
    else
      times64_[to] = times64_[from];
  }

  void put(std::size_t p, Index c, double t)
  {
    order_[p] = c;
    position_[c] = Index(p);
    if(single_)
      times32_[p] = float(t);
    else
      times64_[p] = t;
  }

  // A negative time not below the time of the cell before position p: half
  // of it (exact in binary floating point), or that time itself when halving
  // underflows to 0.
  double time_before_zero(std::size_t p) const
  {
    if(p == 0)
      return -double(std::numeric_limits<float>::min());
    const double t = time_at(p - 1), h = single_ ? double(float(t) / 2) : t / 2;
    return h < 0 ? h : t;
  }

  // A non-negative time not above the time of the cell at position p.
  double time_after_zero(std::size_t p) const
  {
    if(p >= size())
      return double(std::numeric_limits<float>::min());
    const double t = time_at(p), h = single_ ? double(float(t) / 2) : t / 2;
    return h > 0 ? h : t;
  }

  template <class Times>
  void set_times(const Times& times)
  {
    single_ = std::all_of(times.begin(), times.end(), [](double t) { return internal::is_float_exact(t); });
    times32_.clear();
    times64_.clear();
    if(single_)
      times32_.assign(times.begin(), times.end());
    else
      times64_.assign(times.begin(), times.end());
    split_ = std::size_t(std::partition_point(times.begin(), times.end(), [](double t) { return t < 0; }) -
                         times.begin());
  }

public:
  /// \cond SKIP_IN_MANUAL
  // Construction from arrays that the caller guarantees consistent: a
  // permutation, its inverse, and non-decreasing finite times per position.
  static Filtration from_trusted_arrays(std::vector<Index> order, std::vector<Index> position,
                                        std::vector<float> times32, std::vector<double> times64)
  {
    Filtration f;
    f.order_ = std::move(order);
    f.position_ = std::move(position);
    f.single_ = times64.empty();
    f.times32_ = std::move(times32);
    f.times64_ = std::move(times64);
    std::size_t lo = 0, hi = f.size();
    while(lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if(f.time_at(mid) < 0)
        lo = mid + 1;
      else
        hi = mid;
    }
    f.split_ = lo;
    return f;
  }
  /// \endcond

private:
  std::vector<Index> order_, position_;
  std::vector<float> times32_;
  std::vector<double> times64_;
  bool single_ = false;
  std::size_t split_ = 0;
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_FILTRATION_H
