// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Sweeps whose every step starts with a cache miss (a union-find node or a
// state word of a cell met in filtration order, scattered in memory): the
// items are decoded a few steps ahead of their use, so that their memory is
// fetched while earlier items are processed. The order of the work, and so
// its result, does not change.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_LOOKAHEAD_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_LOOKAHEAD_H

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// A hint that *p will soon be read (or written: the same instruction, as
// GCC emits for both without -march). On x86 an asm statement, because GCC
// deletes a loop whose only effect is __builtin_prefetch (to the optimizer
// it has none), such as a walk over the facets of a cell that only fetches
// their words; the asm is volatile, so it stays.
inline void prefetch_for_read(const void* p)
{
#if(defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
  asm volatile("prefetcht0 %0" : : "m"(*static_cast<const char*>(p)));
#elif defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p, 0);
#else
  (void)p;
#endif
}

inline void prefetch_for_write(const void* p)
{
#if(defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
  prefetch_for_read(p);
#elif defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p, 1);
#else
  (void)p;
#endif
}

// Calls use(item) for each item that next(item) produces, in order; next()
// runs `Ahead` items before the use of the same item (it decodes the item
// and prefetches what use() will read) and returns false when there is none
// left.
template <class Item, int Ahead = 16, class Next, class Use>
void with_lookahead(Next&& next, Use&& use)
{
  static_assert(Ahead > 0 && (Ahead & (Ahead - 1)) == 0, "a power of two");
  Item ring[Ahead];
  int head = 0, count = 0;
  bool more = true;
  for(;;) {
    while(more && count < Ahead) {
      if(next(ring[(head + count) & (Ahead - 1)]))
        ++count;
      else
        more = false;
    }
    if(count == 0)
      return;
    use(static_cast<const Item&>(ring[head]));
    head = (head + 1) & (Ahead - 1);
    --count;
  }
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_LOOKAHEAD_H
