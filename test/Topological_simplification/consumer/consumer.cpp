// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Consumer of the installed package: a small grid, its lower-star filtration.
#include <CGAL/topological_simplification.h>

#include <iostream>
#include <vector>

int main()
{
  namespace TS = CGAL::Topological_simplification;
  const TS::Cubical_complex<3> grid({4, 4, 4});
  std::vector<double> values(std::size_t(grid.number_of_vertices()));
  for(std::size_t v = 0; v < values.size(); ++v)
    values[v] = double(v % 7) - 3.0;
  const auto filtration = TS::make_lower_star_filtration(grid, values);
  long long euler = 0;
  for(int k = 0; k <= 3; ++k)
    euler += (k % 2 ? -1 : 1) * static_cast<long long>(grid.number_of_cells(k));
  std::cout << "cells " << grid.number_of_cells() << ", shape cells " << filtration.number_of_negative_cells()
            << ", Euler characteristic " << euler << "\n";
  return (euler == 1 && filtration.is_valid(grid)) ? 0 : 1;
}
