// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The cells of simplify()'s protected_cells() parameter: a bit per cell,
// asked of the caller's predicate once, and the range that the skeletons'
// set-up reads: the (co-)generator cells, then the protected cells of one
// side, without a list of them in memory (a label map may protect most
// of a large complex).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_PROTECTED_CELLS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_PROTECTED_CELLS_H

#include <CGAL/Topological_simplification/filtration/Filtration.h>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

class Protected_cells
{
public:
  Protected_cells() = default;
  template <class Predicate>
  Protected_cells(std::size_t cells, const Predicate& is_protected) : bits_((cells + 63) / 64, 0)
  {
    for(std::size_t c = 0; c < cells; ++c)
      if(is_protected(std::uint64_t(c)))
        bits_[c >> 6] |= std::uint64_t(1) << (c & 63);
  }
  bool contains(std::size_t c) const { return (bits_[c >> 6] >> (c & 63)) & 1u; }
  const std::vector<std::uint64_t>& words() const { return bits_; }

private:
  std::vector<std::uint64_t> bits_;
};

// The cells of `first`, then the protected cells that the side `Side` of
// `F` contains: a range for `for(c : range)`.
template <class Side, class Index>
class Protected_on_side
{
public:
  struct End
  {};
  class Iterator
  {
  public:
    Iterator(const Protected_on_side& r) : r_(r) { settle(); }
    Index operator*() const { return i_ < r_.first_.size() ? r_.first_[i_] : Index(64 * w_ + ctz(bits_)); }
    Iterator& operator++()
    {
      if(i_ < r_.first_.size())
        ++i_;
      else
        bits_ &= bits_ - 1;
      settle();
      return *this;
    }
    bool operator!=(End) const { return i_ < r_.first_.size() || w_ < r_.words_.size(); }

  private:
    static std::size_t ctz(std::uint64_t x) { return std::size_t(__builtin_ctzll(x)); }
    // Past the listed cells: on the next protected cell of the side, or at the end.
    void settle()
    {
      if(i_ < r_.first_.size())
        return;
      for(;;) {
        for(; bits_ != 0; bits_ &= bits_ - 1)
          if(Side::contains(r_.F_, 64 * w_ + ctz(bits_)))
            return;
        if(++w_ >= r_.words_.size())
          return;
        bits_ = r_.words_[w_];
      }
    }

    const Protected_on_side& r_;
    std::size_t i_ = 0, w_ = 0;
    std::uint64_t bits_ = r_.words_.empty() ? 0 : r_.words_[0];
  };

  Protected_on_side(const std::vector<Index>& first, const Protected_cells& cells, const Filtration<Index>& F)
    : first_(first), words_(cells.words()), F_(F)
  {}
  Iterator begin() const { return Iterator(*this); }
  End end() const { return {}; }

private:
  const std::vector<Index>& first_;
  const std::vector<std::uint64_t>& words_;
  const Filtration<Index>& F_;
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_PROTECTED_CELLS_H
