// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// MetaImage reader (ITK MetaIO): `.mha` with LOCAL data, `.mhd` with a data
// file (`.raw`, `.zraw`), CompressedData with zlib.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_METAIMAGE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_METAIMAGE_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_io_support.h>

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {
namespace volume_io {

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
  const std::string v = lowercase(value);
  if(v == "met_char") return Sample_type::int8;
  if(v == "met_uchar") return Sample_type::uint8;
  if(v == "met_short") return Sample_type::int16;
  if(v == "met_ushort") return Sample_type::uint16;
  if(v == "met_int") return Sample_type::int32;
  if(v == "met_uint") return Sample_type::uint32;
  if(v == "met_long_long") return Sample_type::int64;
  if(v == "met_ulong_long") return Sample_type::uint64;
  if(v == "met_float") return Sample_type::float32;
  if(v == "met_double") return Sample_type::float64;
  return std::nullopt;
}

} // namespace volume_io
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
  using namespace internal::volume_io;
  Input_file file(path);
  const std::string header = file.read_prefix(max_header_bytes);
  Header_lines lines(file, header);

  std::optional<std::uint64_t> ndims;
  std::optional<Sample_type> type;
  std::vector<std::string_view> dims_w, spacing_w, size_w, origin_w, matrix_w;
  std::string data_file;
  bool binary = true, compressed = false, msb = false, have_data_file = false;
  std::optional<std::uint64_t> compressed_size;
  std::int64_t header_size = 0;
  std::string_view line;
  while(lines.next(line)) {
    if(trim(line).empty())
      continue;
    std::string key;
    std::string_view value;
    if(!split_key_value(line, "=", key, value))
      file.fail("header line " + std::to_string(lines.line_number()) + ", " + shown(line) +
                ", is not a 'Key = Value' line" + (lines.line_number() == 1 ? " (not a MetaImage file?)" : ""));
    if(key == "objecttype") {
      if(lowercase(value) != "image")
        file.fail("ObjectType " + shown(value) + " is not supported (Image expected)");
    } else if(key == "ndims")
      ndims = parse_u64(file, value, "NDims");
    else if(key == "dimsize")
      dims_w = words(value);
    else if(key == "elementtype") {
      type = metaimage_type(value);
      if(!type)
        file.fail("unsupported ElementType " + shown(value));
    } else if(key == "elementspacing")
      spacing_w = words(value);
    else if(key == "elementsize")
      size_w = words(value);
    else if(key == "offset" || key == "origin" || key == "position")
      origin_w = words(value);
    else if(key == "transformmatrix" || key == "rotation" || key == "orientation")
      matrix_w = words(value);
    else if(key == "binarydata")
      binary = metaimage_bool(file, value, "BinaryData");
    else if(key == "binarydatabyteordermsb" || key == "elementbyteordermsb")
      msb = metaimage_bool(file, value, "ByteOrderMSB");
    else if(key == "compresseddata")
      compressed = metaimage_bool(file, value, "CompressedData");
    else if(key == "compresseddatasize")
      compressed_size = parse_u64(file, value, "CompressedDataSize");
    else if(key == "headersize")
      header_size = parse_i64(file, value, "HeaderSize");
    else if(key == "elementnumberofchannels") {
      if(parse_u64(file, value, "ElementNumberOfChannels") != 1)
        file.fail("ElementNumberOfChannels " + std::string(value) + " is not supported (1 expected)");
    } else if(key == "elementdatafile") {
      data_file = std::string(value);
      have_data_file = true;
      break; // the last field; LOCAL data follows
    }
  }
  if(!have_data_file)
    file.fail(header.size() < file.size() ? "header is longer than " + std::to_string(max_header_bytes) + " bytes"
                                          : std::string("missing 'ElementDataFile' field"));
  if(!ndims)
    file.fail("missing 'NDims' field");
  if(*ndims != 3)
    file.fail("NDims " + std::to_string(*ndims) + " is not supported (3 expected)");
  if(dims_w.empty())
    file.fail("missing 'DimSize' field");
  if(!type)
    file.fail("missing 'ElementType' field");
  const Grid grid = check_grid(file, parse_list(file, dims_w, 3, "DimSize", parse_u64), *type, options);
  std::array<double, 3> spacing{{1, 1, 1}}, origin{{0, 0, 0}};
  const auto& sw = !spacing_w.empty() ? spacing_w : size_w;
  if(!sw.empty()) {
    const std::vector<double> s = parse_list(file, sw, 3, "ElementSpacing", parse_finite);
    std::copy(s.begin(), s.end(), spacing.begin());
  }
  if(!origin_w.empty()) {
    const std::vector<double> o = parse_list(file, origin_w, 3, "Offset", parse_finite);
    std::copy(o.begin(), o.end(), origin.begin());
  }
  // TransformMatrix: the direction of index axis a is its numbers 3a..3a+2
  // (as ITK reads it; the step of axis a is spacing[a] times it).
  std::array<std::array<double, 3>, 3> axes{};
  for(std::size_t a = 0; a < 3; ++a)
    axes[a][a] = spacing[a];
  if(!matrix_w.empty()) {
    const std::vector<double> m = parse_list(file, matrix_w, 9, "TransformMatrix", parse_finite);
    for(std::size_t a = 0; a < 3; ++a) {
      if(m[3 * a] == 0 && m[3 * a + 1] == 0 && m[3 * a + 2] == 0)
        file.fail("TransformMatrix: the direction of axis " + std::to_string(a) + " is the zero vector");
      for(std::size_t c = 0; c < 3; ++c)
        axes[a][c] = spacing[a] * m[3 * a + c];
    }
  }

  std::optional<Input_file> detached;
  std::uint64_t offset = 0;
  const std::string df = lowercase(data_file);
  if(df == "local")
    offset = lines.offset();
  else if(data_file.empty() || df == "list" || data_file.find('%') != std::string::npos)
    file.fail("ElementDataFile " + shown(data_file) + " is not supported (LOCAL or one file name expected)");
  else
    detached.emplace(resolve_data_file(path, data_file), path);
  Input_file& data = detached ? *detached : file;
  const Byte_order order = msb ? Byte_order::big : Byte_order::little;

  Scalar_volume v;
  if(compressed) {
    const std::uint64_t available = data.size() > offset ? data.size() - offset : 0;
    // CompressedDataSize is only checked against the file: some writers store a wrong one,
    // and the stream's own end is reliable.
    if(compressed_size && *compressed_size > available)
      data.fail("compressed data is truncated: " + std::to_string(*compressed_size) + " bytes expected, " +
                std::to_string(available) + " found");
    const std::vector<unsigned char> z = data.read_exact(offset, available, "compressed data");
    v = inflate_samples(data, z, 0, grid, *type, order);
  } else if(!binary) {
    const std::uint64_t available = data.size() > offset ? data.size() - offset : 0;
    if(available < 2 * grid.points - 1)
      data.fail("data is truncated: " + std::to_string(grid.points) + " text values expected in " +
                std::to_string(available) + " bytes");
    const std::vector<unsigned char> bytes = data.read_exact(offset, available);
    v = make_volume(grid, *type);
    check_finite(data, v, decode_text_samples(data, std::string(bytes.begin(), bytes.end()), 0, v.values.size(), *type,
                                              v.values.data()));
  } else {
    if(header_size == -1)
      offset = data.size() >= grid.bytes ? data.size() - grid.bytes : 0;
    else if(header_size < 0)
      file.fail("HeaderSize " + std::to_string(header_size) + " is negative");
    else
      offset += std::uint64_t(header_size);
    v = read_samples(data, offset, grid, *type, order);
  }
  set_geometry(file, v, axes, origin);
  return v;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_METAIMAGE_H
