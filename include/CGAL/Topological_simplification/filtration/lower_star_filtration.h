// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The lower-star filtration of vertex values: f = value - iso (inside below)
// or iso - value (inside above); a cell's time is the largest f over its
// vertices; cells are ordered by (time, dimension, cell id).
//
// Construction is a counting sort, O(cells + vertices log vertices) with a
// radix sort of the vertices: the vertices are sorted once into groups of
// equal value, and every cell goes to the bucket (group of its highest
// vertex, its dimension). Scattering cells in id order makes each bucket
// sorted by id, which gives exactly the (time, dimension, id) order. The
// benchmark compares it with a comparison sort of all cells. On large
// complexes two threads count and scatter the two halves of the cell ids,
// each with its own counts: the second half goes after the first in every
// bucket, so the order is the same as on one thread.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_LOWER_STAR_FILTRATION_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_LOWER_STAR_FILTRATION_H

#include <CGAL/Topological_simplification/complexes/cell_complex_traits.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/filtration/internal/radix_sort.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>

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

// f per vertex, checked, with -0 folded into +0 so that equal values share
// one group.
template <class Complex, class Values>
std::vector<double> lower_star_vertex_times(const Complex& complex, const Values& values, double iso, Inside inside)
{
  const std::uint64_t nv = std::uint64_t(complex.number_of_vertices());
  if(std::uint64_t(std::size(values)) != nv)
    throw Invalid_input("lower-star filtration: " + std::to_string(std::size(values)) +
                        " vertex values given for a complex with " + std::to_string(nv) + " vertices");
  if(!std::isfinite(iso))
    throw Invalid_input("lower-star filtration: the iso value is not finite");
  std::vector<double> f(nv);
  for(std::uint64_t v = 0; v < nv; ++v) {
    const double x = double(values[v]);
    if(!std::isfinite(x))
      throw Invalid_input("lower-star filtration: the value of vertex " + std::to_string(v) + " is " +
                          (std::isnan(x) ? "NaN" : "infinite"));
    const double t = (inside == Inside::below ? x - iso : iso - x) + 0.0;
    if(!std::isfinite(t))
      throw Invalid_input("lower-star filtration: value - iso overflows at vertex " + std::to_string(v));
    f[v] = t;
  }
  return f;
}

template <class Index>
void check_cell_count(std::uint64_t n)
{
  if(n >= std::uint64_t(std::numeric_limits<Index>::max()))
    throw Invalid_input("lower-star filtration: " + std::to_string(n) + " cells do not fit in " +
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
  const std::size_t nv = f.size();

  // Vertices into groups of equal value, in increasing value.
  std::vector<Index> group(nv);
  std::vector<double> group_time;
  {
    std::vector<std::uint64_t> keys(nv);
    std::vector<Index> ids(nv);
    for(std::size_t v = 0; v < nv; ++v) {
      keys[v] = internal::order_preserving_key(f[v]);
      ids[v] = Index(v);
    }
    internal::radix_sort_by_key(keys, ids);
    for(std::size_t i = 0; i < nv; ++i) {
      if(i == 0 || keys[i] != keys[i - 1])
        group_time.push_back(f[ids[i]]);
      group[ids[i]] = Index(group_time.size() - 1);
    }
  }

  // Buckets (group, dimension); the key of each cell is kept in the
  // position array between the two passes when it fits.
  const std::uint64_t dims = std::uint64_t(complex.dimension()) + 1;
  const std::uint64_t n_keys = std::uint64_t(group_time.size()) * dims;
  const bool keep_keys = n_keys < std::uint64_t(std::numeric_limits<Index>::max());
  auto key_of = [&](Cell c) {
    Index g = 0;
    complex.for_each_vertex(c, [&](Cell v) {
      const Index gv = group[std::size_t(v)];
      if(gv > g)
        g = gv;
    });
    return std::uint64_t(g) * dims + std::uint64_t(complex.cell_dimension(c));
  };
  std::vector<Index> order(n_cells), position(n_cells);
  // Cells [0, half) counted in `start`, [half, n_cells) in `start2`.
  const bool two = internal::use_second_thread(n_cells);
  const std::uint64_t half = two ? n_cells / 2 : n_cells;
  std::vector<Index> start(std::size_t(n_keys) + 1, Index(0)), start2(two ? std::size_t(n_keys) + 1 : 0, Index(0));
  auto count = [&](std::uint64_t from, std::uint64_t to, std::vector<Index>& counts) {
    for(std::uint64_t c = from; c < to; ++c) {
      const std::uint64_t k = key_of(Cell(c));
      ++counts[std::size_t(k) + 1];
      if(keep_keys)
        position[c] = Index(k);
    }
  };
  internal::run_side_by_side(two, [&]() { count(0, half, start); }, [&]() { count(half, n_cells, start2); });
  // Bucket k begins after all cells of lower buckets; in it, the first
  // half's cells come first.
  Index running = 0;
  for(std::size_t k = 0; k < n_keys; ++k) {
    const Index first = start[k + 1], second = two ? start2[k + 1] : Index(0);
    start[k] = running;
    if(two)
      start2[k] = Index(running + first);
    running = Index(running + first + second);
  }
  auto scatter = [&](std::uint64_t from, std::uint64_t to, std::vector<Index>& next) {
    for(std::uint64_t c = from; c < to; ++c) {
      const std::uint64_t k = keep_keys ? std::uint64_t(position[c]) : key_of(Cell(c));
      const Index p = next[std::size_t(k)]++;
      order[p] = Index(c);
      position[c] = p;
    }
  };
  internal::run_side_by_side(two, [&]() { scatter(0, half, start); }, [&]() { scatter(half, n_cells, start2); });
  if(two)
    start.swap(start2);
  // Now start[k] is the end of bucket k; the last bucket of a group ends it.
  const bool single = std::all_of(group_time.begin(), group_time.end(),
                                  [](double t) { return double(float(t)) == t; });
  std::vector<float> times32;
  std::vector<double> times64;
  if(single)
    times32.resize(n_cells);
  else
    times64.resize(n_cells);
  std::size_t p = 0;
  for(std::size_t g = 0; g < group_time.size(); ++g) {
    const std::size_t end = start[g * dims + dims - 1];
    if(single)
      std::fill(times32.begin() + p, times32.begin() + end, float(group_time[g]));
    else
      std::fill(times64.begin() + p, times64.begin() + end, group_time[g]);
    p = end;
  }
  return Filtration<Index>::from_trusted_arrays(std::move(order), std::move(position), std::move(times32),
                                                std::move(times64));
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
