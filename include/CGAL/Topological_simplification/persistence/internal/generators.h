// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Canonical generators (the column of d after exhaustive reduction) and
// co-generators (the column of b after exhaustive reduction of the
// anti-transposed matrix) of the active pairs, from what the pair
// computation leaves: the partners, the twist passes' reducers of the middle
// dimensions and, for the union-find dimensions, the older root at each
// merge that made an active pair.
//  - dim 0: generator {a, b}, a the root of the older component at d;
//    co-generator = the edges leaving S, where S is the component of b in
//    the graph of death edges whose vertex is younger than b;
//  - dim n-1: dually, generator = the (n-1)-cells with exactly one
//    co-facet in S, S the component of d among top cells joined by birth
//    (n-1)-cells whose partner is older than d; co-generator {d, r}, r the
//    older root at the merge (omitted when it is the outside node);
//  - middle dimensions: exhaustive reduction of the column of d, starting
//    from its stored column of the twist pass and, for co-generators, a
//    lazy exhaustive reduction of the anti-transposed column of b that
//    computes, on demand, only the columns it needs (a needed column is
//    apparent exactly when the twist pass did not store its partner's).
// Generators and co-generators share no data that one of them writes, so
// they can be computed on two threads at the same time; co-generators,
// the longer of the two, are shared out through a Two_ended_range, so that
// the generator thread takes the last of them once its own work is done
// (each thread with its own lazy reducer: the results are canonical, the
// same whoever computes them).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_GENERATORS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_GENERATORS_H

#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/internal/incidence.h>
#include <CGAL/Topological_simplification/internal/phase_clock.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>
#include <CGAL/Topological_simplification/persistence/Persistence_pair.h>
#include <CGAL/Topological_simplification/persistence/internal/column_reduction.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// One list of cells per active pair, in the order of the active pairs'
// indices (their slots): list i is cells[offsets[i], offsets[i + 1]).
template <class Index>
struct Cell_lists
{
  std::vector<Index> cells;
  std::vector<std::size_t> offsets;

  Cell_range<Index> list(std::size_t slot) const
  {
    return Cell_range<Index>(cells.data() + offsets[slot], offsets[slot + 1] - offsets[slot]);
  }
  std::size_t memory_bytes() const
  {
    return cells.capacity() * sizeof(Index) + offsets.capacity() * sizeof(std::size_t);
  }
  std::size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  void append(Cell_range<Index> list)
  {
    if(offsets.empty())
      offsets.push_back(0);
    cells.insert(cells.end(), list.begin(), list.end());
    offsets.push_back(cells.size());
  }
};

// The lists of one Two_ended_range's slots, kept by the thread that
// computed them: `front` in increasing slot order from slot 0, `back` in
// decreasing order from the last slot; together, every slot once.
template <class Index>
struct Two_ended_lists
{
  Cell_lists<Index> front, back;
  // All lists in slot order.
  Cell_lists<Index> joined()
  {
    Cell_lists<Index> out = std::move(front);
    if(out.offsets.empty())
      out.offsets.push_back(0);
    out.cells.reserve(out.cells.size() + back.cells.size());
    for(std::size_t i = back.size(); i-- > 0;)
      out.append(back.list(i));
    out.cells.shrink_to_fit();
    back = {};
    return out;
  }
};

// What the lazy co-generator reduction stored and held at most.
struct Coreduction_statistics
{
  std::size_t columns = 0, entries = 0, peak_bytes = 0;
};

template <class Complex, class Index>
class Generators
{
public:
  using Pair = Persistence_pair<Index>;
  using Cell = typename Complex::Cell;
  static constexpr Index none() { return std::numeric_limits<Index>::max(); }

  // `root_at_merge`: (death edge or birth (n-1)-cell, older root) of the
  // active pairs of the union-find dimensions, sorted. `uf_0` and `uf_top`:
  // whether dimensions 0 and n-1 went through union-find. All must outlive
  // this object; `partner` is only read.
  Generators(const Complex& K, const Filtration<Index>& F, std::vector<Index>& partner,
             const Middle_dimension_reducers<Complex, Index>& reducers,
             const std::vector<std::pair<Index, Index>>& root_at_merge, bool uf_0, bool uf_top)
    : K_(K), order_(F.order()), position_(F.positions()), partner_(partner), reducers_(reducers),
      root_at_merge_(root_at_merge), n_(K.dimension()), uf_0_(uf_0), uf_top_(uf_top)
  {}

