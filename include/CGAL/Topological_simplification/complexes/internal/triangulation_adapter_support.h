// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Shared by the triangulation adapters: dense vertex ids for vertex handles
// (a vector of handles, and a hash map from the vertex's address to its id,
// both built once), and what an adapter collects from its triangulation:
// the flat, sorted, per-dimension tuples of the top simplices that
// Simplicial_structure takes, with the handles of the top simplices.
//
// Why a hash map and not vertex info: a `Triangulation_vertex_base_with_info`
// would force the user's vertex type and write into the user's
// triangulation; the adapter must work on any triangulation, read-only. The
// map is used only at construction and by `vertex_id(handle)`; the
// CellComplex queries never touch it.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_TRIANGULATION_ADAPTER_SUPPORT_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_TRIANGULATION_ADAPTER_SUPPORT_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/complexes/internal/simplicial_structure.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

template <class VertexHandle>
class Vertex_handle_index
{
public:
  void add(VertexHandle v)
  {
    if(handles_.size() >= std::size_t(std::numeric_limits<std::uint32_t>::max()) - 1)
      throw Invalid_input("triangulation adapter: more than 2^32 - 2 vertices");
    ids_.emplace(key(v), std::uint32_t(handles_.size()));
    handles_.push_back(v);
  }
  void reserve(std::size_t n)
  {
    handles_.reserve(n);
    ids_.reserve(n);
  }
  std::size_t size() const { return handles_.size(); }
  VertexHandle handle(std::size_t i) const { return handles_[i]; }
  // The id of v, or size() when v is not indexed (e.g. the infinite vertex).
  std::size_t id(VertexHandle v) const
  {
    const auto it = ids_.find(key(v));
    return it == ids_.end() ? handles_.size() : std::size_t(it->second);
  }

private:
  static const void* key(VertexHandle v) { return static_cast<const void*>(&*v); }
  std::vector<VertexHandle> handles_;
  std::unordered_map<const void*, std::uint32_t> ids_;
};

// Appends the sorted ids of the vertices `v[0..w)` as one tuple.
template <class VertexIndex, class VertexHandle>
void append_sorted_tuple(const VertexIndex& index, const VertexHandle* v, std::size_t w, std::vector<std::uint32_t>& out)
{
  std::uint32_t t[simplicial_max_dimension + 1];
  for(std::size_t i = 0; i < w; ++i)
    t[i] = std::uint32_t(index.id(v[i]));
  std::sort(t, t + w);
  out.insert(out.end(), t, t + w);
}

// What an adapter collects from its triangulation before the base is built:
// the vertex index, the sorted tuples of the top simplices (one dimension)
// and, when the top simplices have handles, those handles in input order.
template <class VertexHandle, class TopHandle>
struct Triangulation_adapter_input
{
  Vertex_handle_index<VertexHandle> index;
  std::vector<std::vector<std::uint32_t>> by_dimension;
  std::vector<TopHandle> tops;

  // Indexes the n finite vertices [begin, end) in that order and starts the
  // tuples of dimension d (the top simplices all have it). `handle` turns
  // an iterator into a VertexHandle.
  template <class Iterator, class ToHandle>
  void start(Iterator begin, Iterator end, std::size_t n, int d, ToHandle handle)
  {
    index.reserve(n);
    for(Iterator it = begin; it != end; ++it)
      index.add(handle(it));
    by_dimension.assign(std::size_t(d) + 1, {});
  }
  // The n top simplices [begin, end) of w vertices each (`it->vertex(i)`),
  // with their handles `handle(it)`.
  template <class Iterator, class ToHandle>
  void add_tops(Iterator begin, Iterator end, std::size_t n, std::size_t w, ToHandle handle)
  {
    VertexHandle v[simplicial_max_dimension + 1];
    tops.reserve(n);
    for(Iterator it = begin; it != end; ++it) {
      for(std::size_t i = 0; i < w; ++i)
        v[i] = it->vertex(int(i));
      add_top(v, w, handle(it));
    }
  }
  // The same for iterators that are handles.
  template <class Iterator>
  void add_tops(Iterator begin, Iterator end, std::size_t n, std::size_t w)
  {
    add_tops(begin, end, n, w, [](Iterator it) { return TopHandle(it); });
  }
  // One top simplex of vertices v[0..w), with its handle.
  void add_top(const VertexHandle* v, std::size_t w, TopHandle h)
  {
    add_top(v, w);
    tops.push_back(h);
  }
  // One top simplex without a handle (a degenerate triangulation's faces).
  void add_top(const VertexHandle* v, std::size_t w) { append_sorted_tuple(index, v, w, by_dimension.back()); }
  // The top simplices of a 2D or 3D triangulation `tr` of dimension 1 (its
  // finite edges, whose two vertices `ends(edge, v)` writes) or 0 (its
  // single vertex).
  template <class Tr, class Ends>
  void add_edges_or_vertex(const Tr& tr, Ends ends)
  {
    if(tr.dimension() == 0) {
      by_dimension.back().push_back(0);
      return;
    }
    VertexHandle v[2];
    for(auto it = tr.finite_edges_begin(); it != tr.finite_edges_end(); ++it) {
      ends(*it, v);
      add_top(v, 2);
    }
  }
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_TRIANGULATION_ADAPTER_SUPPORT_H
