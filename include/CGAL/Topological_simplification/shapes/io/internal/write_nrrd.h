// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// NRRD writer: `.nrrd` with the data attached, `.nhdr` with a `.raw` (or
// `.raw.gz`) data file; encoding raw or gzip; the frame as space directions
// and space origin.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_NRRD_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_NRRD_H

#include <CGAL/Topological_simplification/shapes/io/internal/volume_writing.h>

#include <string>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

inline std::string nrrd_vector(double x, double y, double z)
{
  return "(" + number_text(x) + "," + number_text(y) + "," + number_text(z) + ")";
}

inline Volume_write_report write_nrrd(const std::string& path, const Scalar_volume& v, const Volume_write_options& o)
{
  Volume_write_report r;
  const bool gzip = compressed(o);
  static const char* names[] = {"int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64", "",
                                "float", "double"};
  const Sample_layout l{choose_sample_type(path, v, o,
                                           all_but_float16(),
                                           "NRRD")};
  r.type = l.type;
  std::string h = "NRRD0004\n# Written by Topological_simplification\ntype: " + std::string(names[int(l.type)]) +
                  "\ndimension: 3\nspace dimension: 3\nsizes: " + std::to_string(v.size[0]) + " " +
                  std::to_string(v.size[1]) + " " + std::to_string(v.size[2]) + "\nspace directions:";
  for(std::size_t a = 0; a < 3; ++a)
    h += " " + nrrd_vector(v.direction[a] * v.spacing[a], v.direction[3 + a] * v.spacing[a],
                           v.direction[6 + a] * v.spacing[a]);
  h += "\nspace origin: " + nrrd_vector(v.origin[0], v.origin[1], v.origin[2]) +
       "\nkinds: domain domain domain\nendian: little\nencoding: " + (gzip ? "gzip" : "raw") + "\n";
  const bool detached = lower_extension(path) == ".nhdr";
  const std::string data = detached ? detached_data_file(path, gzip ? ".raw.gz" : ".raw") : path;
  if(detached)
    h += "data file: " + file_name(data) + "\n";
  h += "\n";
  write_header_and_samples(r, path, h, data, [&](Output_file& f) { write_payload(f, v, l, gzip, true); });
  return r;
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_NRRD_H
