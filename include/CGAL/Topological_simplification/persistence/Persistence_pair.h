// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One persistence pair (birth cell, death cell) or an essential class.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_PAIR_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_PAIR_H

#include <cstddef>
#include <limits>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationPersistence
/// A persistence pair of a filtration: the cell that creates a homology
/// class and the cell that kills it, or `essential()` for a class that
/// never dies.
template <class Index>
struct Persistence_pair
{
  Index birth;   ///< birth cell id
  Index death;   ///< death cell id, or `essential()`
  int dimension; ///< dimension of the birth cell (and of the class)

  /// The `death` of an essential class (one that never dies).
  static constexpr Index essential() { return std::numeric_limits<Index>::max(); }
  /// Whether the class never dies.
  bool is_essential() const { return death == essential(); }

  /// Same birth, death and dimension.
  friend bool operator==(const Persistence_pair& a, const Persistence_pair& b)
  {
    return a.birth == b.birth && a.death == b.death && a.dimension == b.dimension;
  }
  /// Not `==`.
  friend bool operator!=(const Persistence_pair& a, const Persistence_pair& b) { return !(a == b); }
};

/// \ingroup PkgTopologicalSimplificationPersistence
/// A read-only range of cell ids (a generator or co-generator), valid as
/// long as the `Persistence` object that returned it.
template <class Index>
class Cell_range
{
public:
  /// An empty range.
  Cell_range() = default;
  /// The `size` cells from `begin`.
  Cell_range(const Index* begin, std::size_t size) : begin_(begin), size_(size) {}
  /// The first cell.
  const Index* begin() const { return begin_; }
  /// Past the last cell.
  const Index* end() const { return begin_ + size_; }
  /// The number of cells.
  std::size_t size() const { return size_; }
  /// Whether there is no cell.
  bool empty() const { return size_ == 0; }
  /// The `i`-th cell.
  Index operator[](std::size_t i) const { return begin_[i]; }

private:
  const Index* begin_ = nullptr;
  std::size_t size_ = 0;
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_PAIR_H
