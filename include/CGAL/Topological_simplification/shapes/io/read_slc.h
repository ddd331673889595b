// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// SLC reader (the VolVis slice format of the classic test volumes): a text
// header, an RGB icon that is skipped, then 8-bit slices, raw or run-length
// encoded.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_SLC_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_SLC_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/header_fields.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_grid.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {
namespace io {

// Blank-separated tokens of the SLC header, read from the file a few bytes
// at a time: the binary icon and slices follow a token ('X') directly, and
// the slices are read from the file one at a time, never the whole file.
class Slc_cursor
{
public:
  explicit Slc_cursor(Input_file& f) : f_(f) {}
  std::string token(const std::string& what)
  {
    const std::string w = f_.read_prefix(128, pos_);
    std::size_t i = 0;
    while(i < w.size() && std::isspace(static_cast<unsigned char>(w[i])))
      ++i;
    const std::size_t start = i;
    while(i < w.size() && !std::isspace(static_cast<unsigned char>(w[i])) && w[i] != 'X' && i - start < 64)
      ++i;
    if(i == start && i < w.size() && w[i] == 'X')
      ++i;
    if(i == start)
      f_.fail("header is truncated: no " + what);
    pos_ += i;
    return w.substr(start, i - start);
  }
  std::uint64_t number(const std::string& what) { return parse_u64(f_, token(what), what); }
  std::int64_t integer(const std::string& what) { return parse_i64(f_, token(what), what); }
  // The 'X' that ends an icon or slice size.
  void marker(const std::string& what)
  {
    if(token("'X' after the " + what) != "X")
      f_.fail("'X' expected after the " + what);
  }
  void skip(std::uint64_t n, const std::string& what)
  {
    if(n > left())
      f_.fail(what + " is truncated: " + std::to_string(n) + " bytes expected, " + std::to_string(left()) +
              " found");
    pos_ += n;
  }
  // Bytes after the cursor.
  std::uint64_t left() const { return f_.size() > pos_ ? f_.size() - pos_ : 0; }
  // The next `n` bytes (checked against the file size before allocating).
  void read(std::uint64_t n, std::vector<unsigned char>& out, const std::string& what)
  {
    f_.read_exact(pos_, n, out, what.c_str());
    pos_ += n;
  }

private:
  Input_file& f_;
  std::uint64_t pos_ = 0;
};

// One run-length encoded slice into `out` (exactly out_len bytes): a byte c
// with count c & 0x7f (0 ends the slice), followed by that many literal
// bytes when c & 0x80, else by one byte repeated that many times.
inline void slc_decode_rle(const Input_file& f, const unsigned char* in, std::size_t in_len, unsigned char* out,
                           std::size_t out_len, std::uint64_t slice)
{
  const std::string where = "slice " + std::to_string(slice) + ": ";
  std::size_t i = 0, o = 0;
  while(i < in_len) {
    const unsigned char c = in[i++];
    const std::size_t n = c & 0x7f;
    if(n == 0)
      break;
    if(n > out_len - o)
      f.fail(where + "the run-length data decode to more than the " + std::to_string(out_len) + " bytes of a slice");
    if(c & 0x80) {
      if(n > in_len - i)
        f.fail(where + "the run-length data end inside a literal run");
      std::copy(in + i, in + i + n, out + o);
      i += n;
    } else {
      if(i >= in_len)
        f.fail(where + "the run-length data end before a run's value");
      std::fill(out + o, out + o + n, in[i++]);
    }
    o += n;
  }
  if(o != out_len)
    f.fail(where + "the run-length data decode to " + std::to_string(o) + " bytes, " + std::to_string(out_len) +
           " expected");
}

} // namespace io
} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Reads a VolVis SLC file (`.slc`): magic number 11111, sizes x y z and 8 bits per voxel,
/// spacing, units, data origin and modification (ignored) and compression (0 none, 1 run-length),
/// an RGB icon (skipped), then the slices along z, each `size X` followed by its run-length
/// encoded bytes, or the raw bytes of the slice when uncompressed. Values are uint8, x fastest;
/// the origin is 0.
///
/// \throws Volume_read_error on another magic number or bit depth, a bad header, truncated or
/// inconsistent slices.
inline Scalar_volume read_slc(const std::string& path, const Volume_read_options& options = {})
{
  using namespace internal::io;
  Input_file file(path);
  Slc_cursor in(file);
  const std::string magic = in.token("magic number");
  if(magic != "11111")
    file.fail("not an SLC file: it does not start with the magic number 11111");
  std::vector<std::uint64_t> sizes(3);
  sizes[0] = in.number("x size");
  sizes[1] = in.number("y size");
  sizes[2] = in.number("z size");
  const std::uint64_t bits = in.number("bits per voxel");
  if(bits != 8)
    file.fail(std::to_string(bits) + " bits per voxel are not supported (8 expected)");
  std::array<double, 3> spacing{{1, 1, 1}};
  for(int a = 0; a < 3; ++a) { // checked now, kept signed: set_geometry() reverses a flipped axis
    spacing[std::size_t(a)] = parse_finite(file, in.token("spacing"), "spacing");
    checked_spacing(file, spacing[std::size_t(a)], "spacing along axis " + std::to_string(a));
  }
  in.integer("units");
  in.integer("data origin");
  in.integer("data modification");
  const std::uint64_t compression = in.number("compression");
  if(compression > 1)
    file.fail("compression " + std::to_string(compression) + " is not supported (0 none or 1 run-length)");
  const Grid grid = check_grid(file, sizes, Sample_type::uint8, options);
  const std::uint64_t icon_w = in.number("icon width"), icon_h = in.number("icon height");
  in.marker("icon size");
  std::uint64_t icon = 0;
  if(__builtin_mul_overflow(icon_w, icon_h, &icon) || __builtin_mul_overflow(icon, std::uint64_t(3), &icon))
    file.fail("icon size " + std::to_string(icon_w) + " x " + std::to_string(icon_h) + " overflows");
  in.skip(icon, "icon");

  // Before allocating: the bytes left must be able to hold the voxels, one
  // per byte raw, at most 127 per 2 bytes run-length encoded.
  const std::size_t plane = std::size_t(sizes[0] * sizes[1]);
  if(compression == 0 && grid.points > in.left())
    file.fail("slice " + std::to_string(in.left() / plane) + " is truncated: the " + std::to_string(grid.points) +
              " voxels need as many bytes after the header, " + std::to_string(in.left()) + " found");
  if(compression == 1 && grid.points / 64 > in.left())
    file.fail("data is truncated: " + std::to_string(grid.points) + " voxels cannot be stored in the " +
              std::to_string(in.left()) + " run-length encoded bytes after the header");
  Scalar_volume v = make_volume(grid, Sample_type::uint8);
  std::vector<unsigned char> slice(plane), stored;
  for(std::uint64_t z = 0; z < sizes[2]; ++z) {
    const std::string what = "slice " + std::to_string(z);
    if(compression == 1) {
      const std::uint64_t n = in.number(what + " size");
      in.marker(what + " size");
      in.read(n, stored, what);
      slc_decode_rle(file, stored.data(), stored.size(), slice.data(), plane, z);
    } else {
      in.read(plane, slice, what);
    }
    std::copy(slice.begin(), slice.end(), v.values.begin() + std::ptrdiff_t(z * plane));
  }
  set_geometry(file, v, spacing, {{0, 0, 0}});
  return v;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_SLC_H
