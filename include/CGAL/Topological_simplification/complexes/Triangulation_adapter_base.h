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

#include <cstdint>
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
/// \tparam Tr the triangulation type
/// \tparam VertexHandle its vertex handle type
/// \tparam TopHandle the handle type of its top simplices (faces, cells, full cells)
template <class Tr, class VertexHandle, class TopHandle>
class Triangulation_adapter_base : public Simplicial_complex<void>
{
  using Base = Simplicial_complex<void>;

public:
  /// The triangulation.
  const Tr& triangulation() const { return *tr_; }
  /// The position of vertex `v`, read from the triangulation.
  const typename Tr::Point& point(Cell v) const { return index_.handle(std::size_t(v))->point(); }
  /// The vertex handle of vertex id `v`.
  VertexHandle vertex_handle(Cell v) const { return index_.handle(std::size_t(v)); }
  /// The vertex id of a finite vertex `vh`, or `number_of_vertices()` for the
  /// infinite vertex (or a vertex not in the triangulation at construction).
  Cell vertex_id(VertexHandle vh) const { return Cell(index_.id(vh)); }

protected:
  /// \cond SKIP_IN_MANUAL
  using Input = internal::Triangulation_adapter_input<VertexHandle, TopHandle>;

  Triangulation_adapter_base(const Tr& tr, Input&& in, const char* name)
    : Triangulation_adapter_base(tr, std::move(in), name, std::vector<std::vector<std::uint32_t>>())
  {}

  // The handle of top cell c (valid when handles were collected).
  TopHandle top_handle(Cell c) const { return tops_[std::size_t(c - offset(dimension()))]; }

  // The cell of the top simplex h (vertices h->vertex(0..w)), or
  // number_of_cells() when one of its vertices is infinite.
  Cell top_cell_of(TopHandle h, std::size_t w) const
  {
    std::uint32_t v[internal::simplicial_max_dimension + 1];
    for(std::size_t i = 0; i < w; ++i) {
      const std::size_t id = index_.id(h->vertex(int(i)));
      if(id >= index_.size())
        return number_of_cells();
      v[i] = std::uint32_t(id);
    }
    return find_simplex(std::vector<std::uint32_t>(v, v + w));
  }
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
