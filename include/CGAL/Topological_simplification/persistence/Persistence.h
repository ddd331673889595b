// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Z/2 persistent homology of a filtered cell complex: all pairs (identical
// to a standard column reduction of the boundary matrix in filtration
// order), active pairs of the shape {f < 0}, their ranking, and canonical
// generators and co-generators of the active pairs.
//
// How:
//  - dimension 0: union-find over vertices and edges in filtration order,
//    elder rule;
//  - dimension n-1 (n = dimension of the complex, n >= 2): union-find over
//    top cells and (n-1)-cells in reverse order, with an outside node that
//    every (n-1)-cell with a single co-facet joins (the anti-transposed
//    matrix restricted to these two dimensions is a graph incidence
//    matrix). Falls back to reduction when an (n-1)-cell has more than two
//    co-facets;
//  - dimensions 1..n-2: apparent pairs first, found in cell id order
//    without building columns; then twist reduction (clearing by the pairs
//    of the dimension above) of the other columns, the non-apparent
//    reduced columns stored in one pool;
//  - the apparent pairs and dimension 0 run on a second thread, beside
//    dimension n-1, when the machine has one and the complex is large
//    (each writes the partners of its own cells only and none reads a
//    partner); the result is the same, bit for bit;
//  - the union-find nodes are compact on cubical grids (vertex ids, cube
//    indices: one entry per node, not per cell), each with the elder key
//    next to its parent; large cell-indexed arrays are advised for huge
//    pages (their accesses follow the filtration order, random in space).
//
// Generators and co-generators of the active pairs are computed from what
// the pair computation leaves, in internal/generators.h.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_H

#include <CGAL/Topological_simplification/complexes/cell_complex_traits.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/internal/lookahead.h>
#include <CGAL/Topological_simplification/internal/phase_clock.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>
#include <CGAL/Topological_simplification/persistence/Persistence_pair.h>
#include <CGAL/Topological_simplification/persistence/internal/apparent_pairs.h>
#include <CGAL/Topological_simplification/persistence/internal/column_reduction.h>
#include <CGAL/Topological_simplification/persistence/internal/generators.h>
#include <CGAL/Topological_simplification/persistence/internal/huge_pages.h>
#include <CGAL/Topological_simplification/persistence/internal/union_find.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationPersistence
/// What `Persistence` computes besides the pairs.
struct Persistence_options
{
  bool generators = true;   ///< canonical generators of the active pairs
  bool cogenerators = true; ///< canonical co-generators of the active pairs
  /// Dimensions 0 and n-1 by union-find (default). When false, every
  /// dimension goes through column reduction (a reference path for tests).
  bool use_union_find = true;
  /// Threads: 0 (default) for two on a machine that has them when the
  /// complex has 2^20 cells or more, else one. With two, the apparent pairs
  /// and the union-find of dimension 0 are found while the union-find of
  /// dimension n-1 runs (they share no data that one writes and another
  /// reads); the result is the same, bit for bit.
  std::size_t threads = 0;
  /// When false, `pairs()` holds the active pairs only (what Algorithm 1
  /// reads): one pass over the partners instead of two, and no list of the
  /// zero- and low-persistence pairs of the whole complex (12 bytes per pair
  /// with 32-bit indices, about 6 per cell).
  bool all_pairs = true;
};

namespace internal {

/// \cond SKIP_IN_MANUAL
// What only simplify() asks of a persistence computation.
struct Persistence_hooks
{
  // When false (with all_pairs false, on a contractible complex), the
  // union-find of dimension 0 is skipped and its only active pair is taken
  // to be the essential class of the cell at position 0 (when negative):
  // right exactly when the shape has at most one component. For callers
  // who know that, such as Algorithm 1 after an iteration that took every
  // minor 0-pair (Proposition 5.1), with an exact check at the end.
  bool dimension_0 = true;
  // Jobs of the caller's that need nothing of this computation (Algorithm
  // 1 sets up the two sides of its skeletons there): each runs once during
  // phase 1, taken in order by whichever of its two threads has finished
  // its share and the jobs it took before, so that they fill the wait for
  // the slower thread; with one thread, all after the first share. Jobs
  // may run at the same time as each other: they must not write the
  // complex or the filtration, nor what another job reads or writes.
  std::vector<std::function<void()>> beside_phase_1{};
};
/// \endcond

} // namespace internal

