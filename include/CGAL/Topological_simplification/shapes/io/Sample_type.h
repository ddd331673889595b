// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The types of samples that volumes hold: in files, and in the buffers a
// Volume_view looks at.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_SAMPLE_TYPE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_SAMPLE_TYPE_H

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Sample types the readers decode.
enum class Sample_type
{
  int8, uint8, int16, uint16, int32, uint32, int64, uint64, float16, float32, float64
};

/// \ingroup PkgTopologicalSimplificationShapes
/// The name of a sample type as it appears in `Scalar_volume::source_type` ("uint8", ...,
/// "float16", "float32", "float64").
inline const char* sample_type_name(Sample_type t)
{
  switch(t) {
  case Sample_type::int8: return "int8";
  case Sample_type::uint8: return "uint8";
  case Sample_type::int16: return "int16";
  case Sample_type::uint16: return "uint16";
  case Sample_type::int32: return "int32";
  case Sample_type::uint32: return "uint32";
  case Sample_type::int64: return "int64";
  case Sample_type::uint64: return "uint64";
  case Sample_type::float16: return "float16";
  case Sample_type::float32: return "float32";
  case Sample_type::float64: return "float64";
  }
  return "?";
}

/// \ingroup PkgTopologicalSimplificationShapes
/// Bytes per sample.
inline std::size_t sample_type_size(Sample_type t)
{
  switch(t) {
  case Sample_type::int8: case Sample_type::uint8: return 1;
  case Sample_type::int16: case Sample_type::uint16: case Sample_type::float16: return 2;
  case Sample_type::int32: case Sample_type::uint32: case Sample_type::float32: return 4;
  case Sample_type::int64: case Sample_type::uint64: case Sample_type::float64: return 8;
  }
  return 1;
}

/// \ingroup PkgTopologicalSimplificationShapes
/// The sample type named `name` in the spelling of the RAW options (`--raw-type`):
/// `uint8`, `int8`, `uint16`, `int16`, `uint32`, `int32`, `float32`, `float64`; also `float16`,
/// `int64`, `uint64`. `std::nullopt` for anything else.
inline std::optional<Sample_type> sample_type_from_name(const std::string& name)
{
  for(Sample_type t : {Sample_type::int8, Sample_type::uint8, Sample_type::int16, Sample_type::uint16,
                       Sample_type::int32, Sample_type::uint32, Sample_type::int64, Sample_type::uint64,
                       Sample_type::float16, Sample_type::float32, Sample_type::float64})
    if(name == sample_type_name(t))
      return t;
  return std::nullopt;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_SAMPLE_TYPE_H
