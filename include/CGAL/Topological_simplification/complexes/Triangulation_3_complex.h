// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The finite part of a CGAL 3D triangulation as a model of
// EmbeddedCellComplex, without copying its points.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_3_COMPLEX_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_3_COMPLEX_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/complexes/Triangulation_adapter_base.h>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationComplexes
/// The finite part of a `CGAL::Triangulation_3` (or `Delaunay_triangulation_3`,
/// `Regular_triangulation_3`, ...) as a model of `EmbeddedCellComplex`: its
/// finite vertices, edges, facets and cells. The infinite vertex and every
/// simplex incident to it are excluded.
///
/// The finite part of a triangulation of a point set covers exactly its
/// convex hull, so it is a triangulated ball (or, for degenerate point sets,
/// a triangulated polygon, segment or point): contractible, with Euler
/// characteristic 1, as the package requires. Degenerate triangulations
/// (`tr.dimension() < 3`) are supported: their finite facets, edges or their
/// single vertex are then the top simplices.
///
/// **Ids.** Vertex ids follow the order of `tr.finite_vertices()` at
/// construction; cell ids are those of `Simplicial_complex` (by dimension,
/// then lexicographically by vertex ids), so vertex `v` is cell `v`.
/// The handles are mapped to ids once: a vector of vertex handles, and a
/// hash map from a vertex's address to its id used only at construction
/// and by `vertex_id()` (vertex info is not used, so any vertex base works
/// and the triangulation is only read).
///
/// **Cost.** Points stay in the triangulation (`point()` reads them).
/// Facets and co-facets are precomputed at construction, as in
/// `Simplicial_complex`: per `k`-simplex `k+1` vertex ids, `k+1` facet ids,
/// one row start and one entry per co-facet (32-bit each), plus one vertex
/// handle per vertex and one cell handle per tetrahedron; construction is
/// linear in the number of simplices, plus one hash look-up per cell vertex.
/// The triangulation must outlive the adapter and must not change meanwhile.
///
/// \tparam Tr a `CGAL::Triangulation_3` or a class derived from it.
template <class Tr>
class Triangulation_3_complex
  : public Triangulation_adapter_base<Tr, typename Tr::Vertex_handle, typename Tr::Cell_handle>
{
  using Base = Triangulation_adapter_base<Tr, typename Tr::Vertex_handle, typename Tr::Cell_handle>;

public:
  /// The triangulation type.
  using Triangulation = Tr;
  /// The point type of the triangulation.
  using Point = typename Tr::Point;
  /// Vertex handles of the triangulation.
  using Vertex_handle = typename Tr::Vertex_handle;
  /// Cell handles of the triangulation.
  using Cell_handle = typename Tr::Cell_handle;
  /// Cell ids.
  using Cell = typename Base::Cell;

  /// The finite part of `tr`.
  /// \throws Invalid_input when `tr` has no finite vertex.
  explicit Triangulation_3_complex(const Tr& tr) : Base(tr, collect(tr), "Triangulation_3_complex") {}

  /// The cell handle of a 3-cell `c` (when `triangulation().dimension() == 3`).
  Cell_handle cell_handle(Cell c) const { return this->top_handle(c); }
  /// The cell id of a finite 3D cell `ch` (when `triangulation().dimension() == 3`),
  /// or `number_of_cells()` when it is infinite.
  Cell cell_of(Cell_handle ch) const { return this->top_cell_of(ch, 4); }

private:
  static typename Base::Input collect(const Tr& tr)
  {
    if(tr.number_of_vertices() == 0)
      throw Invalid_input("Triangulation_3_complex: the triangulation has no finite vertex");
    typename Base::Input in;
    const int d = tr.dimension();
    const auto same = [](auto it) { return it; };
    in.start(tr.finite_vertices_begin(), tr.finite_vertices_end(), tr.number_of_vertices(), d, same);
    Vertex_handle v[3];
    if(d == 3) {
      in.add_tops(tr.finite_cells_begin(), tr.finite_cells_end(), tr.number_of_finite_cells(), 4, same);
    } else if(d == 2) {
      for(auto it = tr.finite_facets_begin(); it != tr.finite_facets_end(); ++it) {
        int k = 0;
        for(int i = 0; i < 4; ++i)
          if(i != it->second)
            v[k++] = it->first->vertex(i);
        in.add_top(v, 3);
      }
    } else if(d == 1) {
      for(auto it = tr.finite_edges_begin(); it != tr.finite_edges_end(); ++it) {
        v[0] = it->first->vertex(it->second);
        v[1] = it->first->vertex(it->third);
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

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_3_COMPLEX_H