/// \ingroup PkgTopologicalSimplificationPersistence
/// Phase timings (seconds) and memory of a `Persistence` computation.
struct Persistence_statistics
{
  double setup_seconds = 0;       ///< dimensions per position, partner array
  double union_find_seconds = 0;  ///< dimensions 0 and n-1
  double apparent_seconds = 0;    ///< apparent pairs of the middle dimensions (beside dimension n-1)
  double reduction_seconds = 0;   ///< middle dimensions (or all, without union-find)
  double pairs_seconds = 0;       ///< pair list, activity, ranking
  double generators_seconds = 0;  ///< generators and co-generators
  /// Of which: dimension 0 (union-find), top dimension (union-find), middle
  /// generators (exhaustive reduction), middle co-generators (lazy
  /// anti-transposed reduction).
  double generator_seconds_by_kind[4] = {0, 0, 0, 0};
  double total_seconds = 0;           ///< everything
  std::size_t apparent_pairs = 0;     ///< pairs found without building a column
  std::size_t stored_columns = 0;     ///< reduced columns kept in the pool
  std::size_t stored_entries = 0;     ///< their total length
  std::size_t peak_bytes = 0;         ///< largest sum of this object's arrays at any phase
  std::size_t result_bytes = 0;       ///< bytes held after construction
};

template <class Complex, class Index>
class Persistence;

/// \ingroup PkgTopologicalSimplificationPersistence
/// The largest working arrays of a `Persistence` computation (a partner
/// and a dimension per cell, 5 bytes per cell with 32-bit indices), lent to
/// it and handed back when it ends. A caller that computes persistence
/// again and again on the same complex, as `simplify()` does once per
/// iteration, keeps one workspace: every computation after the first
/// reuses storage that is already allocated and faulted in, instead of
/// asking the kernel for fresh pages (for arrays of hundreds of megabytes
/// that can cost several times as much as filling them). The results do
/// not depend on it. One computation at a time.
template <class Index = std::uint32_t>
class Persistence_workspace
{
public:
  /// Bytes held between computations.
  std::size_t memory_bytes() const { return partners_.capacity() * sizeof(Index) + dimensions_.capacity(); }
  /// Frees the arrays.
  void clear()
  {
    std::vector<Index>().swap(partners_);
    std::vector<std::uint8_t>().swap(dimensions_);
  }

private:
  template <class, class>
  friend class Persistence;
  std::vector<Index> partners_;
  std::vector<std::uint8_t> dimensions_;
};

/// \ingroup PkgTopologicalSimplificationPersistence
/// Persistence pairs, active pairs and their generators for a filtration
/// `F` of a complex `K` (a model of `CellComplex`, with fewer than
/// `numeric_limits<Index>::max()` cells).
///
/// Generators and co-generators are returned as cell ids sorted by
/// increasing filtration position: a generator ends with its youngest cell
/// b, a co-generator starts with its oldest cell d.
template <class Complex, class Index = std::uint32_t>
class Persistence
{
public:
  using Pair = Persistence_pair<Index>;      ///< a persistence pair
  using Cell_span = Cell_range<Index>;      ///< a generator or co-generator
  using Cell = typename Complex::Cell;      ///< cell ids of the complex
  /// A cell id that stands for no cell.
  static constexpr Index none() { return std::numeric_limits<Index>::max(); }

  /// Computes the pairs of `F` (a filtration of `K`) and, as `options` say,
  /// the generators and co-generators of its active pairs. `K` and `F` must
  /// outlive this object.
  Persistence(const Complex& K, const Filtration<Index>& F, const Persistence_options& options = {})
    : Persistence(K, F, options, internal::Persistence_hooks(), nullptr)
  {}

  /// The same, with the working arrays borrowed from `workspace` (see
  /// `Persistence_workspace`) and handed back to it at the end.
  Persistence(const Complex& K, const Filtration<Index>& F, const Persistence_options& options,
              Persistence_workspace<Index>& workspace)
    : Persistence(K, F, options, internal::Persistence_hooks(), &workspace)
  {}

  /// \cond SKIP_IN_MANUAL
  // With what only simplify() needs (see internal::Persistence_hooks).
  Persistence(const Complex& K, const Filtration<Index>& F, const Persistence_options& options,
              const internal::Persistence_hooks& hooks, Persistence_workspace<Index>* workspace = nullptr)
    : K_(K), F_(F), options_(options), dimension_0_(hooks.dimension_0), workspace_(workspace)
  {
    check_cell_complex<Complex>();
    compute(hooks);
  }
  /// \endcond

