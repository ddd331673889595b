// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Simplicial complexes made by CGAL's Delaunay triangulation, for the tests
// of the simplicial contouring and its smoothing.

#ifndef TOPOSIMP_TEST_DELAUNAY_FIXTURES_H
#define TOPOSIMP_TEST_DELAUNAY_FIXTURES_H

#include <CGAL/Topological_simplification/complexes/Simplicial_complex.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <array>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace toposimp_test {

// The Delaunay complex of the points (vertex i is points[i]).
inline CGAL::Topological_simplification::Simplicial_complex<CGAL::Epick::Point_3>
delaunay_complex(const std::vector<CGAL::Epick::Point_3>& points)
{
  using Kernel = CGAL::Epick;
  using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, Kernel>;
  using Tds = CGAL::Triangulation_data_structure_3<Vb>;
  using DT = CGAL::Delaunay_triangulation_3<Kernel, Tds>;
  std::vector<std::pair<Kernel::Point_3, std::uint32_t>> pts;
  for(std::size_t i = 0; i < points.size(); ++i)
    pts.emplace_back(points[i], std::uint32_t(i));
  DT dt(pts.begin(), pts.end());
  std::vector<std::array<std::uint32_t, 4>> tets;
  for(auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
    tets.push_back({c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()});
  return CGAL::Topological_simplification::Simplicial_complex<Kernel::Point_3>(tets, points);
}

// The Delaunay complex of n random points in the unit cube.
inline CGAL::Topological_simplification::Simplicial_complex<CGAL::Epick::Point_3> random_delaunay(std::mt19937& rng,
                                                                                                  int n)
{
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<CGAL::Epick::Point_3> points;
  for(int i = 0; i < n; ++i)
    points.emplace_back(U(rng), U(rng), U(rng));
  return delaunay_complex(points);
}

} // namespace toposimp_test

#endif // TOPOSIMP_TEST_DELAUNAY_FIXTURES_H
