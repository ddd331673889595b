// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Z/2 column reduction of the boundary matrix of a filtered cell complex,
// or of its anti-transpose, by one routine templated on a direction policy:
//
//  - Homology: the column of cell c holds its facets; matrix order is the
//    filtration position.
//  - Cohomology: the column of cell c holds its co-facets; matrix order is
//    the reversed filtration (key = N - 1 - position). This is the
//    anti-transposed boundary matrix; the dual complex is never built.
//
// Columns are implicit (enumerated from the complex); only reduced columns
// that differ from their boundary are stored, in one pool of keys with an
// open-addressing table from column cell to pool slice. Working columns are
// radix heaps of keys (Monotone_column) with Z/2 cancellation. No per-column
// heap allocation: working columns are reused.
//
// `partner[c]` is shared between directions: the cell paired with c, or
// NONE. In either direction a row r can be eliminated in column c exactly
// when its partner j is a column after r and before c in the matrix order;
// the reduced column of j then has pivot r.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_COLUMN_REDUCTION_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_COLUMN_REDUCTION_H

#include <CGAL/Topological_simplification/internal/incidence.h>
#include <CGAL/Topological_simplification/internal/lookahead.h>

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Open addressing, linear probing: cell -> (offset, length) in a pool.
template <class Index>
class Column_table
{
public:
  struct Slot
  {
    Index key;
    std::uint32_t length;
    std::uint64_t offset;
  };
  static constexpr Index empty_key() { return std::numeric_limits<Index>::max(); }

  Column_table() { slots_.assign(16, Slot{empty_key(), 0, 0}); }

  const Slot* find(Index key) const
  {
    std::size_t i = hash(key);
    for(;;) {
      const Slot& s = slots_[i];
      if(s.key == key)
        return &s;
      if(s.key == empty_key())
        return nullptr;
      i = (i + 1) & (slots_.size() - 1);
    }
  }
  void insert(Index key, std::uint64_t offset, std::uint32_t length)
  {
    if(2 * (size_ + 1) > slots_.size())
      grow();
    place(Slot{key, length, offset});
    ++size_;
  }
  std::size_t size() const { return size_; }
  std::size_t memory_bytes() const { return slots_.capacity() * sizeof(Slot); }
  void clear()
  {
    std::vector<Slot>().swap(slots_);
    slots_.assign(16, Slot{empty_key(), 0, 0});
    size_ = 0;
  }

private:
  std::size_t hash(Index key) const
  {
    return std::size_t((std::uint64_t(key) * 0x9E3779B97F4A7C15ull) >> 17) & (slots_.size() - 1);
  }
  void place(const Slot& s)
  {
    std::size_t i = hash(s.key);
    while(slots_[i].key != empty_key()) {
      assert(slots_[i].key != s.key);
      i = (i + 1) & (slots_.size() - 1);
    }
    slots_[i] = s;
  }
  void grow()
  {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(old.size() * 2, Slot{empty_key(), 0, 0});
    for(const Slot& s : old)
      if(s.key != empty_key())
        place(s);
  }
  std::vector<Slot> slots_;
  std::size_t size_ = 0;
};

// A working column: a max-priority queue of keys with Z/2 multiplicity, for
// the reduction's access pattern, where every key pushed is at most the
// last key popped (a column added to eliminate row x only has rows below
// x). A radix heap: key k sits in bucket bit_width(last ^ k), so pushes are
// O(1) and each key moves to a lower bucket at most once per bit;
// duplicates of the current maximum are only counted (their parity is what
// matters).
template <class Index>
class Monotone_column
{
  static constexpr int bits = int(sizeof(Index) * 8);

public:
  static constexpr Index none() { return std::numeric_limits<Index>::max(); }

