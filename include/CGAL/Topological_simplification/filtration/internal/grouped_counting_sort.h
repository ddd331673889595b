// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The counting sort that builds the filtrations of per-element values
// (lower-star, top-cell): the values are sorted once into groups of equal
// value, every cell gets a key (its group, its dimension), and the cells are
// scattered in id order into the buckets of the keys, which gives exactly
// the (time, dimension, id) order. On large complexes two threads count and
// scatter the two halves of the cell ids, each with its own counts: the
// second half goes after the first in every bucket, so the order is the same
// as on one thread.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_FILTRATION_INTERNAL_GROUPED_COUNTING_SORT_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_FILTRATION_INTERNAL_GROUPED_COUNTING_SORT_H

#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/filtration/internal/radix_sort.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// The groups of equal values of `f` in increasing value: `group[i]` is the
// group of f[i]; returns the value of each group.
template <class Index>
std::vector<double> group_equal_values(const std::vector<double>& f, std::vector<Index>& group)
{
  const std::size_t n = f.size();
  group.assign(n, Index(0));
  std::vector<double> group_time;
  std::vector<std::uint64_t> keys(n);
  std::vector<Index> ids(n);
  for(std::size_t v = 0; v < n; ++v) {
    keys[v] = order_preserving_key(f[v]);
    ids[v] = Index(v);
  }
  radix_sort_by_key(keys, ids);
  for(std::size_t i = 0; i < n; ++i) {
    if(i == 0 || keys[i] != keys[i - 1])
      group_time.push_back(f[ids[i]]);
    group[ids[i]] = Index(group_time.size() - 1);
  }
  return group_time;
}

// The filtration of `n_cells` cells whose keys are `key_of(c)` = group *
// `dims` + dimension. `position` (n_cells entries) is the scratch that
// becomes the filtration's position array: key_of(c) may read position[c]
// (and nothing else of it), which keeps what the caller put there until
// the cell's key has been read in both passes.
template <class Index, class KeyOf>
Filtration<Index> filtration_by_group_keys(std::uint64_t n_cells, std::uint64_t dims,
                                           const std::vector<double>& group_time, std::vector<Index>&& position,
                                           KeyOf key_of)
{
  const std::uint64_t n_keys = std::uint64_t(group_time.size()) * dims;
  // The key of each cell is kept in the position array between the two
  // passes when it fits.
  const bool keep_keys = n_keys < std::uint64_t(std::numeric_limits<Index>::max());
  std::vector<Index> order(n_cells);
  // Cells [0, half) counted in `start`, [half, n_cells) in `start2`.
  const bool two = use_second_thread(n_cells);
  const std::uint64_t half = two ? n_cells / 2 : n_cells;
  std::vector<Index> start(std::size_t(n_keys) + 1, Index(0)), start2(two ? std::size_t(n_keys) + 1 : 0, Index(0));
  auto count = [&](std::uint64_t from, std::uint64_t to, std::vector<Index>& counts) {
    for(std::uint64_t c = from; c < to; ++c) {
      const std::uint64_t k = key_of(c);
      ++counts[std::size_t(k) + 1];
      if(keep_keys)
        position[c] = Index(k);
    }
  };
  run_side_by_side(two, [&]() { count(0, half, start); }, [&]() { count(half, n_cells, start2); });
  // Bucket k begins after all cells of lower buckets; in it, the first
  // half's cells come first.
  Index running = 0;
  for(std::size_t k = 0; k < n_keys; ++k) {
    const Index first = start[k + 1], second = two ? start2[k + 1] : Index(0);
    start[k] = running;
    if(two)
      start2[k] = Index(running + first);
    running = Index(running + first + second);
  }
  auto scatter = [&](std::uint64_t from, std::uint64_t to, std::vector<Index>& next) {
    for(std::uint64_t c = from; c < to; ++c) {
      const std::uint64_t k = keep_keys ? std::uint64_t(position[c]) : key_of(c);
      const Index p = next[std::size_t(k)]++;
      order[p] = Index(c);
      position[c] = p;
    }
  };
  run_side_by_side(two, [&]() { scatter(0, half, start); }, [&]() { scatter(half, n_cells, start2); });
  if(two)
    start.swap(start2);
  // Now start[k] is the end of bucket k; the last bucket of a group ends it.
  const bool single = std::all_of(group_time.begin(), group_time.end(), is_float_exact);
  std::vector<float> times32;
  std::vector<double> times64;
  if(single)
    times32.resize(n_cells);
  else
    times64.resize(n_cells);
  std::size_t p = 0;
  for(std::size_t g = 0; g < group_time.size(); ++g) {
    const std::size_t end = start[g * dims + dims - 1];
    if(single)
      std::fill(times32.begin() + p, times32.begin() + end, float(group_time[g]));
    else
      std::fill(times64.begin() + p, times64.begin() + end, group_time[g]);
    p = end;
  }
  return Filtration<Index>::from_trusted_arrays(std::move(order), std::move(position), std::move(times32),
                                                std::move(times64));
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_FILTRATION_INTERNAL_GROUPED_COUNTING_SORT_H
