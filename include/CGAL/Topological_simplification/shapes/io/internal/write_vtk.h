// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Legacy VTK writer: BINARY (big-endian) STRUCTURED_POINTS with one SCALARS
// array; spacing and origin, no direction.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_VTK_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_VTK_H

#include <CGAL/Topological_simplification/shapes/io/internal/volume_writing.h>

#include <string>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

inline Volume_write_report write_vtk(const std::string& path, const Scalar_volume& v, const Volume_write_options& o)
{
  Volume_write_report r;
  static const char* names[] = {"char", "unsigned_char", "short", "unsigned_short", "int", "unsigned_int",
                                "vtktypeint64", "vtktypeuint64", "", "float", "double"};
  const Sample_layout l{choose_sample_type(path, v, o, all_but_float16(), "legacy VTK"), Byte_order::big};
  r.type = l.type;
  const std::string header =
    "# vtk DataFile Version 3.0\nWritten by Topological_simplification\nBINARY\nDATASET STRUCTURED_POINTS\n"
    "DIMENSIONS " + std::to_string(v.size[0]) + " " + std::to_string(v.size[1]) + " " + std::to_string(v.size[2]) +
    "\nSPACING " + numbers_text(v.spacing.data(), 3) + "\nORIGIN " + numbers_text(v.origin.data(), 3) +
    "\nPOINT_DATA " + std::to_string(v.number_of_voxels()) + "\nSCALARS values " + names[int(l.type)] +
    " 1\nLOOKUP_TABLE default\n";
  write_header_and_samples(r, path, header, path, [&](Output_file& f) {
    write_payload(f, v, l, false);
    f.write("\n");
  });
  return r;
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_VTK_H
