// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// MetaImage reader (ITK MetaIO): `.mha` with LOCAL data, `.mhd` with a data
// file (`.raw`, `.zraw`), CompressedData with zlib.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_METAIMAGE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_METAIMAGE_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/header_fields.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text_header_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_grid.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_payload.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {
namespace io {

inline bool metaimage_bool(const Input_file& f, std::string_view value, const std::string& key)
{
  const std::string v = lowercase(value);
  if(v == "true" || v == "1" || v == "yes")
    return true;
  if(v == "false" || v == "0" || v == "no")
    return false;
  f.fail(key + ": " + shown(value) + " is not True or False");
}

inline std::optional<Sample_type> metaimage_type(std::string_view value)
{
  static const Type_spelling table[] = {
    {"met_char", Sample_type::int8},       {"met_uchar", Sample_type::uint8},
    {"met_short", Sample_type::int16},     {"met_ushort", Sample_type::uint16},
    {"met_int", Sample_type::int32},       {"met_uint", Sample_type::uint32},
    {"met_long_long", Sample_type::int64}, {"met_ulong_long", Sample_type::uint64},
    {"met_float", Sample_type::float32},   {"met_double", Sample_type::float64}};
  return spelled(lowercase(value), table);
}

// The fields of a MetaImage header that the reader uses (views into the
// header's text), and the steps of read_text_header_volume() for them.
struct Metaimage_fields
{
  std::optional<std::uint64_t> ndims;
  std::optional<Sample_type> type;
  std::vector<std::string_view> dims, spacing, size, origin, matrix;
  std::string data_file;
  bool binary = true, compressed = false, msb = false, have_data_file = false;
  std::optional<std::uint64_t> compressed_size;
  std::int64_t header_size = 0;
};

inline void read_fields(Text_header& header, Metaimage_fields& h)
{
  const Input_file& file = header.file;
  std::string_view line;
  while(header.lines.next(line)) {
    if(trim(line).empty())
      continue;
    std::string key;
    std::string_view value;
    split_field(file, header.lines, line, "=", "Key = Value", key, value,
                header.lines.line_number() == 1 ? " (not a MetaImage file?)" : "");
    if(key == "objecttype") {
      if(lowercase(value) != "image")
        file.fail("ObjectType " + shown(value) + " is not supported (Image expected)");
    } else if(key == "ndims")
      h.ndims = parse_u64(file, value, "NDims");
    else if(key == "dimsize")
      h.dims = words(value);
    else if(key == "elementtype")
      h.type = known_type(file, metaimage_type(value), value, "ElementType");
    else if(key == "elementspacing")
      h.spacing = words(value);
    else if(key == "elementsize")
      h.size = words(value);
    else if(key == "offset" || key == "origin" || key == "position")
      h.origin = words(value);
    else if(key == "transformmatrix" || key == "rotation" || key == "orientation")
      h.matrix = words(value);
    else if(key == "binarydata")
      h.binary = metaimage_bool(file, value, "BinaryData");
    else if(key == "binarydatabyteordermsb" || key == "elementbyteordermsb")
      h.msb = metaimage_bool(file, value, "ByteOrderMSB");
    else if(key == "compresseddata")
      h.compressed = metaimage_bool(file, value, "CompressedData");
    else if(key == "compresseddatasize")
      h.compressed_size = parse_u64(file, value, "CompressedDataSize");
    else if(key == "headersize")
      h.header_size = parse_i64(file, value, "HeaderSize");
    else if(key == "elementnumberofchannels") {
      if(parse_u64(file, value, "ElementNumberOfChannels") != 1)
        file.fail("ElementNumberOfChannels " + std::string(value) + " is not supported (1 expected)");
    } else if(key == "elementdatafile") {
      h.data_file = std::string(value);
      h.have_data_file = true;
      break; // the last field; LOCAL data follows
    }
  }
}

// The required fields checked; the sample type, byte order and encoding.
inline Volume_payload encoding_of(const Text_header& header, const Metaimage_fields& h)
{
  const Input_file& file = header.file;
  if(!h.have_data_file)
    file.fail(header.text.size() < file.size() ? "header is longer than " + std::to_string(max_header_bytes) + " bytes"
                                               : std::string("missing 'ElementDataFile' field"));
  require_3d(file, h.ndims, "NDims");
  require_field(file, !h.dims.empty(), "DimSize");
  require_field(file, h.type.has_value(), "ElementType");
  Volume_payload p;
  p.type = *h.type;
  p.order = h.msb ? Byte_order::big : Byte_order::little;
  p.encoding = h.compressed ? Payload_encoding::zlib : !h.binary ? Payload_encoding::text : Payload_encoding::raw;
  p.compressed_bytes = h.compressed_size;
  // HeaderSize applies to raw data only (-1: the samples end the file).
  const bool raw = p.encoding == Payload_encoding::raw;
  p.at_end = raw && h.header_size == -1;
  p.skip = raw && h.header_size > 0 ? std::uint64_t(h.header_size) : 0;
  return p;
}

inline std::vector<std::uint64_t> sizes_of(const Input_file& file, const Metaimage_fields& h)
{
  return parse_list(file, h.dims, 3, "DimSize", parse_u64);
}

// TransformMatrix: the direction of index axis a is its numbers 3a..3a+2
// (as ITK reads it; the step of axis a is spacing[a] times it).
inline Axis_frame frame_of(const Input_file& file, const Metaimage_fields& h)
{
  Axis_frame frame;
  std::array<double, 3> spacing{{1, 1, 1}};
  const auto& sw = !h.spacing.empty() ? h.spacing : h.size;
  if(!sw.empty()) {
    const std::vector<double> s = parse_list(file, sw, 3, "ElementSpacing", parse_finite);
    std::copy(s.begin(), s.end(), spacing.begin());
  }
  if(!h.origin.empty()) {
    const std::vector<double> o = parse_list(file, h.origin, 3, "Offset", parse_finite);
    std::copy(o.begin(), o.end(), frame.origin.begin());
  }
  auto& axes = frame.axes;
  axes = {};
  for(std::size_t a = 0; a < 3; ++a)
    axes[a][a] = spacing[a];
  if(!h.matrix.empty()) {
    const std::vector<double> m = parse_list(file, h.matrix, 9, "TransformMatrix", parse_finite);
    for(std::size_t a = 0; a < 3; ++a) {
      if(m[3 * a] == 0 && m[3 * a + 1] == 0 && m[3 * a + 2] == 0)
        file.fail("TransformMatrix: the direction of axis " + std::to_string(a) + " is the zero vector");
      for(std::size_t c = 0; c < 3; ++c)
        axes[a][c] = spacing[a] * m[3 * a + c];
    }
  }
  return frame;
}

// LOCAL data follows the header; otherwise one data file.
inline void locate_data(const Text_header& header, const Metaimage_fields& h, Volume_payload& p)
{
  const std::string df = lowercase(h.data_file);
  if(df == "local")
    p.offset = header.lines.offset();
  else if(h.data_file.empty() || df == "list" || h.data_file.find('%') != std::string::npos)
    header.file.fail("ElementDataFile " + shown(h.data_file) + " is not supported (LOCAL or one file name expected)");
  else
    p.data_file = h.data_file;
}

inline void check_skip(const Input_file& file, const Metaimage_fields& h)
{
  if(h.binary && !h.compressed && h.header_size < -1)
    file.fail("HeaderSize " + std::to_string(h.header_size) + " is negative");
}

} // namespace io
} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Reads a 3D scalar MetaImage volume. `ElementDataFile = LOCAL` (data follows the header,
/// `.mha`) or a file name relative to the header's folder (`.mhd`); `CompressedData = True`
/// (zlib or gzip; `CompressedDataSize` is only checked
/// against the file size, since writers are known to store wrong ones), `BinaryData = False` (text samples);
/// ElementType MET_CHAR, MET_UCHAR, MET_SHORT, MET_USHORT, MET_INT, MET_UINT, MET_LONG_LONG,
/// MET_ULONG_LONG, MET_FLOAT, MET_DOUBLE; byte order from `BinaryDataByteOrderMSB` or
/// `ElementByteOrderMSB`; spacing from `ElementSpacing` (else `ElementSize`); origin from
/// `Offset`, `Origin` or `Position`; `HeaderSize` (-1: data at the end of the file).
/// `ElementNumberOfChannels` must be 1. `TransformMatrix` (or `Rotation`, `Orientation`) gives
/// the `direction`: its numbers `3a` to `3a+2` are the direction of index axis `a`, as ITK
/// reads them.
///
/// \throws Volume_read_error on any unsupported or inconsistent header, missing or truncated
/// data, NaN or infinite values.
inline Scalar_volume read_metaimage(const std::string& path, const Volume_read_options& options = {})
{
  return internal::io::read_text_header_volume<internal::io::Metaimage_fields>(path, options);
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_METAIMAGE_H
