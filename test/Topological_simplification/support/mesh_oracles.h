// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the tests count on an output mesh themselves, independently of the
// package's mesh checks: its Euler characteristic V - E + F and its
// connected components. For a closed surface bounding a solid with Betti
// numbers (b0, b1, b2) in R^3, there are b0 + b2 surfaces (an outer one per
// component, one per void) and V - E + F = 2 (b0 - b1 + b2).

#ifndef TOPOSIMP_TEST_MESH_ORACLES_H
#define TOPOSIMP_TEST_MESH_ORACLES_H

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <set>
#include <utility>
#include <vector>

namespace toposimp_test {

struct Euler_and_components
{
  long long euler = 0;
  long long components = 0;
};

template <class Mesh>
Euler_and_components euler_and_components(const Mesh& m)
{
  std::vector<std::size_t> parent(std::size_t(m.number_of_vertices()));
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t x) {
    while(parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  };
  std::set<std::pair<std::size_t, std::size_t>> edges;
  std::vector<char> used(parent.size(), 0);
  for(auto f : m.faces()) {
    std::vector<std::size_t> v;
    for(auto u : CGAL::vertices_around_face(m.halfedge(f), m))
      v.push_back(std::size_t(u));
    for(std::size_t i = 0; i < v.size(); ++i) {
      const std::size_t a = v[i], b = v[(i + 1) % v.size()];
      edges.insert({std::min(a, b), std::max(a, b)});
      parent[find(a)] = find(b);
      used[a] = 1;
    }
  }
  Euler_and_components r;
  std::set<std::size_t> roots;
  long long vertices = 0;
  for(std::size_t u = 0; u < parent.size(); ++u)
    if(used[u]) {
      ++vertices;
      roots.insert(find(u));
    }
  r.euler = vertices - static_cast<long long>(edges.size()) + static_cast<long long>(m.number_of_faces());
  r.components = static_cast<long long>(roots.size());
  return r;
}

// Whether a closed surface mesh with these counts can bound a solid with
// Betti numbers b = (b0, b1, b2).
inline bool counts_fit_solid(const Euler_and_components& c, const std::vector<std::size_t>& b)
{
  const long long b0 = static_cast<long long>(b[0]), b1 = static_cast<long long>(b[1]),
                  b2 = static_cast<long long>(b[2]);
  return c.components == b0 + b2 && c.euler == 2 * (b0 - b1 + b2);
}

// Whether two meshes have the same vertices and faces counts and the same
// point at every vertex index (two computations that must agree exactly).
template <class Mesh>
bool same_mesh_point_for_point(const Mesh& a, const Mesh& b)
{
  if(a.number_of_vertices() != b.number_of_vertices() || a.number_of_faces() != b.number_of_faces())
    return false;
  for(auto vd : a.vertices())
    if(!(a.point(vd) == b.point(vd)))
      return false;
  return true;
}

} // namespace toposimp_test

#endif // TOPOSIMP_TEST_MESH_ORACLES_H
