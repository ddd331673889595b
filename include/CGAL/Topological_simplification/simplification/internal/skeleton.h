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
// Data: per side, one state word per cell (alive, protected, on-this-side,
// swept and waited-on flags, and the number of alive up-neighbours on the
// same side; a byte on cubical grids up to 3D, 32 bits otherwise), and the
// partner of each removed cell: on cubical grids a step code in the bits
// of the count, which a removed cell no longer needs, so that a removal
// writes no cache line besides the words that the collapse reads anyway;
// otherwise an id per cell. Each side reads and writes only its own words
// and the partners of its own cells, so the two collapses can run at the
// same time on two threads with the same result as one after the other;
// candidates come from a sweep in priority order plus a heap of the cells
// that an earlier removal made collapsible again. The sweep is memory
// bound (cells in priority order are scattered): positions are read only
// to rank several candidates or to push a swept cell on the heap.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_SKELETON_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_SKELETON_H

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/internal/incidence.h>
#include <CGAL/Topological_simplification/internal/lookahead.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <queue>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// The two sides of a collapse. The shape complex (`Background` false):
// negative cells; a simple pair is {facet, cell}; priorities are positions
// [0, split), the highest collapsed first. The background: positive cells
// with facets and co-facets swapped (the dual complex, read without building
// it); priorities are reversed positions, so the lowest positive position is
// collapsed first.
template <bool Background>
struct Collapse_side
{
  static constexpr int side = Background ? 1 : 0;
  template <class Complex, class F>
  static void up(const Complex& K, typename Complex::Cell c, F&& f) { for_each_incident<!Background>(K, c, f); }
  template <class Complex, class F>
  static void down(const Complex& K, typename Complex::Cell c, F&& f) { for_each_incident<Background>(K, c, f); }
  template <class Index>
  static bool contains(const Filtration<Index>& F, std::size_t c) { return F.is_negative(c) != Background; }
  template <class Index>
  static std::size_t number_of_cells(const Filtration<Index>& F)
  {
    return Background ? F.size() - F.number_of_negative_cells() : F.number_of_negative_cells();
  }
  template <class Index>
  static std::size_t priority(const Filtration<Index>& F, std::size_t c)
  {
    return Background ? F.size() - 1 - F.position(c) : F.position(c);
  }
  // The cell of priority `priority` (the inverse of priority()).
  template <class Index>
  static std::size_t cell(const Filtration<Index>& F, std::size_t priority)
  {
    return F.cell(Background ? F.size() - 1 - priority : priority);
  }
};
using Shape_side = Collapse_side<false>;
using Background_side = Collapse_side<true>;

// The state word of a cell: 32 bits in general; one byte on cubical grids
// of dimension <= 3, where a cell has at most 6 facets and 6 co-facets, so
// that the words that the collapse reads at random are 4 times denser.
// On a cubical grid of dimension D (`step_axes`), the partner of a removed
// cell is one step away along one axis: 2D codes of the axis and the sign.
template <class Complex>
struct Skeleton_state
{
  using type = std::uint32_t;
  static constexpr int step_axes = 0; // partners are ids
};
template <int D>
struct Skeleton_state<Cubical_complex<D>>
{
  using type = std::conditional_t<(2 * D <= 7), std::uint8_t, std::uint32_t>;
  static constexpr int step_axes = D;
};

// State of the collapses of both sides. With `StepAxes` > 0 (only for a
// cubical grid of that dimension, see Skeleton_state) the partners are
// step codes in the state words; otherwise ids in an array.
template <class Index, class State = std::uint32_t, int StepAxes = 0>
class Skeleton
{
  static_assert(std::is_unsigned<State>::value, "the state word is an unsigned integer");
  static constexpr int bits = int(8 * sizeof(State));
  static constexpr bool coded = StepAxes > 0;

public:
  // From the top: alive, protected, on this side (so that side tests read
  // the word that the collapse reads anyway instead of the filtration's
  // position array), passed by the sweep, waited on (an up-neighbour was
  // swept and found no facet to collapse with, see try_collapse()); the low
  // bits count the alive up-neighbours on the same side (in a removed cell
  // with step codes: the code of its partner, see step_code()).
  static constexpr State alive_bit = State(State(1) << (bits - 1)), protected_bit = State(State(1) << (bits - 2)),
                         on_side_bit = State(State(1) << (bits - 3)), swept_bit = State(State(1) << (bits - 4)),
                         waited_on_bit = State(State(1) << (bits - 5)), count_mask = State(waited_on_bit - 1);
  static_assert(2 * StepAxes <= int(count_mask), "the state word is too small for the step codes");
  static constexpr Index no_partner = std::numeric_limits<Index>::max();