  /// All pairs (zero-persistence ones too) and essential classes, sorted by
  /// birth cell id; only the active ones when `Persistence_options::all_pairs`
  /// is false.
  const std::vector<Pair>& pairs() const { return pairs_; }
  /// The time of the birth cell.
  double birth_time(const Pair& p) const { return F_.time(p.birth); }
  /// The time of the death cell, `+infinity` for an essential class.
  double death_time(const Pair& p) const
  {
    return p.is_essential() ? std::numeric_limits<double>::infinity() : F_.time(p.death);
  }
  /// Death time minus birth time (`+infinity` for an essential class).
  double persistence(const Pair& p) const
  {
    return p.is_essential() ? std::numeric_limits<double>::infinity() : death_time(p) - birth_time(p);
  }
  /// f(b) < 0 and (essential or f(d) >= 0): the class lives in the shape
  /// {f < 0} and dies outside it.
  bool is_active(const Pair& p) const
  {
    return F_.is_negative(p.birth) && (p.is_essential() || !F_.is_negative(p.death));
  }
  /// Indices into `pairs()` of the active k-pairs, most persistent first,
  /// ties by birth cell id ascending.
  const std::vector<std::size_t>& active_pairs(int k) const
  {
    static const std::vector<std::size_t> nothing;
    return k >= 0 && std::size_t(k) < active_.size() ? active_[std::size_t(k)] : nothing;
  }
  /// Active pairs per dimension 0..n: the Betti numbers of the shape.
  std::vector<std::size_t> betti_numbers() const
  {
    std::vector<std::size_t> b(active_.size());
    for(std::size_t k = 0; k < b.size(); ++k)
      b[k] = active_[k].size();
    return b;
  }
  /// The canonical generator of the active pair `pairs()[i]`: a Z/2 cycle
  /// of shape cells whose youngest cell is the birth cell, sorted by
  /// filtration position.
  /// \throws Invalid_input when the pair is not active or generators were not requested.
  Cell_span generator(std::size_t i) const { return span(i, generators_, options_.generators, "generator"); }
  /// The canonical co-generator of the active pair `pairs()[i]`: a cocycle
  /// of positive cells whose oldest cell is the death cell, sorted by
  /// filtration position (empty for an essential class).
  Cell_span cogenerator(std::size_t i) const
  {
    return span(i, cogenerators_, options_.cogenerators, "co-generator");
  }
  /// Whether dimensions 0 and n-1 went through union-find.
  bool used_union_find_dimension_0() const { return uf0_; }
  /// Whether dimension n-1 went through union-find.
  bool used_union_find_top_dimension() const { return uf_top_; }
  /// Time per phase and memory.
  const Persistence_statistics& statistics() const { return stats_; }
  /// Bytes held by this object (pairs, rankings, generators).
  std::size_t memory_bytes() const { return stats_.result_bytes; }

private:
  Cell_span span(std::size_t i, const internal::Cell_lists<Index>& lists, bool requested, const char* what) const
  {
    if(!requested)
      throw Invalid_input(std::string("persistence: ") + what + "s were not requested (Persistence_options)");
    if(i >= pairs_.size())
      throw Invalid_input(std::string("persistence: pair index ") + std::to_string(i) + " out of range");
    const auto it = std::lower_bound(active_sorted_.begin(), active_sorted_.end(), i);
    if(it == active_sorted_.end() || *it != i)
      throw Invalid_input(std::string("persistence: pair ") + std::to_string(i) +
                          " is not active; only active pairs have a " + what);
    const std::size_t slot = std::size_t(it - active_sorted_.begin());
    if(&lists == &generators_ && std::binary_search(unsupported_gen_.begin(), unsupported_gen_.end(), slot))
      throw Invalid_input(std::string("persistence: no ") + what + " for the essential class of pair " +
                          std::to_string(i) + " in dimension > 0 (the complex is not contractible)");
    return lists.list(slot);
  }

  // Dimension per position (read only once set, by every phase).
  int dim_at(std::size_t p) const { return int(dim_at_position_[p]); }
  // Whether the column at position p was paired in phase 1 (the death of an
  // apparent pair, or an (n-1)-cell paired by the top dimension): the twist
  // pass skips it without reading its partner (a random access).
  bool paired_in_phase_1(const std::vector<std::uint64_t>& apparent_at, Index p) const
  {
    const std::uint64_t w = apparent_at[p >> 6] | (cleared_at_.empty() ? 0 : cleared_at_[p >> 6]);
    return (w >> (p & 63)) & 1u;
  }
  Index pos(Index c) const { return position_[c]; }
  bool use_two_threads() const { return internal::use_second_thread(std::uint64_t(N_), options_.threads); }

