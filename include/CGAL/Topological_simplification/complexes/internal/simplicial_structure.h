// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The combinatorial core of the simplicial models: from simplices given per
// dimension (flat arrays of sorted vertex tuples), every face is derived,
// top dimension first. The k-simplices are the input k-simplices plus the
// facets of the (k+1)-simplices; they are sorted lexicographically, stably
// (as one packed integer key when a tuple fits in 128 bits: a counting sort
// by the first vertex and small sorts per bucket when there are few tuples
// per vertex, as for the faces of a mesh, an LSD radix sort otherwise; else
// an LSD radix sort over the k+1 vertex columns of an index permutation),
// and duplicates are merged in one pass. Because every candidate facet
// remembers the slot (simplex, omitted vertex) it came from, the facet array
// of the dimension above is filled at the same time: facets need no search.
// Co-facets are the transpose, in compressed-row form.
//
// Storage per k-simplex: k+1 vertex ids and k+1 facet ids (32-bit), one
// 32-bit row start and, per co-facet, one 32-bit entry; nothing is
// allocated per cell.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_SIMPLICIAL_STRUCTURE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_SIMPLICIAL_STRUCTURE_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Largest simplex dimension accepted (17 vertices).
constexpr int simplicial_max_dimension = 16;

// Sorts the tuples `t[j*w .. j*w+w)` (j < m) lexicographically: returns the
// permutation. Keys are vertex ids < nv. Generic path: LSD radix sort over
// the columns of an index permutation.
inline std::vector<std::uint32_t> radix_sort_tuples(const std::vector<std::uint32_t>& t, std::size_t m,
                                                    std::size_t w, std::size_t nv)
{
  std::vector<std::uint32_t> perm(m), tmp(m);
  for(std::size_t j = 0; j < m; ++j)
    perm[j] = std::uint32_t(j);
  std::vector<std::uint32_t> count(nv + 1);
  for(std::size_t col = w; col-- > 0;) {
    std::fill(count.begin(), count.end(), 0u);
    for(std::size_t j = 0; j < m; ++j)
      ++count[t[std::size_t(perm[j]) * w + col] + 1];
    for(std::size_t v = 1; v <= nv; ++v)
      count[v] += count[v - 1];
    for(std::size_t j = 0; j < m; ++j) {
      const std::uint32_t p = perm[j];
      tmp[count[t[std::size_t(p) * w + col]]++] = p;
    }
    perm.swap(tmp);
  }
  return perm;
}

// Scratch arrays reused across dimensions (fresh pages are costly).
struct Sort_workspace
{
  std::vector<std::uint32_t> candidates, permutation; // the tuples of one dimension, their sorted order
  std::vector<std::uint64_t> key64, key64_tmp;
#ifdef __SIZEOF_INT128__
  std::vector<unsigned __int128> key128, key128_tmp;
#endif
  std::vector<std::uint32_t> tmp;
  std::vector<std::uint32_t> count;
  std::vector<unsigned char> first; // first[j]: sorted tuple j differs from tuple j-1
};

// When a tuple fits in one integer key of type Key (the vertex ids packed,
// first vertex most significant, so that numeric order is lexicographic
// order), two sorts of (key, index) pairs, both stable. This one, for many
// tuples per vertex: LSD radix sort with 11-bit digits, streaming memory
// access only. `bits` per vertex id.
template <class Key>
void radix_sort_packed(const std::vector<std::uint32_t>& t, std::size_t m, std::size_t w, unsigned bits,
                       std::vector<Key>& key, std::vector<Key>& key_tmp, std::vector<std::uint32_t>& perm,
                       Sort_workspace& ws)
{
  key.resize(m);
  key_tmp.resize(m);
  perm.resize(m);
  ws.tmp.resize(m);
  for(std::size_t j = 0; j < m; ++j) {
    Key k = 0;
    const std::uint32_t* x = t.data() + j * w;
    for(std::size_t c = 0; c < w; ++c)
      k = (k << bits) | Key(x[c]);
    key[j] = k;
    perm[j] = std::uint32_t(j);
  }
  const unsigned total = unsigned(w) * bits, digit = 11, buckets = 1u << digit;
  ws.count.resize(buckets + 1);
  for(unsigned shift = 0; shift < total; shift += digit) {
    std::fill(ws.count.begin(), ws.count.end(), 0u);
    for(std::size_t j = 0; j < m; ++j)
      ++ws.count[unsigned((key[j] >> shift) & Key(buckets - 1)) + 1];
    for(unsigned b = 1; b <= buckets; ++b)
      ws.count[b] += ws.count[b - 1];
    for(std::size_t j = 0; j < m; ++j) {
      const std::uint32_t p = ws.count[unsigned((key[j] >> shift) & Key(buckets - 1))]++;
      key_tmp[p] = key[j];
      ws.tmp[p] = perm[j];
    }
    key.swap(key_tmp);
    perm.swap(ws.tmp);
  }
  ws.first.resize(m);
  for(std::size_t j = 0; j < m; ++j)
    ws.first[j] = j == 0 || key[j] != key[j - 1];
}