  bool is_alive(std::size_t c) const { return (word(c) & alive_bit) != 0; }
  bool is_protected(std::size_t c) const { return (word(c) & protected_bit) != 0; }
  // Alive with no alive up-neighbour on its side.
  bool is_isolated(std::size_t c) const { return is_alive(c) && (word(c) & count_mask) == 0; }
  // The other cell of the removed pair of `c`, or no_partner.
  Index partner(std::size_t c) const
  {
    if constexpr(coded) {
      const int side = side_of(c);
      const State w = state_[side][c];
      const unsigned code = unsigned(w & count_mask);
      if((w & alive_bit) || code == 0)
        return no_partner;
      const std::uint64_t step = steps_[side][(code - 1) >> 1];
      return Index((code - 1) & 1u ? c + step : c - step);
    } else {
      return partner_[c];
    }
  }
  // Over both sides collapsed so far.
  std::size_t number_of_removed_pairs() const { return removed_pairs_[0] + removed_pairs_[1]; }
  std::size_t number_of_alive_cells() const { return alive_[0] + alive_[1]; }
  std::size_t memory_bytes() const
  {
    return (state_[0].capacity() + state_[1].capacity()) * sizeof(State) + partner_.capacity() * sizeof(Index);
  }

  // No arrays yet: for prepare_side() on both sides and reset_partners().
  Skeleton() = default;
  explicit Skeleton(const Filtration<Index>& F) { reset(F); }

  // Back to nothing collapsed, reusing the arrays.
  void reset(const Filtration<Index>& F)
  {
    reset_partners(F);
    reset_side<Shape_side>(F);
    reset_side<Background_side>(F);
  }

  // The part of the set-up that needs only the filtration: every cell of
  // both sides alive, with its count of alive up-neighbours. Algorithm 1
  // runs it beside the persistence computation; collapse() does it
  // otherwise. Once after construction or reset().
  template <class Complex>
  void count_up_neighbours(const Complex& K, const Filtration<Index>& F)
  {
    count<Shape_side>(K, F);
    count<Background_side>(K, F);
  }

  // The same set-up one side at a time, from any state (reset and counted),
  // so that the two sides can be prepared on two threads: each writes only
  // the words of its side. With reset_partners() (once, on either thread),
  // both sides prepared are the same as reset() then count_up_neighbours().
  template <class Side, class Complex>
  void prepare_side(const Complex& K, const Filtration<Index>& F)
  {
    reset_side<Side>(F);
    count<Side>(K, F);
  }
  // (Step codes need no array: a cell's word holds its code once removed.)
  void reset_partners(const Filtration<Index>& F)
  {
    if constexpr(coded)
      (void)F;
    else
      partner_.assign(F.size(), no_partner);
  }

  // Collapses both sides, each never removing a cell of its protected range;
  // on two threads when `two_threads` (falls back to one thread if the
  // second cannot be created). The result does not depend on it.
  template <class Complex, class ShapeProtected, class BackgroundProtected>
  void collapse_both(const Complex& K, const Filtration<Index>& F, const ShapeProtected& protect_shape,
                     const BackgroundProtected& protect_background, bool two_threads)
  {
    run_side_by_side(
      two_threads, [&]() { collapse<Shape_side>(K, F, protect_shape); },
      [&]() { collapse<Background_side>(K, F, protect_background); });
  }

  // The same, sweeping only the cells of `shape_region` and
  // `background_region` (see collapse_region()).
  template <class Complex, class ShapeProtected, class BackgroundProtected>
  void collapse_both_in_regions(const Complex& K, const Filtration<Index>& F, const ShapeProtected& protect_shape,
                                const BackgroundProtected& protect_background, const std::vector<Index>& shape_region,
                                const std::vector<Index>& background_region, bool two_threads)
  {
    run_side_by_side(
      two_threads, [&]() { collapse_region<Shape_side>(K, F, protect_shape, shape_region); },
      [&]() { collapse_region<Background_side>(K, F, protect_background, background_region); });
  }

