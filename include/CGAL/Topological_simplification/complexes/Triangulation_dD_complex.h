// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The finite part of a CGAL dD triangulation (CGAL::Triangulation,
// Delaunay_triangulation, Regular_triangulation) as a model of
// EmbeddedCellComplex, in any dimension, without copying its points.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_DD_COMPLEX_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_DD_COMPLEX_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/complexes/Triangulation_adapter_base.h>

#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationComplexes
/// The finite part of a dD `CGAL::Triangulation<Traits>` (or
/// `Delaunay_triangulation<Traits>`, ...) as a model of `EmbeddedCellComplex`,
/// of dimension `tr.current_dimension()` (at most 16): its finite full cells
/// and all their faces. The infinite vertex and every simplex incident to it
/// are excluded.
///
/// The finite part covers the convex hull of the points, a triangulated
/// ball of dimension `current_dimension()`: contractible, Euler
/// characteristic 1, as the package requires.
///
/// Ids, cost and lifetime are as for `Triangulation_3_complex`: vertex ids in
/// the order of `tr.finite_vertices_begin()`, cell ids as in
/// `Simplicial_complex`, facets and co-facets precomputed (32-bit per
/// entry), one vertex handle per vertex and one full-cell handle per top
/// simplex; the points are read from the triangulation, which must outlive
/// the adapter unchanged.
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
  /// The triangulation type.
  using Triangulation = Tr;
  /// The point type of the triangulation.
  using Point = typename Tr::Point;
  /// Vertex handles of the triangulation.
  using Vertex_handle = typename Tr::Vertex_const_handle;
  /// Full-cell handles of the triangulation.
  using Full_cell_handle = typename Tr::Full_cell_const_handle;
  /// Cell ids.
  using Cell = typename Base::Cell;

  /// The finite part of `tr`.
  /// \throws Invalid_input when `tr` has no finite vertex or its current
  ///         dimension is above 16.
  explicit Triangulation_dD_complex(const Tr& tr) : Base(tr, collect(tr), "Triangulation_dD_complex") {}

  /// The full-cell handle of a top cell `c` (of dimension `dimension()`).
  Full_cell_handle full_cell_handle(Cell c) const { return this->top_handle(c); }
  /// The cell id of a finite full cell `fc`, or `number_of_cells()` when it is infinite.
  Cell cell_of(Full_cell_handle fc) const
  {
    return this->top_cell_of(fc, std::size_t(this->triangulation().current_dimension()) + 1);
  }

private:
  static typename Base::Input collect(const Tr& tr)
  {
    if(tr.number_of_vertices() == 0 || tr.current_dimension() < 0)
      throw Invalid_input("Triangulation_dD_complex: the triangulation has no finite vertex");
    const int d = tr.current_dimension();
    if(d > internal::simplicial_max_dimension)
      throw Invalid_input("Triangulation_dD_complex: dimension " + std::to_string(d) +
                          " is above 16, which is not supported");
    typename Base::Input in;
    in.start(tr.finite_vertices_begin(), tr.finite_vertices_end(), tr.number_of_vertices(), d,
             [](auto it) { return Vertex_handle(it.base()); });
    in.add_tops(tr.finite_full_cells_begin(), tr.finite_full_cells_end(), tr.number_of_full_cells(),
                std::size_t(d) + 1, [](auto it) { return Full_cell_handle(it.base()); });
    return in;
  }
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_DD_COMPLEX_H
