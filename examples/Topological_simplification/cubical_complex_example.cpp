// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A 3D cubical complex carrying an analytic torus field: builds the implicit
// grid and its lower-star filtration, then prints the cells per dimension,
// the Euler characteristic and the number of cells of the shape {f < 0}.

#include <CGAL/topological_simplification.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

namespace TS = CGAL::Topological_simplification;

int main(int argc, char** argv)
{
  const std::uint64_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 48;
  if(n < 2 || n > 1024) {
    std::cerr << "usage: cubical_complex_example [N]   (grid of N^3 vertices, 2 <= N <= 1024)\n";
    return 2;
  }
  // The grid spans [-1, 1]^3.
  const double h = 2.0 / double(n - 1);
  const TS::Cubical_complex<3> grid({n, n, n}, {h, h, h}, {-1.0, -1.0, -1.0});

  // Signed distance to a torus with radii R = 0.6 and r = 0.25 around the z axis:
  // negative inside, so the shape is {value < 0} (Inside::below).
  std::vector<double> value(std::size_t(grid.number_of_vertices()));
  for(std::uint64_t v = 0; v < grid.number_of_vertices(); ++v) {
    const auto p = grid.point(v);
    const double ring = std::hypot(p[0], p[1]) - 0.6;
    value[std::size_t(v)] = std::hypot(ring, p[2]) - 0.25;
  }
  const auto filtration = TS::make_lower_star_filtration(grid, value, 0.0, TS::Inside::below);

  long long euler = 0;
  std::cout << "grid of " << n << "^3 vertices: " << grid.number_of_cells() << " cells\n";
  for(int k = 0; k <= grid.dimension(); ++k) {
    std::cout << "  " << k << "-cells: " << grid.number_of_cells(k) << "\n";
    euler += (k % 2 ? -1 : 1) * static_cast<long long>(grid.number_of_cells(k));
  }
  std::cout << "Euler characteristic of the grid: " << euler << "\n";
  std::cout << "shape cells (f < 0): " << filtration.number_of_negative_cells() << "\n";
  std::cout << "filtration valid: " << (filtration.is_valid(grid) ? "yes" : "no") << "\n";
  return filtration.is_valid(grid) && euler == 1 ? 0 : 1;
}