  void note_memory(std::size_t extra)
  {
    std::size_t b = dim_at_position_.capacity() + partner_.capacity() * sizeof(Index) + extra;
    stats_.peak_bytes = std::max(stats_.peak_bytes, b);
  }
  std::size_t result_arrays_bytes() const
  {
    std::size_t b = generators_.memory_bytes() + cogenerators_.memory_bytes() +
                    active_sorted_.capacity() * sizeof(std::size_t);
    for(const auto& a : active_)
      b += a.capacity() * sizeof(std::size_t);
    return b;
  }

  // The phases, each timed by one clock: set-up, phase 1 (union-find and
  // apparent pairs), phase 2 (twist reduction), pairs, generators; then the
  // working arrays go back.
  void compute(const internal::Persistence_hooks& hooks)
  {
    internal::Phase_clock clock;
    set_up();
    stats_.setup_seconds = clock.lap();
    note_memory(0);
    std::vector<std::uint64_t> apparent_at; // positions of the deaths of apparent pairs
    phase_1(hooks, apparent_at);
    clock.restart(); // phase 1 is timed on its threads
    reduce_middle_dimensions(apparent_at);
    stats_.reduction_seconds = clock.lap();
    build_pairs();
    stats_.pairs_seconds = clock.lap();
    note_memory(reducers_.memory_bytes() + pairs_.capacity() * sizeof(Pair));
    if(options_.generators || options_.cogenerators)
      compute_generators();
    stats_.generators_seconds = clock.lap();
    note_memory(reducers_.memory_bytes() + pairs_.capacity() * sizeof(Pair) + result_arrays_bytes());
    hand_back();
    stats_.total_seconds = clock.total_seconds();
  }

  // Checks the sizes; the dimension per position; the partners, none yet.
  void set_up()
  {
    const std::size_t n_cells = F_.size();
    if(std::uint64_t(K_.number_of_cells()) != std::uint64_t(n_cells))
      throw Invalid_input("persistence: the filtration has " + std::to_string(n_cells) + " cells but the complex has " +
                          std::to_string(K_.number_of_cells()));
    if(std::uint64_t(n_cells) >= std::uint64_t(none()))
      throw Invalid_input("persistence: too many cells for the index type");
    N_ = Index(n_cells);
    n_ = K_.dimension();
    if(workspace_) {
      dim_at_position_.swap(workspace_->dimensions_);
      partner_.swap(workspace_->partners_);
    }
    internal::assign_with_huge_pages(dim_at_position_, n_cells, std::uint8_t(0));
    for(std::size_t p = 0; p < n_cells; ++p)
      dim_at_position_[p] = static_cast<std::uint8_t>(K_.cell_dimension(Cell(order_[p])));
    // Random accesses in every phase: huge pages (a hint). Collapsing the
    // filtration's arrays after the fact (MADV_COLLAPSE) costs about as
    // much as it saves here; the filtration could advise them before its
    // first touch instead.
    internal::assign_with_huge_pages(partner_, n_cells, none());
    active_.assign(std::size_t(std::max(n_, 0)) + 1, {});
  }

