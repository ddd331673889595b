// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Division of 64-bit integers by a divisor fixed at run time, by one 128-bit
// multiplication and one correction step instead of a hardware division
// (which costs tens of cycles): the implicit cubical complex decodes cell
// ids into coordinates in every facet and co-facet query.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_FAST_DIVISION_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_FAST_DIVISION_H

#include <cstdint>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

class Fast_divisor
{
public:
  Fast_divisor() = default;
  explicit Fast_divisor(std::uint64_t d) : d_(d), m_(d ? ~std::uint64_t(0) / d : 0) {}

  std::uint64_t divisor() const { return d_; }

  // q = x / d and r = x % d. With m = floor((2^64 - 1) / d), the estimate
  // floor(x m / 2^64) is q or q - 1 for every x < 2^64, so one step fixes it.
  void divide(std::uint64_t x, std::uint64_t& q, std::uint64_t& r) const
  {
    q = std::uint64_t((static_cast<unsigned __int128>(x) * m_) >> 64);
    r = x - q * d_;
    if(r >= d_) {
      ++q;
      r -= d_;
    }
  }

private:
  std::uint64_t d_ = 1, m_ = ~std::uint64_t(0);
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_FAST_DIVISION_H
