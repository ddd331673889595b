// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Union-find on a plain array of parent indices with path halving. The
// representative of a set is chosen by the caller (link(child, root)), which
// is how the elder rule keeps the oldest cell as representative.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_UNION_FIND_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_UNION_FIND_H

#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

template <class Index>
class Union_find
{
public:
  explicit Union_find(std::size_t n) : parent_(n)
  {
    for(std::size_t i = 0; i < n; ++i)
      parent_[i] = Index(i);
  }
  Index find(Index x)
  {
    while(parent_[x] != x) {
      const Index g = parent_[parent_[x]];
      parent_[x] = g;
      x = g;
    }
    return x;
  }
  // Makes root `child` point to root `root`.
  void link(Index child, Index root) { parent_[child] = root; }
  std::size_t memory_bytes() const { return parent_.capacity() * sizeof(Index); }

private:
  std::vector<Index> parent_;
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_PERSISTENCE_INTERNAL_UNION_FIND_H
