// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How rough a contoured mesh is where it was changed and where it was not:
// the mean angle between the normals of adjacent faces, over the faces of
// cuts and fills and over the unchanged faces. The measure that says whether
// the cuts and fills look like the rest of the surface (the staircases of a
// cell complex do not).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_MESH_ROUGHNESS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_MESH_ROUGHNESS_H

#include <CGAL/Topological_simplification/shapes/internal/vec3.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// The result of `mesh_roughness()`: angles in degrees.
struct Mesh_roughness
{
  double changed_degrees = 0;   ///< mean over the faces labelled cut or filled
  double unchanged_degrees = 0; ///< mean over the faces labelled unchanged
  std::size_t changed_faces = 0;   ///< faces in the first mean
  std::size_t unchanged_faces = 0; ///< faces in the second mean
};

/// \ingroup PkgTopologicalSimplificationShapes
/// For each face of `mesh`, the mean angle between its normal and the normals
/// of the faces across its edges (border edges and degenerate faces left
/// out); then the mean of that over the faces labelled cut or filled and over
/// the unchanged ones, by the face property `"f:label"` (all unchanged
/// without it). 0° is flat; a staircase of grid faces has 90° at every step.
template <class Point>
Mesh_roughness mesh_roughness(const CGAL::Surface_mesh<Point>& mesh)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  // (CGAL 5.5: a map and whether the property exists.)
  const auto label = mesh.template property_map<typename Mesh::Face_index, std::uint8_t>("f:label");
  std::vector<internal::Vec3> normal(mesh.number_of_faces() + mesh.number_of_removed_faces(), {0, 0, 0});
  for(auto f : mesh.faces()) {
    // The area vector of any polygon (twice it): the cross products of its
    // edges' ends, taken from its first corner.
    const auto point = [&](typename Mesh::Vertex_index v) {
      const auto& p = mesh.point(v);
      return internal::Vec3{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    };
    internal::Vec3 n{0, 0, 0};
    const auto h0 = mesh.halfedge(f);
    const internal::Vec3 o = point(mesh.source(h0));
    auto h = h0;
    do {
      const internal::Vec3 c =
        internal::cross3(internal::sub3(point(mesh.source(h)), o), internal::sub3(point(mesh.target(h)), o));
      for(int k = 0; k < 3; ++k)
        n[k] += c[k];
      h = mesh.next(h);
    } while(h != h0);
    const double len = std::sqrt(internal::dot3(n, n));
    if(len > 0 && std::isfinite(len))
      normal[std::size_t(f)] = {n[0] / len, n[1] / len, n[2] / len};
  }
  const double to_degrees = 180 / 3.14159265358979323846;
  double sum[2] = {0, 0};
  Mesh_roughness r;
  for(auto f : mesh.faces()) {
    const internal::Vec3& n = normal[std::size_t(f)];
    if(internal::dot3(n, n) == 0)
      continue;
    double angles = 0;
    int count = 0;
    for(auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      const auto g = mesh.face(mesh.opposite(h));
      if(g == Mesh::null_face())
        continue;
      const internal::Vec3& m = normal[std::size_t(g)];
      if(internal::dot3(m, m) == 0)
        continue;
      angles += std::acos(std::clamp(internal::dot3(n, m), -1.0, 1.0)) * to_degrees;
      ++count;
    }
    if(count == 0)
      continue;
    const bool changed = label.second && label.first[f] != 0;
    sum[changed] += angles / count;
    ++(changed ? r.changed_faces : r.unchanged_faces);
  }
  r.changed_degrees = r.changed_faces ? sum[1] / r.changed_faces : 0;
  r.unchanged_degrees = r.unchanged_faces ? sum[0] / r.unchanged_faces : 0;
  return r;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_MESH_ROUGHNESS_H
