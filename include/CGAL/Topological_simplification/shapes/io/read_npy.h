// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// NumPy `.npy` reader (format versions 1.0, 2.0 and 3.0).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_NPY_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_NPY_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/bytes.h>
#include <CGAL/Topological_simplification/shapes/io/internal/header_fields.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_grid.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_payload.h>

#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {
namespace io {

// The header of a .npy file: a Python dict literal with 'descr' (a string),
// 'fortran_order' (True/False) and 'shape' (a tuple of integers).
struct Npy_header
{
  std::string descr;
  std::optional<bool> fortran_order;
  std::optional<std::vector<std::uint64_t>> shape;
};

inline Npy_header parse_npy_header(const Input_file& f, std::string_view h)
{
  Npy_header r;
  std::size_t i = 0;
  auto skip = [&] {
    while(i < h.size() && (h[i] == ' ' || h[i] == '\t' || h[i] == '\n' || h[i] == '\r'))
      ++i;
  };
  auto bad = [&](const std::string& what) -> void {
    f.fail("header is not a valid dict: " + what + " at " + shown(h.substr(std::min(i, h.size()))));
  };
  auto string_literal = [&]() {
    skip();
    if(i >= h.size() || (h[i] != '\'' && h[i] != '"'))
      bad("string expected");
    const char q = h[i++];
    const std::size_t e = h.find(q, i);
    if(e == std::string_view::npos)
      bad("unterminated string");
    const std::string s(h.substr(i, e - i));
    i = e + 1;
    return s;
  };
  skip();
  if(i >= h.size() || h[i] != '{')
    bad("'{' expected");
  ++i;
  while(true) {
    skip();
    if(i < h.size() && h[i] == '}')
      break;
    const std::string key = string_literal();
    skip();
    if(i >= h.size() || h[i] != ':')
      bad("':' expected");
    ++i;
    skip();
    if(key == "descr") {
      if(i < h.size() && h[i] == '[')
        f.fail("structured dtypes are not supported (one scalar field expected)");
      r.descr = string_literal();
    } else if(key == "fortran_order") {
      if(h.substr(i, 4) == "True") {
        r.fortran_order = true;
        i += 4;
      } else if(h.substr(i, 5) == "False") {
        r.fortran_order = false;
        i += 5;
      } else
        bad("True or False expected");
    } else if(key == "shape") {
      if(i >= h.size() || h[i] != '(')
        bad("'(' expected");
      ++i;
      std::vector<std::uint64_t> shape;
      while(true) {
        skip();
        if(i < h.size() && h[i] == ')')
          break;
        const std::size_t b = i;
        while(i < h.size() && h[i] >= '0' && h[i] <= '9')
          ++i;
        std::uint64_t n = 0;
        if(!to_number(h.substr(b, i - b), n))
          bad("non-negative integer expected");
        shape.push_back(n);
        if(shape.size() > 32)
          bad("too many axes");
        skip();
        if(i < h.size() && h[i] == ',')
          ++i;
        else if(i >= h.size() || h[i] != ')')
          bad("',' or ')' expected");
      }
      ++i;
      r.shape = shape;
    } else
      bad("unknown key " + shown(key));
    skip();
    if(i < h.size() && h[i] == ',')
      ++i;
    else if(i >= h.size() || h[i] != '}')
      bad("',' or '}' expected");
  }
  if(r.descr.empty())
    f.fail("header has no 'descr'");
  if(!r.fortran_order)
    f.fail("header has no 'fortran_order'");
  if(!r.shape)
    f.fail("header has no 'shape'");
  return r;
}

} // namespace io
} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Reads a 2D or 3D NumPy array (`.npy` format 1.0, 2.0 or 3.0) of dtype float16, float32,
/// float64, int8 ... int64, uint8 ... uint64 or bool, byte order `<`, `>`, `|` or `=`.
///
/// **Axis convention: x is the axis that varies fastest in memory.** For a C-order array
/// (the NumPy default) of shape `(Z, Y, X)` (or `(Y, X)` in 2D) the last axis is x:
/// `size = {X, Y, Z}` and `value(i,j,k) == a[k, j, i]`. For a Fortran-order array of shape
/// `(X, Y, Z)` the first axis is x: `value(i,j,k) == a[i, j, k]`. So `np.save(f, a)` of a
/// volume indexed `a[z, y, x]`, as image libraries index it, reads with x, y, z as usual, and
/// the samples are never reordered. Spacing 1, origin 0.
///
/// \throws Volume_read_error on a bad magic, version or header, an unsupported dtype, a rank
/// other than 2 or 3, an empty axis, truncated data, NaN or infinite values.
inline Scalar_volume read_npy(const std::string& path, const Volume_read_options& options = {})
{
  using namespace internal::io;
  Input_file file(path);
  const std::string pre = file.read_prefix(12);
  if(pre.size() < 10 || pre.compare(0, 6, "\x93NUMPY") != 0)
    file.fail("not a .npy file: the magic string \\x93NUMPY is missing");
  const unsigned major = static_cast<unsigned char>(pre[6]), minor = static_cast<unsigned char>(pre[7]);
  if(major < 1 || major > 3)
    file.fail("unsupported .npy format version " + std::to_string(major) + "." + std::to_string(minor));
  std::uint64_t header_len = 0, start = 0;
  const unsigned char* p = reinterpret_cast<const unsigned char*>(pre.data()) + 8;
  if(major == 1) {
    header_len = load_in_order<std::uint16_t>(p, false);
    start = 10;
  } else {
    if(pre.size() < 12)
      file.fail("header is truncated");
    header_len = load_in_order<std::uint32_t>(p, false);
    start = 12;
  }
  if(header_len > max_header_bytes)
    file.fail("header length " + std::to_string(header_len) + " is too large");
  if(start + header_len > file.size())
    file.fail("header is truncated: " + std::to_string(header_len) + " bytes expected, " +
              std::to_string(file.size() - start) + " found");
  const std::string text = file.read_prefix(header_len, start);
  const Npy_header h = parse_npy_header(file, text);

  // descr: byte order, kind, item size.
  const std::string& d = h.descr;
  if(d.size() < 3 || std::string("<>|=").find(d[0]) == std::string::npos)
    file.fail("unsupported dtype " + shown(d));
  static const Type_spelling kinds[] = {
    {"i1", Sample_type::int8},    {"u1", Sample_type::uint8},   {"b1", Sample_type::uint8},
    {"i2", Sample_type::int16},   {"u2", Sample_type::uint16},  {"i4", Sample_type::int32},
    {"u4", Sample_type::uint32},  {"i8", Sample_type::int64},   {"u8", Sample_type::uint64},
    {"f2", Sample_type::float16}, {"f4", Sample_type::float32}, {"f8", Sample_type::float64}};
  const std::string ks = d.substr(1);
  const std::optional<Sample_type> type = spelled(ks, kinds);
  if(!type)
    file.fail("unsupported dtype " + shown(d) + " (float16/32/64, int8..int64, uint8..uint64 or bool expected)");
  if(d[0] == '|' && sample_type_size(*type) > 1)
    file.fail("dtype " + shown(d) + " has no byte order");
  const Byte_order order =
    d[0] == '>' ? Byte_order::big
                : (d[0] == '=' && !host_is_little_endian() ? Byte_order::big : Byte_order::little);

  const std::vector<std::uint64_t>& shape = *h.shape;
  if(shape.size() != 2 && shape.size() != 3)
    file.fail("arrays of rank " + std::to_string(shape.size()) + " are not supported (2 or 3 expected)");
  std::vector<std::uint64_t> sizes(shape.begin(), shape.end());
  if(!*h.fortran_order)
    std::reverse(sizes.begin(), sizes.end()); // last axis fastest: it is x
  Grid grid = check_grid(file, sizes, *type, options);
  Scalar_volume v = Payload_reader(file, raw_payload(*type, order, start + header_len)).read(grid);
  if(ks == "b1")
    v.source_type = "bool";
  return v;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_NPY_H
