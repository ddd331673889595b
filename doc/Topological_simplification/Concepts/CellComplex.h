/*!
\ingroup PkgTopologicalSimplificationConcepts

\brief A finite cell complex, seen through integer cell ids and its
codimension-1 incidences: the only view of a shape that the filtration,
persistence and simplification layers need.

\headerfile cell_complex_traits.h <CGAL/Topological_simplification/complexes/cell_complex_traits.h>

<b>Concept.</b> This page describes a set of requirements (a concept), not a
class of the package. A type models `CellComplex` when it provides every type
and member function listed below with the stated semantics and complexity.
No header declares the concept; the header shown above provides its
compile-time check.

\par Cells and ids

Every cell of the complex is named by an id of type `Cell`, an unsigned
integer type. The ids are dense: they are exactly the integers of
`[0, number_of_cells())`, so that algorithms keep per-cell data in plain
arrays indexed by id, never in maps. `Cell` must be able to hold the id of
every cell; a 64-bit type (`std::uint64_t`) is recommended, so that
complexes with more than 2^32 cells can be addressed. The filtration may
still use 32-bit positions when the number of cells allows it (see
`CGAL::Topological_simplification::Filtration`).

The vertices (0-cells) have a second, independent numbering: vertex ids are
the integers of `[0, number_of_vertices())`, in the order in which vertex
values are given (for example the sample order of a volume).
`vertex_cell()` maps a vertex id to the cell id of its 0-cell.

\par Invariants

A model must satisfy the following; the algorithms rely on them without
checking them at run time.
- <b>Coefficients in Z/2.</b> Chains are sets of cells and boundaries are
  computed modulo 2, so cells carry no orientation and incidences carry no
  sign or multiplicity. `for_each_facet()` reports each facet of a cell
  exactly once, and `for_each_cofacet()` each cofacet exactly once.
- <b>Dimensions.</b> `cell_dimension(c)` lies in `[0, dimension()]`. Every
  facet of a `k`-cell has dimension `k - 1`, every cofacet dimension `k + 1`;
  0-cells have no facets and `dimension()`-cells have no cofacets.
- <b>Symmetry.</b> `t` is reported by `for_each_facet(s, f)` if and only if
  `s` is reported by `for_each_cofacet(t, f)`.
- <b>Boundary of a boundary.</b> For every cell `c`, every cell reached
  from `c` by two facet steps is reached an even number of times (for regular
  complexes such as cubical and simplicial ones: exactly twice), i.e. the
  boundary of the boundary of `c` is zero over Z/2.
- <b>Closure.</b> Every face of a cell is a cell of the complex (this is
  implied by the facet relation staying inside `[0, number_of_cells())`).
- <b>Vertices.</b> `for_each_vertex(c, f)` reports the vertex ids of the
  0-cells in the closure of `c`, each exactly once, in an order left to the
  model. `number_of_vertices()` equals the number of 0-cells,
  `vertex_cell()` is a bijection from vertex ids onto the 0-cells, and for a
  0-cell `c = vertex_cell(v)`, `for_each_vertex(c, f)` reports `v` alone.
- <b>Trivial topology.</b> The whole complex is contractible (it has the
  homology of a point), as Section 5.1 of the paper of Rong and Ju assumes:
  the persistent pairs of a filtration of the complex then describe the
  topology of the shape and of its background completely. A grid, a
  triangulated ball or box, or a tetrahedralized enclosing box are
  contractible. A cheap necessary check is the Euler characteristic
  \f$ \sum_k (-1)^k n_k = 1 \f$, where \f$ n_k \f$ is the number of
  `k`-cells; a model may perform it in debug builds.

\par Complexity

The member functions are called once or a few times per cell by every
algorithm of the package, so they must be cheap: `dimension()`,
`number_of_cells()` and `number_of_vertices()` in constant time;
`cell_dimension()` and `vertex_cell()` in constant time for a fixed
dimension of the complex; `for_each_facet()`, `for_each_cofacet()` and
`for_each_vertex()` in time proportional to the dimension plus the number of
cells reported. None of them may allocate memory on the heap.

\par Compile-time check

`CGAL::Topological_simplification::is_cell_complex<T>` is `true` when `T`
provides the members of this concept, and
`CGAL::Topological_simplification::check_cell_complex<T>()` fails to compile,
with a `static_assert` message naming the first missing requirement, when it
does not. Every algorithm of the package that takes a complex performs this
check, so a type that is not a model is reported in one readable line rather
than through a template backtrace. The check covers the syntax only; the
invariants above are the model's responsibility.

\par Refined by

`EmbeddedCellComplex`

\par Has models

- `CGAL::Topological_simplification::Cubical_complex<D>`
- `CGAL::Topological_simplification::Simplicial_complex<Point>`
- `CGAL::Topological_simplification::Triangulation_2_complex<Tr>`
- `CGAL::Topological_simplification::Triangulation_3_complex<Tr>`
- `CGAL::Topological_simplification::Triangulation_dD_complex<Tr>`

\sa `EmbeddedCellComplex`
\sa `CGAL::Topological_simplification::is_cell_complex`
\sa `CGAL::Topological_simplification::check_cell_complex()`
*/
class CellComplex
{
public:
  /// \name Types
  /// @{

