// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Which format a file name means, by its extension: what read_mesh(),
// write_mesh(), read_volume() and write_volume() choose, for programs that
// must tell a mesh from a volume before reading (the tool does).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_FILE_FORMATS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_FILE_FORMATS_H

#include <CGAL/Topological_simplification/shapes/io/internal/text.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_formats.h>

#include <string>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// The mesh format of a file name, by its extension (case-insensitive):
/// "off", "obj", "ply" or "stl", or "" when it names none.
inline std::string mesh_format_of(const std::string& path)
{
  const std::string ext = internal::io::lower_extension(path);
  for(const char* known : {".off", ".obj", ".ply", ".stl"})
    if(ext == known)
      return ext.substr(1);
  return "";
}

/// \ingroup PkgTopologicalSimplificationShapes
/// The volume format of a file name, by its extension (case-insensitive; NIfTI
/// names may end in `.gz`): "nrrd", "metaimage", "npy", "mrc", "vtk", "vti",
/// "nifti", "tiff", "slc" or "raw", or "" when it names none. `read_volume()`
/// reads all of them; `write_volume()` all but "slc" and "raw".
inline std::string volume_format_of(const std::string& path)
{
  return internal::io::volume_format_of_extension(path);
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_FILE_FORMATS_H
