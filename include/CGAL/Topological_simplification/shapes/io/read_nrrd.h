// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// NRRD reader (http://teem.sourceforge.net/nrrd/format.html): attached
// `.nrrd` and detached `.nhdr` headers, encodings raw, gzip and text.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_NRRD_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_NRRD_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_io_support.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {
namespace volume_io {

inline std::optional<Sample_type> nrrd_type(std::string_view spelled)
{
  // Every spelling of the format description, with runs of blanks folded.
  std::string t;
  for(const std::string_view w : words(spelled))
    t += (t.empty() ? "" : " ") + lowercase(w);
  struct Spelling { const char* name; Sample_type type; };
  static const Spelling table[] = {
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
  for(const Spelling& s : table)
    if(t == s.name)
      return s.type;
  return std::nullopt;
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

} // namespace volume_io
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
  using namespace internal::volume_io;
  Input_file file(path);
  const std::string header = file.read_prefix(max_header_bytes);
  Header_lines lines(file, header);
  std::string_view line;
  if(!lines.next(line) || line.substr(0, 7) != "NRRD000")
    file.fail("not a NRRD file: it does not start with NRRD000x");

  std::optional<std::uint64_t> dimension;
  std::optional<Sample_type> type;
  std::string encoding, endian, data_file;
  std::vector<std::string_view> sizes_w, spacings_w, mins_w;
  std::string_view directions_s, origin_s;
  std::int64_t byte_skip = 0;
  std::uint64_t line_skip = 0;
  bool blank_line = false;
  while(lines.next(line)) {
    if(line.empty()) {
      blank_line = true;
      break;
    }
    if(line[0] == '#' || line.find(":=") != std::string_view::npos)
      continue; // comment or key/value pair
    std::string key;
    std::string_view value;
    if(!split_key_value(line, ":", key, value))
      file.fail("header line " + std::to_string(lines.line_number()) + ", " + shown(line) +
                ", is not a 'field: value' line");
    if(key == "dimension")
      dimension = parse_u64(file, value, "dimension");
    else if(key == "type") {
      type = nrrd_type(value);
      if(!type)
        file.fail("unsupported type " + shown(value));
    } else if(key == "encoding")
      encoding = lowercase(value);
    else if(key == "endian")
      endian = lowercase(value);
    else if(key == "sizes")
      sizes_w = words(value);
    else if(key == "spacings")
      spacings_w = words(value);
    else if(key == "kinds") {
      for(std::string_view k : words(value)) {
        const std::string kind = lowercase(k);
        if(kind != "domain" && kind != "space" && kind != "none" && kind != "???")
          file.fail("axis kind " + shown(k) + " is not supported (a scalar volume has domain axes only)");
      }
    } else if(key == "axis mins")
      mins_w = words(value);
    else if(key == "space directions")
      directions_s = value;
    else if(key == "space origin")
      origin_s = value;
    else if(key == "data file" || key == "datafile")
      data_file = std::string(value);
    else if(key == "byte skip")
      byte_skip = parse_i64(file, value, "byte skip");
    else if(key == "line skip")
      line_skip = parse_u64(file, value, "line skip");
    // Other fields (kinds, labels, units, centers, min, max, ...) do not change the samples.
  }
  if(!blank_line && header.size() < file.size())
    file.fail("header is longer than " + std::to_string(max_header_bytes) + " bytes or has no blank line ending it");

  if(!dimension)
    file.fail("missing 'dimension' field");
  if(*dimension != 3)
    file.fail("dimension " + std::to_string(*dimension) + " is not supported (3 expected)");
  if(!type)
    file.fail("missing 'type' field");
  if(sizes_w.empty())
    file.fail("missing 'sizes' field");
  if(encoding.empty())
    file.fail("missing 'encoding' field");
  const bool text = encoding == "text" || encoding == "txt" || encoding == "ascii";
  const bool gzip = encoding == "gzip" || encoding == "gz";
  if(!text && !gzip && encoding != "raw")
    file.fail("unsupported encoding " + shown(encoding) + " (raw, gzip or text expected)");
  Byte_order order = Byte_order::little;
  if(endian == "big")
    order = Byte_order::big;
  else if(endian.empty() ? (!text && sample_type_size(*type) > 1) : endian != "little")
    file.fail(endian.empty() ? "missing 'endian' field" : "unsupported endian " + shown(endian));
  const std::vector<std::uint64_t> sizes = parse_list(file, sizes_w, 3, "sizes", parse_u64);
  const Grid grid = check_grid(file, sizes, *type, options);

  // The world step of each index axis: the vectors themselves in a 3D
  // space; otherwise a signed length along the axis (negative: flipped).
  std::array<std::array<double, 3>, 3> axes{{{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}}};
  std::array<double, 3> origin{{0, 0, 0}};
  if(!directions_s.empty()) {
    const auto dirs = nrrd_vectors(file, directions_s, "space directions");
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
  } else if(!spacings_w.empty()) {
    if(spacings_w.size() != 3)
      file.fail("spacings: 3 values expected, " + std::to_string(spacings_w.size()) + " found");
    for(std::size_t a = 0; a < 3; ++a) {
      double s = 0;
      if(!to_double(spacings_w[a], s))
        file.fail("spacings: " + shown(spacings_w[a]) + " is not a number");
      axes[a][a] = std::isnan(s) ? 1.0 : s;
    }
  }
  if(!origin_s.empty()) {
    const auto o = nrrd_vectors(file, origin_s, "space origin");
    if(o.size() != 1)
      file.fail("space origin: one vector expected");
    for(std::size_t a = 0; a < o[0].size(); ++a)
      origin[a] = o[0][a];
  } else if(!mins_w.empty()) {
    if(mins_w.size() != 3)
      file.fail("axis mins: 3 values expected, " + std::to_string(mins_w.size()) + " found");
    for(int a = 0; a < 3; ++a) {
      double m = 0;
      if(!to_double(mins_w[a], m))
        file.fail("axis mins: " + shown(mins_w[a]) + " is not a number");
      origin[a] = std::isnan(m) ? 0.0 : m;
    }
  }

  // Where the data is: this file after the blank line, or the data file.
  std::optional<Input_file> detached;
  std::uint64_t offset = 0;
  if(!data_file.empty()) {
    const std::vector<std::string_view> w = words(data_file);
    if(lowercase(w[0]) == "list" || (w.size() >= 4 && data_file.find('%') != std::string::npos))
      file.fail("data file " + shown(data_file) + ": lists and patterns of data files are not supported");
    detached.emplace(resolve_data_file(path, data_file), path);
  } else {
    if(!blank_line)
      file.fail("no data: the header has no 'data file' field and no blank line followed by data");
    offset = lines.offset();
  }
  Input_file& data = detached ? *detached : file;
  {
    std::string chunk;
    std::size_t at = 0;
    for(std::uint64_t l = 0; l < line_skip; ++l) {
      std::size_t nl = chunk.find('\n', at);
      while(nl == std::string::npos) { // read on, a chunk at a time
        offset += chunk.size() - at;
        chunk = data.read_prefix(max_header_bytes, offset);
        at = 0;
        if(chunk.empty())
          data.fail("line skip " + std::to_string(line_skip) + " goes past the end of the data");
        nl = chunk.find('\n');
      }
      offset += nl + 1 - at;
      at = nl + 1;
    }
  }
  if(byte_skip < -1 || (byte_skip == -1 && encoding != "raw"))
    file.fail("byte skip " + std::to_string(byte_skip) + " is not supported with encoding " + encoding);

  Scalar_volume v;
  if(text) {
    const std::uint64_t available = data.size() > offset ? data.size() - offset : 0;
    if(available < 2 * grid.points - 1)
      data.fail("data is truncated: " + std::to_string(grid.points) + " text values expected in " +
                std::to_string(available) + " bytes");
    const std::vector<unsigned char> bytes = data.read_exact(offset, available);
    const std::string s(bytes.begin(), bytes.end());
    v = make_volume(grid, *type);
    check_finite(data, v, decode_text_samples(data, s, 0, v.values.size(), *type, v.values.data()));
  } else if(gzip) {
    const std::uint64_t skip = std::uint64_t(byte_skip);
    const std::vector<unsigned char> z = data.read_exact(offset, data.size() > offset ? data.size() - offset : 0);
    v = inflate_samples(data, z, skip, grid, *type, order);
  } else {
    if(byte_skip == -1)
      offset = data.size() >= grid.bytes ? data.size() - grid.bytes : 0;
    else
      offset += std::uint64_t(byte_skip);
    v = read_samples(data, offset, grid, *type, order);
  }
  set_geometry(file, v, axes, origin);
  return v;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_NRRD_H
