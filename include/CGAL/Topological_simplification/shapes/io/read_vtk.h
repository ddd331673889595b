// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Legacy VTK reader: DATASET STRUCTURED_POINTS with POINT_DATA SCALARS,
// BINARY (big-endian) or ASCII.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_VTK_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_VTK_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_io_support.h>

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
  using namespace internal::volume_io;
  Input_file file(path);
  const std::string header = file.read_prefix(max_header_bytes);
  Header_lines lines(file, header);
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
      file.fail(header.size() < file.size() ? "header is longer than " + std::to_string(max_header_bytes) + " bytes"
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
      const std::string t = lowercase(args[1]);
      if(t == "unsigned_char") type = Sample_type::uint8;
      else if(t == "char" || t == "signed_char") type = Sample_type::int8;
      else if(t == "unsigned_short") type = Sample_type::uint16;
      else if(t == "short") type = Sample_type::int16;
      else if(t == "unsigned_int") type = Sample_type::uint32;
      else if(t == "int") type = Sample_type::int32;
      else if(t == "vtktypeint64") type = Sample_type::int64;
      else if(t == "vtktypeuint64") type = Sample_type::uint64;
      else if(t == "float") type = Sample_type::float32;
      else if(t == "double") type = Sample_type::float64;
      else
        file.fail("unsupported SCALARS type " + shown(args[1]));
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
    while(!binary && p < header.size() && std::isspace(static_cast<unsigned char>(header[p])))
      ++p;
    if(lowercase(std::string_view(header).substr(p, 12)) == "lookup_table") {
      const std::size_t nl = header.find('\n', p);
      if(nl == std::string::npos)
        file.fail("header is truncated after the LOOKUP_TABLE line");
      offset = nl + 1;
    }
  }
  Scalar_volume v;
  if(binary) {
    v = read_samples(file, offset, grid, *type, Byte_order::big);
  } else {
    const std::uint64_t available = file.size() - offset;
    if(available < 2 * grid.points - 1)
      file.fail("data is truncated: " + std::to_string(grid.points) + " text values expected in " +
                std::to_string(available) + " bytes");
    const std::vector<unsigned char> bytes = file.read_exact(offset, available);
    v = make_volume(grid, *type);
    check_finite(file, v, decode_text_samples(file, std::string(bytes.begin(), bytes.end()), 0, v.values.size(), *type,
                                              v.values.data()));
  }
  set_geometry(file, v, spacing, origin);
  return v;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_VTK_H
