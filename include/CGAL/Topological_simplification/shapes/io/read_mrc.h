// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// MRC / CCP4 map reader (MRC2014 and older CCP4 maps).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_MRC_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_MRC_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/bytes.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_grid.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_payload.h>

#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Reads an MRC / CCP4 map (`.mrc`, `.map`, `.ccp4`): modes 0 (int8), 1 (int16), 2 (float32),
/// 6 (uint16), 12 (float16). The byte order comes from the machine stamp (0x44 little,
/// 0x11 big); without a valid stamp, the order in which the header is plausible is taken.
/// Columns, rows and sections are mapped to x, y, z by MAPC, MAPR, MAPS (any permutation;
/// all 0 means 1, 2, 3), so the returned volume is always x fastest. Spacing along an axis is
/// the cell length divided by the sampling (MX, MY, MZ), 1 when either is 0. Origin: the
/// MRC2000 ORIGIN words when one is non-zero, otherwise the start indices (NCSTART, NRSTART,
/// NSSTART) times the spacing. The extended header (NSYMBT bytes) is skipped.
///
/// \throws Volume_read_error on a short or implausible header, an unsupported mode, a bad axis
/// map, truncated data, NaN or infinite values.
inline Scalar_volume read_mrc(const std::string& path, const Volume_read_options& options = {})
{
  using namespace internal::io;
  Input_file file(path);
  if(file.size() < 1024)
    file.fail("file is shorter than the 1024-byte MRC header (" + std::to_string(file.size()) + " bytes)");
  const std::vector<unsigned char> h = file.read_exact(0, 1024, "header");
  auto word = [&](int w, bool little) { return load_in_order<std::int32_t>(&h[4 * w], !little); };
  auto real = [&](int w, bool little) { return double(load_in_order<float>(&h[4 * w], !little)); };
  auto plausible = [&](bool little) {
    const std::int32_t mode = word(3, little);
    bool ok = mode >= 0 && mode <= 12 && word(0, little) > 0 && word(1, little) > 0 && word(2, little) > 0;
    for(int w = 16; w < 19; ++w)
      ok = ok && word(w, little) >= 0 && word(w, little) <= 3;
    return ok;
  };
  bool little = true;
  if(h[212] == 0x44)
    little = true;
  else if(h[212] == 0x11)
    little = false;
  else if(plausible(true) != plausible(false))
    little = plausible(true);
  else if(!plausible(true))
    file.fail("not an MRC/CCP4 map: the header is implausible in both byte orders");
  const Byte_order order = little ? Byte_order::little : Byte_order::big;

  std::array<std::int64_t, 3> n{{word(0, little), word(1, little), word(2, little)}};
  for(int a = 0; a < 3; ++a)
    if(n[a] <= 0)
      file.fail(std::string("N") + "XYZ"[a] + " is " + std::to_string(n[a]) + " (must be positive)");
  const std::int32_t mode = word(3, little);
  std::optional<Sample_type> type;
  switch(mode) {
  case 0: type = Sample_type::int8; break;
  case 1: type = Sample_type::int16; break;
  case 2: type = Sample_type::float32; break;
  case 6: type = Sample_type::uint16; break;
  case 12: type = Sample_type::float16; break;
  default:
    file.fail("unsupported mode " + std::to_string(mode) + " (0, 1, 2, 6 or 12 expected)");
  }
  std::array<int, 3> map{{word(16, little), word(17, little), word(18, little)}};
  if(map[0] == 0 && map[1] == 0 && map[2] == 0)
    map = {{1, 2, 3}};
  {
    int seen = 0;
    for(int a = 0; a < 3; ++a)
      if(map[a] >= 1 && map[a] <= 3)
        seen |= 1 << (map[a] - 1);
    if(seen != 7)
      file.fail("MAPC, MAPR, MAPS = " + std::to_string(map[0]) + ", " + std::to_string(map[1]) + ", " +
                std::to_string(map[2]) + " is not a permutation of 1, 2, 3");
  }
  const std::int32_t nsymbt = word(23, little);
  if(nsymbt < 0)
    file.fail("NSYMBT " + std::to_string(nsymbt) + " is negative");

  const Grid file_grid = check_grid(file, {std::uint64_t(n[0]), std::uint64_t(n[1]), std::uint64_t(n[2])}, *type,
                                    options);
  // File axis a (columns, rows, sections) is volume axis map[a] - 1.
  Grid grid = file_grid;
  for(int a = 0; a < 3; ++a)
    grid.size[map[a] - 1] = file_grid.size[a];
  Scalar_volume v = Payload_reader(file, raw_payload(*type, order, 1024 + std::uint64_t(nsymbt))).read(file_grid);
  if(map[0] != 1 || map[1] != 2 || map[2] != 3) {
    std::vector<double> permuted(v.values.size());
    const std::array<std::uint64_t, 3> out_stride{{1, grid.size[0], grid.size[0] * grid.size[1]}};
    const std::uint64_t sc = out_stride[map[0] - 1], sr = out_stride[map[1] - 1], ss = out_stride[map[2] - 1];
    std::size_t in = 0;
    for(std::uint64_t s = 0; s < file_grid.size[2]; ++s)
      for(std::uint64_t r = 0; r < file_grid.size[1]; ++r)
        for(std::uint64_t c = 0; c < file_grid.size[0]; ++c)
          permuted[std::size_t(c * sc + r * sr + s * ss)] = v.values[in++];
    v.values.swap(permuted);
    v.size = grid.size;
  }

  // Geometry, in x, y, z.
  std::array<double, 3> spacing{{1, 1, 1}}, origin{{0, 0, 0}};
  for(int a = 0; a < 3; ++a) {
    const std::int32_t m = word(7 + a, little);
    const double cell = real(10 + a, little);
    if(m > 0 && std::isfinite(cell) && cell > 0)
      spacing[a] = cell / m;
  }
  bool mrc2000_origin = false;
  for(int a = 0; a < 3; ++a) {
    const double o = real(49 + a, little);
    if(std::isfinite(o) && o != 0)
      mrc2000_origin = true;
  }
  for(int a = 0; a < 3; ++a) {
    if(mrc2000_origin)
      origin[a] = real(49 + a, little);
    else
      origin[map[a] - 1] = double(word(4 + a, little)) * spacing[map[a] - 1];
  }
  set_geometry(file, v, spacing, origin);
  return v;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_MRC_H
