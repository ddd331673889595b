// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The finite part of a CGAL dD triangulation (CGAL::Triangulation,
// Delaunay_triangulation, Regular_triangulation) as a model of
// EmbeddedCellComplex, in any dimension, without copying its points.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_DD_COMPLEX_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_DD_COMPLEX_H

#include <CGAL/Topological_simplification/complexes/Triangulation_adapter_base.h>

#include <cstddef>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationComplexes
/// The finite part of a dD `CGAL::Triangulation<Traits>` (or
/// `Delaunay_triangulation<Traits>`, ...) as a model of `EmbeddedCellComplex`,
/// of dimension `tr.current_dimension()` (at most 16): its finite full cells
/// and all their faces. Ids, cost and lifetime: see
/// `Triangulation_adapter_base`.
///
/// \tparam Tr a `CGAL::Triangulation<Traits, TDS>` or a class derived from it.
template <class Tr>
class Triangulation_dD_complex
  : public Triangulation_adapter_base<Tr, typename Tr::Vertex_const_handle,
                                                typename Tr::Full_cell_const_handle>
{
  using Base = Triangulation_adapter_base<Tr, typename Tr::Vertex_const_handle,
                                                    typename Tr::Full_cell_const_handle>;

public:
  /// Full-cell handles of the triangulation.
  using Full_cell_handle = typename Tr::Full_cell_const_handle;
  using typename Base::Cell;

  /// The finite part of `tr`.
  /// \throws Invalid_input when `tr` has no finite vertex or its current
  ///         dimension is above 16.
  explicit Triangulation_dD_complex(const Tr& tr) : Base(tr, collect(tr), "Triangulation_dD_complex") {}

  /// The full-cell handle of a top cell `c` (of dimension `dimension()`).
  Full_cell_handle full_cell_handle(Cell c) const { return this->top_handle(c); }

private:
  static typename Base::Input collect(const Tr& tr)
  {
    using Vertex_handle = typename Base::Vertex_handle;
    const int d = tr.current_dimension();
    auto in = Base::start_input("Triangulation_dD_complex", tr.number_of_vertices(), d, tr.finite_vertices_begin(),
                                tr.finite_vertices_end(), [](auto it) { return Vertex_handle(it.base()); });
    in.add_tops(tr.finite_full_cells_begin(), tr.finite_full_cells_end(), tr.number_of_full_cells(),
                std::size_t(d) + 1, [](auto it) { return Full_cell_handle(it.base()); });
    return in;
  }
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_DD_COMPLEX_H