  // Collapses the side `Side` of `F`, never removing a cell of `protect`
  // (cell ids of that side, any order, duplicates allowed). It reads and
  // writes the words of this side only. Once per side (after construction
  // or reset()).
  template <class Side, class Complex, class ProtectedRange>
  void collapse(const Complex& K, const Filtration<Index>& F, const ProtectedRange& protect)
  {
    initialize<Side>(K, F, protect);
    sweep<Side>(K, F, nullptr);
  }

  // A partial collapse: the sweep visits only the cells of `region` (of
  // this side, any order, duplicates allowed), so only they and the cells
  // that their removals make collapsible (none outside the region: only
  // swept cells are revived) are removed as the upper cell of a pair. Every
  // removal is still a simple pair of what is left that avoids the
  // protected cells, so generating sets and Proposition 5.1 hold as for the
  // full collapse; the skeleton is only larger away from the region. It
  // may be called again with other regions (the collapse goes on from where
  // it is); `protect` is read on the first call only.
  template <class Side, class Complex, class ProtectedRange>
  void collapse_region(const Complex& K, const Filtration<Index>& F, const ProtectedRange& protect,
                       const std::vector<Index>& region)
  {
    if(!initialized_[Side::side])
      initialize<Side>(K, F, protect);
    // A cell swept by an earlier call is skipped: a sweep ends with no swept
    // alive cell collapsible (each change that could make one so revives
    // it), so sweeping it again would change nothing. The priorities are
    // sorted and freed of duplicates through a bitmap: a third of the time
    // of a comparison sort on the regions of millions of cells of later
    // iterations, whose priorities are scattered.
    const std::vector<State>& state = state_[Side::side];
    std::vector<std::uint64_t> marked((F.size() + 63) / 64, 0);
    for(const Index c : region)
      if(!(state[std::size_t(c)] & swept_bit)) {
        const std::size_t p = Side::priority(F, std::size_t(c));
        marked[p >> 6] |= std::uint64_t(1) << (p & 63);
      }
    std::vector<std::size_t> priorities;
    priorities.reserve(region.size());
    for(std::size_t i = 0; i < marked.size(); ++i)
      for(std::uint64_t w = marked[i]; w != 0; w &= w - 1)
        priorities.push_back(64 * i + std::size_t(__builtin_ctzll(w)));
    sweep<Side>(K, F, &priorities);
  }

private:
  template <class Side>
  void reset_side(const Filtration<Index>& F)
  {
    std::vector<State>& s = state_[Side::side];
    s.clear();
    s.reserve(F.size()); // written once, not zeroed first
    for(std::size_t c = 0; c < F.size(); ++c)
      s.push_back(Side::contains(F, c) ? on_side_bit : State(0));
    removed_pairs_[Side::side] = alive_[Side::side] = 0;
    counted_[Side::side] = initialized_[Side::side] = false;
  }

  // Every cell of the side alive, with its count of alive up-neighbours
  // (unless count_up_neighbours() did it); the protected ones marked.
  template <class Side, class Complex, class ProtectedRange>
  void initialize(const Complex& K, const Filtration<Index>& F, const ProtectedRange& protect)
  {
    if(initialized_[Side::side])
      throw std::logic_error("Topological_simplification: a skeleton side collapsed twice without reset()");
    initialized_[Side::side] = true;
    if(!counted_[Side::side])
      count<Side>(K, F);
    std::vector<State>& state = state_[Side::side];
    for(const auto& c : protect)
      state[std::size_t(c)] |= protected_bit;
  }

  template <class Side, class Complex>
  void count(const Complex& K, const Filtration<Index>& F)
  {
    using Cell = typename Complex::Cell;
    if(counted_[Side::side])
      throw std::logic_error("Topological_simplification: a skeleton side counted twice without reset()");
    counted_[Side::side] = true;
    bind_steps<Side>(K);
    std::vector<State>& state = state_[Side::side];
    alive_[Side::side] += Side::number_of_cells(F);
    // In cell id order, not in priority order: the same words, written
    // with local instead of random accesses (the side bits it reads stay).
    const std::size_t n = state.size();
    for(std::size_t c = 0; c < n; ++c) {
      if(!(state[c] & on_side_bit))
        continue;
      std::uint32_t count = 0;
      Side::up(K, Cell(c), [&](Cell u) { count += (state[std::size_t(u)] & on_side_bit) ? 1u : 0u; });
      if(count > count_mask)
        throw std::logic_error("Topological_simplification: too many co-faces for the skeleton's state word");
      state[c] = State(on_side_bit | alive_bit | count);
    }
  }

