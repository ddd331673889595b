// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The implicit cubical complex of a D-dimensional grid of vertices. Nothing
// per cell is stored: a cell is a point of the Khalimsky grid of size
// (2 n_1 - 1) x ... x (2 n_D - 1), its dimension is the number of odd
// coordinates, and its id is the linear index of that point (first axis
// fastest). Vertices are the all-even points; vertex ids are linear indices in
// the n_1 x ... x n_D vertex grid (first axis fastest, as in raw volumes).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_CUBICAL_COMPLEX_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_CUBICAL_COMPLEX_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/complexes/internal/fast_division.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationComplexes
/// A model of `EmbeddedCellComplex`: the cubical complex of a grid of
/// `n_1 x ... x n_D` vertices, computed on the fly from Khalimsky coordinates.
///
/// \tparam D the dimension of the grid, at least 1.
template <int D>
class Cubical_complex
{
  static_assert(D >= 1, "Cubical_complex<D>: D must be at least 1");
  static_assert(D <= 16, "Cubical_complex<D>: D above 16 is not supported (2^D vertices per cell)");

public:
  /// Cell ids, dense in `[0, number_of_cells())`; vertex ids use the same type,
  /// dense in `[0, number_of_vertices())`.
  using Cell = std::uint64_t;
  /// Integer coordinates, one per axis.
  using Coordinates = std::array<std::uint64_t, D>;
  /// Points of the embedding.
  using Point = std::array<double, D>;

  /// A grid of `vertex_counts[i]` vertices along axis `i`, vertex `(i_1,...,i_D)`
  /// at `origin + (i_1 spacing_1, ..., i_D spacing_D)`.
  /// \throws Invalid_input when a count is 0, when the number of cells
  ///         overflows 64 bits, or when a spacing or origin is not finite or a
  ///         spacing is not positive.
  explicit Cubical_complex(const Coordinates& vertex_counts,
                           const Point& spacing = uniform(1.0),
                           const Point& origin = uniform(0.0))
    : vertex_counts_(vertex_counts), spacing_(spacing), origin_(origin)
  {
    std::uint64_t cells = 1, vertices = 1;
    for(int i = 0; i < D; ++i) {
      const std::uint64_t n = vertex_counts_[i];
      if(n == 0)
        throw Invalid_input("Cubical_complex: grid size along axis " + std::to_string(i) +
                            " is 0; every axis needs at least one vertex");
      std::uint64_t m = 0;
      if(__builtin_mul_overflow(n, std::uint64_t(2), &m))
        throw Invalid_input("Cubical_complex: grid size " + std::to_string(n) + " along axis " +
                            std::to_string(i) + " overflows 64-bit cell ids");
      m -= 1;
      khalimsky_sizes_[i] = m;
      khalimsky_divisors_[i] = internal::Fast_divisor(m);
      vertex_divisors_[i] = internal::Fast_divisor(n);
      strides_[i] = cells;
      vertex_strides_[i] = vertices;
      if(__builtin_mul_overflow(cells, m, &cells))
        throw Invalid_input("Cubical_complex: the number of cells of the grid overflows 64 bits");
      vertices *= n; // cannot overflow: n <= m for every axis
      if(!std::isfinite(spacing_[i]) || !(spacing_[i] > 0))
        throw Invalid_input("Cubical_complex: spacing along axis " + std::to_string(i) +
                            " must be finite and positive");
      if(!std::isfinite(origin_[i]))
        throw Invalid_input("Cubical_complex: origin along axis " + std::to_string(i) +
                            " must be finite");
    }
    number_of_cells_ = cells;
    number_of_vertices_ = vertices;
  }

  /// The dimension D of the complex.
  static constexpr int dimension() { return D; }
  /// The number of cells of all dimensions, `prod (2 n_i - 1)`.
  Cell number_of_cells() const { return number_of_cells_; }
  /// The number of vertices, `prod n_i`.
  Cell number_of_vertices() const { return number_of_vertices_; }

  /// The number of `k`-cells, in closed form: the elementary symmetric
  /// polynomial of degree `k` in the edge counts `n_i - 1`, each term
  /// weighted by the vertex counts of the remaining axes.
  Cell number_of_cells(int k) const
  {
    if(k < 0 || k > D)
      return 0;
    // e[j] = number of cells of dimension j on the axes processed so far.
    std::array<std::uint64_t, D + 1> e{};
    e[0] = 1;
    for(int i = 0; i < D; ++i) {
      const std::uint64_t odd = vertex_counts_[i] - 1, even = vertex_counts_[i];
      for(int j = i + 1; j >= 1; --j)
        e[j] = e[j] * even + e[j - 1] * odd;
      e[0] *= even;
    }
    return e[k];
  }

  /// Vertex counts per axis.
  const Coordinates& vertex_counts() const { return vertex_counts_; }
  /// Khalimsky grid sizes per axis, `2 n_i - 1`.
  const Coordinates& khalimsky_sizes() const { return khalimsky_sizes_; }
  /// Linear-index strides of the Khalimsky grid, per axis.
  const Coordinates& strides() const { return strides_; }
  /// Linear-index strides of the vertex grid (vertex ids), per axis.
  const Coordinates& vertex_strides() const { return vertex_strides_; }
  /// The spacing between consecutive vertices along each axis.
  const Point& spacing() const { return spacing_; }
  /// The position of vertex 0.
  const Point& origin() const { return origin_; }

