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
  const Sample_layout l{choose_sample_type(path, v, o,
                                           all_but_float16(),
                                           "legacy VTK"),
                        Byte_order::big};
  r.type = l.type;
  const std::string dims = std::to_string(v.size[0]) + " " + std::to_string(v.size[1]) + " " + std::to_string(v.size[2]);
  Output_file out(path);
  out.write("# vtk DataFile Version 3.0\nWritten by Topological_simplification\nBINARY\nDATASET STRUCTURED_POINTS\n"
            "DIMENSIONS " + dims + "\nSPACING " + number_text(v.spacing[0]) + " " + number_text(v.spacing[1]) + " " +
            number_text(v.spacing[2]) + "\nORIGIN " + number_text(v.origin[0]) + " " + number_text(v.origin[1]) + " " +
            number_text(v.origin[2]) + "\nPOINT_DATA " + std::to_string(v.number_of_voxels()) + "\nSCALARS values " +
            names[int(l.type)] + " 1\nLOOKUP_TABLE default\n");
  write_payload(out, v, l, false);
  out.write("\n");
  out.close();
  r.files.push_back(path);
  Format_holds holds;
  holds.direction = false;
  note_lost(r, v, holds);
  return r;
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_VTK_H
