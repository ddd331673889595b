// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// NRRD reader (http://teem.sourceforge.net/nrrd/format.html): attached
// `.nrrd` and detached `.nhdr` headers, encodings raw, gzip and text.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_NRRD_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_NRRD_H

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

inline std::optional<Sample_type> nrrd_type(std::string_view value)
{
  // Every spelling of the format description, with runs of blanks folded.
  std::string t;
  for(const std::string_view w : words(value))
    t += (t.empty() ? "" : " ") + lowercase(w);
  static const Type_spelling table[] = {
    {"signed char", Sample_type::int8}, {"int8", Sample_type::int8}, {"int8_t", Sample_type::int8},
    {"uchar", Sample_type::uint8}, {"unsigned char", Sample_type::uint8}, {"uint8", Sample_type::uint8},
    {"uint8_t", Sample_type::uint8},
    {"short", Sample_type::int16}, {"short int", Sample_type::int16}, {"signed short", Sample_type::int16},
    {"signed short int", Sample_type::int16}, {"int16", Sample_type::int16}, {"int16_t", Sample_type::int16},
    {"ushort", Sample_type::uint16}, {"unsigned short", Sample_type::uint16},
    {"unsigned short int", Sample_type::uint16}, {"uint16", Sample_type::uint16}, {"uint16_t", Sample_type::uint16},
    {"int", Sample_type::int32}, {"signed int", Sample_type::int32}, {"int32", Sample_type::int32},
    {"int32_t", Sample_type::int32},
    {"uint", Sample_type::uint32}, {"unsigned int", Sample_type::uint32}, {"uint32", Sample_type::uint32},
    {"uint32_t", Sample_type::uint32},
    {"longlong", Sample_type::int64}, {"long long", Sample_type::int64}, {"long long int", Sample_type::int64},
    {"signed long long", Sample_type::int64}, {"signed long long int", Sample_type::int64},
    {"int64", Sample_type::int64}, {"int64_t", Sample_type::int64},
    {"ulonglong", Sample_type::uint64}, {"unsigned long long", Sample_type::uint64},
    {"unsigned long long int", Sample_type::uint64}, {"uint64", Sample_type::uint64},
    {"uint64_t", Sample_type::uint64},
    {"float", Sample_type::float32}, {"double", Sample_type::float64}};
  return spelled(t, table);
}

// "(1,0,0) (0,1,0) none" -> one entry per vector, empty for "none".
inline std::vector<std::vector<double>> nrrd_vectors(const Input_file& f, std::string_view s, const std::string& what)
{
  std::vector<std::vector<double>> r;
  std::size_t i = 0;
  while(true) {
    while(i < s.size() && (s[i] == ' ' || s[i] == '\t'))
      ++i;
    if(i == s.size())
      break;
    if(lowercase(s.substr(i, 4)) == "none") {
      r.emplace_back();
      i += 4;
      continue;
    }
    const std::size_t close = s.find(')', i);
    if(s[i] != '(' || close == std::string_view::npos)
      f.fail(what + ": " + shown(s.substr(i)) + " is not a vector like (1,0,0) or none");
    std::vector<double> v;
    std::string_view inside = s.substr(i + 1, close - i - 1);
    while(true) {
      const std::size_t comma = inside.find(',');
      v.push_back(parse_finite(f, trim(inside.substr(0, comma)), what));
      if(comma == std::string_view::npos)
        break;
      inside.remove_prefix(comma + 1);
    }
    if(v.size() > 3)
      f.fail(what + ": vectors of " + std::to_string(v.size()) + " components are not supported");
    r.push_back(std::move(v));
    i = close + 1;
  }
  return r;
}

// The fields of a NRRD header that the reader uses (views into the header's
// text), and the steps of read_text_header_volume() for them.
struct Nrrd_fields
{
  std::optional<std::uint64_t> dimension;
  std::optional<Sample_type> type;
  std::string encoding, endian, data_file;
  std::vector<std::string_view> sizes, spacings, mins;
  std::string_view directions, origin;
  std::int64_t byte_skip = 0;
  std::uint64_t line_skip = 0;
  bool blank_line = false; // ends the header; attached data follows it
};