  // The generators of the active pairs `pairs[active[slot]]`; the slots of
  // the essential classes of dimension > 0 (which have none on a complex
  // that is not contractible) go to `unsupported`. Seconds per kind (see
  // kind()) are added to `seconds`.
  void generators(const std::vector<Pair>& pairs, const std::vector<std::size_t>& active, Cell_lists<Index>& out,
                  std::vector<std::size_t>& unsupported, double* seconds) const
  {
    Component_scratch scratch(order_.size());
    std::size_t next = 0;
    auto in_order = [&](std::size_t& slot) { return next < active.size() ? (slot = next++, true) : false; };
    lists(pairs, active, in_order, out, seconds,
          [&](std::size_t slot, const Pair& pr, int kind, std::vector<Index>& cells) {
            if(pr.is_essential()) {
              if(pr.dimension == 0)
                cells.push_back(pr.birth);
              else
                unsupported.push_back(slot);
            } else if(kind == 0) {
              cells.push_back(merge_root(pr.death));
              cells.push_back(pr.birth);
            } else if(kind == 1)
              boundary_of_component<true>(pr.death, scratch, cells);
            else
              reducers_.for_dimension(pr.dimension)->exhaustive(pr.death, cells);
          });
  }

  // The co-generators of the same pairs (empty for essential classes), of
  // the slots this thread takes from `slots` (from its front or its back),
  // into `out.front` or `out.back`. Two threads may call this at the same
  // time with the same `slots` and `out`, one from each end.
  void cogenerators(const std::vector<Pair>& pairs, const std::vector<std::size_t>& active,
                    Two_ended_range& slots, bool from_back, Two_ended_lists<Index>& out, double* seconds,
                    Coreduction_statistics& statistics) const
  {
    Component_scratch scratch(order_.size());
    std::unique_ptr<Coreducer> coreducer;
    auto take = [&](std::size_t& slot) { return slots.take(from_back, slot); };
    lists(pairs, active, take, from_back ? out.back : out.front, seconds,
          [&](std::size_t, const Pair& pr, int kind, std::vector<Index>& cells) {
            if(pr.is_essential()) {
              // no death, no positive cells: empty
            } else if(kind == 0)
              boundary_of_component<false>(pr.birth, scratch, cells);
            else if(kind == 1) {
              cells.push_back(pr.death);
              const Index r = merge_root(pr.birth);
              if(r != none())
                cells.push_back(r);
            } else {
              if(!coreducer)
                coreducer = make_coreducer();
              coreducer->exhaustive(pr.birth, cells);
              statistics.peak_bytes = std::max(statistics.peak_bytes, coreducer->memory_bytes());
            }
          });
    if(coreducer) {
      statistics.columns = coreducer->stored_columns();
      statistics.entries = coreducer->stored_entries();
    }
  }

private:
  using Coreducer = Column_reducer<Complex, Index, Cohomology_direction>;

  // The marks and the list of a breadth-first search over components; one
  // per thread.
  struct Component_scratch
  {
    std::vector<std::uint64_t> visited;
    std::vector<Index> component;
    explicit Component_scratch(std::size_t n) : visited((n + 64) / 64, 0) {}
    void mark(Index c) { visited[c >> 6] |= std::uint64_t(1) << (c & 63); }
    bool marked(Index c) const { return (visited[c >> 6] >> (c & 63)) & 1u; }
    void unmark_all()
    {
      for(Index c : component)
        visited[c >> 6] &= ~(std::uint64_t(1) << (c & 63));
    }
  };

  Index pos(Index c) const { return position_[c]; }

  // Kind of an active pair: dimension 0 by union-find, top dimension by
  // union-find, middle.
  int kind(const Pair& pr) const
  {
    return (pr.dimension == 0 && uf_0_) ? 0 : (uf_top_ && pr.dimension == n_ - 1) ? 1 : 2;
  }