  /// Khalimsky coordinates of a cell.
  Coordinates coordinates(Cell c) const { return split(c, khalimsky_divisors_); }

  /// The cell at Khalimsky coordinates `x` (each `x[i] < 2 n_i - 1`).
  Cell cell(const Coordinates& x) const { return linear_index(x, strides_); }

  /// The number of odd Khalimsky coordinates of `c`.
  int cell_dimension(Cell c) const
  {
    int k = 0;
    for(int i = 0; i < D - 1; ++i) {
      std::uint64_t r;
      khalimsky_divisors_[i].divide(c, c, r);
      k += int(r & 1u);
    }
    return k + int(c & 1u);
  }

  /// Calls `f(facet)` for the `2k` facets of a `k`-cell: a step of -1 and +1
  /// along each odd coordinate. Never allocates.
  template <class F>
  void for_each_facet(Cell c, F&& f) const
  {
    const Coordinates x = coordinates(c);
    for(int i = 0; i < D; ++i)
      if(x[i] & 1u) {
        f(c - strides_[i]);
        f(c + strides_[i]);
      }
  }

  /// Calls `f(cofacet)` for each cofacet: a step of -1 and +1 along each even
  /// coordinate, where the step stays inside the grid.
  template <class F>
  void for_each_cofacet(Cell c, F&& f) const
  {
    const Coordinates x = coordinates(c);
    for(int i = 0; i < D; ++i)
      if(!(x[i] & 1u)) {
        if(x[i] > 0)
          f(c - strides_[i]);
        if(x[i] + 1 < khalimsky_sizes_[i])
          f(c + strides_[i]);
      }
  }

  /// Calls `f(vertex_id)` for the `2^k` vertices of a `k`-cell, in
  /// increasing order of vertex id.
  template <class F>
  void for_each_vertex(Cell c, F&& f) const
  {
    const Coordinates x = coordinates(c);
    Cell base = 0;
    std::array<Cell, D> steps;
    int k = 0;
    for(int i = 0; i < D; ++i) {
      base += (x[i] >> 1) * vertex_strides_[i]; // (x-1)/2 for odd x, x/2 for even x
      if(x[i] & 1u)
        steps[k++] = vertex_strides_[i];
    }
    const unsigned corners = 1u << k;
    for(unsigned mask = 0; mask < corners; ++mask) {
      Cell v = base;
      for(int j = 0; j < k; ++j)
        if(mask & (1u << j))
          v += steps[j];
      f(v);
    }
  }

  /// Integer coordinates `(i_1, ..., i_D)` of a vertex id.
  Coordinates vertex_coordinates(Cell v) const { return split(v, vertex_divisors_); }

  /// The vertex id of integer vertex coordinates.
  Cell vertex(const Coordinates& p) const { return linear_index(p, vertex_strides_); }

  /// The cell id of the 0-cell of vertex `v`.
  Cell vertex_cell(Cell v) const
  {
    Cell c = 0;
    for(int i = 0; i < D - 1; ++i) {
      std::uint64_t r;
      vertex_divisors_[i].divide(v, v, r);
      c += 2 * r * strides_[i];
    }
    return c + 2 * v * strides_[D - 1];
  }

  /// The vertex id of the 0-cell `c` (precondition: `cell_dimension(c) == 0`).
  Cell cell_vertex(Cell c) const
  {
    const Coordinates x = coordinates(c);
    Cell v = 0;
    for(int i = 0; i < D; ++i)
      v += (x[i] >> 1) * vertex_strides_[i];
    return v;
  }

  /// The embedded position of vertex `v`.
  Point point(Cell v) const
  {
    const Coordinates p = vertex_coordinates(v);
    Point q;
    for(int i = 0; i < D; ++i)
      q[i] = origin_[i] + double(p[i]) * spacing_[i];
    return q;
  }

  /// A point with every coordinate equal to `value` (default spacing and origin).
  static Point uniform(double value)
  {
    Point p;
    p.fill(value);
    return p;
  }

private:
  // The digits of the linear index `c` in the mixed radix of `divisors`
  // (first axis fastest), and the linear index of digits `x`.
  static Coordinates split(Cell c, const std::array<internal::Fast_divisor, D>& divisors)
  {
    Coordinates x;
    for(int i = 0; i < D - 1; ++i)
      divisors[i].divide(c, c, x[i]);
    x[D - 1] = c;
    return x;
  }
  static Cell linear_index(const Coordinates& x, const Coordinates& strides)
  {
    Cell c = 0;
    for(int i = 0; i < D; ++i)
      c += x[i] * strides[i];
    return c;
  }

  Coordinates vertex_counts_, khalimsky_sizes_, strides_, vertex_strides_;
  std::array<internal::Fast_divisor, D> khalimsky_divisors_, vertex_divisors_;
  Point spacing_, origin_;
  Cell number_of_cells_ = 0, number_of_vertices_ = 0;
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_CUBICAL_COMPLEX_H
