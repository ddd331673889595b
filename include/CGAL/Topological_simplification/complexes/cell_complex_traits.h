// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Compile-time checks that a type models the CellComplex (and
// EmbeddedCellComplex) concept. Every algorithm of the package that takes a
// complex calls `check_cell_complex<T>()`, so a wrong type fails with a
// message that names the missing requirement instead of a template backtrace.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_CELL_COMPLEX_TRAITS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_CELL_COMPLEX_TRAITS_H

#include <type_traits>
#include <utility>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// A callable that accepts one cell id; used to probe the for_each_* members.
template <class Cell>
struct Cell_sink
{
  void operator()(Cell) const {}
};

template <class T, class = void>
struct has_cell_type : std::false_type {};
template <class T>
struct has_cell_type<T, std::void_t<typename T::Cell>>
  : std::bool_constant<std::is_integral<typename T::Cell>::value &&
                       std::is_unsigned<typename T::Cell>::value> {};

template <class T, class = void>
struct has_dimension : std::false_type {};
template <class T>
struct has_dimension<T, std::void_t<decltype(int(std::declval<const T&>().dimension()))>>
  : std::true_type {};

template <class T, class = void>
struct has_number_of_cells : std::false_type {};
template <class T>
struct has_number_of_cells<
  T, std::void_t<decltype(typename T::Cell(std::declval<const T&>().number_of_cells()))>>
  : std::true_type {};

template <class T, class = void>
struct has_cell_dimension : std::false_type {};
template <class T>
struct has_cell_dimension<
  T, std::void_t<decltype(int(std::declval<const T&>().cell_dimension(typename T::Cell())))>>
  : std::true_type {};

template <class T, class = void>
struct has_for_each_facet : std::false_type {};
template <class T>
struct has_for_each_facet<
  T, std::void_t<decltype(std::declval<const T&>().for_each_facet(
       typename T::Cell(), Cell_sink<typename T::Cell>()))>> : std::true_type {};

template <class T, class = void>
struct has_for_each_cofacet : std::false_type {};
template <class T>
struct has_for_each_cofacet<
  T, std::void_t<decltype(std::declval<const T&>().for_each_cofacet(
       typename T::Cell(), Cell_sink<typename T::Cell>()))>> : std::true_type {};

template <class T, class = void>
struct has_for_each_vertex : std::false_type {};
template <class T>
struct has_for_each_vertex<
  T, std::void_t<decltype(std::declval<const T&>().for_each_vertex(
       typename T::Cell(), Cell_sink<typename T::Cell>()))>> : std::true_type {};

template <class T, class = void>
struct has_vertex_queries : std::false_type {};
template <class T>
struct has_vertex_queries<
  T, std::void_t<decltype(typename T::Cell(std::declval<const T&>().number_of_vertices())),
                 decltype(typename T::Cell(std::declval<const T&>().vertex_cell(typename T::Cell())))>>
  : std::true_type {};

template <class T, class = void>
struct has_point : std::false_type {};
template <class T>
struct has_point<T, std::void_t<typename T::Point,
                                decltype(typename T::Point(
                                  std::declval<const T&>().point(typename T::Cell())))>>
  : std::true_type {};

} // namespace internal

/// \ingroup PkgTopologicalSimplificationRef
/// `true` when `T` provides every member that the `CellComplex` concept requires.
template <class T>
struct is_cell_complex
  : std::bool_constant<internal::has_cell_type<T>::value && internal::has_dimension<T>::value &&
                       internal::has_number_of_cells<T>::value &&
                       internal::has_cell_dimension<T>::value &&
                       internal::has_for_each_facet<T>::value &&
                       internal::has_for_each_cofacet<T>::value &&
                       internal::has_for_each_vertex<T>::value &&
                       internal::has_vertex_queries<T>::value> {};

/// \ingroup PkgTopologicalSimplificationRef
/// `true` when `T` models `EmbeddedCellComplex`: a `CellComplex` with `point(vertex)`.
template <class T>
struct is_embedded_cell_complex
  : std::bool_constant<is_cell_complex<T>::value && internal::has_point<T>::value> {};

/// \ingroup PkgTopologicalSimplificationRef
/// Fails to compile, with a message naming the first missing requirement,
/// unless `T` models `CellComplex`. Every algorithm taking a complex calls it.
template <class T>
constexpr bool check_cell_complex()
{
  static_assert(internal::has_cell_type<T>::value,
                "CellComplex: the type must define `Cell`, an unsigned integer type of cell ids");
  static_assert(internal::has_dimension<T>::value,
                "CellComplex: the type must provide `int dimension() const`");
  static_assert(internal::has_number_of_cells<T>::value,
                "CellComplex: the type must provide `Cell number_of_cells() const`");
  static_assert(internal::has_cell_dimension<T>::value,
                "CellComplex: the type must provide `int cell_dimension(Cell) const`");
  static_assert(internal::has_for_each_facet<T>::value,
                "CellComplex: the type must provide `for_each_facet(Cell, F)` calling F(Cell)");
  static_assert(internal::has_for_each_cofacet<T>::value,
                "CellComplex: the type must provide `for_each_cofacet(Cell, F)` calling F(Cell)");
  static_assert(internal::has_for_each_vertex<T>::value,
                "CellComplex: the type must provide `for_each_vertex(Cell, F)` calling F(vertex id)");
  static_assert(internal::has_vertex_queries<T>::value,
                "CellComplex: the type must provide `number_of_vertices()` and `vertex_cell(vertex id)`");
  return true;
}

/// \ingroup PkgTopologicalSimplificationRef
/// As `check_cell_complex()`, and also requires `Point` and `point(vertex id)`.
template <class T>
constexpr bool check_embedded_cell_complex()
{
  check_cell_complex<T>();
  static_assert(internal::has_point<T>::value,
                "EmbeddedCellComplex: the type must define `Point` and `Point point(vertex id) const`");
  return true;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_CELL_COMPLEX_TRAITS_H
