// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Simplifies a 3D shape: a noisy built-in field on a 64^3 grid (a solid
// torus with small bubbles, handles and specks from added noise) to a
// prescribed topology. Prints the Betti numbers before and after and what
// was cut and filled.
//
//   simplify_cubical_3d [b0 b1 b2]   (default: 1 1 0, the clean torus)

#include <CGAL/topological_simplification.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <vector>

namespace TS = CGAL::Topological_simplification;

int main(int argc, char** argv)
{
  std::vector<std::size_t> target{1, 1, 0};
  if(argc == 4)
    for(int k = 0; k < 3; ++k)
      target[std::size_t(k)] = std::size_t(std::strtoul(argv[k + 1], nullptr, 10));
  else if(argc != 1) {
    std::cerr << "usage: simplify_cubical_3d [b0 b1 b2]\n";
    return 2;
  }
  const std::uint64_t n = 64;
  const double h = 2.0 / double(n - 1);
  const TS::Cubical_complex<3> grid({n, n, n}, {h, h, h}, {-1, -1, -1});
  // Signed distance to a torus plus value noise at the scale of ~3 voxels.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::size_t m = n / 3 + 2;
  std::vector<double> noise(m * m * m);
  for(double& x : noise)
    x = u(rng);
  std::vector<double> value(std::size_t(grid.number_of_vertices()));
  for(std::uint64_t v = 0; v < grid.number_of_vertices(); ++v) {
    const auto p = grid.point(v);
    const auto q = grid.vertex_coordinates(v);
    const std::size_t i = std::size_t(q[0] / 3), j = std::size_t(q[1] / 3), k = std::size_t(q[2] / 3);
    const double torus = std::hypot(std::hypot(p[0], p[1]) - 0.55, p[2]) - 0.28;
    value[std::size_t(v)] = torus + 0.07 * noise[i + m * (j + m * k)];
  }
  const auto filtration = TS::make_lower_star_filtration(grid, value);
  const auto result = TS::simplify(grid, filtration, TS::Target::betti_numbers(target));

  std::cout << result.summary();
  std::size_t cut_by_dim[3] = {0, 0, 0}, fill_by_dim[3] = {0, 0, 0};
  for(const auto& c : result.cut_cells)
    ++cut_by_dim[c.dimension];
  for(const auto& c : result.filled_cells)
    ++fill_by_dim[c.dimension];
  std::cout << "cells cut removing components/handles/voids: " << cut_by_dim[0] << "/" << cut_by_dim[1] << "/"
            << cut_by_dim[2] << ", filled: " << fill_by_dim[0] << "/" << fill_by_dim[1] << "/" << fill_by_dim[2]
            << "\n";
  for(const auto& it : result.iterations)
    std::cout << "  iteration " << it.iteration << ": minor pairs " << it.minor[0] << "/" << it.minor[1] << "/"
              << it.minor[2] << ", " << it.candidate_cuts << " cuts and " << it.candidate_fills << " fills proposed, "
              << it.selected_cuts << " and " << it.selected_fills << " selected, " << it.conflicts << " conflicts ("
              << it.seconds_persistence + it.seconds_skeletons + it.seconds_candidates + it.seconds_selection +
                   it.seconds_migration + it.seconds_betti_check
              << " s)\n";
  return result.maximal ? 0 : 3;
}