  // Empties the column; every key pushed from now on is <= `upper`.
  void reset(Index upper)
  {
    while(mask_) {
      const int i = __builtin_ctzll(mask_);
      buckets_[std::size_t(i)].clear();
      mask_ &= mask_ - 1;
    }
    top_count_ = 0;
    last_ = upper;
  }
  void push(Index k)
  {
    assert(k <= last_);
    if(k == last_) {
      ++top_count_;
      return;
    }
    const int i = bits - 1 - leading_zeros(Index(last_ ^ k)); // bucket i + 1
    buckets_[std::size_t(i)].push_back(k);
    mask_ |= std::uint64_t(1) << i;
  }
  // Pops the largest key that occurs an odd number of times, or none().
  Index pop_odd()
  {
    for(;;) {
      if(top_count_) {
        const bool odd = top_count_ & 1u;
        top_count_ = 0;
        if(odd)
          return last_;
      }
      if(!mask_)
        return none();
      const int i = __builtin_ctzll(mask_);
      mask_ &= mask_ - 1;
      std::vector<Index>& v = buckets_[std::size_t(i)];
      Index m = v[0];
      for(std::size_t t = 1; t < v.size(); ++t)
        m = v[t] > m ? v[t] : m;
      last_ = m;
      for(const Index k : v) {
        if(k == m)
          ++top_count_;
        else {
          const int j = bits - 1 - leading_zeros(Index(m ^ k));
          buckets_[std::size_t(j)].push_back(k);
          mask_ |= std::uint64_t(1) << j;
        }
      }
      v.clear();
    }
  }
  std::size_t memory_bytes() const
  {
    std::size_t b = 0;
    for(const auto& v : buckets_)
      b += v.capacity() * sizeof(Index);
    return b;
  }

private:
  static int leading_zeros(Index x)
  {
    if(sizeof(Index) <= 4)
      return __builtin_clz(unsigned(x)) - int(sizeof(unsigned) * 8 - sizeof(Index) * 8);
    return __builtin_clzll((unsigned long long)x) - int(sizeof(unsigned long long) * 8 - sizeof(Index) * 8);
  }
  std::vector<Index> buckets_[bits];
  std::uint64_t mask_ = 0;
  std::size_t top_count_ = 0;
  Index last_ = none();
};

// The two directions of the reduction: the boundary matrix (a column lists
// its facets) and the anti-transposed one (a column lists its co-facets).
template <bool Cohomology>
struct Reduction_direction
{
  static constexpr bool cohomology = Cohomology;
  template <class Complex, class F>
  static void for_each_entry(const Complex& K, typename Complex::Cell c, F&& f)
  {
    for_each_incident<Cohomology>(K, c, f);
  }
  template <class Complex, class F>
  static void for_each_opposite(const Complex& K, typename Complex::Cell c, F&& f)
  {
    for_each_incident<!Cohomology>(K, c, f);
  }
};
using Homology_direction = Reduction_direction<false>;
using Cohomology_direction = Reduction_direction<true>;

// The reduction engine for one direction. Keys are matrix positions in that
// direction; cells are the complex's ids (stored as Index). Working columns
// and stored columns hold entries: with 32-bit indices, (key << 32) | cell,
// ordered as their keys, so that the cell of a popped row needs no lookup in
// the order array (a random access); with 64-bit indices, the key alone.
template <class Complex, class Index, class Direction>
class Column_reducer
{
public:
  using Cell = typename Complex::Cell;
  static constexpr bool packed = sizeof(Index) <= 4;
  using Entry = std::conditional_t<packed, std::uint64_t, Index>;
  using Column = Monotone_column<Entry>;
  static constexpr Index none() { return std::numeric_limits<Index>::max(); }
  static constexpr Entry no_entry() { return std::numeric_limits<Entry>::max(); }

  Column_reducer(const Complex& K, const std::vector<Index>& order, const std::vector<Index>& position,
                 std::vector<Index>& partner)
    : K_(K), order_(order), position_(position), partner_(partner), n_(Index(order.size())),
      stored_((std::size_t(n_) + 64) / 64, 0)
  {}

  Index key(Index cell) const
  {
    const Index p = position_[cell];
    return Direction::cohomology ? Index(n_ - 1 - p) : p;
  }
  Index cell_at(Index key) const { return order_[Direction::cohomology ? Index(n_ - 1 - key) : key]; }

