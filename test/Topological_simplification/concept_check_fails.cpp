// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Must NOT compile: a type without for_each_cofacet given to an algorithm.
// CTest checks that the compiler's message names the missing requirement.
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>

#include <cstdint>
#include <vector>

struct Not_a_complex
{
  using Cell = std::uint32_t;
  int dimension() const { return 1; }
  Cell number_of_cells() const { return 1; }
  int cell_dimension(Cell) const { return 0; }
  template <class F> void for_each_facet(Cell, F&&) const {}
  template <class F> void for_each_vertex(Cell, F&&) const {}
  Cell number_of_vertices() const { return 1; }
  Cell vertex_cell(Cell v) const { return v; }
};

int main()
{
  const std::vector<double> values{1.0};
  auto f = CGAL::Topological_simplification::make_lower_star_filtration(Not_a_complex(), values);
  return int(f.size());
}
