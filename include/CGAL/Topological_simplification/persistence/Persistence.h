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
// Generators (canonical: the column of d after exhaustive reduction) and
// co-generators (the column of b after exhaustive reduction of the
// anti-transposed matrix) are computed only for active pairs:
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
// All are checked against a dense exhaustive reduction in the tests.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_H

#include <CGAL/Topological_simplification/complexes/cell_complex_traits.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/internal/lookahead.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>
#include <CGAL/Topological_simplification/persistence/Persistence_pair.h>
#include <CGAL/Topological_simplification/persistence/internal/apparent_pairs.h>
#include <CGAL/Topological_simplification/persistence/internal/column_reduction.h>
#include <CGAL/Topological_simplification/persistence/internal/huge_pages.h>
#include <CGAL/Topological_simplification/persistence/internal/union_find.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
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
  /// When false (with `all_pairs` false, on a contractible complex), the
  /// union-find of dimension 0 is skipped and its only active pair is taken
  /// to be the essential class of the cell at position 0 (when negative):
  /// right exactly when the shape has at most one component. For callers
  /// who know that, such as Algorithm 1 after an iteration that took every
  /// minor 0-pair (Proposition 5.1), with an exact check at the end.
  bool dimension_0 = true;
  /// Jobs of the caller's that need nothing of this computation (Algorithm
  /// 1 sets up the two sides of its skeletons there): each runs once during
  /// phase 1, taken in order by whichever of its two threads has finished
  /// its share and the jobs it took before, so that they fill the wait for
  /// the slower thread; with one thread, all after the first share. Jobs
  /// may run at the same time as each other: they must not write the
  /// complex or the filtration, nor what another job reads or writes.
  std::vector<std::function<void()>> beside_phase_1{};
};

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
    : K_(K), F_(F), options_(options)
  {
    check_cell_complex<Complex>();
    compute();
  }

  /// The same, with the working arrays borrowed from `workspace` (see
  /// `Persistence_workspace`) and handed back to it at the end.
  Persistence(const Complex& K, const Filtration<Index>& F, const Persistence_options& options,
              Persistence_workspace<Index>& workspace)
    : K_(K), F_(F), options_(options), workspace_(&workspace)
  {
    check_cell_complex<Complex>();
    compute();
  }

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
  Cell_span generator(std::size_t i) const { return span(i, generators_, gen_offsets_, options_.generators, "generator"); }
  /// The canonical co-generator of the active pair `pairs()[i]`: a cocycle
  /// of positive cells whose oldest cell is the death cell, sorted by
  /// filtration position (empty for an essential class).
  Cell_span cogenerator(std::size_t i) const
  {
    return span(i, cogenerators_, cogen_offsets_, options_.cogenerators, "co-generator");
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
  using Clock = std::chrono::steady_clock;
  static double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

  Cell_span span(std::size_t i, const std::vector<Index>& cells, const std::vector<std::size_t>& offsets,
                 bool requested, const char* what) const
  {
    if(!requested)
      throw Invalid_input(std::string("persistence: ") + what + "s were not requested (Persistence_options)");
    if(i >= pairs_.size())
      throw Invalid_input(std::string("persistence: pair index ") + std::to_string(i) + " out of range");
    const auto it = std::lower_bound(active_sorted_.begin(), active_sorted_.end(), i);
    if(it == active_sorted_.end() || *it != i)
      throw Invalid_input(std::string("persistence: pair ") + std::to_string(i) + " is not active; only active pairs have a " + what);
    const std::size_t slot = std::size_t(it - active_sorted_.begin());
    if(&offsets == &gen_offsets_ && std::binary_search(unsupported_gen_.begin(), unsupported_gen_.end(), slot))
      throw Invalid_input(std::string("persistence: no ") + what + " for the essential class of pair " +
                          std::to_string(i) + " in dimension > 0 (the complex is not contractible)");
    return Cell_span(cells.data() + offsets[slot], offsets[slot + 1] - offsets[slot]);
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

  void note_memory(std::size_t extra)
  {
    std::size_t b = dim_at_position_.capacity() + partner_.capacity() * sizeof(Index) + extra;
    stats_.peak_bytes = std::max(stats_.peak_bytes, b);
  }

  void compute()
  {
    const auto t_all = Clock::now();
    auto t = Clock::now();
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
    stats_.setup_seconds = since(t);
    note_memory(0);

    // Phase 1, on two threads: the top dimension by union-find on one; on
    // the other the apparent pairs of the middle dimensions (found in cell
    // id order, local reads) and then dimension 0. Each writes the partners
    // of its own cells only (positive (n-1)-cells and top cells; negative
    // middle cells of apparent pairs and their facets; vertices and the
    // edges that join two components) and its own marks, and none reads a
    // partner. The caller's jobs (Persistence_options::beside_phase_1) go
    // to whichever thread is free. Phase 2: the twist reduction of the
    // middle dimensions, from high to low (the births of each pass clear
    // columns of the next), skipping the columns paired in phase 1.
    const int reduce_to = options_.use_union_find ? 1 : 0;
    const bool with_top = n_ >= 2 && options_.use_union_find;
    if(!options_.dimension_0 && (options_.all_pairs || !options_.use_union_find || n_ < 2))
      throw Invalid_input("persistence: dimension 0 can be skipped only with all_pairs = false, union-find, "
                          "and a complex of dimension 2 or more");
    const bool with_uf0 = options_.use_union_find && n_ >= 1 && options_.dimension_0;
    std::vector<std::uint64_t> apparent_at; // positions of the deaths of apparent pairs
    std::vector<std::pair<Index, Index>> uf0_roots;
    std::size_t uf0_bytes = 0;
    double top_seconds = 0, uf0_seconds = 0;
    auto bitmap_bytes = [&]() { return (apparent_at.capacity() + cleared_at_.capacity()) * sizeof(std::uint64_t); };
    auto below_top = [&](int highest_column_dimension) {
      auto t0 = Clock::now();
      stats_.apparent_pairs = mark_apparent_pairs(reduce_to + 1, highest_column_dimension, apparent_at);
      stats_.apparent_seconds = since(t0);
      if(with_uf0) {
        t0 = Clock::now();
        uf0_roots.clear();
        uf0_bytes = dimension_0_union_find(uf0_roots);
        uf0_seconds = since(t0);
      }
    };
    std::atomic<std::size_t> next_caller_job{0};
    auto caller_work = [&]() {
      const auto& jobs = options_.beside_phase_1;
      for(std::size_t j; (j = next_caller_job.fetch_add(1)) < jobs.size();)
        if(jobs[j])
          jobs[j]();
    };
    internal::run_side_by_side(
      with_top && use_two_threads(),
      [&]() {
        if(with_top) {
          const auto t0 = Clock::now();
          uf_top_ = top_dimension_union_find();
          top_seconds = since(t0);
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
    note_memory(uf0_bytes + bitmap_bytes());
    if(with_uf0) {
      root_at_merge_.insert(root_at_merge_.end(), uf0_roots.begin(), uf0_roots.end());
      uf0_ = true;
    }

    const int reduce_from = uf_top_ ? n_ - 2 : n_ - 1;
    t = Clock::now();
    for(int k = reduce_from; k >= reduce_to; --k) {
      reducers_.emplace_back(new Reducer(K_, order_, position_, partner_));
      reducer_dim_.push_back(k);
      // Columns paired in phase 1 read as another dimension.
      reducers_.back()->reduce_dimension(k + 1, [&](Index p) {
        return paired_in_phase_1(apparent_at, p) ? -1 : int(dim_at_position_[p]);
      });
      note_memory(reducers_memory() + bitmap_bytes());
    }
    stats_.reduction_seconds = since(t);
    std::vector<std::uint64_t>().swap(apparent_at);
    std::vector<std::uint64_t>().swap(cleared_at_);
    for(const auto& r : reducers_) {
      stats_.stored_columns += r->stored_columns();
      stats_.stored_entries += r->stored_entries();
    }

    t = Clock::now();
    build_pairs();
    stats_.pairs_seconds = since(t);
    note_memory(reducers_memory() + pairs_.capacity() * sizeof(Pair));

    t = Clock::now();
    if(options_.generators || options_.cogenerators)
      compute_generators();
    stats_.generators_seconds = since(t);
    stats_.stored_columns += cogenerator_columns_;
    stats_.stored_entries += cogenerator_entries_;
    note_memory(reducers_memory() + pairs_.capacity() * sizeof(Pair) + result_arrays_bytes());

    for(auto& r : reducers_)
      r->release();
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
    stats_.total_seconds = since(t_all);
  }

  std::size_t result_arrays_bytes() const
  {
    std::size_t b = (generators_.capacity() + cogenerators_.capacity()) * sizeof(Index) +
                    (gen_offsets_.capacity() + cogen_offsets_.capacity() + active_sorted_.capacity()) * sizeof(std::size_t);
    for(const auto& a : active_)
      b += a.capacity() * sizeof(std::size_t);
    return b;
  }
  std::size_t reducers_memory() const
  {
    std::size_t b = 0;
    for(const auto& r : reducers_)
      b += r->memory_bytes();
    return b;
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
  // compute()).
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

  bool use_two_threads() const
  {
    return internal::use_second_thread(std::uint64_t(N_), options_.threads);
  }

  // Dimension n-1 by duality. Runs first; returns false when some
  // (n-1)-cell has more than two co-facets (partners then need a reset). Roots
  // keep the position of their youngest top cell (the oldest in the
  // reversed order); the outside node is older than all.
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
          if(e.m > 2) { // not a pseudo-manifold: reduction instead (compute() resets what was written)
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
  void build_pairs()
  {
    const std::size_t split = F_.number_of_negative_cells();
    const bool all = options_.all_pairs, skip_0 = !options_.dimension_0;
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
    if(all) {
      std::size_t count = 0;
      for(Index c = 0; c < N_; ++c)
        count += listed(c, partner_[c]) ? 1 : 0;
      pairs_.reserve(count);
      internal::advise_huge_pages(pairs_.data(), count * sizeof(Pair), false); // fewer page faults
    }
    for(Index c = 0; c < N_; ++c) {
      const Index d = partner_[c];
      if(listed(c, d))
        pairs_.push_back(Pair{c, d == none() ? Pair::essential() : d, K_.cell_dimension(Cell(c))});
    }
    if(!all)
      pairs_.shrink_to_fit();
    rank_active_pairs(split);
  }

  // The active pairs of `pairs_` per dimension, most persistent first.
  void rank_active_pairs(std::size_t split)
  {
    for(std::size_t i = 0; i < pairs_.size(); ++i)
      if(std::size_t(pos(pairs_[i].birth)) < split && is_active(pairs_[i])) {
        active_[std::size_t(pairs_[i].dimension)].push_back(i);
        active_sorted_.push_back(i);
      }
    for(auto& list : active_)
      std::sort(list.begin(), list.end(), [&](std::size_t a, std::size_t b) {
        const double pa = persistence(pairs_[a]), pb = persistence(pairs_[b]);
        if(pa != pb)
          return pa > pb;
        return pairs_[a].birth < pairs_[b].birth;
      });
  }

  // --- generators ---------------------------------------------------------

  using Reducer = internal::Column_reducer<Complex, Index, internal::Homology_direction>;
  using Coreducer = internal::Column_reducer<Complex, Index, internal::Cohomology_direction>;

  Reducer* reducer_for(int k)
  {
    for(std::size_t i = 0; i < reducers_.size(); ++i)
      if(reducer_dim_[i] == k)
        return reducers_[i].get();
    return nullptr;
  }

  Index merge_root(Index key_cell) const
  {
    const auto it = std::lower_bound(root_at_merge_.begin(), root_at_merge_.end(), std::make_pair(key_cell, Index(0)));
    return it != root_at_merge_.end() && it->first == key_cell ? it->second : none();
  }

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

  // S = component of `start` over the links accepted by `crosses(link)`;
  // then the links with exactly one end in S (the boundary of S, with
  // `Links` = co-facets for dimension 0, facets for the dual).
  template <bool Dual, class Crosses>
  void boundary_of_component(Index start, Crosses crosses, Component_scratch& scratch, std::vector<Index>& out) const
  {
    std::vector<Index>& S = scratch.component;
    S.clear();
    S.push_back(start);
    scratch.mark(start);
    auto for_each_link = [&](Index x, auto&& f) {
      if(Dual)
        K_.for_each_facet(Cell(x), [&](Cell l) { f(Index(l)); });
      else
        K_.for_each_cofacet(Cell(x), [&](Cell l) { f(Index(l)); });
    };
    auto other_end = [&](Index link, Index x) {
      Index y = none();
      auto g = [&](Cell z) {
        if(Index(z) != x)
          y = Index(z);
      };
      if(Dual)
        K_.for_each_cofacet(Cell(link), g);
      else
        K_.for_each_facet(Cell(link), g);
      return y; // none(): the outside node
    };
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

  void sort_by_position(std::vector<Index>& cells) const
  {
    std::sort(cells.begin(), cells.end(), [&](Index a, Index b) { return pos(a) < pos(b); });
  }

  // Kind of an active pair for the timings: dimension 0 by union-find, top
  // dimension by union-find, middle.
  int generator_kind(const Pair& pr) const
  {
    return (pr.dimension == 0 && uf0_) ? 0 : (uf_top_ && pr.dimension == n_ - 1) ? 1 : 2;
  }

  // Generators and co-generators are independent computations that only
  // read the pairs and the twist passes' stored columns (the homology
  // reducers need no new column: every column they lack is apparent), so
  // they run on two threads when there are two, each with its own scratch.
  void compute_generators()
  {
    std::sort(root_at_merge_.begin(), root_at_merge_.end());
    double gen_seconds[3] = {0, 0, 0}, cogen_seconds[3] = {0, 0, 0};
    std::size_t cogen_bytes = 0;
    internal::run_side_by_side(
      options_.generators && options_.cogenerators && use_two_threads(),
      [&]() {
        if(options_.generators)
          generator_lists(gen_seconds);
      },
      [&]() {
        if(options_.cogenerators)
          cogenerator_lists(cogen_seconds, cogen_bytes);
      });
    for(int kind = 0; kind < 3; ++kind) {
      stats_.generator_seconds_by_kind[kind] += gen_seconds[kind];
      stats_.generator_seconds_by_kind[kind == 2 ? 3 : kind] += cogen_seconds[kind];
    }
    note_memory(reducers_memory() + cogen_bytes + pairs_.capacity() * sizeof(Pair) + result_arrays_bytes() +
                2 * ((std::size_t(N_) + 64) / 64) * sizeof(std::uint64_t));
    if(!options_.generators)
      gen_offsets_.clear();
    if(!options_.cogenerators)
      cogen_offsets_.clear();
    generators_.shrink_to_fit();
    cogenerators_.shrink_to_fit();
  }

  // One list of cells per active pair, in slot order, each sorted by
  // position: `compute(slot, pair, kind, cells)` fills `cells`.
  template <class Compute>
  void active_pair_lists(std::vector<Index>& out, std::vector<std::size_t>& offsets, double* seconds, Compute&& compute)
  {
    std::vector<Index> cells;
    offsets.assign(1, 0);
    for(std::size_t slot = 0; slot < active_sorted_.size(); ++slot) {
      const Pair& pr = pairs_[active_sorted_[slot]];
      const int kind = generator_kind(pr);
      const auto t0 = Clock::now();
      cells.clear();
      compute(slot, pr, kind, cells);
      sort_by_position(cells);
      out.insert(out.end(), cells.begin(), cells.end());
      offsets.push_back(out.size());
      seconds[kind] += since(t0);
    }
  }

  void generator_lists(double* seconds)
  {
    Component_scratch scratch(N_);
    active_pair_lists(generators_, gen_offsets_, seconds, [&](std::size_t slot, const Pair& pr, int kind, std::vector<Index>& cells) {
      if(pr.is_essential()) {
        if(pr.dimension == 0)
          cells.push_back(pr.birth);
        else
          unsupported_gen_.push_back(slot);
      } else if(kind == 0) {
        cells.push_back(merge_root(pr.death));
        cells.push_back(pr.birth);
      } else if(kind == 1) {
        const Index pd = pos(pr.death);
        boundary_of_component<true>(
          pr.death,
          [&](Index s) {
            const Index q = partner_[s];
            return q != none() && pos(q) > pos(s) && pos(q) < pd;
          },
          scratch, cells);
      } else
        reducer_for(pr.dimension)->exhaustive(pr.death, cells);
    });
  }

  void cogenerator_lists(double* seconds, std::size_t& coreducer_bytes)
  {
    Component_scratch scratch(N_);
    std::unique_ptr<Coreducer> coreducer;
    active_pair_lists(cogenerators_, cogen_offsets_, seconds, [&](std::size_t, const Pair& pr, int kind, std::vector<Index>& cells) {
      if(pr.is_essential()) {
        // no death, no positive cells: empty
      } else if(kind == 0) {
        const Index pb = pos(pr.birth);
        boundary_of_component<false>(
          pr.birth,
          [&](Index e) {
            const Index q = partner_[e];
            return q != none() && pos(q) < pos(e) && pos(q) > pb;
          },
          scratch, cells);
      } else if(kind == 1) {
        cells.push_back(pr.death);
        const Index r = merge_root(pr.birth);
        if(r != none())
          cells.push_back(r);
      } else {
        if(!coreducer) {
          coreducer.reset(new Coreducer(K_, order_, position_, partner_));
          coreducer->set_lazy();
          // The columns it needs are those of middle-dimension pairs, all
          // found by the twist passes.
          std::vector<const std::vector<std::uint64_t>*> stored;
          for(const auto& r : reducers_)
            stored.push_back(&r->stored_bitmap());
          coreducer->set_apparent_oracle(std::move(stored));
        }
        coreducer->exhaustive(pr.birth, cells);
        coreducer_bytes = std::max(coreducer_bytes, coreducer->memory_bytes());
      }
    });
    if(coreducer) {
      cogenerator_columns_ = coreducer->stored_columns();
      cogenerator_entries_ = coreducer->stored_entries();
    }
  }

  const Complex& K_;
  const Filtration<Index>& F_;
  Persistence_options options_;
  const std::vector<Index>& order_ = F_.order();
  const std::vector<Index>& position_ = F_.positions();
  Index N_ = 0;
  int n_ = 0;
  bool uf0_ = false, uf_top_ = false;
  Persistence_workspace<Index>* workspace_ = nullptr;

  std::vector<std::uint8_t> dim_at_position_;
  std::vector<std::uint64_t> cleared_at_; // positions of the (n-1)-cells paired by the top dimension
  std::vector<Index> partner_;
  std::vector<std::unique_ptr<Reducer>> reducers_;
  std::vector<int> reducer_dim_;
  std::vector<std::pair<Index, Index>> root_at_merge_; // (death edge or birth (n-1)-cell, older root)
  std::size_t cogenerator_columns_ = 0, cogenerator_entries_ = 0; // of the lazy co-generator reduction

  std::vector<Pair> pairs_;
  std::vector<std::vector<std::size_t>> active_;
  std::vector<std::size_t> active_sorted_;
  std::vector<Index> generators_, cogenerators_;
  std::vector<std::size_t> gen_offsets_, cogen_offsets_;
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