  // Phase 1, on two threads: the top dimension by union-find on one; on
  // the other the apparent pairs of the middle dimensions (found in cell
  // id order, local reads) and then dimension 0. Each writes the partners
  // of its own cells only (positive (n-1)-cells and top cells; negative
  // middle cells of apparent pairs and their facets; vertices and the
  // edges that join two components) and its own marks, and none reads a
  // partner. The caller's jobs (Persistence_hooks::beside_phase_1) go to
  // whichever thread is free.
  void phase_1(const internal::Persistence_hooks& hooks, std::vector<std::uint64_t>& apparent_at)
  {
    const int reduce_to = options_.use_union_find ? 1 : 0;
    const bool with_top = n_ >= 2 && options_.use_union_find;
    if(!dimension_0_ && (options_.all_pairs || !options_.use_union_find || n_ < 2))
      throw Invalid_input("persistence: dimension 0 can be skipped only with all_pairs = false, union-find, "
                          "and a complex of dimension 2 or more");
    const bool with_uf0 = options_.use_union_find && n_ >= 1 && dimension_0_;
    std::vector<std::pair<Index, Index>> uf0_roots;
    std::size_t uf0_bytes = 0;
    double top_seconds = 0, uf0_seconds = 0;
    auto below_top = [&](int highest_column_dimension) {
      internal::Phase_clock clock;
      stats_.apparent_pairs = mark_apparent_pairs(reduce_to + 1, highest_column_dimension, apparent_at);
      stats_.apparent_seconds = clock.lap();
      if(with_uf0) {
        uf0_roots.clear();
        uf0_bytes = dimension_0_union_find(uf0_roots);
        uf0_seconds = clock.lap();
      }
    };
    std::atomic<std::size_t> next_caller_job{0};
    auto caller_work = [&]() {
      const auto& jobs = hooks.beside_phase_1;
      for(std::size_t j; (j = next_caller_job.fetch_add(1)) < jobs.size();)
        if(jobs[j])
          jobs[j]();
    };
    internal::run_side_by_side(
      with_top && use_two_threads(),
      [&]() {
        if(with_top) {
          const internal::Phase_clock clock;
          uf_top_ = top_dimension_union_find();
          top_seconds = clock.seconds();
        }
        caller_work();
      },
      [&]() {
        below_top(with_top ? n_ - 1 : n_);
        caller_work();
      });
    if(with_top && !uf_top_) { // not a pseudo-manifold: the top dimension is reduced too, from a clean start
      std::fill(partner_.begin(), partner_.end(), none());
      std::vector<std::uint64_t>().swap(cleared_at_);
      root_at_merge_.clear();
      below_top(n_);
    }
    stats_.union_find_seconds = top_seconds + uf0_seconds;
    note_memory(uf0_bytes + (apparent_at.capacity() + cleared_at_.capacity()) * sizeof(std::uint64_t));
    if(with_uf0) {
      root_at_merge_.insert(root_at_merge_.end(), uf0_roots.begin(), uf0_roots.end());
      uf0_ = true;
    }
  }

  // Phase 2: the twist reduction of the middle dimensions, from high to low
  // (the births of each pass clear columns of the next), skipping the
  // columns paired in phase 1, which read as another dimension.
  void reduce_middle_dimensions(std::vector<std::uint64_t>& apparent_at)
  {
    const int reduce_to = options_.use_union_find ? 1 : 0;
    const int reduce_from = uf_top_ ? n_ - 2 : n_ - 1;
    for(int k = reduce_from; k >= reduce_to; --k) {
      reducers_.add(k, K_, order_, position_, partner_).reduce_dimension(k + 1, [&](Index p) {
        return paired_in_phase_1(apparent_at, p) ? -1 : int(dim_at_position_[p]);
      });
      note_memory(reducers_.memory_bytes() + (apparent_at.capacity() + cleared_at_.capacity()) * sizeof(std::uint64_t));
    }
    std::vector<std::uint64_t>().swap(apparent_at);
    std::vector<std::uint64_t>().swap(cleared_at_);
    stats_.stored_columns += reducers_.stored_columns();
    stats_.stored_entries += reducers_.stored_entries();
  }

  // What a union-find step of `cell`, between the nodes `ends`, reads first.
  template <class Union_find>
  void prefetch_merge(const Union_find& uf, const Index ends[2], Index cell) const
  {
    uf.prefetch(ends[0]);
    uf.prefetch(ends[1]);
    internal::prefetch_for_write(&partner_[cell]);
  }

