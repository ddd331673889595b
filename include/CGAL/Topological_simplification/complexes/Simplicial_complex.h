// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An explicit simplicial complex, a model of CellComplex (and of
// EmbeddedCellComplex when it carries points), built from its top
// simplices: every face is derived; vertex tuples per dimension in flat
// arrays, facets at a fixed stride, co-facets in compressed-row form.
// Construction is linear in the number of face slots (radix sort), see
// internal/simplicial_structure.h.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLICIAL_COMPLEX_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLICIAL_COMPLEX_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/complexes/internal/simplicial_structure.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationComplexes
/// Simplices of one dimension `k` as one flat array of `k+1` vertex ids per
/// simplex: the fastest input of `Simplicial_complex` (no per-simplex object).
struct Simplex_array
{
  int dimension = 0;                   ///< the dimension `k` of every simplex
  std::vector<std::uint32_t> vertices; ///< `k+1` vertex ids per simplex, in any order within a simplex
};

/// \ingroup PkgTopologicalSimplificationComplexes
/// An explicit simplicial complex, a model of `CellComplex`, and of
/// `EmbeddedCellComplex` when `Point_` is not `void`.
///
/// It is built from simplices given as tuples of vertex ids (its top
/// simplices, of one dimension or mixed, in any order within a tuple);
/// every face is derived and duplicates are merged.
///
/// **Cell ids** are ordered by dimension, then lexicographically by the
/// sorted vertex tuple: the `k`-cells are `[offset(k), offset(k+1))`. In
/// particular vertex `v` is cell `v`. The facet `i` of a `k`-cell (in
/// `for_each_facet()` order) omits its `i`-th vertex; co-facets come in
/// increasing id order.
///
/// **Vertex ids** must be `0..n-1` and each must be in some simplex; `n` is
/// the number of points when points are given, else the largest id plus one.
///
/// **Contractibility.** The algorithms of the package require a
/// contractible complex (a triangulated ball, for instance), as the paper's
/// §5.1 assumes; the Euler characteristic of such a complex is 1. The
/// constructor does not reject other complexes (persistence is defined on
/// any complex); `euler_characteristic()` is the cheap necessary check.
///
/// **Cost.** Per `k`-simplex: `k+1` vertex ids and `k+1` facet ids, one row
/// start and one entry per co-facet, all 32-bit. A million tetrahedra build
/// in about a second (see the tests).
///
/// \tparam Point_ the point type of the vertices, or `void` for a purely
///         combinatorial complex.
template <class Point_ = void>
class Simplicial_complex
{
  template <class T>
  using is_flat = std::bool_constant<std::is_same<T, Simplex_array>::value ||
                                     std::is_same<T, std::vector<Simplex_array>>::value>;

public:
  /// Cell ids, dense in `[0, number_of_cells())`; vertex ids use the same type.
  using Cell = std::uint64_t;
  /// The point type (`void` for a complex without points, which then has no `point()`).
  using Point = Point_;

  /// The complex of `simplices`, a range of ranges of non-negative integer
  /// vertex ids (e.g. `std::vector<std::array<int, 4>>`); available when
  /// `Point_` is `void`.
  /// \throws Invalid_input on an empty input or simplex, a negative vertex
  ///         id, a repeated vertex in a simplex, a simplex of dimension above
  ///         16, or a vertex id in `[0, max id]` used by no simplex.
  template <class SimplexRange, class P = Point_,
            std::enable_if_t<std::is_void<P>::value && !is_flat<SimplexRange>::value, int> = 0>
  explicit Simplicial_complex(const SimplexRange& simplices)
  {
    build_from_ranges(simplices, nullptr);
  }

  /// The complex of `simplices` (as above) with `points[v]` at vertex `v`;
  /// available when `Point_` is not `void`.
  /// \throws Invalid_input as above, and when a vertex id is not below
  ///         `points.size()`.
  template <class SimplexRange, class P = Point_,
            std::enable_if_t<!std::is_void<P>::value && !is_flat<SimplexRange>::value, int> = 0>
  Simplicial_complex(const SimplexRange& simplices, std::vector<P> points) : points_(std::move(points))
  {
    const std::size_t n = points_.size();
    build_from_ranges(simplices, &n);
  }

  /// The complex of the flat simplex arrays `simplices` (one per dimension
  /// present, or several of one dimension); available when `Point_` is `void`.
  /// \throws Invalid_input as the range constructor.
  template <class P = Point_, std::enable_if_t<std::is_void<P>::value, int> = 0>
  explicit Simplicial_complex(const std::vector<Simplex_array>& simplices)
  {
    build_from_arrays(simplices, nullptr);
  }

  /// The complex of one flat simplex array; available when `Point_` is `void`.
  /// \throws Invalid_input as the range constructor.
  template <class P = Point_, std::enable_if_t<std::is_void<P>::value, int> = 0>
  explicit Simplicial_complex(const Simplex_array& simplices)
  {
    build_from_arrays(std::vector<Simplex_array>{simplices}, nullptr);
  }

