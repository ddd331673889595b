// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Section 5.3: generating sets. The cut of a birth cell isolated in the
// skeleton K is the smallest set of whole removed pairs that contains it and
// is closed under co-faces inside the shape; the fill of a death cell
// isolated in the background skeleton is the same on the positive cells with
// faces and co-faces swapped. Both are grown by one breadth-first search:
// every up-neighbour on the same side brings itself and its partner.
//
// Sets are stored one after the other (compressed rows), so thousands of
// candidates cost two vectors.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_GENERATING_SETS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_GENERATING_SETS_H

#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/simplification/internal/skeleton.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Sets of cells in compressed-row form.
template <class Index>
class Cell_sets
{
public:
  std::size_t size() const { return start_.size() - 1; }
  const Index* begin(std::size_t i) const { return cells_.data() + start_[i]; }
  const Index* end(std::size_t i) const { return cells_.data() + start_[i + 1]; }
  std::size_t size(std::size_t i) const { return start_[i + 1] - start_[i]; }
  std::size_t total_size() const { return cells_.size(); }
  std::vector<Index>& open() { return cells_; }        // append cells, then close()
  void close() { start_.push_back(cells_.size()); }
  std::size_t memory_bytes() const { return cells_.capacity() * sizeof(Index) + start_.capacity() * sizeof(std::size_t); }

private:
  std::vector<Index> cells_;
  std::vector<std::size_t> start_{0};
};

// A bit per cell, cleared after each use through the list of set bits.
class Cell_marker
{
public:
  explicit Cell_marker(std::size_t n) : bits_((n + 63) / 64, 0) {}
  bool test_and_set(std::size_t c)
  {
    std::uint64_t& w = bits_[c >> 6];
    const std::uint64_t b = std::uint64_t(1) << (c & 63);
    if(w & b)
      return true;
    w |= b;
    return false;
  }
  void reset(std::size_t c) { bits_[c >> 6] &= ~(std::uint64_t(1) << (c & 63)); }

private:
  std::vector<std::uint64_t> bits_;
};

// Appends the generating set of `seed` (isolated in `S`) to `out`.
template <class Side, class Complex, class Index, class State, int StepAxes>
void append_generating_set(const Complex& K, const Filtration<Index>& F, const Skeleton<Index, State, StepAxes>& S,
                           std::size_t seed, Cell_marker& marker, Cell_sets<Index>& out)
{
  using Cell = typename Complex::Cell;
  std::vector<Index>& cells = out.open();
  const std::size_t first = cells.size();
  marker.test_and_set(seed);
  cells.push_back(Index(seed));
  for(std::size_t i = first; i < cells.size(); ++i) {
    const Cell x = Cell(cells[i]);
    Side::up(K, x, [&](Cell u) {
      const std::size_t t = std::size_t(u);
      if(!Side::contains(F, t) || marker.test_and_set(t))
        return;
      cells.push_back(Index(t));
      // Up-neighbours of removed cells were removed before them, so every
      // cell reached here belongs to a removed pair.
      const Index partner = S.partner(t);
      if(partner == Skeleton<Index, State, StepAxes>::no_partner)
        throw std::logic_error("Topological_simplification: generating set reached a cell of the skeleton");
      if(!marker.test_and_set(std::size_t(partner)))
        cells.push_back(partner);
    });
  }
  for(std::size_t i = first; i < cells.size(); ++i)
    marker.reset(std::size_t(cells[i]));
  out.close();
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_GENERATING_SETS_H
