// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Meshes with cut and fill labels for the tests of pictures and reports: a
// torus of quads split in triangles, labelled by a rule.

#ifndef TOPOSIMP_TEST_LABELLED_MESHES_H
#define TOPOSIMP_TEST_LABELLED_MESHES_H

#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace toposimp_test {

// A torus in the xy plane (radii 3 and 1) of `rings` x `sides` quads, each
// split in two triangles; triangle k (0 or 1) of quad (i, j) gets the face
// property f:label `label(i, j, k)`.
template <class Mesh, class Label>
Mesh labelled_torus(int rings, int sides, Label&& label)
{
  using Point = typename Mesh::Point;
  Mesh m;
  auto f_label = m.template add_property_map<typename Mesh::Face_index, std::uint8_t>("f:label", 0).first;
  std::vector<typename Mesh::Vertex_index> v;
  const double pi = 3.14159265358979323846;
  for(int i = 0; i < rings; ++i)
    for(int j = 0; j < sides; ++j) {
      const double u = 2 * pi * i / rings, w = 2 * pi * j / sides;
      v.push_back(m.add_vertex(Point((3 + std::cos(w)) * std::cos(u), (3 + std::cos(w)) * std::sin(u), std::sin(w))));
    }
  const auto at = [&](int i, int j) { return v[std::size_t((i % rings) * sides + (j % sides))]; };
  for(int i = 0; i < rings; ++i)
    for(int j = 0; j < sides; ++j) {
      f_label[m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1))] = std::uint8_t(label(i, j, 0));
      f_label[m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1))] = std::uint8_t(label(i, j, 1));
    }
  return m;
}

} // namespace toposimp_test

#endif // TOPOSIMP_TEST_LABELLED_MESHES_H