  Entry entry(Index k, Index cell) const
  {
    if constexpr(packed)
      return (Entry(k) << 32) | Entry(cell);
    else {
      (void)cell;
      return k;
    }
  }
  Entry entry(Index cell) const { return entry(key(cell), cell); }
  static Index entry_key(Entry e)
  {
    if constexpr(packed)
      return Index(e >> 32);
    else
      return e;
  }
  Index entry_cell(Entry e) const
  {
    if constexpr(packed)
      return Index(e & 0xffffffffu);
    else
      return cell_at(e);
  }

  // Row r (key kr) can be eliminated in column c (key column_key).
  bool eliminable(Index r, Index kr, Index column_key) const
  {
    const Index j = partner_[r];
    if(j == none())
      return false;
    const Index kj = key(j);
    return kj > kr && kj < column_key;
  }

  // Largest entry of the column of c, or no_entry() when empty.
  Entry extreme_entry(Index c) const
  {
    Entry best = no_entry();
    Direction::for_each_entry(K_, Cell(c), [&](Cell f) {
      const Entry e = entry(Index(f));
      if(best == no_entry() || e > best)
        best = e;
    });
    return best;
  }
  // Smallest key among the opposite entries of r (its columns' rows in the
  // other direction), or none().
  Index first_opposite(Index r) const
  {
    Index best = none();
    Direction::for_each_opposite(K_, Cell(r), [&](Cell f) {
      const Index k = key(Index(f));
      if(k < best)
        best = k;
    });
    return best;
  }

  // --- twist pass: reduce the columns of all cells of dimension `column_dim`
  // in matrix order, skipping cleared ones (already paired). Stores every
  // reduced column that is not apparent. `dim_at_position` gives the
  // dimension per filtration position. The apparent pairs must be paired
  // already (Persistence finds them first, in cell id order), so every
  // column met here needs its reduction.
  template <class DimAt>
  void reduce_dimension(int column_dim, const DimAt& dim_at_position)
  {
    assume_apparent_on_miss_ = true;
    for(Index k = 0; k < n_; ++k) {
      const Index p = Direction::cohomology ? Index(n_ - 1 - k) : k;
      if(dim_at_position(p) != column_dim)
        continue;
      const Index c = order_[p];
      if(partner_[c] != none())
        continue; // cleared: a birth paired in the pass before, or already known
      const Entry pe = extreme_entry(c);
      if(pe == no_entry())
        continue;
      assert(first_opposite(entry_cell(pe)) != k); // not apparent
      heap_.reset(pe);
      push_entries(c, heap_, no_entry());
      const Entry pivot = reduce_to_pivot(heap_, k);
      if(pivot == no_entry())
        continue; // a zero column: c is positive
      const Index r = entry_cell(pivot);
      partner_[r] = c;
      partner_[c] = r;
      store(c, pivot, heap_);
    }
    // Invariant from now on: every reduced column of this dimension that is
    // not stored is apparent (its boundary).
  }

  // For a reducer that did not run reduce_dimension (lazy use): test
  // apparency on a table miss.
  void set_lazy()
  {
    assume_apparent_on_miss_ = false;
    apparent_.assign((std::size_t(n_) + 64) / 64, 0);
  }
  // Lazy use when every pair (j, partner r) whose column j may be needed
  // came from a twist pass in the other direction, which stored r's column
  // exactly when it was not apparent: a pair is apparent in one direction
  // iff it is in the other (j the youngest facet of r, r the oldest
  // co-facet of j). `stored` are those passes' bitmaps of stored columns.
  void set_apparent_oracle(std::vector<const std::vector<std::uint64_t>*> stored)
  {
    other_stored_ = std::move(stored);
    use_oracle_ = true;
  }
  const std::vector<std::uint64_t>& stored_bitmap() const { return stored_; }
  bool is_stored(Index j) const { return (stored_[j >> 6] >> (j & 63)) & 1u; }

  // --- exhaustive reduction of the column of c (pairs known): writes the
  // cells of the canonical reduced column into `out`, in decreasing key.
  void exhaustive(Index c, std::vector<Index>& out)
  {
    out.clear();
    const Index ck = key(c);
    Column& h = top_heap_;
    h.reset(entry(ck, c));
    // Start from the standard-reduced column when it is stored: the same
    // coset of earlier columns, so the same canonical result.
    if(is_stored(c)) {
      const auto* s = table_.find(c);
      const Entry* e = pool_.data() + s->offset;
      for(std::uint32_t i = 0; i < s->length; ++i)
        h.push(e[i]);
    } else
      push_entries(c, h, no_entry());
    for(;;) {
      const Entry x = h.pop_odd();
      if(x == no_entry())
        break;
      const Index r = entry_cell(x);
      if(eliminable(r, entry_key(x), ck)) {
        const Index j = partner_[r];
        ensure_column(j);
        add_column(j, h, x);
      } else
        out.push_back(r);
    }
  }

