// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The finite part of a CGAL 2D triangulation as a model of
// EmbeddedCellComplex, without copying its points.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_2_COMPLEX_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_2_COMPLEX_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/complexes/Simplicial_complex.h>
#include <CGAL/Topological_simplification/complexes/internal/triangulation_adapter_support.h>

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
class Triangulation_2_complex : public Simplicial_complex<void>
{
  using Base = Simplicial_complex<void>;

public:
  /// The triangulation type.
  using Triangulation = Tr;
  /// The point type of the triangulation.
  using Point = typename Tr::Point;
  /// Vertex handles of the triangulation.
  using Vertex_handle = typename Tr::Vertex_handle;
  /// Face handles of the triangulation.
  using Face_handle = typename Tr::Face_handle;

  /// The finite part of `tr`.
  /// \throws Invalid_input when `tr` has no finite vertex.
  explicit Triangulation_2_complex(const Tr& tr) : Triangulation_2_complex(tr, Build(tr)) {}

  /// The triangulation.
  const Tr& triangulation() const { return *tr_; }
  /// The position of vertex `v`, read from the triangulation.
  const Point& point(Cell v) const { return index_.handle(std::size_t(v))->point(); }
  /// The vertex handle of vertex id `v`.
  Vertex_handle vertex_handle(Cell v) const { return index_.handle(std::size_t(v)); }
  /// The vertex id of a finite vertex `vh`, or `number_of_vertices()` for the infinite vertex.
  Cell vertex_id(Vertex_handle vh) const { return Cell(index_.id(vh)); }
  /// The face handle of a 2-cell `c` (when `triangulation().dimension() == 2`).
  Face_handle face_handle(Cell c) const { return faces_[std::size_t(c - offset(2))]; }
  /// The cell id of a finite face `fh` (when `triangulation().dimension() == 2`),
  /// or `number_of_cells()` when it is infinite.
  Cell cell_of(Face_handle fh) const
  {
    std::vector<std::uint32_t> v(3);
    for(int i = 0; i < 3; ++i) {
      const std::size_t id = index_.id(fh->vertex(i));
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
    std::vector<Face_handle> faces;

    explicit Build(const Tr& tr)
    {
      if(tr.number_of_vertices() == 0)
        throw Invalid_input("Triangulation_2_complex: the triangulation has no finite vertex");
      index.reserve(tr.number_of_vertices());
      for(auto it = tr.finite_vertices_begin(); it != tr.finite_vertices_end(); ++it)
        index.add(it);
      const int d = tr.dimension();
      by_dimension.assign(std::size_t(d) + 1, {});
      std::vector<std::uint32_t>& out = by_dimension[std::size_t(d)];
      Vertex_handle v[3];
      if(d == 2) {
        faces.reserve(tr.number_of_faces());
        for(auto it = tr.finite_faces_begin(); it != tr.finite_faces_end(); ++it) {
          for(int i = 0; i < 3; ++i)
            v[i] = it->vertex(i);
          internal::append_sorted_tuple(index, v, 3, out);
          faces.push_back(it);
        }
      } else if(d == 1) {
        for(auto it = tr.finite_edges_begin(); it != tr.finite_edges_end(); ++it) {
          v[0] = it->first->vertex(Tr::cw(it->second));
          v[1] = it->first->vertex(Tr::ccw(it->second));
          internal::append_sorted_tuple(index, v, 2, out);
        }
      } else {
        out.push_back(0);
      }
    }
  };

  Triangulation_2_complex(const Tr& tr, Build&& b)
    : Base(b.by_dimension, b.index.size(), b.ids, "Triangulation_2_complex"), tr_(&tr),
      index_(std::move(b.index))
  {
    if(!b.faces.empty()) {
      faces_.resize(b.faces.size());
      const std::vector<std::uint32_t>& ids = b.ids.back();
      for(std::size_t j = 0; j < ids.size(); ++j)
        faces_[ids[j]] = b.faces[j];
    }
  }

  const Tr* tr_;
  internal::Vertex_handle_index<Vertex_handle> index_;
  std::vector<Face_handle> faces_;
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_2_COMPLEX_H
