// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Section 5.3: the skeleton K of the shape complex and the background
// skeleton of the positive cells, by collapsing simple pairs while never
// removing a protected cell (a cell of a generator, resp. co-generator, of an
// active pair). One routine serves both sides through a Side policy: on the
// shape side "up" is co-facets and the collapse goes from the highest
// position down (peeling the shape from its surface inward); on the
// background side "up" is facets and it goes from the lowest position up.
//
// Data: one state word per cell (alive, protected, side and swept flags, and
// the number of alive up-neighbours on the same side; a byte on cubical
// grids up to 3D, 32 bits otherwise) and one partner id per cell;
// candidates come from a sweep in priority order plus a heap of the cells
// that an earlier removal made collapsible again. The sweep is memory
// bound (cells in priority order are scattered): positions are read only
// to rank several candidates or to push a swept cell on the heap.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_SKELETON_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_SKELETON_H

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/filtration/Filtration.h>

#include <cstdint>
#include <limits>
#include <queue>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// The shape complex: negative cells; a simple pair is {facet, cell}.
// Priorities are positions [0, split), the highest collapsed first.
struct Shape_side
{
  template <class Complex, class F>
  static void up(const Complex& K, typename Complex::Cell c, F&& f) { K.for_each_cofacet(c, f); }
  template <class Complex, class F>
  static void down(const Complex& K, typename Complex::Cell c, F&& f) { K.for_each_facet(c, f); }
  template <class Index>
  static bool contains(const Filtration<Index>& F, std::size_t c) { return F.is_negative(c); }
  static constexpr int side = 0;
  template <class Index>
  static std::size_t number_of_cells(const Filtration<Index>& F) { return F.number_of_negative_cells(); }
  template <class Index>
  static std::size_t priority(const Filtration<Index>& F, std::size_t c) { return F.position(c); }
  template <class Index>
  static std::size_t cell(const Filtration<Index>& F, std::size_t priority) { return F.cell(priority); }
};

// The background: positive cells with facets and co-facets swapped (the dual
// complex, read without building it). Priorities are reversed positions, so
// the lowest positive position is collapsed first.
struct Background_side
{
  template <class Complex, class F>
  static void up(const Complex& K, typename Complex::Cell c, F&& f) { K.for_each_facet(c, f); }
  template <class Complex, class F>
  static void down(const Complex& K, typename Complex::Cell c, F&& f) { K.for_each_cofacet(c, f); }
  template <class Index>
  static bool contains(const Filtration<Index>& F, std::size_t c) { return !F.is_negative(c); }
  static constexpr int side = 1;
  template <class Index>
  static std::size_t number_of_cells(const Filtration<Index>& F) { return F.size() - F.number_of_negative_cells(); }
  template <class Index>
  static std::size_t priority(const Filtration<Index>& F, std::size_t c) { return F.size() - 1 - F.position(c); }
  template <class Index>
  static std::size_t cell(const Filtration<Index>& F, std::size_t priority) { return F.cell(F.size() - 1 - priority); }
};

// The state word of a cell: 32 bits in general; one byte on cubical grids
// of dimension <= 3, where a cell has at most 6 facets and 6 co-facets, so
// that the words that the collapse reads at random are 4 times denser.
template <class Complex>
struct Skeleton_state
{
  using type = std::uint32_t;
};
template <int D>
struct Skeleton_state<Cubical_complex<D>>
{
  using type = std::conditional_t<(2 * D <= 7), std::uint8_t, std::uint32_t>;
};

// State of the collapse of one side; cells of the other side are ignored.
template <class Index, class State = std::uint32_t>
class Skeleton
{
  static_assert(std::is_unsigned<State>::value, "the state word is an unsigned integer");
  static constexpr int bits = int(8 * sizeof(State));

public:
  // From the top: alive, protected, on the shape side, on the background
  // side (so that side tests read the word that the collapse reads anyway
  // instead of the filtration's position array), passed by the sweep; the
  // low bits count the alive up-neighbours on the same side.
  static constexpr State alive_bit = State(State(1) << (bits - 1)), protected_bit = State(State(1) << (bits - 2)),
                         swept_bit = State(State(1) << (bits - 5)), count_mask = State(swept_bit - 1);
  static constexpr Index no_partner = std::numeric_limits<Index>::max();

  bool is_alive(std::size_t c) const { return (state_[c] & alive_bit) != 0; }
  bool is_protected(std::size_t c) const { return (state_[c] & protected_bit) != 0; }
  // Alive with no alive up-neighbour on its side.
  bool is_isolated(std::size_t c) const { return is_alive(c) && (state_[c] & count_mask) == 0; }
  // The other cell of the removed pair of `c`, or no_partner.
  Index partner(std::size_t c) const { return partner_[c]; }
  // Over both sides collapsed so far.
  std::size_t number_of_removed_pairs() const { return removed_pairs_; }
  std::size_t number_of_alive_cells() const { return alive_; }
  std::size_t memory_bytes() const { return state_.capacity() * sizeof(State) + partner_.capacity() * sizeof(Index); }

  // Both sides share the arrays: they hold disjoint cells.
  explicit Skeleton(const Filtration<Index>& F) : partner_(F.size(), no_partner)
  {
    state_.reserve(F.size()); // written once, not zeroed first
    for(std::size_t c = 0; c < F.size(); ++c)
      state_.push_back(F.is_negative(c) ? side_bit<Shape_side>() : side_bit<Background_side>());
  }