// This one, for a few tuples per vertex (the faces of a mesh): a counting
// sort by the first vertex (one pass to count, one to scatter the keys),
// then each bucket, small and in cache, sorted by key; a bucket's entries
// are scattered in input order and its sort is stable. Half the memory
// traffic of the radix sort.
template <class Key>
void bucket_sort_packed(const std::vector<std::uint32_t>& t, std::size_t m, std::size_t w, unsigned bits,
                        std::vector<Key>& key, std::vector<std::uint32_t>& perm, Sort_workspace& ws)
{
  key.resize(m);
  perm.resize(m);
  // Buckets: the first vertex, or its high bits when there are fewer tuples
  // than ids (about one tuple per bucket at least).
  unsigned bucket_bits = 1;
  while(bucket_bits < bits && (std::size_t(1) << bucket_bits) < m)
    ++bucket_bits;
  const unsigned shift = bits - bucket_bits;
  const std::size_t buckets = std::size_t(1) << bucket_bits;
  ws.count.assign(buckets + 1, 0u);
  for(std::size_t j = 0; j < m; ++j)
    ++ws.count[std::size_t(t[j * w] >> shift) + 1];
  for(std::size_t b = 1; b <= buckets; ++b)
    ws.count[b] += ws.count[b - 1];
  for(std::size_t j = 0; j < m; ++j) {
    Key k = 0;
    const std::uint32_t* x = t.data() + j * w;
    for(std::size_t c = 0; c < w; ++c)
      k = (k << bits) | Key(x[c]);
    const std::uint32_t p = ws.count[x[0] >> shift]++;
    key[p] = k;
    perm[p] = std::uint32_t(j);
  }
  // Bucket b is now [count[b-1], count[b]).
  std::vector<std::pair<Key, std::uint32_t>> large;
  for(std::size_t b = 0, begin = 0; b < buckets; begin = ws.count[b], ++b) {
    const std::size_t end = ws.count[b];
    if(end - begin > 48) { // a vertex in many simplices: by (key, input order)
      large.clear();
      for(std::size_t i = begin; i < end; ++i)
        large.emplace_back(key[i], perm[i]);
      std::sort(large.begin(), large.end());
      for(std::size_t i = begin; i < end; ++i) {
        key[i] = large[i - begin].first;
        perm[i] = large[i - begin].second;
      }
      continue;
    }
    for(std::size_t i = begin + 1; i < end; ++i) { // insertion sort, stable: buckets are small
      const Key k = key[i];
      const std::uint32_t p = perm[i];
      std::size_t j = i;
      for(; j > begin && key[j - 1] > k; --j) {
        key[j] = key[j - 1];
        perm[j] = perm[j - 1];
      }
      key[j] = k;
      perm[j] = p;
    }
  }
  ws.first.resize(m);
  for(std::size_t j = 0; j < m; ++j)
    ws.first[j] = j == 0 || key[j] != key[j - 1];
}