inline void read_fields(Text_header& header, Nrrd_fields& h)
{
  const Input_file& file = header.file;
  std::string_view line;
  if(!header.lines.next(line) || line.substr(0, 7) != "NRRD000")
    file.fail("not a NRRD file: it does not start with NRRD000x");
  while(header.lines.next(line)) {
    if(line.empty()) {
      h.blank_line = true;
      break;
    }
    if(line[0] == '#' || line.find(":=") != std::string_view::npos)
      continue; // comment or key/value pair
    std::string key;
    std::string_view value;
    split_field(file, header.lines, line, ":", "field: value", key, value);
    if(key == "dimension")
      h.dimension = parse_u64(file, value, "dimension");
    else if(key == "type")
      h.type = known_type(file, nrrd_type(value), value, "type");
    else if(key == "encoding")
      h.encoding = lowercase(value);
    else if(key == "endian")
      h.endian = lowercase(value);
    else if(key == "sizes")
      h.sizes = words(value);
    else if(key == "spacings")
      h.spacings = words(value);
    else if(key == "kinds") {
      for(std::string_view k : words(value)) {
        const std::string kind = lowercase(k);
        if(kind != "domain" && kind != "space" && kind != "none" && kind != "???")
          file.fail("axis kind " + shown(k) + " is not supported (a scalar volume has domain axes only)");
      }
    } else if(key == "axis mins")
      h.mins = words(value);
    else if(key == "space directions")
      h.directions = value;
    else if(key == "space origin")
      h.origin = value;
    else if(key == "data file" || key == "datafile")
      h.data_file = std::string(value);
    else if(key == "byte skip")
      h.byte_skip = parse_i64(file, value, "byte skip");
    else if(key == "line skip")
      h.line_skip = parse_u64(file, value, "line skip");
    // Other fields (labels, units, centers, min, max, ...) do not change the samples.
  }
  if(!h.blank_line && header.text.size() < file.size())
    file.fail("header is longer than " + std::to_string(max_header_bytes) + " bytes or has no blank line ending it");
}

// The sample type, byte order and encoding; the data's place is added later.
inline Volume_payload encoding_of(const Text_header& header, const Nrrd_fields& h)
{
  const Input_file& file = header.file;
  require_3d(file, h.dimension, "dimension");
  require_field(file, h.type.has_value(), "type");
  require_field(file, !h.sizes.empty(), "sizes");
  require_field(file, !h.encoding.empty(), "encoding");
  const bool text = h.encoding == "text" || h.encoding == "txt" || h.encoding == "ascii";
  const bool gzip = h.encoding == "gzip" || h.encoding == "gz";
  if(!text && !gzip && h.encoding != "raw")
    file.fail("unsupported encoding " + shown(h.encoding) + " (raw, gzip or text expected)");
  Volume_payload p;
  p.type = *h.type;
  if(h.endian == "big")
    p.order = Byte_order::big;
  else if(h.endian.empty() ? (!text && sample_type_size(*h.type) > 1) : h.endian != "little")
    file.fail(h.endian.empty() ? "missing 'endian' field" : "unsupported endian " + shown(h.endian));
  p.encoding = text ? Payload_encoding::text : gzip ? Payload_encoding::zlib : Payload_encoding::raw;
  p.line_skip = h.line_skip;
  p.at_end = h.byte_skip == -1;
  p.skip = text || h.byte_skip < 0 ? 0 : std::uint64_t(h.byte_skip); // the byte skip applies to binary data
  return p;
}

inline std::vector<std::uint64_t> sizes_of(const Input_file& file, const Nrrd_fields& h)
{
  return parse_list(file, h.sizes, 3, "sizes", parse_u64);
}

// "spacings" or "axis mins": a number per axis, `nan` for `unknown`.
inline std::array<double, 3> nrrd_per_axis(const Input_file& file, const std::vector<std::string_view>& w,
                                           const std::string& what, double unknown)
{
  if(w.size() != 3)
    file.fail(what + ": 3 values expected, " + std::to_string(w.size()) + " found");
  std::array<double, 3> r;
  for(std::size_t a = 0; a < 3; ++a) {
    double x = 0;
    if(!to_number(w[a], x))
      file.fail(what + ": " + shown(w[a]) + " is not a number");
    r[a] = std::isnan(x) ? unknown : x;
  }
  return r;
}

