// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// RAW reader: headerless samples described by the options.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_RAW_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_RAW_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_grid.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_payload.h>

#include <string>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// RAW options from their command-line spellings: `dims` "X,Y,Z" (or "X,Y" for one slice),
/// `type` uint8|int8|uint16|int16|uint32|int32|float32|float64 (also float16, int64, uint64),
/// `endian` little|big.
/// \throws Invalid_input with a one-line message naming the option and the bad value.
inline Volume_read_options raw_read_options(const std::string& dims, const std::string& type,
                                            const std::string& endian = "little")
{
  Volume_read_options o;
  std::size_t n = 0, start = 0;
  while(true) {
    const std::size_t comma = dims.find(',', start);
    const std::string item = dims.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    std::uint64_t v = 0;
    if(n >= 3 || !internal::io::to_number(internal::io::trim(item), v) || v == 0)
      throw Invalid_input("--raw-dims: " + internal::io::shown(dims) +
                          " is not X,Y,Z with positive integers");
    o.raw_dims[n++] = v;
    if(comma == std::string::npos)
      break;
    start = comma + 1;
  }
  if(n < 2)
    throw Invalid_input("--raw-dims: " + internal::io::shown(dims) + " is not X,Y,Z with positive integers");
  if(n == 2)
    o.raw_dims[2] = 1;
  o.raw_type = sample_type_from_name(type);
  if(!o.raw_type)
    throw Invalid_input("--raw-type: " + internal::io::shown(type) +
                        " is not uint8, int8, uint16, int16, uint32, int32, float32 or float64");
  if(endian == "big")
    o.raw_endian = Byte_order::big;
  else if(endian != "little")
    throw Invalid_input("--raw-endian: " + internal::io::shown(endian) + " is not little or big");
  o.format = "raw";
  return o;
}

/// \ingroup PkgTopologicalSimplificationShapes
/// Reads a headerless RAW volume of `options.raw_dims` points (x fastest) of
/// `options.raw_type` in `options.raw_endian` order, after `options.raw_header_bytes` bytes;
/// spacing and origin from `options.raw_spacing`, `options.raw_origin`. The file must hold
/// exactly the header bytes plus the samples: a longer file means wrong dimensions or type.
///
/// \throws Volume_read_error when `raw_dims` or `raw_type` is missing, when the file size does
/// not match, on NaN or infinite values.
inline Scalar_volume read_raw(const std::string& path, const Volume_read_options& options)
{
  using namespace internal::io;
  Input_file file(path);
  const auto& d = options.raw_dims;
  if(d[0] == 0 || d[1] == 0 || d[2] == 0 || !options.raw_type)
    file.fail("a RAW volume needs the options raw_dims X,Y,Z and raw_type "
              "uint8|int8|uint16|int16|uint32|int32|float32|float64 (and raw_endian little|big)");
  const Grid grid = check_grid(file, {d[0], d[1], d[2]}, *options.raw_type, options);
  const std::string what = std::to_string(d[0]) + " x " + std::to_string(d[1]) + " x " + std::to_string(d[2]) +
                           " " + sample_type_name(*options.raw_type);
  std::uint64_t expected = grid.bytes;
  if(__builtin_add_overflow(expected, options.raw_header_bytes, &expected))
    file.fail("raw_header_bytes is too large");
  if(file.size() > expected)
    file.fail("file has " + std::to_string(file.size()) + " bytes, more than the " + std::to_string(expected) +
              " bytes of " + what + " samples: check raw_dims and raw_type");
  if(file.size() < expected)
    file.fail("data is truncated: " + std::to_string(expected) + " bytes expected for " + what + " samples, " +
              std::to_string(file.size()) + " found");
  Scalar_volume v =
    Payload_reader(file, raw_payload(*options.raw_type, options.raw_endian, options.raw_header_bytes)).read(grid);
  set_geometry(file, v, options.raw_spacing, options.raw_origin);
  return v;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_RAW_H