// Lexicographic order `perm` of the m tuples of width w, by the fastest
// path, and ws.first marking the first tuple of each group of equal ones.
inline void sort_tuples(const std::vector<std::uint32_t>& t, std::size_t m, std::size_t w, std::size_t nv,
                        std::vector<std::uint32_t>& perm, Sort_workspace& ws)
{
  unsigned bits = 1;
  while(bits < 32 && (std::size_t(1) << bits) < nv)
    ++bits;
  const bool few_per_vertex = m < 16 * nv;
  if(w * bits <= 64)
    return few_per_vertex ? bucket_sort_packed<std::uint64_t>(t, m, w, bits, ws.key64, perm, ws)
                          : radix_sort_packed<std::uint64_t>(t, m, w, bits, ws.key64, ws.key64_tmp, perm, ws);
#ifdef __SIZEOF_INT128__
  if(w * bits <= 128)
    return few_per_vertex ? bucket_sort_packed<unsigned __int128>(t, m, w, bits, ws.key128, perm, ws)
                          : radix_sort_packed<unsigned __int128>(t, m, w, bits, ws.key128, ws.key128_tmp, perm, ws);
#endif
  perm = radix_sort_tuples(t, m, w, nv);
  ws.first.resize(m);
  for(std::size_t j = 0; j < m; ++j)
    ws.first[j] = j == 0 || !std::equal(t.data() + std::size_t(perm[j]) * w, t.data() + std::size_t(perm[j] + 1) * w,
                                        t.data() + std::size_t(perm[j - 1]) * w);
}

class Simplicial_structure
{
public:
  using Cell = std::uint64_t;

  Simplicial_structure() = default;

  // `input[k]`: flat sorted (k+1)-tuples of the given k-simplices, vertex ids
  // < nv (checked by the caller). On return `input_ids[k][j]` is the local id
  // (within dimension k) of the j-th input k-simplex.
  // Throws Invalid_input when a vertex id < nv is in no simplex.
  void build(const std::vector<std::vector<std::uint32_t>>& input, std::size_t nv,
             std::vector<std::vector<std::uint32_t>>& input_ids, const std::string& who)
  {
    int d = -1;
    for(std::size_t k = 0; k < input.size(); ++k)
      if(!input[k].empty())
        d = int(k);
    if(d < 0)
      throw Invalid_input(who + ": no simplex given");
    dimension_ = d;
    const std::size_t D = std::size_t(d);
    vertices_.assign(D + 1, {});
    facets_.assign(D + 1, {});
    cofacet_start_.assign(D + 1, {});
    cofacets_.assign(D + 1, {});
    counts_.assign(D + 1, 0);
    input_ids.assign(D + 1, {});
    Sort_workspace ws;
    for(std::size_t k = D; k >= 1; --k)
      build_dimension(k, input, nv, input_ids[k], ws, who);
    build_vertices(input, nv, input_ids[0], who);
    build_cofacets(who);
    offsets_.assign(D + 2, 0);
    for(std::size_t k = 0; k <= D; ++k)
      offsets_[k + 1] = offsets_[k] + counts_[k];
  }

  int dimension() const { return dimension_; }
  Cell number_of_cells() const { return offsets_.empty() ? 0 : offsets_.back(); }
  Cell number_of_cells(int k) const { return k < 0 || k > dimension_ ? 0 : counts_[std::size_t(k)]; }
  Cell number_of_vertices() const { return counts_.empty() ? 0 : counts_[0]; }
  Cell offset(int k) const { return offsets_[std::size_t(k)]; }

  int cell_dimension(Cell c) const
  {
    int k = 0;
    while(c >= offsets_[std::size_t(k) + 1])
      ++k;
    return k;
  }

  const std::uint32_t* vertices(int k, Cell local) const
  {
    return vertices_[std::size_t(k)].data() + std::size_t(local) * std::size_t(k + 1);
  }

  template <class F>
  void for_each_facet(Cell c, F&& f) const
  {
    const int k = cell_dimension(c);
    if(k == 0)
      return;
    const std::size_t w = std::size_t(k) + 1;
    const std::uint32_t* x = facets_[std::size_t(k)].data() + std::size_t(c - offsets_[std::size_t(k)]) * w;
    const Cell base = offsets_[std::size_t(k) - 1];
    for(std::size_t i = 0; i < w; ++i)
      f(Cell(base + x[i]));
  }

