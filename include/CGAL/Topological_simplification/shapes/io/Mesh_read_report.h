// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the mesh readers report: the error they throw and the counts of what
// they read.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_MESH_READ_REPORT_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_MESH_READ_REPORT_H

#include <CGAL/Topological_simplification/exceptions.h>

#include <cstddef>
#include <string>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Thrown by `read_mesh()`. `what()` is one line naming the file and the problem, for example
/// `Topological_simplification: cube.off: face 3: vertex index 12 out of range (8 vertices)`.
class Mesh_read_error : public File_read_error
{
public:
  /// An error reading `file`: `problem` says what is wrong.
  Mesh_read_error(const std::string& file, const std::string& problem) : File_read_error(file, problem) {}
};

/// \ingroup PkgTopologicalSimplificationShapes
/// What `read_mesh()` read.
struct Mesh_read_report
{
  /// "OFF", "OFF BINARY", "OBJ", "PLY ascii", "PLY binary_little_endian",
  /// "PLY binary_big_endian", "STL ascii" or "STL binary".
  std::string format;
  std::size_t vertices_read = 0;          ///< vertices in the file (STL: 3 per facet)
  std::size_t polygons_read = 0;          ///< faces in the file
  std::size_t polygons_triangulated = 0;  ///< faces of more than 3 vertices, split into triangles
  std::size_t nonconvex_polygons = 0;     ///< of those, the ones ear-clipped rather than fanned
  std::size_t polygons_dropped = 0;       ///< faces of fewer than 3 vertices, ignored
  std::size_t stl_vertices_merged = 0;    ///< STL: facet corners merged into identical points
  std::size_t triangles = 0;              ///< triangles returned

  /// One line: format and counts.
  std::string to_string() const
  {
    std::string s = format + ": " + std::to_string(vertices_read) + " vertices, " + std::to_string(polygons_read) +
                    " polygons, " + std::to_string(triangles) + " triangles";
    if(polygons_triangulated)
      s += ", " + std::to_string(polygons_triangulated) + " polygons triangulated (" +
           std::to_string(nonconvex_polygons) + " non-convex)";
    if(polygons_dropped)
      s += ", " + std::to_string(polygons_dropped) + " polygons of fewer than 3 vertices dropped";
    if(stl_vertices_merged)
      s += ", " + std::to_string(stl_vertices_merged) + " STL corners merged";
    return s;
  }
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_MESH_READ_REPORT_H
