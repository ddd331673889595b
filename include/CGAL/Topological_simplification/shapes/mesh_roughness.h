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

namespace internal {

// The unit normal of a face (any polygon: the sum of the cross products of
// its edges' ends taken from its first corner), or 0 when degenerate.
template <class Mesh>
Vec3 face_unit_normal(const Mesh& mesh, typename Mesh::Face_index f)
{
  const auto point = [&](typename Mesh::Vertex_index v) {
    const auto& p = mesh.point(v);
    return Vec3{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  };
  Vec3 n{0, 0, 0};
  const auto h0 = mesh.halfedge(f);
  const Vec3 o = point(mesh.source(h0));
  auto h = h0;
  do {
    const Vec3 c = cross3(sub3(point(mesh.source(h)), o), sub3(point(mesh.target(h)), o));
    for(int k = 0; k < 3; ++k)
      n[k] += c[k];
    h = mesh.next(h);
  } while(h != h0);
  const double len = std::sqrt(dot3(n, n));
  if(!(len > 0) || !std::isfinite(len))
    return {0, 0, 0};
  return {n[0] / len, n[1] / len, n[2] / len};
}

// The mean angle in degrees between the normal of f and those of the faces
// across its edges (`normal(g)`, unit or 0 for degenerate faces, left out);
// false when no angle was defined.
template <class Mesh, class NormalOf>
bool mean_angle_to_neighbours(const Mesh& mesh, typename Mesh::Face_index f, const NormalOf& normal, double& degrees)
{
  const Vec3 n = normal(f);
  if(dot3(n, n) == 0)
    return false;
  double angles = 0;
  int count = 0;
  for(auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
    const auto g = mesh.face(mesh.opposite(h));
    if(g == Mesh::null_face())
      continue;
    const Vec3 m = normal(g);
    if(dot3(m, m) == 0)
      continue;
    angles += std::acos(std::clamp(dot3(n, m), -1.0, 1.0)) * (180 / 3.14159265358979323846);
    ++count;
  }
  if(count == 0)
    return false;
  degrees = angles / count;
  return true;
}

} // namespace internal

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
  for(auto f : mesh.faces())
    normal[std::size_t(f)] = internal::face_unit_normal(mesh, f);
  const auto normal_of = [&](typename Mesh::Face_index g) { return normal[std::size_t(g)]; };
  double sum[2] = {0, 0};
  Mesh_roughness r;
  for(auto f : mesh.faces()) {
    double degrees = 0;
    if(!internal::mean_angle_to_neighbours(mesh, f, normal_of, degrees))
      continue;
    const bool changed = label.second && label.first[f] != 0;
    sum[changed] += degrees;
    ++(changed ? r.changed_faces : r.unchanged_faces);
  }
  r.changed_degrees = r.changed_faces ? sum[1] / r.changed_faces : 0;
  r.unchanged_degrees = r.unchanged_faces ? sum[0] / r.unchanged_faces : 0;
  return r;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_MESH_ROUGHNESS_H