  template <class F>
  void for_each_cofacet(Cell c, F&& f) const
  {
    const int k = cell_dimension(c);
    if(k == dimension_)
      return;
    const std::size_t local = std::size_t(c - offsets_[std::size_t(k)]);
    const std::vector<std::uint32_t>& start = cofacet_start_[std::size_t(k)];
    const std::uint32_t* co = cofacets_[std::size_t(k)].data();
    const Cell base = offsets_[std::size_t(k) + 1];
    for(std::uint32_t j = start[local]; j < start[local + 1]; ++j)
      f(Cell(base + co[j]));
  }

  template <class F>
  void for_each_vertex(Cell c, F&& f) const
  {
    const int k = cell_dimension(c);
    const std::uint32_t* v = vertices(k, c - offsets_[std::size_t(k)]);
    for(int i = 0; i <= k; ++i)
      f(Cell(v[i]));
  }

  long long euler_characteristic() const
  {
    long long e = 0;
    for(std::size_t k = 0; k < counts_.size(); ++k)
      e += (k % 2 ? -1 : 1) * static_cast<long long>(counts_[k]);
    return e;
  }

  std::size_t memory_bytes() const
  {
    std::size_t b = 0;
    for(std::size_t k = 0; k < vertices_.size(); ++k)
      b += 4 * (vertices_[k].size() + facets_[k].size() + cofacet_start_[k].size() + cofacets_[k].size());
    return b;
  }

  // The cell id of the k-simplex with sorted vertices `v`, or
  // number_of_cells() when there is none (binary search).
  Cell find(const std::uint32_t* v, int k) const
  {
    if(k < 0 || k > dimension_)
      return number_of_cells();
    const std::size_t w = std::size_t(k) + 1;
    const std::vector<std::uint32_t>& V = vertices_[std::size_t(k)];
    std::size_t lo = 0, hi = std::size_t(counts_[std::size_t(k)]);
    while(lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      const std::uint32_t* x = V.data() + mid * w;
      if(std::lexicographical_compare(x, x + w, v, v + w))
        lo = mid + 1;
      else
        hi = mid;
    }
    if(lo < std::size_t(counts_[std::size_t(k)]) && std::equal(v, v + w, V.data() + lo * w))
      return offsets_[std::size_t(k)] + lo;
    return number_of_cells();
  }

private:
  // The k-simplices (k >= 1): the input ones and the facets of the
  // (k+1)-simplices, sorted and merged; fills the facets of dimension k+1.
  void build_dimension(std::size_t k, const std::vector<std::vector<std::uint32_t>>& input, std::size_t nv,
                       std::vector<std::uint32_t>& ids, Sort_workspace& ws, const std::string& who)
  {
    const std::size_t D = std::size_t(dimension_), w = k + 1;
    const std::size_t a = k < input.size() ? input[k].size() / w : 0;
    const std::size_t b = k < D ? std::size_t(counts_[k + 1]) * (k + 2) : 0;
    const std::size_t m = a + b;
    if(m >= std::size_t(std::numeric_limits<std::uint32_t>::max()))
      throw Invalid_input(who + ": more than 2^32 - 1 candidate " + std::to_string(k) +
                          "-simplices; the complex is too large");
    std::vector<std::uint32_t>& cand = ws.candidates;
    cand.resize(m * w);
    if(a)
      std::copy(input[k].begin(), input[k].end(), cand.begin());
    if(b) { // facets of the (k+1)-simplices, slot (s, i) omits vertex i
      const std::vector<std::uint32_t>& up = vertices_[k + 1];
      std::uint32_t* out = cand.data() + a * w;
      for(std::size_t s = 0; s < std::size_t(counts_[k + 1]); ++s) {
        const std::uint32_t* v = up.data() + s * (k + 2);
        for(std::size_t i = 0; i < k + 2; ++i)
          for(std::size_t c = 0; c < k + 2; ++c)
            if(c != i)
              *out++ = v[c];
      }
    }
    std::vector<std::uint32_t>& V = vertices_[k];
    std::vector<std::uint32_t>& perm = ws.permutation;
    sort_tuples(cand, m, w, nv, perm, ws);
    std::size_t groups = 0;
    for(std::size_t j = 0; j < m; ++j)
      groups += ws.first[j];
    V.resize(groups * w);
    ids.resize(a);
    if(b)
      facets_[k + 1].resize(b);
    std::uint32_t id = 0;
    for(std::size_t j = 0; j < m; ++j) {
      const std::uint32_t p = perm[j];
      if(ws.first[j]) {
        const std::uint32_t* t = cand.data() + std::size_t(p) * w;
        std::uint32_t* out = V.data() + std::size_t(id) * w;
        for(std::size_t c = 0; c < w; ++c)
          out[c] = t[c];
        ++id;
      }
      if(p < a)
        ids[p] = id - 1;
      else
        facets_[k + 1][p - a] = id - 1;
    }
    counts_[k] = id;
  }

