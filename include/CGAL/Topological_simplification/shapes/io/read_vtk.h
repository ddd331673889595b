// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Legacy VTK reader: DATASET STRUCTURED_POINTS with POINT_DATA SCALARS,
// BINARY (big-endian) or ASCII.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_VTK_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_VTK_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/header_fields.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_grid.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_payload.h>

#include <array>
#include <cctype>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Reads a legacy VTK file (`.vtk`) of `DATASET STRUCTURED_POINTS`: `DIMENSIONS`,
/// `SPACING` (or `ASPECT_RATIO`), `ORIGIN`, then `POINT_DATA n` and the first array,
/// `SCALARS name type [1]` with an optional `LOOKUP_TABLE` line. `BINARY` data is big-endian;
/// `ASCII` data is whitespace-separated numbers. Types unsigned_char, char, signed_char,
/// unsigned_short, short, unsigned_int, int, vtktypeint64, vtktypeuint64, float, double.
///
/// \throws Volume_read_error on another dataset or attribute, more than one component, a
/// POINT_DATA count that is not the number of points, missing fields, truncated data, NaN or
/// infinite values.
inline Scalar_volume read_vtk(const std::string& path, const Volume_read_options& options = {})
{
  using namespace internal::io;
  static const Type_spelling types[] = {
    {"unsigned_char", Sample_type::uint8},  {"char", Sample_type::int8},
    {"signed_char", Sample_type::int8},     {"unsigned_short", Sample_type::uint16},
    {"short", Sample_type::int16},          {"unsigned_int", Sample_type::uint32},
    {"int", Sample_type::int32},            {"vtktypeint64", Sample_type::int64},
    {"vtktypeuint64", Sample_type::uint64}, {"float", Sample_type::float32},
    {"double", Sample_type::float64}};
  Text_header header(path);
  Input_file& file = header.file;
  Header_lines& lines = header.lines;
  std::string_view line;
  if(!lines.next(line) || lowercase(line).find("# vtk datafile") != 0)
    file.fail("not a legacy VTK file: it does not start with '# vtk DataFile'");
  if(!lines.next(line))
    file.fail("header is truncated: no title line");
  bool binary = false;
  {
    do
      if(!lines.next(line))
        file.fail("header is truncated: no ASCII/BINARY line");
    while(trim(line).empty());
    const std::string f = lowercase(trim(line));
    if(f == "binary")
      binary = true;
    else if(f != "ascii")
      file.fail("line " + std::to_string(lines.line_number()) + " is " + shown(line) + ", not ASCII or BINARY");
  }
  std::optional<std::vector<std::uint64_t>> dims;
  std::array<double, 3> spacing{{1, 1, 1}}, origin{{0, 0, 0}};
  std::optional<std::uint64_t> point_data;
  std::optional<Sample_type> type;
  bool dataset = false;
  while(!type) {
    bool terminated = false;
    if(!lines.next(line, &terminated))
      file.fail(header.text.size() < file.size()
                  ? "header is longer than " + std::to_string(max_header_bytes) + " bytes"
                  : std::string("header is truncated: no POINT_DATA SCALARS"));
    const std::vector<std::string_view> w = words(line);
    if(w.empty())
      continue;
    const std::string key = lowercase(w[0]);
    const std::vector<std::string_view> args(w.begin() + 1, w.end());
    if(key == "dataset") {
      if(args.size() != 1 || lowercase(args[0]) != "structured_points")
        file.fail("dataset " + shown(line.substr(7)) + " is not supported (STRUCTURED_POINTS expected)");
      dataset = true;
    } else if(!dataset)
      file.fail("line " + std::to_string(lines.line_number()) + ": DATASET STRUCTURED_POINTS expected, " +
                shown(line) + " found");
    else if(key == "dimensions")
      dims = parse_list(file, args, 3, "DIMENSIONS", parse_u64);
    else if(key == "spacing" || key == "aspect_ratio") {
      const std::vector<double> s = parse_list(file, args, 3, "SPACING", parse_finite);
      std::copy(s.begin(), s.end(), spacing.begin());
    } else if(key == "origin") {
      const std::vector<double> o = parse_list(file, args, 3, "ORIGIN", parse_finite);
      std::copy(o.begin(), o.end(), origin.begin());
    } else if(key == "point_data") {
      point_data = parse_list(file, args, 1, "POINT_DATA", parse_u64)[0];
    } else if(key == "scalars" && point_data) {
      if(args.size() < 2 || args.size() > 3)
        file.fail("SCALARS line " + shown(line) + ": 'SCALARS name type [components]' expected");
      if(args.size() == 3 && parse_u64(file, args[2], "SCALARS components") != 1)
        file.fail("SCALARS with " + std::string(args[2]) + " components are not supported (1 expected)");
      type = known_type(file, spelled(lowercase(args[1]), types), args[1], "SCALARS type");
      if(!terminated)
        file.fail("header is truncated after the SCALARS line");
    } else
      file.fail("line " + std::to_string(lines.line_number()) + ", " + shown(line) +
                ", is not supported (only DIMENSIONS, SPACING, ORIGIN, POINT_DATA and SCALARS)");
  }
  if(!dims)
    file.fail("missing DIMENSIONS");
  const Grid grid = check_grid(file, *dims, *type, options);
  if(*point_data != grid.points)
    file.fail("POINT_DATA " + std::to_string(*point_data) + " is not the number of points " +
              std::to_string(grid.points));
  // An optional LOOKUP_TABLE line, then the data (binary data may contain any byte).
  std::size_t offset = lines.offset();
  {
    std::size_t p = offset;
    const std::string& text = header.text;
    while(!binary && p < text.size() && std::isspace(static_cast<unsigned char>(text[p])))
      ++p;
    if(lowercase(std::string_view(text).substr(p, 12)) == "lookup_table") {
      const std::size_t nl = text.find('\n', p);
      if(nl == std::string::npos)
        file.fail("header is truncated after the LOOKUP_TABLE line");
      offset = nl + 1;
    }
  }
  Volume_payload payload = raw_payload(*type, Byte_order::big, offset);
  if(!binary)
    payload.encoding = Payload_encoding::text;
  Scalar_volume v = Payload_reader(file, payload).read(grid);
  set_geometry(file, v, spacing, origin);
  return v;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_VTK_H