  std::size_t stored_columns() const { return table_.size(); }
  std::size_t stored_entries() const { return pool_.size(); }
  std::size_t memory_bytes() const
  {
    std::size_t b = pool_.capacity() * sizeof(Entry) + table_.memory_bytes() + heap_.memory_bytes() +
                    top_heap_.memory_bytes() + (apparent_.capacity() + stored_.capacity()) * sizeof(std::uint64_t);
    for(const auto& f : frames_)
      b += f.heap.memory_bytes();
    return b;
  }
  void release()
  {
    std::vector<Entry>().swap(pool_);
    table_.clear();
    heap_ = Column();
    top_heap_ = Column();
    frames_.clear();
    std::vector<std::uint64_t>().swap(apparent_);
    std::vector<std::uint64_t>().swap(stored_);
  }

private:
  struct Frame
  {
    Index column = 0;
    Column heap;
  };

  // The partner of a row is read when the row is popped: fetch it now.
  void prefetch_partner(Index r) const { prefetch_for_read(partner_.data() + r); }

  void push_entries(Index c, Column& h, Entry skip) const
  {
    Direction::for_each_entry(K_, Cell(c), [&](Cell f) {
      const Entry e = entry(Index(f));
      if(e != skip) {
        prefetch_partner(Index(f));
        h.push(e);
      }
    });
  }

  bool known_apparent(Index j) const { return (apparent_[j >> 6] >> (j & 63)) & 1u; }
  bool oracle_apparent(Index j) const
  {
    const Index r = partner_[j];
    for(const auto* b : other_stored_)
      if(((*b)[r >> 6] >> (r & 63)) & 1u)
        return false;
    return true;
  }

  // Whether the reduced column of j is available without computation.
  bool available(Index j)
  {
    if(assume_apparent_on_miss_)
      return true;
    if(known_apparent(j) || is_stored(j))
      return true;
    if(use_oracle_)
      return oracle_apparent(j);
    const Index r = partner_[j];
    const Index kr = key(r);
    if(first_opposite(r) == key(j) && entry_key(extreme_entry(j)) == kr) {
      apparent_[j >> 6] |= std::uint64_t(1) << (j & 63);
      return true;
    }
    return false;
  }

  // Adds the reduced column of j (pivot entry `pivot`, already popped) to h.
  void add_column(Index j, Column& h, Entry pivot) const
  {
    if(!is_stored(j))
      push_entries(j, h, pivot); // apparent: the column is its boundary
    else {
      const auto* s = table_.find(j);
      const Entry* e = pool_.data() + s->offset;
      assert(e[0] == pivot);
      for(std::uint32_t i = 1; i < s->length; ++i) {
        if constexpr(packed)
          prefetch_partner(entry_cell(e[i]));
        h.push(e[i]);
      }
    }
  }

  // Standard reduction of a working column up to its pivot, which stays
  // popped; returns it (no_entry() for a zero column). All needed columns
  // are available (twist pass invariant).
  Entry reduce_to_pivot(Column& h, Index column_key)
  {
    for(;;) {
      const Entry x = h.pop_odd();
      if(x == no_entry())
        return x;
      const Index r = entry_cell(x);
      if(!eliminable(r, entry_key(x), column_key))
        return x;
      const Index j = partner_[r];
      ensure_column(j);
      add_column(j, h, x);
    }
  }

  void store(Index c, Entry pivot, Column& h)
  {
    const std::uint64_t offset = pool_.size();
    pool_.push_back(pivot);
    for(;;) {
      const Entry x = h.pop_odd();
      if(x == no_entry())
        break;
      pool_.push_back(x);
    }
    table_.insert(c, offset, std::uint32_t(pool_.size() - offset));
    stored_[c >> 6] |= std::uint64_t(1) << (c & 63);
  }

