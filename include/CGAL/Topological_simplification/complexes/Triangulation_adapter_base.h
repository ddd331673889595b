// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The base of the triangulation adapters: the finite part of a triangulation
// as a Simplicial_complex, with vertex handles <-> ids and top cells <->
// top-simplex handles. The adapters differ only in how they enumerate the
// finite simplices of their kind of triangulation.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_ADAPTER_BASE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_ADAPTER_BASE_H

#include <CGAL/Topological_simplification/complexes/Simplicial_complex.h>
#include <CGAL/Topological_simplification/complexes/internal/triangulation_adapter_support.h>
#include <CGAL/Topological_simplification/exceptions.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationComplexes
/// What the triangulation adapters (`Triangulation_2_complex`,
/// `Triangulation_3_complex`, `Triangulation_dD_complex`) share: the
/// `Simplicial_complex` of the finite simplices of a triangulation, which
/// is only read, never copied, and vertex handles mapped to dense ids.
/// Not used directly: each adapter derives from it and says how to
/// enumerate the finite simplices of its kind of triangulation.
///
/// The infinite vertex and every simplex incident to it are excluded. The
/// finite part of a triangulation of a point set covers exactly its convex
/// hull, so it is a triangulated ball (or, for degenerate point sets, of a
/// lower dimension): contractible, with Euler characteristic 1, as the
/// package requires.
///
/// **Ids.** Vertex ids follow the order of the triangulation's finite
/// vertices at construction; cell ids are those of `Simplicial_complex` (by
/// dimension, then lexicographically by vertex ids), so vertex `v` is cell
/// `v`. The handles are mapped to ids once: a vector of vertex handles, and
/// a hash map from a vertex's address to its id used only at construction
/// and by `vertex_id()` (vertex info is not used, so any vertex base works
/// and the triangulation is only read).
///
/// **Cost.** Points stay in the triangulation (`point()` reads them).
/// Facets and co-facets are precomputed at construction, as in
/// `Simplicial_complex`: per `k`-simplex `k+1` vertex ids, `k+1` facet ids,
/// one row start and one entry per co-facet (32-bit each), plus one vertex
/// handle per vertex and one handle per top simplex; construction is linear
/// in the number of simplices, plus one hash look-up per simplex vertex.
/// The triangulation must outlive the adapter and must not change meanwhile.
///
/// \tparam Tr the triangulation type
/// \tparam VertexHandle its vertex handle type
/// \tparam TopHandle the handle type of its top simplices (faces, cells, full cells)
template <class Tr, class VertexHandle, class TopHandle>
class Triangulation_adapter_base : public Simplicial_complex<void>
{
  using Base = Simplicial_complex<void>;

public:
  /// The triangulation type.
  using Triangulation = Tr;
  /// The point type of the triangulation.
  using Point = typename Tr::Point;
  /// Vertex handles of the triangulation.
  using Vertex_handle = VertexHandle;
  /// Cell ids.
  using Cell = typename Base::Cell;

  /// The triangulation.
  const Tr& triangulation() const { return *tr_; }
  /// The position of vertex `v`, read from the triangulation.
  const Point& point(Cell v) const { return index_.handle(std::size_t(v))->point(); }
  /// The vertex handle of vertex id `v`.
  VertexHandle vertex_handle(Cell v) const { return index_.handle(std::size_t(v)); }
  /// The vertex id of a finite vertex `vh`, or `number_of_vertices()` for the
  /// infinite vertex (or a vertex not in the triangulation at construction).
  Cell vertex_id(VertexHandle vh) const { return Cell(index_.id(vh)); }
  /// The cell id of a finite top simplex `h` of the triangulation (a face of
  /// a 2D triangulation of dimension 2, a cell of a 3D one of dimension 3, a
  /// full cell of a dD one), or `number_of_cells()` when it is infinite.
  Cell cell_of(TopHandle h) const
  {
    const std::size_t w = std::size_t(dimension()) + 1;
    std::uint32_t v[internal::simplicial_max_dimension + 1];
    for(std::size_t i = 0; i < w; ++i) {
      const std::size_t id = index_.id(h->vertex(int(i)));
      if(id >= index_.size())
        return number_of_cells();
      v[i] = std::uint32_t(id);
    }
    return find_simplex(std::vector<std::uint32_t>(v, v + w));
  }

protected:
  /// \cond SKIP_IN_MANUAL
  using Input = internal::Triangulation_adapter_input<VertexHandle, TopHandle>;

  Triangulation_adapter_base(const Tr& tr, Input&& in, const char* name)
    : Triangulation_adapter_base(tr, std::move(in), name, std::vector<std::vector<std::uint32_t>>())
  {}

  // The input of an adapter named `name`, its `n` finite vertices [begin,
  // end) indexed (`handle` turns an iterator into a vertex handle), ready
  // for top simplices of dimension d.
  template <class Iterator, class ToHandle>
  static Input start_input(const char* name, std::size_t n, int d, Iterator begin, Iterator end, ToHandle handle)
  {
    if(n == 0 || d < 0)
      throw Invalid_input(std::string(name) + ": the triangulation has no finite vertex");
    if(d > internal::simplicial_max_dimension)
      throw Invalid_input(std::string(name) + ": dimension " + std::to_string(d) +
                          " is above 16, which is not supported");
    Input in;
    in.start(begin, end, n, d, handle);
    return in;
  }
  // The same for a 2D or 3D triangulation, whose iterators are handles.
  static Input start_input(const char* name, const Tr& tr)
  {
    return start_input(name, tr.number_of_vertices(), tr.dimension(), tr.finite_vertices_begin(),
                       tr.finite_vertices_end(), [](auto it) { return VertexHandle(it); });
  }

  // The handle of top cell c (valid when handles were collected).
  TopHandle top_handle(Cell c) const { return tops_[std::size_t(c - offset(dimension()))]; }
  /// \endcond

private:
  // `ids` receives, per input dimension, the local id of each input simplex.
  Triangulation_adapter_base(const Tr& tr, Input&& in, const char* name, std::vector<std::vector<std::uint32_t>>&& ids)
    : Base(in.by_dimension, in.index.size(), ids, name), tr_(&tr), index_(std::move(in.index))
  {
    if(!in.tops.empty()) { // tops_[local id] = handle
      tops_.resize(in.tops.size());
      const std::vector<std::uint32_t>& top_ids = ids.back();
      for(std::size_t j = 0; j < top_ids.size(); ++j)
        tops_[top_ids[j]] = in.tops[j];
    }
  }

  const Tr* tr_;
  internal::Vertex_handle_index<VertexHandle> index_;
  std::vector<TopHandle> tops_;
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_TRIANGULATION_ADAPTER_BASE_H