// The world step of each index axis: the vectors themselves in a 3D space;
// otherwise a signed length along the axis (negative: flipped).
inline Axis_frame frame_of(const Input_file& file, const Nrrd_fields& h)
{
  Axis_frame frame;
  auto& axes = frame.axes;
  if(!h.directions.empty()) {
    const auto dirs = nrrd_vectors(file, h.directions, "space directions");
    if(dirs.size() != 3)
      file.fail("space directions: 3 vectors expected, " + std::to_string(dirs.size()) + " found");
    const bool three = dirs[0].size() == 3 && dirs[1].size() == 3 && dirs[2].size() == 3;
    for(std::size_t a = 0; a < 3; ++a) {
      if(three) {
        std::copy(dirs[a].begin(), dirs[a].end(), axes[a].begin());
        continue;
      }
      double n2 = 0;
      for(double c : dirs[a])
        n2 += c * c;
      double length = dirs[a].empty() ? 1.0 : std::sqrt(n2);
      // An axis vector pointing mostly backwards along its own axis is a flipped axis.
      if(a < dirs[a].size() && dirs[a][a] < 0 && dirs[a][a] * dirs[a][a] * 2 > n2)
        length = -length;
      axes[a][a] = length;
    }
  } else if(!h.spacings.empty()) {
    const std::array<double, 3> s = nrrd_per_axis(file, h.spacings, "spacings", 1.0);
    for(std::size_t a = 0; a < 3; ++a)
      axes[a][a] = s[a];
  }
  if(!h.origin.empty()) {
    const auto o = nrrd_vectors(file, h.origin, "space origin");
    if(o.size() != 1)
      file.fail("space origin: one vector expected");
    for(std::size_t a = 0; a < o[0].size(); ++a)
      frame.origin[a] = o[0][a];
  } else if(!h.mins.empty())
    frame.origin = nrrd_per_axis(file, h.mins, "axis mins", 0.0);
  return frame;
}

// Where the data is: the data file, or this file after the blank line.
inline void locate_data(const Text_header& header, const Nrrd_fields& h, Volume_payload& p)
{
  if(!h.data_file.empty()) {
    const std::vector<std::string_view> w = words(h.data_file);
    if(lowercase(w[0]) == "list" || (w.size() >= 4 && h.data_file.find('%') != std::string::npos))
      header.file.fail("data file " + shown(h.data_file) + ": lists and patterns of data files are not supported");
    p.data_file = h.data_file;
  } else {
    if(!h.blank_line)
      header.file.fail("no data: the header has no 'data file' field and no blank line followed by data");
    p.offset = header.lines.offset();
  }
}

// A byte skip of -1 (the data ends the file) is only for raw data.
inline void check_skip(const Input_file& file, const Nrrd_fields& h)
{
  if(h.byte_skip < -1 || (h.byte_skip == -1 && h.encoding != "raw"))
    file.fail("byte skip " + std::to_string(h.byte_skip) + " is not supported with encoding " + h.encoding);
}

} // namespace io
} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Reads a 3D scalar NRRD volume: `.nrrd` with attached data or `.nhdr` with `data file:`
/// (relative to the header's folder; `byte skip`, `line skip` honoured). Encodings `raw`,
/// `gzip`/`gz` and `text`/`ascii`; every NRRD spelling of the types int8 ... uint64, float,
/// double; `endian` little or big.
///
/// Geometry: `space directions` give the spacing as the length of each axis vector and the
/// `direction` as its unit vector (a rotated, permuted or sheared frame is kept exactly when
/// the space is 3D; in a space of another dimension only the lengths are used), and
/// `space origin` the origin; otherwise `spacings` (`nan` means 1) and `axis mins`. A flipped
/// axis (a negative `spacings` entry, or an axis vector pointing mostly backwards along its own
/// axis, as in LPS frames) has its points reordered so that each keeps its position and the
/// spacing is positive.
///
/// \throws Volume_read_error on any unsupported or inconsistent header, missing or truncated
/// data, NaN or infinite values.
inline Scalar_volume read_nrrd(const std::string& path, const Volume_read_options& options = {})
{
  return internal::io::read_text_header_volume<internal::io::Nrrd_fields>(path, options);
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_NRRD_H