  // One list of cells per slot that `next_slot(slot)` hands out (until it
  // returns false), in that order, each sorted by position:
  // `compute(slot, pair, kind, cells)` fills `cells`.
  template <class Next_slot, class Compute>
  void lists(const std::vector<Pair>& pairs, const std::vector<std::size_t>& active, Next_slot&& next_slot,
             Cell_lists<Index>& out, double* seconds, Compute&& compute) const
  {
    std::vector<Index> cells;
    out.offsets.assign(1, 0);
    Phase_clock clock;
    for(std::size_t slot; next_slot(slot);) {
      const Pair& pr = pairs[active[slot]];
      const int k = kind(pr);
      clock.restart();
      cells.clear();
      compute(slot, pr, k, cells);
      sort_by_position(cells);
      out.append(Cell_range<Index>(cells.data(), cells.size()));
      seconds[k] += clock.lap();
    }
  }

  void sort_by_position(std::vector<Index>& cells) const
  {
    std::sort(cells.begin(), cells.end(), [&](Index a, Index b) { return pos(a) < pos(b); });
  }

  Index merge_root(Index key_cell) const
  {
    const auto it =
      std::lower_bound(root_at_merge_.begin(), root_at_merge_.end(), std::make_pair(key_cell, Index(0)));
    return it != root_at_merge_.end() && it->first == key_cell ? it->second : none();
  }

  // S = the component of `start` over the links whose partner q lies
  // between them and `start` in the filtration (dual: the birth
  // (n-1)-cells s joining top cells, pos(s) < pos(q) < pos(start) for the
  // death top cell `start`; else the death edges e joining vertices,
  // pos(start) < pos(q) < pos(e) for the birth vertex `start`); then the
  // links with exactly one end in S (the boundary of S; links are co-facets
  // for dimension 0, facets for the dual, whose outside node ends every
  // (n-1)-cell with a single co-facet).
  template <bool Dual>
  void boundary_of_component(Index start, Component_scratch& scratch, std::vector<Index>& out) const
  {
    const Index ps = pos(start);
    auto crosses = [&](Index l) {
      const Index q = partner_[l];
      if(q == none())
        return false;
      return Dual ? pos(q) > pos(l) && pos(q) < ps : pos(q) < pos(l) && pos(q) > ps;
    };
    auto for_each_link = [&](Index x, auto&& f) {
      for_each_incident<!Dual>(K_, Cell(x), [&](Cell l) { f(Index(l)); });
    };
    auto other_end = [&](Index link, Index x) {
      Index y = none();
      for_each_incident<Dual>(K_, Cell(link), [&](Cell z) {
        if(Index(z) != x)
          y = Index(z);
      });
      return y; // none(): the outside node
    };
    std::vector<Index>& S = scratch.component;
    S.clear();
    S.push_back(start);
    scratch.mark(start);
    for(std::size_t i = 0; i < S.size(); ++i) {
      const Index x = S[i];
      for_each_link(x, [&](Index l) {
        if(!crosses(l))
          return;
        const Index y = other_end(l, x);
        if(y != none() && !scratch.marked(y)) {
          scratch.mark(y);
          S.push_back(y);
        }
      });
    }
    out.clear();
    for(const Index x : S)
      for_each_link(x, [&](Index l) {
        const Index y = other_end(l, x);
        if(y == none() || !scratch.marked(y))
          out.push_back(l);
      });
    scratch.unmark_all();
  }

  // The lazy reduction of the anti-transposed matrix: the columns it needs
  // are those of middle-dimension pairs, all found by the twist passes.
  std::unique_ptr<Coreducer> make_coreducer() const
  {
    std::unique_ptr<Coreducer> coreducer(new Coreducer(K_, order_, position_, partner_));
    coreducer->set_lazy();
    coreducer->set_apparent_oracle(reducers_.stored_bitmaps());
    return coreducer;
  }

  const Complex& K_;
  const std::vector<Index>& order_;
  const std::vector<Index>& position_;
  std::vector<Index>& partner_;
  const Middle_dimension_reducers<Complex, Index>& reducers_;
  const std::vector<std::pair<Index, Index>>& root_at_merge_;
  int n_;
  bool uf_0_, uf_top_;
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_GENERATORS_H