  // Dimension 0: vertices and edges in filtration order, elder rule. Roots
  // keep the position of their oldest vertex. The (death edge, older root)
  // of the active pairs go to `roots`; returns the bytes of its union-find.
  // Writes no member but the partners of vertices and of death edges (see
  // phase_1()).
  std::size_t dimension_0_union_find(std::vector<std::pair<Index, Index>>& roots)
  {
    const internal::Union_find_nodes<Complex, Index> nodes(K_);
    const std::size_t nv = nodes.vertex_count();
    internal::Keyed_union_find<Index> uf(nv);
    for(std::size_t v = 0; v < nv; ++v) // vertex (or cell) order: local reads
      uf.init(Index(v), pos(Index(nodes.vertex_cell(Index(v)))));
    const Index split = Index(F_.number_of_negative_cells());
    // As in the top dimension: edges decoded a few steps ahead.
    struct Edge
    {
      Index p, e, ends[2];
    };
    Index q = 0;
    internal::with_lookahead<Edge>(
      [&](Edge& x) {
        for(; q < N_; ++q) {
          if(dim_at(q) != 1)
            continue;
          x.p = q;
          x.e = order_[q++];
          x.ends[0] = x.ends[1] = none();
          const int m = internal::edge_end_nodes(K_, nodes, Cell(x.e), x.ends);
          if(m != 2)
            throw Invalid_input("persistence: edge " + std::to_string(x.e) + " has " + std::to_string(m) +
                                " facets; union-find needs two");
          prefetch_merge(uf, x.ends, x.e);
          return true;
        }
        return false;
      },
      [&](const Edge& x) {
        Index a = uf.find(x.ends[0]), b = uf.find(x.ends[1]);
        if(a == b)
          return;
        if(uf.key(a) > uf.key(b))
          std::swap(a, b); // a older
        const Index pb = uf.key(b);
        uf.link(b, a);
        const Index bc = Index(nodes.vertex_cell(b));
        partner_[bc] = x.e;
        partner_[x.e] = bc;
        if(pb < split && x.p >= split)
          roots.emplace_back(x.e, Index(nodes.vertex_cell(a)));
      });
    return uf.memory_bytes();
  }

  // The apparent pairs (r, c) with c of dimension lo..hi: r the youngest
  // facet of c and c the oldest co-facet of r. They are pairs of the
  // reduction (no earlier column can reach r), so their partners are set
  // here and the twist passes skip the positions of c, marked in `at`.
  // Reads positions only; writes the partners of these cells only. Returns
  // their number.
  std::size_t mark_apparent_pairs(int lo, int hi, std::vector<std::uint64_t>& at)
  {
    at.assign((std::size_t(N_) + 64) / 64, 0);
    if(lo > hi)
      return 0;
    return internal::for_each_apparent_pair(K_, position_.data(), lo, hi, [&](Index r, Index c) {
      partner_[r] = c;
      partner_[c] = r;
      const Index pc = pos(c);
      at[pc >> 6] |= std::uint64_t(1) << (pc & 63);
    });
  }

  // Dimension n-1 by duality. Runs first; returns false when some
  // (n-1)-cell has more than two co-facets (partners then need a reset, see
  // phase_1()). Roots keep the position of their youngest top cell (the
  // oldest in the reversed order); the outside node is older than all.
  bool top_dimension_union_find()
  {
    const internal::Union_find_nodes<Complex, Index> nodes(K_);
    const std::size_t nt = nodes.top_count();
    const Index outside = Index(nt);
    internal::Keyed_union_find<Index> uf(nt + 1);
    note_memory(uf.memory_bytes());
    const Index outside_key = N_; // above every position
    for(std::size_t t = 0; t < nt; ++t) {
      const Index c = Index(nodes.top_cell(Index(t)));
      // Generic complexes: every cell is a node, only top cells are used.
      uf.init(Index(t), std::size_t(c) < std::size_t(N_) && K_.cell_dimension(Cell(c)) == n_ ? pos(c) : Index(0));
    }
    uf.init(outside, outside_key);
    cleared_at_.assign((std::size_t(N_) + 64) / 64, 0);
    const Index split = Index(F_.number_of_negative_cells());
    // The first read of a node is a cache miss: the (n-1)-cells are decoded
    // a few steps ahead and their nodes and partner slots fetched.
    struct Face
    {
      Index p, s, ends[2];
      int m;
    };
    Index q = N_;
    bool manifold = true;
    internal::with_lookahead<Face>(
      [&](Face& e) {
        while(q > 0) { // not called again once it returned false
          if(dim_at(--q) != n_ - 1)
            continue;
          e.p = q;
          e.s = order_[q];
          e.m = internal::dual_edge_end_nodes(K_, nodes, Cell(e.s), outside, e.ends);
          if(e.m > 2) { // not a pseudo-manifold: reduction instead (phase_1() resets what was written)
            manifold = false;
            return false;
          }
          prefetch_merge(uf, e.ends, e.s);
          return true;
        }
        return false;
      },
      [&](const Face& e) {
        if(!manifold || e.m == 0) // zero column in the anti-transposed matrix
          return;
        Index a = uf.find(e.ends[0]), b = uf.find(e.ends[1]);
        if(a == b)
          return;
        if(uf.key(a) < uf.key(b))
          std::swap(a, b); // a older in the reversed order; b (a top cell) dies
        uf.link(b, a);
        const Index bc = Index(nodes.top_cell(b));
        partner_[e.s] = bc;
        partner_[bc] = e.s;
        cleared_at_[e.p >> 6] |= std::uint64_t(1) << (e.p & 63);
        if(e.p < split && pos(bc) >= split)
          root_at_merge_.emplace_back(e.s, a == outside ? none() : Index(nodes.top_cell(a)));
      });
    return manifold;
  }