  // Dimension 0: vertex ids are local ids; all must be used.
  void build_vertices(const std::vector<std::vector<std::uint32_t>>& input, std::size_t nv,
                      std::vector<std::uint32_t>& ids, const std::string& who)
  {
    const std::size_t D = std::size_t(dimension_);
    std::vector<unsigned char> used(nv, 0);
    if(!input.empty())
      for(std::uint32_t v : input[0])
        used[v] = 1;
    if(D >= 1)
      for(std::uint32_t v : vertices_[1])
        used[v] = 1;
    for(std::size_t v = 0; v < nv; ++v)
      if(!used[v])
        throw Invalid_input(who + ": vertex " + std::to_string(v) + " is in no simplex (vertex ids must be 0.." +
                            std::to_string(nv - 1) + ", each used)");
    counts_[0] = nv;
    vertices_[0].resize(nv);
    for(std::size_t v = 0; v < nv; ++v)
      vertices_[0][v] = std::uint32_t(v);
    if(!input.empty())
      ids.assign(input[0].begin(), input[0].end());
    if(D >= 1) { // facet i of an edge omits its vertex i
      const std::vector<std::uint32_t>& e = vertices_[1];
      facets_[1].resize(e.size());
      for(std::size_t j = 0; j < e.size(); j += 2) {
        facets_[1][j] = e[j + 1];
        facets_[1][j + 1] = e[j];
      }
    }
  }

  // The co-facets of the k-simplices: the transpose of the facets of the
  // (k+1)-simplices.
  void transpose(std::size_t k)
  {
    std::vector<std::uint32_t>& start = cofacet_start_[k];
    start.assign(std::size_t(counts_[k]) + 1, 0);
    const std::vector<std::uint32_t>& f = facets_[k + 1];
    for(std::uint32_t x : f)
      ++start[std::size_t(x) + 1];
    for(std::size_t i = 1; i < start.size(); ++i)
      start[i] += start[i - 1];
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    std::vector<std::uint32_t>& co = cofacets_[k];
    co.resize(f.size());
    const std::size_t w = k + 2;
    for(std::size_t j = 0; j < f.size(); ++j)
      co[fill[f[j]]++] = std::uint32_t(j / w);
  }

  // Co-facets of every dimension; on large complexes the dimensions are
  // shared out between two threads (each writes its own arrays only): the
  // largest dimension on one side, the others on the other.
  void build_cofacets(const std::string& who)
  {
    const std::size_t D = std::size_t(dimension_);
    std::size_t entries = 0;
    for(std::size_t k = 0; k < D; ++k) {
      if(facets_[k + 1].size() >= std::size_t(std::numeric_limits<std::uint32_t>::max()))
        throw Invalid_input(who + ": too many co-facets of " + std::to_string(k) + "-simplices");
      entries += facets_[k + 1].size();
    }
    std::size_t largest = 0;
    for(std::size_t k = 1; k < D; ++k)
      if(facets_[k + 1].size() > facets_[largest + 1].size())
        largest = k;
    if(D >= 1)
      run_side_by_side(
        D >= 2 && use_second_thread(entries), [&]() { transpose(largest); },
        [&]() {
          for(std::size_t k = 0; k < D; ++k)
            if(k != largest)
              transpose(k);
        });
    cofacet_start_[D].assign(std::size_t(counts_[D]) + 1, 0);
  }

  int dimension_ = -1;
  std::vector<std::vector<std::uint32_t>> vertices_, facets_, cofacet_start_, cofacets_;
  std::vector<Cell> counts_, offsets_;
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_SIMPLICIAL_STRUCTURE_H
