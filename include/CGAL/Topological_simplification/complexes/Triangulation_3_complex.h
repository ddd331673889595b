// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The finite part of a CGAL 3D triangulation as a model of
// EmbeddedCellComplex, without copying its points.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_3_COMPLEX_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_3_COMPLEX_H

#include <CGAL/Topological_simplification/complexes/Triangulation_adapter_base.h>


namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationComplexes
/// The finite part of a `CGAL::Triangulation_3` (or `Delaunay_triangulation_3`,
/// `Regular_triangulation_3`, ...) as a model of `EmbeddedCellComplex`: its
/// finite vertices, edges, facets and cells. Degenerate triangulations
/// (`tr.dimension() < 3`) are supported: their finite facets, edges or their
/// single vertex are then the top simplices. Ids, cost and lifetime: see
/// `Triangulation_adapter_base`.
///
/// \tparam Tr a `CGAL::Triangulation_3` or a class derived from it.
template <class Tr>
class Triangulation_3_complex
  : public Triangulation_adapter_base<Tr, typename Tr::Vertex_handle, typename Tr::Cell_handle>
{
  using Base = Triangulation_adapter_base<Tr, typename Tr::Vertex_handle, typename Tr::Cell_handle>;

public:
  /// Cell handles of the triangulation.
  using Cell_handle = typename Tr::Cell_handle;
  using typename Base::Cell;

  /// The finite part of `tr`.
  /// \throws Invalid_input when `tr` has no finite vertex.
  explicit Triangulation_3_complex(const Tr& tr) : Base(tr, collect(tr), "Triangulation_3_complex") {}

  /// The cell handle of a 3-cell `c` (when `triangulation().dimension() == 3`).
  Cell_handle cell_handle(Cell c) const { return this->top_handle(c); }

private:
  static typename Base::Input collect(const Tr& tr)
  {
    auto in = Base::start_input("Triangulation_3_complex", tr);
    if(tr.dimension() == 3) {
      in.add_tops(tr.finite_cells_begin(), tr.finite_cells_end(), tr.number_of_finite_cells(), 4);
    } else if(tr.dimension() == 2) {
      typename Base::Vertex_handle v[3];
      for(auto it = tr.finite_facets_begin(); it != tr.finite_facets_end(); ++it) {
        int k = 0;
        for(int i = 0; i < 4; ++i)
          if(i != it->second)
            v[k++] = it->first->vertex(i);
        in.add_top(v, 3);
      }
    } else {
      in.add_edges_or_vertex(tr, [](const auto& e, auto* v) {
        v[0] = e.first->vertex(e.second);
        v[1] = e.first->vertex(e.third);
      });
    }
    return in;
  }
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_3_COMPLEX_H