  // In cell id order: partners are neighbours, so the accesses stay local.
  // Two threads take half of the cells each (all pairs: counted first, so
  // that each writes its own part of the list in place).
  void build_pairs()
  {
    const std::size_t split = F_.number_of_negative_cells();
    const bool all = options_.all_pairs, skip_0 = !dimension_0_;
    const Index first = N_ > 0 ? order_[0] : none();
    // Whether cell c, of partner d, is the birth of a listed pair. An active
    // birth is negative, and a positive partner comes after it. Without
    // dimension 0, vertices and the edges that would join components have
    // no partner: of those only the first cell, the essential class, is kept.
    auto listed = [&](Index c, Index d) {
      if(all)
        return d == none() || pos(d) > pos(c);
      if(std::size_t(pos(c)) >= split)
        return false;
      if(d != none())
        return std::size_t(pos(d)) >= split;
      return !skip_0 || c == first || K_.cell_dimension(Cell(c)) > 1;
    };
    auto pair_of = [&](Index c, Index d) {
      return Pair{c, d == none() ? Pair::essential() : d, K_.cell_dimension(Cell(c))};
    };
    const bool two = use_two_threads();
    if(all) {
      std::size_t count[2] = {0, 0};
      internal::for_two_halves(two, std::size_t(N_), [&](std::size_t begin, std::size_t end) {
        std::size_t n = 0;
        for(Index c = Index(begin); c < Index(end); ++c)
          n += listed(c, partner_[c]) ? 1 : 0;
        count[begin == 0 ? 0 : 1] = n;
      });
      pairs_.reserve(count[0] + count[1]);
      internal::advise_huge_pages(pairs_.data(), pairs_.capacity() * sizeof(Pair), false); // fewer page faults
      pairs_.resize(count[0] + count[1]);
      internal::for_two_halves(two, std::size_t(N_), [&](std::size_t begin, std::size_t end) {
        Pair* out = pairs_.data() + (begin == 0 ? 0 : count[0]);
        for(Index c = Index(begin); c < Index(end); ++c) {
          const Index d = partner_[c];
          if(listed(c, d))
            *out++ = pair_of(c, d);
        }
      });
    } else {
      std::vector<Pair> second_half;
      internal::for_two_halves(two, std::size_t(N_), [&](std::size_t begin, std::size_t end) {
        std::vector<Pair>& out = begin == 0 ? pairs_ : second_half;
        for(Index c = Index(begin); c < Index(end); ++c) {
          const Index d = partner_[c];
          if(listed(c, d))
            out.push_back(pair_of(c, d));
        }
      });
      pairs_.insert(pairs_.end(), second_half.begin(), second_half.end());
      pairs_.shrink_to_fit();
    }
    rank_active_pairs(split);
  }

  // The active pairs of `pairs_` per dimension, most persistent first.
  void rank_active_pairs(std::size_t split)
  {
    std::vector<std::size_t> second_half;
    internal::for_two_halves(use_two_threads(), pairs_.size(), [&](std::size_t begin, std::size_t end) {
      std::vector<std::size_t>& out = begin == 0 ? active_sorted_ : second_half;
      for(std::size_t i = begin; i < end; ++i)
        if(std::size_t(pos(pairs_[i].birth)) < split && is_active(pairs_[i]))
          out.push_back(i);
    });
    active_sorted_.insert(active_sorted_.end(), second_half.begin(), second_half.end());
    for(const std::size_t i : active_sorted_)
      active_[std::size_t(pairs_[i].dimension)].push_back(i);
    for(auto& list : active_)
      std::sort(list.begin(), list.end(), [&](std::size_t a, std::size_t b) {
        const double pa = persistence(pairs_[a]), pb = persistence(pairs_[b]);
        if(pa != pb)
          return pa > pb;
        return pairs_[a].birth < pairs_[b].birth;
      });
  }

