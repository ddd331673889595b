// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Dimension-agnostic use: a 4D Delaunay triangulation (CGAL's dD
// Delaunay_triangulation) of random points carries a noisy field (a thick
// spherical shell of R^4 plus smooth and per-vertex noise); at this sampling
// density its shape {field < 0} is one component with spurious handles and
// voids. It is simplified to one component with no
// hole of any dimension, (1, 0, 0, 0), by default. Prints the Betti numbers
// before and after.
//
//   simplify_triangulation_dD [b0 b1 b2 b3]

#include <CGAL/Delaunay_triangulation.h>
#include <CGAL/Epick_d.h>
#include <CGAL/topological_simplification.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using Kernel = CGAL::Epick_d<CGAL::Dimension_tag<4>>;
using Delaunay = CGAL::Delaunay_triangulation<Kernel>;

int main(int argc, char** argv)
{
  std::vector<std::size_t> target{1, 0, 0, 0};
  if(argc == 5)
    for(int k = 0; k < 4; ++k)
      target[std::size_t(k)] = std::size_t(std::strtoul(argv[k + 1], nullptr, 10));
  else if(argc != 1) {
    std::cerr << "usage: simplify_triangulation_dD [b0 b1 b2 b3]\n";
    return 2;
  }
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Delaunay tr(4);
  for(int i = 0; i < 1500; ++i) {
    const std::array<double, 4> c{u(rng), u(rng), u(rng), u(rng)};
    tr.insert(Delaunay::Point(c.begin(), c.end()));
  }
  const TS::Triangulation_dD_complex<Delaunay> K(tr);
  std::cout << "4D Delaunay triangulation of " << tr.number_of_vertices() << " points: " << K.number_of_cells()
            << " finite simplices (" << K.number_of_cells(4) << " 4-simplices), Euler characteristic "
            << K.euler_characteristic() << "\n";

  std::vector<double> field(std::size_t(K.number_of_vertices()));
  for(std::uint64_t v = 0; v < K.number_of_vertices(); ++v) {
    const Delaunay::Point& p = K.point(v);
    double r2 = 0, wave = 1;
    for(int i = 0; i < 4; ++i) {
      r2 += p[i] * p[i];
      wave *= std::sin(5 * p[i] + i);
    }
    field[std::size_t(v)] = std::abs(std::sqrt(r2) - 0.6) - 0.25 + 0.15 * wave + 0.2 * u(rng);
  }
  const auto filtration = TS::make_lower_star_filtration(K, field);
  const auto result = TS::simplify(K, filtration, TS::Target::betti_numbers(target));

  std::cout << result.summary();
  return result.maximal ? 0 : 3;
}
