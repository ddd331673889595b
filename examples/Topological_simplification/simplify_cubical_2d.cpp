// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Simplifies a 2D image: a built-in field with three rings and a few specks
// on a 96 x 96 grid, to one component with two holes. Prints the Betti
// numbers before and after and what was cut and filled.
//
//   simplify_cubical_2d [b0 b1]   (default: 1 2)

#include <CGAL/topological_simplification.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

namespace TS = CGAL::Topological_simplification;

int main(int argc, char** argv)
{
  std::vector<std::size_t> target{1, 2};
  if(argc == 3)
    target = {std::size_t(std::strtoul(argv[1], nullptr, 10)), std::size_t(std::strtoul(argv[2], nullptr, 10))};
  else if(argc != 1) {
    std::cerr << "usage: simplify_cubical_2d [b0 b1]\n";
    return 2;
  }
  const std::uint64_t n = 96;
  const TS::Cubical_complex<2> grid({n, n});
  // Distance to the nearest of three circles, minus the ring half-width; the
  // rings have different widths, so their holes differ in persistence.
  struct Ring { double x, y, r, w; };
  const Ring rings[] = {{30, 30, 16, 3.0}, {66, 34, 12, 2.2}, {48, 70, 14, 1.4}};
  std::vector<double> value(std::size_t(grid.number_of_vertices()));
  for(std::uint64_t v = 0; v < grid.number_of_vertices(); ++v) {
    const auto p = grid.point(v);
    double d = 1e9;
    for(const Ring& r : rings)
      d = std::min(d, std::abs(std::hypot(p[0] - r.x, p[1] - r.y) - r.r) - r.w);
    // Specks: small discs of shape near the rings.
    for(double s : {0.0, 1.0, 2.0, 3.0})
      d = std::min(d, std::hypot(p[0] - (12 + 20 * s), p[1] - 88) - 1.2);
    // A gap in the thinnest ring: a weak spot the simplification may cut.
    if(std::hypot(p[0] - 48, p[1] - 84) < 2.0)
      d = std::max(d, -0.2);
    value[std::size_t(v)] = d;
  }
  const auto filtration = TS::make_lower_star_filtration(grid, value);
  const auto result = TS::simplify(grid, filtration, TS::Target::betti_numbers(target));

  std::cout << result.summary();
  for(const auto& it : result.iterations)
    std::cout << "  iteration " << it.iteration << ": " << it.minor[0] + it.minor[1] << " minor pairs, "
              << it.candidate_cuts << " cuts and " << it.candidate_fills << " fills proposed, " << it.selected_cuts
              << " cuts and " << it.selected_fills << " fills selected\n";
  // A picture in the terminal, every other vertex: # shape, + filled, - cut.
  std::vector<char> mark(std::size_t(grid.number_of_cells()), 0);
  for(const auto& c : result.filled_cells)
    mark[c.cell] = '+';
  for(const auto& c : result.cut_cells)
    mark[c.cell] = '-';
  for(std::uint64_t y = 0; y < n; y += 2) {
    for(std::uint64_t x = 0; x < n; x += 1) {
      const std::uint64_t c = grid.vertex_cell(grid.vertex({x, y}));
      std::cout << (mark[c] ? mark[c] : result.filtration.is_negative(c) ? '#' : '.');
    }
    std::cout << "\n";
  }
  return result.maximal ? 0 : 3;
}
