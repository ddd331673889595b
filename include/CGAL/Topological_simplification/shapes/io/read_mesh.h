// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading a polygon mesh file (OFF, OBJ, PLY, STL) into a Triangle_soup:
// read_mesh() chooses the reader by the extension (read_off.h, read_obj.h,
// read_ply.h, read_stl.h).
//
// The readers are our own rather than CGAL::IO::read_polygon_soup(): CGAL's
// readers return a bare `false` on failure (we must say which file and what
// is wrong), take a binary STL whose header begins with "solid" for ASCII,
// and cannot read OFF BINARY files that omit the per-face colour count (as
// real files do). Every reader works on the whole file in memory, checks every
// count against the bytes left before reserving anything, checks every index
// and coordinate, and throws Mesh_read_error naming the file and the problem.
// Polygons of more than three vertices are triangulated: convex ones by a fan,
// others by ear clipping in the best-fitting plane (Newell's normal).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_MESH_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_MESH_H

#include <CGAL/Topological_simplification/shapes/io/file_formats.h>
#include <CGAL/Topological_simplification/shapes/io/Mesh_read_report.h>
#include <CGAL/Topological_simplification/shapes/io/Triangle_soup.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>
#include <CGAL/Topological_simplification/shapes/io/read_obj.h>
#include <CGAL/Topological_simplification/shapes/io/read_off.h>
#include <CGAL/Topological_simplification/shapes/io/read_ply.h>
#include <CGAL/Topological_simplification/shapes/io/read_stl.h>

#include <fstream>
#include <string>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Reads a polygon mesh file into a triangle soup, choosing the format by the file's
/// extension (case-insensitive): `.off` (ASCII, and "OFF BINARY"), `.obj` (polygons,
/// `v/vt/vn` face syntax, negative indices), `.ply` (ASCII, binary little and big endian; any
/// numeric property types; other elements and properties skipped) and `.stl` (ASCII and
/// binary; a file of exactly 84 + 50 n bytes is binary even when its header starts with
/// "solid"). Polygons of more than three vertices are triangulated (convex ones by a fan,
/// others by ear clipping in their best-fitting plane); faces of fewer than three vertices
/// are dropped. STL facet corners at identical positions are merged into one point. Nothing
/// else is repaired (see `repair_triangle_soup()`).
/// \param path the file
/// \param report if not null, receives the format and the counts
/// \throws Mesh_read_error (an `Invalid_input`) naming the file, for a missing file, an
/// unknown extension, a truncated or garbled file, an index out of range, a non-finite
/// coordinate, or a file without faces.
inline Triangle_soup read_mesh(const std::string& path, Mesh_read_report* report = nullptr)
{
  const std::string ext = mesh_format_of(path);
  if(ext.empty()) {
    const std::string dotted = internal::io::lower_extension(path);
    throw Mesh_read_error(path, "unknown mesh extension \"" + (dotted.empty() ? dotted : dotted.substr(1)) +
                                  "\" (expected .off, .obj, .ply or .stl)");
  }
  std::ifstream f(path, std::ios::binary);
  if(!f)
    throw Mesh_read_error(path, "cannot open the file");
  std::string data;
  f.seekg(0, std::ios::end);
  const std::streamoff size = f.tellg();
  if(size < 0)
    throw Mesh_read_error(path, "cannot read the file");
  f.seekg(0, std::ios::beg);
  data.resize(std::size_t(size));
  if(size > 0 && !f.read(&data[0], size))
    throw Mesh_read_error(path, "cannot read the file");
  if(data.empty())
    throw Mesh_read_error(path, "the file is empty");
  Triangle_soup soup;
  Mesh_read_report r;
  if(ext == "off")
    internal::io::read_off(path, data, soup, r);
  else if(ext == "obj")
    internal::io::read_obj(path, data, soup, r);
  else if(ext == "ply")
    internal::io::read_ply(path, data, soup, r);
  else
    internal::io::read_stl(path, data, soup, r);
  if(report)
    *report = r;
  return soup;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_MESH_H
