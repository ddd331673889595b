// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The finite part of a CGAL 2D triangulation as a model of
// EmbeddedCellComplex, without copying its points.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_2_COMPLEX_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_2_COMPLEX_H

#include <CGAL/Topological_simplification/complexes/Triangulation_adapter_base.h>


namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationComplexes
/// The finite part of a `CGAL::Triangulation_2` (or `Delaunay_triangulation_2`,
/// `Constrained_triangulation_2`, ...) as a model of `EmbeddedCellComplex`:
/// its finite vertices, edges and faces, a triangulated disk (or a segment
/// or a point for degenerate point sets). Ids, cost and lifetime: see
/// `Triangulation_adapter_base`.
///
/// \tparam Tr a `CGAL::Triangulation_2` or a class derived from it.
template <class Tr>
class Triangulation_2_complex
  : public Triangulation_adapter_base<Tr, typename Tr::Vertex_handle, typename Tr::Face_handle>
{
  using Base = Triangulation_adapter_base<Tr, typename Tr::Vertex_handle, typename Tr::Face_handle>;

public:
  /// Face handles of the triangulation.
  using Face_handle = typename Tr::Face_handle;
  using typename Base::Cell;

  /// The finite part of `tr`.
  /// \throws Invalid_input when `tr` has no finite vertex.
  explicit Triangulation_2_complex(const Tr& tr) : Base(tr, collect(tr), "Triangulation_2_complex") {}

  /// The face handle of a 2-cell `c` (when `triangulation().dimension() == 2`).
  Face_handle face_handle(Cell c) const { return this->top_handle(c); }

private:
  static typename Base::Input collect(const Tr& tr)
  {
    auto in = Base::start_input("Triangulation_2_complex", tr);
    if(tr.dimension() == 2)
      in.add_tops(tr.finite_faces_begin(), tr.finite_faces_end(), tr.number_of_faces(), 3);
    else
      in.add_edges_or_vertex(tr, [](const auto& e, auto* v) {
        v[0] = e.first->vertex(Tr::cw(e.second));
        v[1] = e.first->vertex(Tr::ccw(e.second));
      });
    return in;
  }
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_2_COMPLEX_H