  // Makes the standard-reduced column of j available, computing it and
  // every column it needs (pairs known) with an explicit stack.
  void ensure_column(Index j0)
  {
    if(available(j0))
      return;
    std::size_t depth = 0;
    auto push_frame = [&](Index j) {
      if(frames_.size() <= depth)
        frames_.emplace_back();
      Frame& f = frames_[depth++];
      f.column = j;
      f.heap.reset(entry(j));
      push_entries(j, f.heap, no_entry());
    };
    push_frame(j0);
    while(depth > 0) {
      Frame& f = frames_[depth - 1];
      const Index fk = key(f.column);
      for(;;) {
        const Entry x = f.heap.pop_odd();
        assert(x != no_entry()); // a known death column never reduces to zero
        const Index r = entry_cell(x);
        if(!eliminable(r, entry_key(x), fk)) {
          assert(partner_[f.column] == r);
          store(f.column, x, f.heap);
          --depth;
          break;
        }
        const Index j = partner_[r];
        if(available(j))
          add_column(j, f.heap, x);
        else {
          f.heap.push(x); // retry after j is computed
          push_frame(j);  // may reallocate frames_: do not use f after this
          break;
        }
      }
    }
  }

  const Complex& K_;
  const std::vector<Index>& order_;
  const std::vector<Index>& position_;
  std::vector<Index>& partner_;
  Index n_;
  std::vector<Entry> pool_;
  Column_table<Index> table_;
  Column heap_, top_heap_;
  std::vector<std::uint64_t> stored_;   // columns in the table (a bitmap over cells, local accesses, in front of the table's random ones)
  std::vector<std::uint64_t> apparent_; // lazy use: columns known to be apparent
  std::vector<Frame> frames_;
  bool assume_apparent_on_miss_ = false; // set by reduce_dimension: all non-apparent columns are stored
  bool use_oracle_ = false;
  std::vector<const std::vector<std::uint64_t>*> other_stored_;
};

// The twist passes of the middle dimensions, one homology reducer per
// dimension k of its pairs (it reduces the columns of dimension k + 1),
// kept after the pairs are known for the exhaustive reductions of the
// generators.
template <class Complex, class Index>
class Middle_dimension_reducers
{
public:
  using Reducer = Column_reducer<Complex, Index, Homology_direction>;

  // A new reducer for the pairs of dimension k.
  Reducer& add(int k, const Complex& K, const std::vector<Index>& order, const std::vector<Index>& position,
               std::vector<Index>& partner)
  {
    reducers_.emplace_back(new Reducer(K, order, position, partner));
    dimensions_.push_back(k);
    return *reducers_.back();
  }
  // The reducer of the pairs of dimension k, or nullptr.
  Reducer* for_dimension(int k) const
  {
    for(std::size_t i = 0; i < reducers_.size(); ++i)
      if(dimensions_[i] == k)
        return reducers_[i].get();
    return nullptr;
  }
  // Which columns each pass stored (see Column_reducer::set_apparent_oracle()).
  std::vector<const std::vector<std::uint64_t>*> stored_bitmaps() const
  {
    std::vector<const std::vector<std::uint64_t>*> stored;
    for(const auto& r : reducers_)
      stored.push_back(&r->stored_bitmap());
    return stored;
  }
  std::size_t stored_columns() const { return sum([](const Reducer& r) { return r.stored_columns(); }); }
  std::size_t stored_entries() const { return sum([](const Reducer& r) { return r.stored_entries(); }); }
  std::size_t memory_bytes() const { return sum([](const Reducer& r) { return r.memory_bytes(); }); }
  void clear()
  {
    for(auto& r : reducers_)
      r->release();
    reducers_.clear();
    dimensions_.clear();
  }

private:
  template <class F>
  std::size_t sum(F f) const
  {
    std::size_t s = 0;
    for(const auto& r : reducers_)
      s += f(*r);
    return s;
  }

  std::vector<std::unique_ptr<Reducer>> reducers_;
  std::vector<int> dimensions_;
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_COLUMN_REDUCTION_H
