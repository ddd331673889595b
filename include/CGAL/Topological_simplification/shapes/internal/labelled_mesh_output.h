// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The last step of both contourings (cubes and tetrahedra): the collected
// points and labelled triangles become a Surface_mesh with the face
// property "f:label".

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_LABELLED_MESH_OUTPUT_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_LABELLED_MESH_OUTPUT_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Fills `out` (cleared first) from `points` and `triangles` (members `v[3]`,
// indices into points, and `label`); adds to `stats` the faces that
// Surface_mesh refused and sets its vertex and face counts.
template <class Mesh, class Triangle, class Statistics>
void write_labelled_triangles(const std::vector<std::array<double, 3>>& points, const std::vector<Triangle>& triangles,
                              Mesh& out, Statistics& stats)
{
  using Point = typename Mesh::Point;
  out.clear();
  out.reserve(typename Mesh::size_type(points.size()), typename Mesh::size_type(3 * triangles.size() / 2),
              typename Mesh::size_type(triangles.size()));
  for(const auto& p : points)
    out.add_vertex(Point(p[0], p[1], p[2]));
  auto label = out.template add_property_map<typename Mesh::Face_index, std::uint8_t>("f:label", 0).first;
  for(const Triangle& t : triangles) {
    const auto f = out.add_face(typename Mesh::Vertex_index(t.v[0]), typename Mesh::Vertex_index(t.v[1]),
                                typename Mesh::Vertex_index(t.v[2]));
    if(f == Mesh::null_face())
      ++stats.rejected_faces;
    else
      label[f] = t.label;
  }
  stats.vertices = std::size_t(out.number_of_vertices());
  stats.faces = std::size_t(out.number_of_faces());
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_LABELLED_MESH_OUTPUT_H
