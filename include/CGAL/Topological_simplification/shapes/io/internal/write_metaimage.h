// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// MetaImage writer: `.mha` with LOCAL data, `.mhd` with a `.raw` (or `.zraw`)
// data file; raw or zlib-compressed; the frame as TransformMatrix, Offset and
// ElementSpacing.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_METAIMAGE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_METAIMAGE_H

#include <CGAL/Topological_simplification/shapes/io/internal/volume_writing.h>

#include <string>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

inline Volume_write_report write_metaimage(const std::string& path, const Scalar_volume& v,
                                           const Volume_write_options& o)
{
  Volume_write_report r;
  const bool zlib = compressed(o);
  static const char* names[] = {"MET_CHAR", "MET_UCHAR", "MET_SHORT", "MET_USHORT", "MET_INT", "MET_UINT",
                                "MET_LONG_LONG", "MET_ULONG_LONG", "", "MET_FLOAT", "MET_DOUBLE"};
  const Sample_layout l{choose_sample_type(path, v, o,
                                           all_but_float16(),
                                           "MetaImage")};
  r.type = l.type;
  // TransformMatrix: numbers 3a..3a+2 are the direction of index axis a.
  double matrix[9];
  for(std::size_t a = 0; a < 3; ++a)
    for(std::size_t c = 0; c < 3; ++c)
      matrix[3 * a + c] = v.direction[3 * c + a];
  std::vector<unsigned char> z;
  if(zlib)
    z = deflated_payload(path, v, l);
  const bool detached = lower_extension(path) == ".mhd";
  const std::string data = detached ? detached_data_file(path, zlib ? ".zraw" : ".raw") : path;
  std::string h = "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
                  "CompressedData = " + std::string(zlib ? "True" : "False") + "\n";
  if(zlib)
    h += "CompressedDataSize = " + std::to_string(z.size()) + "\n";
  h += "TransformMatrix = " + numbers_text(matrix, 9) + "\nOffset = " + numbers_text(v.origin.data(), 3) +
       "\nElementSpacing = " + numbers_text(v.spacing.data(), 3) + "\nDimSize = " + std::to_string(v.size[0]) + " " +
       std::to_string(v.size[1]) + " " + std::to_string(v.size[2]) + "\nElementType = " + names[int(l.type)] +
       "\nElementDataFile = " + (detached ? file_name(data) : std::string("LOCAL")) + "\n";
  write_header_and_samples(r, path, h, data, [&](Output_file& f) {
    if(zlib)
      f.write(z.data(), z.size());
    else
      write_payload(f, v, l, false);
  });
  return r;
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_METAIMAGE_H
