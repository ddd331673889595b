// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The shape of a filtration (its cells of negative time) as one bit per
// cell: what Step 3 reads of a simplified filtration, so that the pipelines
// can free the filtration (8 to 16 bytes per cell) before contouring.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_FILTRATION_SHAPE_CELLS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_FILTRATION_SHAPE_CELLS_H

#include <CGAL/Topological_simplification/filtration/Filtration.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationFiltration
/// The cells of the shape of a filtration, `{c : F.is_negative(c)}`, one bit
/// per cell. The contouring functions take it in place of the filtration
/// (with explicit vertex values, since it has no times).
class Shape_cells
{
public:
  Shape_cells() = default;

  /// The shape of `F`.
  template <class Index>
  explicit Shape_cells(const Filtration<Index>& F) : size_(F.size()), bits_((F.size() + 63) / 64, 0)
  {
    // The shape is the first positions of the order: one pass over them.
    const std::size_t negative = F.number_of_negative_cells();
    for(std::size_t p = 0; p < negative; ++p) {
      const std::size_t c = std::size_t(F.cell(p));
      bits_[c >> 6] |= std::uint64_t(1) << (c & 63);
    }
  }

  /// The number of cells of the complex.
  std::size_t size() const { return size_; }
  /// Whether cell `c` belongs to the shape.
  bool is_negative(std::size_t c) const { return (bits_[c >> 6] >> (c & 63)) & 1u; }
  /// Bytes held.
  std::size_t memory_bytes() const { return bits_.capacity() * sizeof(std::uint64_t); }

private:
  std::size_t size_ = 0;
  std::vector<std::uint64_t> bits_;
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_FILTRATION_SHAPE_CELLS_H
