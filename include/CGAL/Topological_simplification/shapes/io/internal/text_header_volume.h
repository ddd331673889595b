// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The steps of the volume formats whose header is "key: value" text lines
// before the data or naming a data file (NRRD, MetaImage), in the order their
// errors are reported.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_TEXT_HEADER_VOLUME_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_TEXT_HEADER_VOLUME_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/header_fields.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_grid.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_payload.h>

#include <string>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

// The fields of a format, `Fields`, select its steps by overloading:
//   read_fields(Text_header&, Fields&): the fields the reader uses;
//   encoding_of(const Text_header&, const Fields&): the required fields
//     checked; a Volume_payload of the sample type, byte order, encoding and
//     skips;
//   sizes_of(const Input_file&, const Fields&): the points per axis;
//   frame_of(const Input_file&, const Fields&): a Axis_frame;
//   locate_data(const Text_header&, const Fields&, Volume_payload&): the
//     data file, or the offset of the data after the header;
//   check_skip(const Input_file&, const Fields&): the skips the format
//     refuses, reported once the data is found.
template <class Fields>
Scalar_volume read_text_header_volume(const std::string& path, const Volume_read_options& options)
{
  Text_header header(path);
  Input_file& file = header.file;
  Fields h;
  read_fields(header, h);
  Volume_payload payload = encoding_of(header, h);
  const Grid grid = check_grid(file, sizes_of(file, h), payload.type, options);
  const Axis_frame frame = frame_of(file, h);
  locate_data(header, h, payload);
  Payload_reader data(file, payload);
  check_skip(file, h);
  Scalar_volume v = data.read(grid);
  set_geometry(file, v, frame);
  return v;
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_TEXT_HEADER_VOLUME_H