  // Collapses the side `Side` of `F`, never removing a cell of `protect`
  // (cell ids, any order, duplicates allowed). Cells of the other side keep
  // their state.
  template <class Side, class Complex, class ProtectedRange>
  void collapse(const Complex& K, const Filtration<Index>& F, const ProtectedRange& protect)
  {
    using Cell = typename Complex::Cell;
    const std::size_t m = Side::number_of_cells(F);
    alive_ += m;
    // In cell id order, not in priority order: the same words, written
    // with local instead of random accesses (the side bits it reads stay).
    const std::size_t n = state_.size();
    for(std::size_t c = 0; c < n; ++c) {
      if(!on<Side>(c))
        continue;
      std::uint32_t count = 0;
      Side::up(K, Cell(c), [&](Cell u) { count += on<Side>(std::size_t(u)) ? 1u : 0u; });
      if(count > count_mask)
        throw std::logic_error("Topological_simplification: too many co-faces for the skeleton's state word");
      state_[c] = State(side_bit<Side>() | alive_bit | count);
      partner_[c] = no_partner;
    }
    for(const auto& c : protect)
      state_[std::size_t(c)] |= protected_bit;

    // Sweep the priorities from m - 1 down to 0; a cell that becomes
    // collapsible above the sweep goes to a max-heap of priorities.
    std::priority_queue<std::size_t> revived;
    std::size_t next = m; // priorities below `next` are still to be swept
    // A cell below the sweep is reached by the sweep anyway; one above it
    // (priority >= next, exactly the swept ones) goes to the heap. The
    // swept bit says which without reading the cell's position.
    auto revive = [&](std::size_t c) {
      if(state_[c] & swept_bit)
        revived.push(Side::priority(F, c));
    };
    while(next > 0 || !revived.empty()) {
      std::size_t p;
      if(!revived.empty() && (next == 0 || revived.top() >= next)) {
        p = revived.top();
        revived.pop();
      } else {
        p = --next;
        state_[Side::cell(F, p)] |= swept_bit;
        // The sweep reads cells in priority order, scattered in memory:
        // fetch the word of a cell a few steps ahead.
        if(next >= prefetch_distance)
          prefetch(&state_[Side::cell(F, next - prefetch_distance)]);
      }
      try_collapse<Side>(K, F, Side::cell(F, p), revive);
    }
  }

private:
  static constexpr std::size_t prefetch_distance = 16;
  static void prefetch(const void* p)
  {
#if defined(__GNUC__) || defined(__clang__)
    __builtin_prefetch(p, 1);
#else
    (void)p;
#endif
  }

  template <class Side>
  static constexpr State side_bit() { return State(State(1) << (bits - 3 - Side::side)); }
  template <class Side>
  bool on(std::size_t c) const { return (state_[c] & side_bit<Side>()) != 0; }

  // Removes {phi, sigma} if sigma is isolated and unprotected and has an
  // alive unprotected down-neighbour phi whose only alive up-neighbour is
  // sigma (the one of highest priority among several). `revive` is called for
  // each cell that may have become collapsible.
  template <class Side, class Complex, class Revive>
  void try_collapse(const Complex& K, const Filtration<Index>& F, std::size_t sigma, Revive&& revive)
  {
    using Cell = typename Complex::Cell;
    if((state_[sigma] & (alive_bit | protected_bit | count_mask)) != alive_bit)
      return;
    // Among the candidates (on this side, alive, unprotected, one alive
    // up-neighbour), the one of highest priority; positions are read only
    // when there are several.
    constexpr State candidate_mask = State(side_bit<Side>() | alive_bit | protected_bit | count_mask);
    constexpr State candidate = State(side_bit<Side>() | alive_bit | 1u);
    std::size_t phi = std::size_t(-1), best = 0;
    bool ranked = false;
    Side::down(K, Cell(sigma), [&](Cell d) {
      const std::size_t c = std::size_t(d);
      if((state_[c] & candidate_mask) != candidate)
        return;
      if(phi == std::size_t(-1)) {
        phi = c;
        return;
      }
      if(!ranked) {
        best = Side::priority(F, phi);
        ranked = true;
      }
      const std::size_t p = Side::priority(F, c);
      if(p > best) {
        phi = c;
        best = p;
      }
    });
    if(phi == std::size_t(-1))
      return;
    state_[sigma] &= State(~alive_bit);
    state_[phi] &= State(~alive_bit);
    partner_[sigma] = Index(phi);
    partner_[phi] = Index(sigma);
    ++removed_pairs_;
    alive_ -= 2;
    constexpr State alive_here = State(side_bit<Side>() | alive_bit);
    auto lose_up_neighbour = [&](Cell d) {
      const std::size_t c = std::size_t(d);
      if((state_[c] & alive_here) != alive_here)
        return;
      const State count = State((state_[c] & count_mask) - 1);
      state_[c] = State((state_[c] & ~count_mask) | count);
      if(count == 0) {
        revive(c); // c itself may now be collapsed
      } else if(count == 1) {
        // its only alive up-neighbour may now collapse onto it
        Side::up(K, d, [&](Cell u) {
          if((state_[std::size_t(u)] & alive_here) == alive_here)
            revive(std::size_t(u));
        });
      }
    };
    Side::down(K, Cell(sigma), lose_up_neighbour);
    Side::down(K, Cell(phi), lose_up_neighbour);
  }

  std::vector<State> state_;
  std::vector<Index> partner_;
  std::size_t removed_pairs_ = 0, alive_ = 0;
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_SKELETON_H
