// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A cell complex of the user's own, simplified to a target: any type with
// the members of the CellComplex concept will do (see the concept page of
// the manual). This one is a disk that is neither a grid nor simplicial: a
// central n-gon with a ring of n quadrilaterals around it, its cells
// numbered by formulas, so nothing is stored. A value per vertex gives a
// lower-star filtration; the shape {value < 0} is an annulus, and
// simplify() takes its hole away by the cheaper of a cut and a fill.
//
//   my_own_complex

#include <CGAL/topological_simplification.h>

#include <cstdint>
#include <iostream>
#include <vector>

namespace TS = CGAL::Topological_simplification;

// Cell ids: inner vertices [0, n), outer vertices [n, 2n), inner edges
// [2n, 3n) (inner i to inner i+1), outer edges [3n, 4n), spokes [4n, 5n)
// (inner i to outer i), quadrilaterals [5n, 6n) (between spokes i and i+1),
// and the n-gon 6n. Indices wrap around modulo n.
class Quad_ring_disk
{
public:
  using Cell = std::uint32_t;
  explicit Quad_ring_disk(Cell n) : n_(n) {}
  int dimension() const { return 2; }
  Cell number_of_cells() const { return 6 * n_ + 1; }
  Cell number_of_vertices() const { return 2 * n_; }
  Cell vertex_cell(Cell v) const { return v; }
  int cell_dimension(Cell c) const { return c < 2 * n_ ? 0 : c < 5 * n_ ? 1 : 2; }

  template <class F>
  void for_each_facet(Cell c, F&& f) const
  {
    const Cell i = c % n_, j = (i + 1) % n_;
    if(c == 6 * n_) // the n-gon: the inner edges
      for(Cell k = 0; k < n_; ++k)
        f(2 * n_ + k);
    else if(c >= 5 * n_) // a quadrilateral: inner edge, outer edge, two spokes
      for(Cell e : {2 * n_ + i, 3 * n_ + i, 4 * n_ + i, 4 * n_ + j})
        f(e);
    else if(c >= 2 * n_) { // an edge (inner, outer, spoke): its two vertices
      const Cell ends[3][2] = {{i, j}, {n_ + i, n_ + j}, {i, n_ + i}};
      f(ends[c / n_ - 2][0]);
      f(ends[c / n_ - 2][1]);
    }
  }

  template <class F>
  void for_each_cofacet(Cell c, F&& f) const
  {
    const Cell i = c % n_, h = (i + n_ - 1) % n_, ring = c < n_ ? 2 * n_ : 3 * n_;
    if(c < 2 * n_) // a vertex: its two ring edges and its spoke
      for(Cell e : {ring + h, ring + i, 4 * n_ + i})
        f(e);
    else if(c < 3 * n_) // an inner edge: its quadrilateral and the n-gon
      for(Cell q : {5 * n_ + i, 6 * n_})
        f(q);
    else if(c < 4 * n_) // an outer edge: its quadrilateral
      f(5 * n_ + i);
    else if(c < 5 * n_) // a spoke: the quadrilaterals on both sides
      for(Cell q : {5 * n_ + h, 5 * n_ + i})
        f(q);
  }

  template <class F>
  void for_each_vertex(Cell c, F&& f) const
  {
    const Cell i = c % n_, j = (i + 1) % n_;
    if(c < 2 * n_)
      f(c);
    else if(c < 5 * n_) // an edge: its facets are its vertices
      for_each_facet(c, f);
    else if(c < 6 * n_)
      for(Cell v : {i, j, n_ + i, n_ + j})
        f(v);
    else
      for(Cell v = 0; v < n_; ++v)
        f(v);
  }

private:
  Cell n_;
};

int main()
{
  const Quad_ring_disk K(12);
  TS::check_cell_complex<Quad_ring_disk>(); // a readable compile error if a member were missing
  // Inner ring, then outer ring. The shape is an annulus around the n-gon;
  // at inner vertex 6 (positive) its ring passes through the outer ring
  // only. Cutting the ring there costs 0.6 (the time of outer vertex 6),
  // filling the hole costs 0.3 (the time of inner vertex 6, which the hole
  // holds, with inner vertex 0 and the n-gon): simplify() fills.
  const std::vector<double> inner = {0.05, -1, -1, -1, -1, -1, 0.3, -1, -1, -1, -1, -1};
  const std::vector<double> outer = {-0.9, -0.9, -0.9, -0.9, -0.9, -0.9, -0.6, -0.9, -0.9, -0.9, -0.9, -0.9};
  std::vector<double> values(inner);
  values.insert(values.end(), outer.begin(), outer.end());

  const auto filtration = TS::make_lower_star_filtration(K, values);
  const auto result = TS::simplify(K, filtration, TS::Target::betti_numbers({1, 0}));
  std::cout << "A disk of " << K.number_of_cells() << " cells (an n-gon and " << 12 << " quadrilaterals)\n"
            << result.summary();
  for(const auto& c : result.filled_cells)
    std::cout << "  filled cell " << c.cell << " (dimension " << K.cell_dimension(c.cell) << ")\n";
  for(const auto& c : result.cut_cells)
    std::cout << "  cut cell " << c.cell << " (dimension " << K.cell_dimension(c.cell) << ")\n";
  return result.maximal && result.betti == std::vector<std::size_t>{1, 0} ? 0 : 3;
}
