// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Simplifies a 2D shape carried by a Delaunay_triangulation_2 of random
// points: the field is the signed distance to an annulus plus smooth noise,
// so {field < 0} is a ring with spurious holes and islands. Prints the Betti
// numbers before and after.
//
//   simplify_triangulation_2 [b0 b1]   (default: 1 1, the clean ring)

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/topological_simplification.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel>;

int main(int argc, char** argv)
{
  std::vector<std::size_t> target{1, 1};
  if(argc == 3)
    for(int k = 0; k < 2; ++k)
      target[std::size_t(k)] = std::size_t(std::strtoul(argv[k + 1], nullptr, 10));
  else if(argc != 1) {
    std::cerr << "usage: simplify_triangulation_2 [b0 b1]\n";
    return 2;
  }
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Delaunay::Point> points;
  for(int i = 0; i < 20000; ++i)
    points.emplace_back(u(rng), u(rng));
  const Delaunay tr(points.begin(), points.end());
  const TS::Triangulation_2_complex<Delaunay> K(tr);
  std::cout << "Delaunay triangulation of " << tr.number_of_vertices() << " points: " << K.number_of_cells()
            << " finite simplices (" << K.number_of_cells(2) << " triangles), Euler characteristic "
            << K.euler_characteristic() << "\n";

  std::vector<double> field(std::size_t(K.number_of_vertices()));
  for(std::uint64_t v = 0; v < K.number_of_vertices(); ++v) {
    const Delaunay::Point& p = K.point(v);
    const double ring = std::abs(std::hypot(p.x(), p.y()) - 0.6) - 0.2;
    field[std::size_t(v)] = ring + 0.07 * std::sin(17 * p.x() + 1) * std::sin(15 * p.y() + 2) + 0.1 * u(rng);
  }
  const auto filtration = TS::make_lower_star_filtration(K, field);
  const auto result = TS::simplify(K, filtration, TS::Target::betti_numbers(target));

  std::cout << result.summary();
  return result.maximal ? 0 : 3;
}
