// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Triangle soups with known topology for the mesh tests.

#ifndef TOPOSIMP_TEST_SUPPORT_SOUP_FIXTURES_H
#define TOPOSIMP_TEST_SUPPORT_SOUP_FIXTURES_H

#include <CGAL/Topological_simplification/shapes/io/Triangle_soup.h>

#include <cmath>
#include <cstdint>

namespace fixtures {

// The analytic torus of major radius R and minor radius r about the z axis
// (its centre at x = cx), nu x nv quads of two triangles each, outward.
inline CGAL::Topological_simplification::Triangle_soup torus_soup(double R, double r, int nu, int nv, double cx = 0)
{
  CGAL::Topological_simplification::Triangle_soup s;
  const double pi = std::acos(-1.0);
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      s.points.emplace_back(cx + (R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                            r * std::sin(v));
    }
  auto id = [&](int i, int j) { return std::uint32_t(((i + nu) % nu) * nv + (j + nv) % nv); };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      s.triangles.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      s.triangles.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
  return s;
}

} // namespace fixtures

#endif // TOPOSIMP_TEST_SUPPORT_SOUP_FIXTURES_H