  // The collapse from the initialized state: a sweep of the priorities
  // (all of them, or those of `order`, increasing) from the highest down; a
  // cell that becomes collapsible above the sweep goes to a max-heap of
  // priorities.
  template <class Side, class Complex>
  void sweep(const Complex& K, const Filtration<Index>& F, const std::vector<std::size_t>* order)
  {
    std::vector<State>& state = state_[Side::side];
    const std::size_t m = Side::number_of_cells(F);
    std::priority_queue<std::size_t> revived;
    // Counted here and added at the end: the counters of the two sides share
    // a cache line, which two threads writing at every removal would pass to
    // and fro (that made the two sweeps side by side up to 60 % slower than
    // one after the other).
    std::size_t removed = 0;
    std::size_t next = order ? order->size() : m; // entries below `next` are still to be swept
    auto sweep_priority = [&](std::size_t i) { return order ? (*order)[i] : i; };
    // A cell below the sweep is reached by the sweep anyway (or, outside
    // the region, never); one above it (exactly the swept ones) goes to the
    // heap. The swept bit says which without reading the cell's position.
    auto revive = [&](std::size_t c) {
      if(state[c] & swept_bit)
        revived.push(Side::priority(F, c));
    };
    while(next > 0 || !revived.empty()) {
      std::size_t p;
      if(!revived.empty() && (next == 0 || revived.top() > sweep_priority(next - 1))) {
        p = revived.top();
        revived.pop();
      } else {
        p = sweep_priority(--next);
        state[Side::cell(F, p)] |= swept_bit;
        if(next >= prefetch_distance)
          prefetch_ahead<Side>(K, F, state, Side::cell(F, sweep_priority(next - prefetch_distance)));
      }
      removed += try_collapse<Side>(K, F, state, Side::cell(F, p), revive) ? 1 : 0;
    }
    removed_pairs_[Side::side] += removed;
    alive_[Side::side] -= 2 * removed;
  }

  static constexpr std::size_t prefetch_distance = 16;

  // The sweep meets cells in priority order, scattered in memory: a few
  // steps ahead, fetch what try_collapse() reads or writes for `c` (its
  // word, its partner slot unless partners are step codes, and the words
  // and positions of its down-neighbours, the candidates that it ranks).
  // The words alone do not help; with the positions and the partner slot
  // the sweep takes about a third less time. Fetching, a few steps later
  // when their words have come, the positions of only the down-neighbours
  // that look like candidates made the sweep more than half again slower.
  template <class Side, class Complex>
  void prefetch_ahead(const Complex& K, const Filtration<Index>& F, const std::vector<State>& state,
                      std::size_t c) const
  {
    prefetch_for_write(&state[c]);
    if constexpr(!coded)
      prefetch_for_write(&partner_[c]);
    const Index* positions = F.positions().data();
    Side::down(K, typename Complex::Cell(c), [&](typename Complex::Cell d) {
      prefetch_for_write(&state[std::size_t(d)]);
      prefetch_for_read(positions + std::size_t(d));
    });
  }

  // The word of `c` on its own side.
  // The side of `c` (Side::side), and its word there.
  int side_of(std::size_t c) const
  {
    return (state_[Shape_side::side][c] & on_side_bit) ? Shape_side::side : Background_side::side;
  }
  State word(std::size_t c) const { return state_[side_of(c)][c]; }

