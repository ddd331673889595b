// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// LSD radix sort of (64-bit key, id) pairs, and the order-preserving map from
// doubles to 64-bit keys that it sorts.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_RADIX_SORT_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_RADIX_SORT_H

#include <array>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Monotone bijection from finite doubles (with -0 folded into +0 by the
// caller) to unsigned integers: flip all bits of negatives, the sign bit of
// non-negatives.
inline std::uint64_t order_preserving_key(double x)
{
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return (bits >> 63) ? ~bits : (bits | (std::uint64_t(1) << 63));
}

// Sorts `keys` ascending and applies the same permutation to `ids`; stable.
// 16-bit digits; a digit on which all keys agree costs one counting pass and
// no scatter, so integer-valued data sorts in one or two scatters.
template <class Id>
void radix_sort_by_key(std::vector<std::uint64_t>& keys, std::vector<Id>& ids)
{
  const std::size_t n = keys.size();
  if(n < 2)
    return;
  std::vector<std::uint64_t> keys_tmp(n);
  std::vector<Id> ids_tmp(n);
  std::vector<std::size_t> count(1u << 16);
  for(int shift = 0; shift < 64; shift += 16) {
    std::fill(count.begin(), count.end(), std::size_t(0));
    for(std::size_t i = 0; i < n; ++i)
      ++count[(keys[i] >> shift) & 0xFFFFu];
    if(count[(keys[0] >> shift) & 0xFFFFu] == n)
      continue; // every key has this digit
    std::size_t sum = 0;
    for(std::size_t& c : count) {
      const std::size_t k = c;
      c = sum;
      sum += k;
    }
    for(std::size_t i = 0; i < n; ++i) {
      const std::size_t dst = count[(keys[i] >> shift) & 0xFFFFu]++;
      keys_tmp[dst] = keys[i];
      ids_tmp[dst] = ids[i];
    }
    keys.swap(keys_tmp);
    ids.swap(ids_tmp);
  }
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_RADIX_SORT_H