  /// The complex of flat simplex arrays with `points[v]` at vertex `v`;
  /// available when `Point_` is not `void`.
  /// \throws Invalid_input as the range constructor with points.
  template <class P = Point_, std::enable_if_t<!std::is_void<P>::value, int> = 0>
  Simplicial_complex(const std::vector<Simplex_array>& simplices, std::vector<P> points)
    : points_(std::move(points))
  {
    const std::size_t n = points_.size();
    build_from_arrays(simplices, &n);
  }

  /// The dimension of the complex: the largest dimension of a simplex.
  int dimension() const { return structure_.dimension(); }
  /// The number of simplices of all dimensions.
  Cell number_of_cells() const { return structure_.number_of_cells(); }
  /// The number of `k`-simplices (0 when `k` is out of `[0, dimension()]`).
  Cell number_of_cells(int k) const { return structure_.number_of_cells(k); }
  /// The number of vertices.
  Cell number_of_vertices() const { return structure_.number_of_vertices(); }
  /// The id of the first `k`-cell (`0 <= k <= dimension() + 1`); `offset(dimension() + 1)` is `number_of_cells()`.
  Cell offset(int k) const { return structure_.offset(k); }
  /// The dimension of cell `c`.
  int cell_dimension(Cell c) const { return structure_.cell_dimension(c); }

  /// Calls `f(facet)` for the `k+1` facets of a `k`-cell (none for a
  /// vertex); facet `i` omits the `i`-th vertex of `for_each_vertex()`.
  template <class F>
  void for_each_facet(Cell c, F&& f) const
  {
    structure_.for_each_facet(c, f);
  }
  /// Calls `f(cofacet)` for each co-facet of `c`, in increasing id order.
  template <class F>
  void for_each_cofacet(Cell c, F&& f) const
  {
    structure_.for_each_cofacet(c, f);
  }
  /// Calls `f(v)` for the `k+1` vertex ids of a `k`-cell, increasing.
  template <class F>
  void for_each_vertex(Cell c, F&& f) const
  {
    structure_.for_each_vertex(c, f);
  }
  /// The cell of vertex `v`, which is `v`.
  Cell vertex_cell(Cell v) const { return v; }

  /// The position of vertex `v`; available when `Point_` is not `void`.
  template <class P = Point_, std::enable_if_t<!std::is_void<P>::value, int> = 0>
  const P& point(Cell v) const
  {
    return points_[std::size_t(v)];
  }

  /// The cell id of the `i`-th input simplex (in input order, counting the
  /// simplices of every input array in turn).
  Cell input_simplex_cell(std::size_t i) const { return input_cells_[i]; }
  /// The number of input simplices.
  std::size_t number_of_input_simplices() const { return input_cells_.size(); }

  /// The cell whose vertex set is `vertices` (in any order), or
  /// `number_of_cells()` when the complex has no such simplex.
  template <class VertexRange>
  Cell find_simplex(const VertexRange& vertices) const
  {
    std::vector<std::uint32_t> v;
    for(const auto& x : vertices) {
      if(is_negative(x) || std::uint64_t(x) >= std::uint64_t(number_of_vertices()))
        return number_of_cells();
      v.push_back(std::uint32_t(x));
    }
    std::sort(v.begin(), v.end());
    if(v.empty() || std::adjacent_find(v.begin(), v.end()) != v.end())
      return number_of_cells();
    return structure_.find(v.data(), int(v.size()) - 1);
  }

  /// The sum over `k` of `(-1)^k` times the number of `k`-simplices; 1 for
  /// a contractible complex, as the algorithms of the package require.
  long long euler_characteristic() const { return structure_.euler_characteristic(); }

  /// Bytes held by the combinatorial arrays (not counting points).
  std::size_t memory_bytes() const { return structure_.memory_bytes(); }

protected:
  /// \cond SKIP_IN_MANUAL
  // For the triangulation adapters: flat sorted-and-checked input per dimension.
  Simplicial_complex(const std::vector<std::vector<std::uint32_t>>& by_dimension, std::size_t nv,
                     std::vector<std::vector<std::uint32_t>>& input_ids, const std::string& who)
  {
    structure_.build(by_dimension, nv, input_ids, who);
  }
  /// \endcond

private:
  struct No_points {};
  using Stored_point = std::conditional_t<std::is_void<Point_>::value, No_points, Point_>;

  template <class T>
  static bool is_negative(const T& x)
  {
    if constexpr(std::is_signed<T>::value)
      return x < 0;
    else
      return false;
  }

  static const char* name() { return "Simplicial_complex"; }

