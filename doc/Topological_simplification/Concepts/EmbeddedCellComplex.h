/*!
\ingroup PkgTopologicalSimplificationConcepts

\brief A `CellComplex` whose vertices have positions in space.

\headerfile cell_complex_traits.h <CGAL/Topological_simplification/complexes/cell_complex_traits.h>

<b>Concept.</b> This page describes a set of requirements (a concept), not a
class of the package. No header declares the concept; the header shown above
provides its compile-time check.

Filtration simplification (Step 2 of the method) is purely combinatorial and
needs only `CellComplex`. Building a complex and its filtration from a shape
(Step 1) and extracting a boundary mesh from the simplified shape complex
(Step 3) also need to know where the vertices are; that is what this
refinement adds. The position of a cell of higher dimension is determined by
the positions of its vertices (an axis-aligned box for a cubical complex, a
simplex for a simplicial one).

All the requirements and invariants of `CellComplex` apply unchanged.

\par Compile-time check

`CGAL::Topological_simplification::is_embedded_cell_complex<T>` is `true`
when `T` provides the members of this concept, and
`CGAL::Topological_simplification::check_embedded_cell_complex<T>()` fails to
compile with a readable `static_assert` message when it does not.

\par Refines

`CellComplex`

\par Has models

- `CGAL::Topological_simplification::Cubical_complex<D>`
- `CGAL::Topological_simplification::Simplicial_complex<Point>` when `Point` is not `void`
- `CGAL::Topological_simplification::Triangulation_2_complex<Tr>`
- `CGAL::Topological_simplification::Triangulation_3_complex<Tr>`
- `CGAL::Topological_simplification::Triangulation_dD_complex<Tr>`

\sa `CellComplex`
\sa `CGAL::Topological_simplification::is_embedded_cell_complex`
\sa `CGAL::Topological_simplification::check_embedded_cell_complex()`
*/
class EmbeddedCellComplex
{
public:
  /// \name Types
  /// @{

  /*!
  The type of the position of a vertex: a point with `dimension()`
  coordinates (for example `std::array<double, D>` or a CGAL kernel point).
  It must be copy constructible.
  */
  typedef unspecified_type Point;

  /// @}

  /// \name Embedding
  /// @{

  /*!
  The position of vertex `vertex`.
  Constant time for a fixed dimension of the complex; no allocation.

  \pre `vertex < number_of_vertices()`.
  */
  Point point(Cell vertex) const;

  /// @}
};
