// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The lower-star filtration of vertex values: f = value - iso (inside below)
// or iso - value (inside above); a cell's time is the largest f over its
// vertices; cells are ordered by (time, dimension, cell id).
//
// Construction is a counting sort, O(cells + vertices) with a radix sort of
// the vertices (internal/grouped_counting_sort.h): every cell goes to the
// bucket (group of its highest vertex, its dimension). The benchmark
// compares it with a comparison sort of all cells.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_LOWER_STAR_FILTRATION_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_LOWER_STAR_FILTRATION_H

#include <CGAL/Topological_simplification/complexes/cell_complex_traits.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/filtration/internal/grouped_counting_sort.h>

#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationFiltration
/// Which side of the iso value is the shape.
enum class Inside
{
  below, ///< the shape is {value < iso}: f = value - iso (distance fields, densities of empty space)
  above  ///< the shape is {value > iso}: f = iso - value (CT-style data, where the object is bright)
};

namespace internal {

// f per element (vertex, top cell, ...), checked, with -0 folded into +0 so
// that equal values share one group; `filtration` and `element` name them
// (singular and plural) in the messages.
template <class Values>
std::vector<double> checked_times(const Values& values, std::uint64_t expected, double iso, Inside inside,
                                  const std::string& filtration, const std::string& element,
                                  const std::string& elements)
{
  if(std::uint64_t(std::size(values)) != expected)
    throw Invalid_input(filtration + ": " + std::to_string(std::size(values)) + " " + element +
                        " values given for a complex with " + std::to_string(expected) + " " + elements);
  if(!std::isfinite(iso))
    throw Invalid_input(filtration + ": the iso value is not finite");
  std::vector<double> f(expected);
  for(std::uint64_t v = 0; v < expected; ++v) {
    const double x = double(values[v]);
    if(!std::isfinite(x))
      throw Invalid_input(filtration + ": the value of " + element + " " + std::to_string(v) + " is " +
                          (std::isnan(x) ? "NaN" : "infinite"));
    const double t = (inside == Inside::below ? x - iso : iso - x) + 0.0;
    if(!std::isfinite(t))
      throw Invalid_input(filtration + ": value - iso overflows at " + element + " " + std::to_string(v));
    f[v] = t;
  }
  return f;
}

template <class Complex, class Values>
std::vector<double> lower_star_vertex_times(const Complex& complex, const Values& values, double iso, Inside inside)
{
  return checked_times(values, std::uint64_t(complex.number_of_vertices()), iso, inside, "lower-star filtration",
                       "vertex", "vertices");
}

template <class Index>
void check_cell_count(std::uint64_t n, const std::string& filtration = "lower-star filtration")
{
  if(n >= std::uint64_t(std::numeric_limits<Index>::max()))
    throw Invalid_input(filtration + ": " + std::to_string(n) + " cells do not fit in " +
                        std::to_string(8 * sizeof(Index)) + "-bit indices; use std::uint64_t");
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationFiltration
/// The lower-star filtration of `values` (one per vertex, indexed by vertex id)
/// on `complex`. The shape, {f < 0}, is {value < iso} for `Inside::below`
/// and {value > iso} for `Inside::above`; a value exactly at `iso` is outside.
/// Cells are ordered by time, then dimension, then cell id, so the result is
/// reproducible bit for bit.
///
/// \tparam Index `std::uint32_t` up to 2^32 - 2 cells, `std::uint64_t` beyond.
/// \tparam Values a random-access range of arithmetic values with `std::size()`.
/// \throws Invalid_input when the number of values differs from the number of
///         vertices, a value or `iso` is NaN or infinite, or the cells do not
///         fit in `Index`.
template <class Index = std::uint32_t, class Complex, class Values>
Filtration<Index> make_lower_star_filtration(const Complex& complex, const Values& values, double iso = 0.0,
                                             Inside inside = Inside::below)
{
  check_cell_complex<Complex>();
  using Cell = typename Complex::Cell;
  const std::uint64_t n_cells = std::uint64_t(complex.number_of_cells());
  internal::check_cell_count<Index>(n_cells);
  const std::vector<double> f = internal::lower_star_vertex_times(complex, values, iso, inside);

  // Vertices into groups of equal value, in increasing value; each cell's
  // key is (group of its highest vertex, its dimension).
  std::vector<Index> group;
  const std::vector<double> group_time = internal::group_equal_values(f, group);
  const std::uint64_t dims = std::uint64_t(complex.dimension()) + 1;
  auto key_of = [&](std::uint64_t c) {
    Index g = 0;
    complex.for_each_vertex(Cell(c), [&](Cell v) {
      const Index gv = group[std::size_t(v)];
      if(gv > g)
        g = gv;
    });
    return std::uint64_t(g) * dims + std::uint64_t(complex.cell_dimension(Cell(c)));
  };
  return internal::filtration_by_group_keys<Index>(n_cells, dims, group_time, std::vector<Index>(n_cells), key_of);
}

namespace internal {

// The same filtration by a comparison sort of all cells on (time, dimension,
// id): the reference that the benchmark measures the counting sort against.
template <class Index = std::uint32_t, class Complex, class Values>
Filtration<Index> make_lower_star_filtration_by_comparison_sort(const Complex& complex, const Values& values,
                                                                double iso = 0.0, Inside inside = Inside::below)
{
  check_cell_complex<Complex>();
  using Cell = typename Complex::Cell;
  const std::uint64_t n_cells = std::uint64_t(complex.number_of_cells());
  check_cell_count<Index>(n_cells);
  const std::vector<double> f = lower_star_vertex_times(complex, values, iso, inside);
  std::vector<double> cell_time(n_cells);
  std::vector<unsigned char> cell_dim(n_cells);
  for(std::uint64_t c = 0; c < n_cells; ++c) {
    double t = -std::numeric_limits<double>::infinity();
    complex.for_each_vertex(Cell(c), [&](Cell v) { t = std::max(t, f[std::size_t(v)]); });
    cell_time[c] = t;
    cell_dim[c] = static_cast<unsigned char>(complex.cell_dimension(Cell(c)));
  }
  std::vector<Index> order(n_cells);
  for(std::uint64_t c = 0; c < n_cells; ++c)
    order[c] = Index(c);
  std::sort(order.begin(), order.end(), [&](Index a, Index b) {
    if(cell_time[a] != cell_time[b])
      return cell_time[a] < cell_time[b];
    if(cell_dim[a] != cell_dim[b])
      return cell_dim[a] < cell_dim[b];
    return a < b;
  });
  std::vector<double> times(n_cells);
  for(std::uint64_t p = 0; p < n_cells; ++p)
    times[p] = cell_time[order[p]];
  return Filtration<Index>(std::move(order), times);
}

} // namespace internal

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_LOWER_STAR_FILTRATION_H
