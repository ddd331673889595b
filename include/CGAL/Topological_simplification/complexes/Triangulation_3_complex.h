// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The finite part of a CGAL 3D triangulation as a model of
// EmbeddedCellComplex, without copying its points.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_3_COMPLEX_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_3_COMPLEX_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/complexes/Simplicial_complex.h>
#include <CGAL/Topological_simplification/complexes/internal/triangulation_adapter_support.h>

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
class Triangulation_3_complex : public Simplicial_complex<void>
{
  using Base = Simplicial_complex<void>;

public:
  /// The triangulation type.
  using Triangulation = Tr;
  /// The point type of the triangulation.
  using Point = typename Tr::Point;
  /// Vertex handles of the triangulation.
  using Vertex_handle = typename Tr::Vertex_handle;
  /// Cell handles of the triangulation.
  using Cell_handle = typename Tr::Cell_handle;

  /// The finite part of `tr`.
  /// \throws Invalid_input when `tr` has no finite vertex.
  explicit Triangulation_3_complex(const Tr& tr) : Triangulation_3_complex(tr, Build(tr)) {}

  /// The triangulation.
  const Tr& triangulation() const { return *tr_; }
  /// The position of vertex `v`, read from the triangulation.
  const Point& point(Cell v) const { return index_.handle(std::size_t(v))->point(); }
  /// The vertex handle of vertex id `v`.
  Vertex_handle vertex_handle(Cell v) const { return index_.handle(std::size_t(v)); }
  /// The vertex id of a finite vertex `vh`, or `number_of_vertices()` for the
  /// infinite vertex (or a vertex not in the triangulation at construction).
  Cell vertex_id(Vertex_handle vh) const { return Cell(index_.id(vh)); }
  /// The cell handle of a 3-cell `c` (when `triangulation().dimension() == 3`).
  Cell_handle cell_handle(Cell c) const { return cells_[std::size_t(c - offset(3))]; }
  /// The cell id of a finite 3D cell `ch` (when `triangulation().dimension() == 3`),
  /// or `number_of_cells()` when it is infinite.
  Cell cell_of(Cell_handle ch) const
  {
    std::vector<std::uint32_t> v(4);
    for(int i = 0; i < 4; ++i) {
      const std::size_t id = index_.id(ch->vertex(i));
      if(id >= index_.size())
        return number_of_cells();
      v[std::size_t(i)] = std::uint32_t(id);
    }
    return find_simplex(v);
  }

private:
  struct Build
  {
    internal::Vertex_handle_index<Vertex_handle> index;
    std::vector<std::vector<std::uint32_t>> by_dimension;
    std::vector<Cell_handle> cells;
    std::vector<std::vector<std::uint32_t>> ids; // filled by the base: ids of the input simplices

    explicit Build(const Tr& tr)
    {
      if(tr.number_of_vertices() == 0)
        throw Invalid_input("Triangulation_3_complex: the triangulation has no finite vertex");
      index.reserve(tr.number_of_vertices());
      for(auto it = tr.finite_vertices_begin(); it != tr.finite_vertices_end(); ++it)
        index.add(it);
      const int d = tr.dimension();
      by_dimension.assign(std::size_t(d) + 1, {});
      std::vector<std::uint32_t>& out = by_dimension[std::size_t(d)];
      Vertex_handle v[4];
      if(d == 3) {
        cells.reserve(tr.number_of_finite_cells());
        for(auto it = tr.finite_cells_begin(); it != tr.finite_cells_end(); ++it) {
          for(int i = 0; i < 4; ++i)
            v[i] = it->vertex(i);
          internal::append_sorted_tuple(index, v, 4, out);
          cells.push_back(it);
        }
      } else if(d == 2) {
        for(auto it = tr.finite_facets_begin(); it != tr.finite_facets_end(); ++it) {
          int k = 0;
          for(int i = 0; i < 4; ++i)
            if(i != it->second)
              v[k++] = it->first->vertex(i);
          internal::append_sorted_tuple(index, v, 3, out);
        }
      } else if(d == 1) {
        for(auto it = tr.finite_edges_begin(); it != tr.finite_edges_end(); ++it) {
          v[0] = it->first->vertex(it->second);
          v[1] = it->first->vertex(it->third);
          internal::append_sorted_tuple(index, v, 2, out);
        }
      } else {
        out.push_back(0);
      }
    }
  };

  Triangulation_3_complex(const Tr& tr, Build&& b)
    : Base(b.by_dimension, b.index.size(), b.ids, "Triangulation_3_complex"), tr_(&tr),
      index_(std::move(b.index))
  {
    if(!b.cells.empty()) { // cells_[local id] = handle
      cells_.resize(b.cells.size());
      const std::vector<std::uint32_t>& ids = b.ids.back();
      for(std::size_t j = 0; j < ids.size(); ++j)
        cells_[ids[j]] = b.cells[j];
    }
  }

  const Tr* tr_;
  internal::Vertex_handle_index<Vertex_handle> index_;
  std::vector<Cell_handle> cells_;
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_3_COMPLEX_H