  // Generators and co-generators are independent computations that only
  // read the pairs and the twist passes' stored columns (the homology
  // reducers need no new column: every column they lack is apparent), so
  // they run on two threads when there are two, each with its own scratch;
  // the generator thread, done first, then takes co-generators from the
  // back of the list.
  void compute_generators()
  {
    std::sort(root_at_merge_.begin(), root_at_merge_.end());
    const internal::Generators<Complex, Index> G(K_, F_, partner_, reducers_, root_at_merge_, uf0_, uf_top_);
    double gen_seconds[3] = {0, 0, 0}, cogen_seconds[2][3] = {{0, 0, 0}, {0, 0, 0}};
    internal::Coreduction_statistics coreduction[2];
    internal::Two_ended_range cogenerator_slots(active_sorted_.size());
    internal::Two_ended_lists<Index> cogenerators;
    const bool two = options_.generators && options_.cogenerators && use_two_threads();
    internal::run_side_by_side(
      two,
      [&]() {
        if(options_.generators)
          G.generators(pairs_, active_sorted_, generators_, unsupported_gen_, gen_seconds);
        if(options_.cogenerators && two)
          G.cogenerators(pairs_, active_sorted_, cogenerator_slots, true, cogenerators, cogen_seconds[1],
                         coreduction[1]);
      },
      [&]() {
        if(options_.cogenerators)
          G.cogenerators(pairs_, active_sorted_, cogenerator_slots, false, cogenerators, cogen_seconds[0],
                         coreduction[0]);
      });
    if(options_.cogenerators)
      cogenerators_ = cogenerators.joined();
    for(int kind = 0; kind < 3; ++kind) {
      stats_.generator_seconds_by_kind[kind] += gen_seconds[kind];
      stats_.generator_seconds_by_kind[kind == 2 ? 3 : kind] += cogen_seconds[0][kind] + cogen_seconds[1][kind];
    }
    note_memory(reducers_.memory_bytes() + coreduction[0].peak_bytes + coreduction[1].peak_bytes +
                pairs_.capacity() * sizeof(Pair) + result_arrays_bytes() +
                2 * ((std::size_t(N_) + 64) / 64) * sizeof(std::uint64_t));
    generators_.cells.shrink_to_fit();
    for(const auto& c : coreduction) {
      stats_.stored_columns += c.columns;
      stats_.stored_entries += c.entries;
    }
  }

  // The working arrays go back to the workspace (or are freed); what is
  // left is the result.
  void hand_back()
  {
    reducers_.clear();
    if(workspace_) {
      workspace_->partners_.swap(partner_);
      workspace_->dimensions_.swap(dim_at_position_);
    }
    std::vector<Index>().swap(partner_);
    std::vector<std::uint8_t>().swap(dim_at_position_);
    root_at_merge_.clear();
    root_at_merge_.shrink_to_fit();
    stats_.result_bytes = pairs_.capacity() * sizeof(Pair) + result_arrays_bytes();
  }

  const Complex& K_;
  const Filtration<Index>& F_;
  Persistence_options options_;
  bool dimension_0_ = true; // see internal::Persistence_hooks
  const std::vector<Index>& order_ = F_.order();
  const std::vector<Index>& position_ = F_.positions();
  Index N_ = 0;
  int n_ = 0;
  bool uf0_ = false, uf_top_ = false;
  Persistence_workspace<Index>* workspace_ = nullptr;

  std::vector<std::uint8_t> dim_at_position_;
  std::vector<std::uint64_t> cleared_at_; // positions of the (n-1)-cells paired by the top dimension
  std::vector<Index> partner_;
  internal::Middle_dimension_reducers<Complex, Index> reducers_;
  std::vector<std::pair<Index, Index>> root_at_merge_; // (death edge or birth (n-1)-cell, older root)

  std::vector<Pair> pairs_;
  std::vector<std::vector<std::size_t>> active_;
  std::vector<std::size_t> active_sorted_;
  internal::Cell_lists<Index> generators_, cogenerators_;
  std::vector<std::size_t> unsupported_gen_;
  Persistence_statistics stats_;
};

/// \ingroup PkgTopologicalSimplificationPersistence
/// Persistence of the filtration `F` of `K`.
template <class Index, class Complex>
Persistence<Complex, Index> compute_persistence(const Complex& K, const Filtration<Index>& F,
                                                const Persistence_options& options = {})
{
  return Persistence<Complex, Index>(K, F, options);
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_H
