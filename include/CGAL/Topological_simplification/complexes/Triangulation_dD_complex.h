// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The finite part of a CGAL dD triangulation (CGAL::Triangulation,
// Delaunay_triangulation, Regular_triangulation) as a model of
// EmbeddedCellComplex, in any dimension, without copying its points.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_DD_COMPLEX_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_DD_COMPLEX_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/complexes/Simplicial_complex.h>
#include <CGAL/Topological_simplification/complexes/internal/triangulation_adapter_support.h>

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
class Triangulation_dD_complex : public Simplicial_complex<void>
{
  using Base = Simplicial_complex<void>;

public:
  /// The triangulation type.
  using Triangulation = Tr;
  /// The point type of the triangulation.
  using Point = typename Tr::Point;
  /// Vertex handles of the triangulation.
  using Vertex_handle = typename Tr::Vertex_const_handle;
  /// Full-cell handles of the triangulation.
  using Full_cell_handle = typename Tr::Full_cell_const_handle;

  /// The finite part of `tr`.
  /// \throws Invalid_input when `tr` has no finite vertex or its current
  ///         dimension is above 16.
  explicit Triangulation_dD_complex(const Tr& tr) : Triangulation_dD_complex(tr, Build(tr)) {}

  /// The triangulation.
  const Tr& triangulation() const { return *tr_; }
  /// The position of vertex `v`, read from the triangulation.
  const Point& point(Cell v) const { return index_.handle(std::size_t(v))->point(); }
  /// The vertex handle of vertex id `v`.
  Vertex_handle vertex_handle(Cell v) const { return index_.handle(std::size_t(v)); }
  /// The vertex id of a finite vertex `vh`, or `number_of_vertices()` for the infinite vertex.
  Cell vertex_id(Vertex_handle vh) const { return Cell(index_.id(vh)); }
  /// The full-cell handle of a top cell `c` (of dimension `dimension()`).
  Full_cell_handle full_cell_handle(Cell c) const { return cells_[std::size_t(c - offset(dimension()))]; }
  /// The cell id of a finite full cell `fc`, or `number_of_cells()` when it is infinite.
  Cell cell_of(Full_cell_handle fc) const
  {
    const int d = tr_->current_dimension();
    std::vector<std::uint32_t> v(std::size_t(d) + 1);
    for(int i = 0; i <= d; ++i) {
      const std::size_t id = index_.id(fc->vertex(i));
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
    std::vector<std::vector<std::uint32_t>> by_dimension, ids;
    std::vector<Full_cell_handle> cells;

    explicit Build(const Tr& tr)
    {
      if(tr.number_of_vertices() == 0 || tr.current_dimension() < 0)
        throw Invalid_input("Triangulation_dD_complex: the triangulation has no finite vertex");
      const int d = tr.current_dimension();
      if(d > internal::simplicial_max_dimension)
        throw Invalid_input("Triangulation_dD_complex: dimension " + std::to_string(d) +
                            " is above 16, which is not supported");
      index.reserve(tr.number_of_vertices());
      for(auto it = tr.finite_vertices_begin(); it != tr.finite_vertices_end(); ++it)
        index.add(Vertex_handle(it.base()));
      by_dimension.assign(std::size_t(d) + 1, {});
      std::vector<std::uint32_t>& out = by_dimension[std::size_t(d)];
      Vertex_handle v[internal::simplicial_max_dimension + 1];
      for(auto it = tr.finite_full_cells_begin(); it != tr.finite_full_cells_end(); ++it) {
        for(int i = 0; i <= d; ++i)
          v[i] = it->vertex(i);
        internal::append_sorted_tuple(index, v, std::size_t(d) + 1, out);
        cells.push_back(Full_cell_handle(it.base()));
      }
    }
  };

  Triangulation_dD_complex(const Tr& tr, Build&& b)
    : Base(b.by_dimension, b.index.size(), b.ids, "Triangulation_dD_complex"), tr_(&tr),
      index_(std::move(b.index))
  {
    cells_.resize(b.cells.size());
    const std::vector<std::uint32_t>& ids = b.ids.back();
    for(std::size_t j = 0; j < ids.size(); ++j)
      cells_[ids[j]] = b.cells[j];
  }

  const Tr* tr_;
  internal::Vertex_handle_index<Vertex_handle> index_;
  std::vector<Full_cell_handle> cells_;
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_DD_COMPLEX_H