  // Removes {phi, sigma} if sigma is isolated and unprotected and has an
  // alive unprotected down-neighbour phi whose only alive up-neighbour is
  // sigma (the one of highest priority among several). `revive` is called for
  // each cell that may have become collapsible. Returns whether it removed
  // the pair.
  template <class Side, class Complex, class Revive>
  bool try_collapse(const Complex& K, const Filtration<Index>& F, std::vector<State>& state, std::size_t sigma,
                    Revive&& revive)
  {
    using Cell = typename Complex::Cell;
    if((state[sigma] & (alive_bit | protected_bit | count_mask)) != alive_bit)
      return false;
    // Among the candidates (on this side, alive, unprotected, one alive
    // up-neighbour), the one of highest priority; positions are read only
    // when there are several.
    constexpr State candidate_mask = State(on_side_bit | alive_bit | protected_bit | count_mask);
    constexpr State candidate = State(on_side_bit | alive_bit | 1u);
    std::size_t phi = std::size_t(-1), best = 0;
    bool ranked = false;
    Side::down(K, Cell(sigma), [&](Cell d) {
      const std::size_t c = std::size_t(d);
      if((state[c] & candidate_mask) != candidate)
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
    if(phi == std::size_t(-1)) {
      // sigma waits for one of its facets to become a candidate: mark those
      // that still can (alive, unprotected, two or more alive
      // up-neighbours), so that only they look for sigma when it happens.
      constexpr State can_become = State(on_side_bit | alive_bit);
      Side::down(K, Cell(sigma), [&](Cell d) {
        const std::size_t c = std::size_t(d);
        if((state[c] & (can_become | protected_bit)) == can_become)
          state[c] |= waited_on_bit;
      });
      return false;
    }
    if constexpr(coded) { // the counts are not read once a cell is removed
      state[sigma] = State((state[sigma] & ~(alive_bit | count_mask)) | step_code<Side>(sigma, phi));
      state[phi] = State((state[phi] & ~(alive_bit | count_mask)) | step_code<Side>(phi, sigma));
    } else {
      state[sigma] &= State(~alive_bit);
      state[phi] &= State(~alive_bit);
      partner_[sigma] = Index(phi);
      partner_[phi] = Index(sigma);
    }
    constexpr State alive_here = State(on_side_bit | alive_bit);
    auto lose_up_neighbour = [&](Cell d) {
      const std::size_t c = std::size_t(d);
      if((state[c] & alive_here) != alive_here)
        return;
      const State count = State((state[c] & count_mask) - 1);
      state[c] = State((state[c] & ~count_mask) | count);
      if(count == 0) {
        revive(c); // c itself may now be collapsed
      } else if(count == 1 && (state[c] & waited_on_bit)) {
        // Its only alive up-neighbour may now collapse onto it. That matters
        // only for a swept one that found no candidate (an unswept one is
        // reached by the sweep, one with alive up-neighbours is revived when
        // it has none left), which marked c then: unmarked cells, nearly
        // all, skip the search, with the same result.
        Side::up(K, d, [&](Cell u) {
          if((state[std::size_t(u)] & alive_here) == alive_here)
            revive(std::size_t(u));
        });
      }
    };
    Side::down(K, Cell(sigma), lose_up_neighbour);
    Side::down(K, Cell(phi), lose_up_neighbour);
    return true;
  }

  // The steps of the grid (its Khalimsky strides), for the codes: a copy
  // per side, each written by its own side only (the two may be set up at
  // the same time).
  template <class Side, class Complex>
  void bind_steps(const Complex& K)
  {
    if constexpr(coded) {
      for(int a = 0; a < StepAxes; ++a)
        steps_[Side::side][std::size_t(a)] = std::uint64_t(K.strides()[std::size_t(a)]);
    } else {
      (void)K;
    }
  }

  // The code of the step from `from` to its facet or co-facet `to`: 1 + 2a
  // for -strides[a], 2 + 2a for +strides[a] (never 0: 0 means no partner).
  template <class Side>
  State step_code(std::size_t from, std::size_t to) const
  {
    const std::uint64_t d = to > from ? to - from : from - to;
    for(int a = 0; a < StepAxes; ++a)
      if(steps_[Side::side][std::size_t(a)] == d)
        return State(1 + 2 * a + (to > from ? 1 : 0));
    throw std::logic_error("Topological_simplification: a skeleton pair that is not one grid step apart");
  }

  std::vector<State> state_[2]; // indexed by Side::side
  std::vector<Index> partner_;  // without step codes
  std::array<std::uint64_t, (StepAxes > 0 ? StepAxes : 1)> steps_[2]{}; // indexed by Side::side
  std::size_t removed_pairs_[2] = {0, 0}, alive_[2] = {0, 0};
  bool counted_[2] = {false, false}, initialized_[2] = {false, false};
};

// The skeleton that Algorithm 1 uses on `Complex`.
template <class Complex, class Index>
using Skeleton_for = Skeleton<Index, typename Skeleton_state<Complex>::type, Skeleton_state<Complex>::step_axes>;

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_SKELETON_H