  // Sorts one tuple in place and checks it.
  static void check_tuple(std::uint32_t* t, std::size_t w, std::size_t index, const std::size_t* nv)
  {
    std::sort(t, t + w);
    for(std::size_t i = 1; i < w; ++i)
      if(t[i] == t[i - 1])
        throw Invalid_input(std::string(name()) + ": simplex " + std::to_string(index) + " repeats vertex " +
                            std::to_string(t[i]));
    if(nv && std::size_t(t[w - 1]) >= *nv)
      throw Invalid_input(std::string(name()) + ": simplex " + std::to_string(index) + " has vertex " +
                          std::to_string(t[w - 1]) + ", out of range: there are " + std::to_string(*nv) +
                          " points");
  }

  template <class SimplexRange>
  void build_from_ranges(const SimplexRange& simplices, const std::size_t* nv)
  {
    std::vector<std::vector<std::uint32_t>> by_dim(internal::simplicial_max_dimension + 1);
    std::vector<std::pair<int, std::uint32_t>> where; // input index -> (dimension, index in it)
    std::uint32_t t[internal::simplicial_max_dimension + 1];
    std::uint64_t max_id = 0;
    std::size_t index = 0;
    for(const auto& s : simplices) {
      std::size_t w = 0;
      for(const auto& x : s) {
        if(w > std::size_t(internal::simplicial_max_dimension))
          throw Invalid_input(std::string(name()) + ": simplex " + std::to_string(index) +
                              " has more than 17 vertices; dimensions above 16 are not supported");
        if(is_negative(x))
          throw Invalid_input(std::string(name()) + ": simplex " + std::to_string(index) +
                              " has a negative vertex id");
        if(std::uint64_t(x) >= std::uint64_t(std::numeric_limits<std::uint32_t>::max()))
          throw Invalid_input(std::string(name()) + ": simplex " + std::to_string(index) +
                              " has a vertex id above 2^32 - 2");
        t[w++] = std::uint32_t(x);
      }
      if(w == 0)
        throw Invalid_input(std::string(name()) + ": simplex " + std::to_string(index) + " has no vertex");
      check_tuple(t, w, index, nv);
      max_id = std::max<std::uint64_t>(max_id, t[w - 1]);
      std::vector<std::uint32_t>& out = by_dim[w - 1];
      where.emplace_back(int(w - 1), std::uint32_t(out.size() / w));
      out.insert(out.end(), t, t + w);
      ++index;
    }
    finish(by_dim, where, nv ? *nv : std::size_t(max_id + 1));
  }

  void build_from_arrays(const std::vector<Simplex_array>& arrays, const std::size_t* nv)
  {
    std::vector<std::vector<std::uint32_t>> by_dim(internal::simplicial_max_dimension + 1);
    std::vector<std::pair<int, std::uint32_t>> where;
    std::uint64_t max_id = 0;
    std::size_t index = 0;
    for(const Simplex_array& a : arrays) {
      if(a.dimension < 0 || a.dimension > internal::simplicial_max_dimension)
        throw Invalid_input(std::string(name()) + ": simplex dimension " + std::to_string(a.dimension) +
                            " is not in [0, 16]");
      const std::size_t w = std::size_t(a.dimension) + 1;
      if(a.vertices.size() % w != 0)
        throw Invalid_input(std::string(name()) + ": a flat array of " + std::to_string(a.dimension) +
                            "-simplices has " + std::to_string(a.vertices.size()) +
                            " vertex ids, not a multiple of " + std::to_string(w));
      std::vector<std::uint32_t>& out = by_dim[w - 1];
      const std::size_t first = out.size();
      out.insert(out.end(), a.vertices.begin(), a.vertices.end());
      for(std::size_t j = first; j < out.size(); j += w, ++index) {
        check_tuple(out.data() + j, w, index, nv);
        max_id = std::max<std::uint64_t>(max_id, out[j + w - 1]);
        where.emplace_back(int(w - 1), std::uint32_t(j / w));
      }
    }
    if(max_id >= std::uint64_t(std::numeric_limits<std::uint32_t>::max()))
      throw Invalid_input(std::string(name()) + ": a vertex id is above 2^32 - 2");
    finish(by_dim, where, nv ? *nv : std::size_t(max_id + 1));
  }

  void finish(const std::vector<std::vector<std::uint32_t>>& by_dim,
              const std::vector<std::pair<int, std::uint32_t>>& where, std::size_t nv)
  {
    if(where.empty())
      throw Invalid_input(std::string(name()) + ": no simplex given; the complex must not be empty");
    std::vector<std::vector<std::uint32_t>> ids;
    structure_.build(by_dim, nv, ids, name());
    input_cells_.resize(where.size());
    for(std::size_t i = 0; i < where.size(); ++i)
      input_cells_[i] = structure_.offset(where[i].first) + ids[std::size_t(where[i].first)][where[i].second];
  }

  internal::Simplicial_structure structure_;
  std::vector<Stored_point> points_;
  std::vector<Cell> input_cells_;
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLICIAL_COMPLEX_H
