// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The finite part of a CGAL 2D triangulation as a model of
// EmbeddedCellComplex, without copying its points.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_2_COMPLEX_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_2_COMPLEX_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/complexes/Triangulation_adapter_base.h>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationComplexes
/// The finite part of a `CGAL::Triangulation_2` (or `Delaunay_triangulation_2`,
/// `Constrained_triangulation_2`, ...) as a model of `EmbeddedCellComplex`:
/// its finite vertices, edges and faces. The infinite vertex and every
/// simplex incident to it are excluded.
///
/// The finite part of a triangulation of a point set covers its convex
/// hull, a triangulated disk (or a segment or a point for degenerate point
/// sets): contractible, Euler characteristic 1, as the package requires.
///
/// Ids, cost and lifetime are as for `Triangulation_3_complex`: vertex ids in
/// the order of `tr.finite_vertices()`, cell ids as in `Simplicial_complex`,
/// facets and co-facets precomputed (32-bit per entry), one vertex handle
/// per vertex and one face handle per triangle; the points are read from the
/// triangulation, which must outlive the adapter unchanged.
///
/// \tparam Tr a `CGAL::Triangulation_2` or a class derived from it.
template <class Tr>
class Triangulation_2_complex
  : public Triangulation_adapter_base<Tr, typename Tr::Vertex_handle, typename Tr::Face_handle>
{
  using Base = Triangulation_adapter_base<Tr, typename Tr::Vertex_handle, typename Tr::Face_handle>;

public:
  /// The triangulation type.
  using Triangulation = Tr;
  /// The point type of the triangulation.
  using Point = typename Tr::Point;
  /// Vertex handles of the triangulation.
  using Vertex_handle = typename Tr::Vertex_handle;
  /// Face handles of the triangulation.
  using Face_handle = typename Tr::Face_handle;
  /// Cell ids.
  using Cell = typename Base::Cell;

  /// The finite part of `tr`.
  /// \throws Invalid_input when `tr` has no finite vertex.
  explicit Triangulation_2_complex(const Tr& tr) : Base(tr, collect(tr), "Triangulation_2_complex") {}

  /// The face handle of a 2-cell `c` (when `triangulation().dimension() == 2`).
  Face_handle face_handle(Cell c) const { return this->top_handle(c); }
  /// The cell id of a finite face `fh` (when `triangulation().dimension() == 2`),
  /// or `number_of_cells()` when it is infinite.
  Cell cell_of(Face_handle fh) const { return this->top_cell_of(fh, 3); }

private:
  static typename Base::Input collect(const Tr& tr)
  {
    if(tr.number_of_vertices() == 0)
      throw Invalid_input("Triangulation_2_complex: the triangulation has no finite vertex");
    typename Base::Input in;
    const int d = tr.dimension();
    const auto same = [](auto it) { return it; };
    in.start(tr.finite_vertices_begin(), tr.finite_vertices_end(), tr.number_of_vertices(), d, same);
    Vertex_handle v[2];
    if(d == 2) {
      in.add_tops(tr.finite_faces_begin(), tr.finite_faces_end(), tr.number_of_faces(), 3, same);
    } else if(d == 1) {
      for(auto it = tr.finite_edges_begin(); it != tr.finite_edges_end(); ++it) {
        v[0] = it->first->vertex(Tr::cw(it->second));
        v[1] = it->first->vertex(Tr::ccw(it->second));
        in.add_top(v, 2);
      }
    } else {
      in.add_single_vertex();
    }
    return in;
  }
};
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_2_COMPLEX_H