  /*!
  An unsigned integer type of cell ids (and of vertex ids). The ids of the
  cells are dense in `[0, number_of_cells())` and the ids of the vertices in
  `[0, number_of_vertices())`. It must be able to represent
  `number_of_cells()`; a 64-bit type is recommended.
  */
  typedef unspecified_type Cell;

  /// @}

  /// \name Sizes
  /// @{

  /*!
  The dimension `n` of the complex: the largest dimension of its cells.
  Constant time.
  */
  int dimension() const;

  /*!
  The number of cells of all dimensions. Cell ids are the integers of
  `[0, number_of_cells())`. Constant time.
  */
  Cell number_of_cells() const;

  /*!
  The number of vertices (0-cells). Vertex ids are the integers of
  `[0, number_of_vertices())`. Constant time.
  */
  Cell number_of_vertices() const;

  /// @}

  /// \name Cells
  /// @{

  /*!
  The dimension of cell `c`, in `[0, dimension()]`.
  Constant time for a fixed dimension of the complex; no allocation.

  \pre `c < number_of_cells()`.
  */
  int cell_dimension(Cell c) const;

  /*!
  Calls `f(facet)` once for each facet of `c`: each cell of dimension
  `cell_dimension(c) - 1` on the boundary of `c`. Calls nothing when `c` is a
  0-cell. The order of the calls is left to the model but must be
  deterministic.
  Time proportional to the dimension plus the number of facets; no allocation.

  \tparam F a callable accepting one argument of type `Cell`.
  \pre `c < number_of_cells()`.
  */
  template <class F>
  void for_each_facet(Cell c, F&& f) const;

  /*!
  Calls `f(cofacet)` once for each cofacet of `c`: each cell of dimension
  `cell_dimension(c) + 1` that has `c` as a facet. Calls nothing when
  `cell_dimension(c) == dimension()`. The order of the calls is left to the
  model but must be deterministic.
  Time proportional to the dimension plus the number of cofacets; no
  allocation.

  \tparam F a callable accepting one argument of type `Cell`.
  \pre `c < number_of_cells()`.
  */
  template <class F>
  void for_each_cofacet(Cell c, F&& f) const;

  /// @}

  /// \name Vertices
  /// @{

  /*!
  Calls `f(v)` once for each vertex id `v`, in `[0, number_of_vertices())`,
  of the 0-cells in the closure of `c`. This is what lower-star filtrations
  need: the time of a cell is the largest value over its vertices.
  Time proportional to the dimension plus the number of vertices of `c`; no
  allocation.

  \tparam F a callable accepting one argument of type `Cell` (a vertex id).
  \pre `c < number_of_cells()`.
  */
  template <class F>
  void for_each_vertex(Cell c, F&& f) const;

  /*!
  The cell id of the 0-cell of vertex `vertex`.
  Constant time for a fixed dimension of the complex.

  \pre `vertex < number_of_vertices()`.
  */
  Cell vertex_cell(Cell vertex) const;

  /// @}
};
