// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// MRC2014 writer: modes 0 (int8), 1 (int16), 2 (float32), 6 (uint16) and 12
// (float16), little-endian, axes in x, y, z order; spacing as cell lengths
// and origin in float32, no direction.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_MRC_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_MRC_H

#include <CGAL/Topological_simplification/shapes/io/internal/volume_writing.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

inline int mrc_mode(Sample_type t)
{
  switch(t) {
  case Sample_type::int8: return 0;
  case Sample_type::int16: return 1;
  case Sample_type::uint16: return 6;
  case Sample_type::float16: return 12;
  default: return 2;
  }
}

inline Volume_write_report write_mrc(const std::string& path, const Scalar_volume& v, const Volume_write_options& o)
{
  Volume_write_report r;
  for(std::uint64_t n : v.size)
    if(n > std::uint64_t(std::numeric_limits<std::int32_t>::max()))
      throw Volume_write_error(path, "MRC sizes are 32-bit: " + std::to_string(n) + " is too large");
  const Sample_layout l{choose_sample_type(path, v, o,
                                           {Sample_type::int8, Sample_type::int16, Sample_type::uint16,
                                            Sample_type::float32, Sample_type::float16},
                                           "MRC")};
  r.type = l.type;
  unsigned char h[1024] = {};
  auto word = [&](int w, std::int32_t x) { store_in_order(h + 4 * w, x, false); };
  auto real = [&](int w, double x) { store_in_order(h + 4 * w, float(x), false); };
  double lo = v.values[0], hi = v.values[0], sum = 0, squares = 0;
  for(double x : v.values) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    sum += x;
  }
  const double mean = sum / double(v.values.size());
  for(double x : v.values)
    squares += (x - mean) * (x - mean);
  for(int a = 0; a < 3; ++a) {
    word(a, std::int32_t(v.size[std::size_t(a)]));     // NX, NY, NZ
    word(7 + a, std::int32_t(v.size[std::size_t(a)])); // MX, MY, MZ: one cell per point
    real(10 + a, double(v.size[std::size_t(a)]) * v.spacing[std::size_t(a)]);
    real(13 + a, 90);
    word(16 + a, a + 1); // MAPC, MAPR, MAPS
    real(49 + a, v.origin[std::size_t(a)]);
  }
  word(3, mrc_mode(l.type));
  real(19, lo);
  real(20, hi);
  real(21, mean);
  word(22, v.size[2] > 1 ? 1 : 0); // ISPG: a volume, or one image
  word(27, 20140);                  // NVERSION
  std::memcpy(h + 208, "MAP ", 4);
  h[212] = 0x44; // little-endian machine stamp
  h[213] = 0x44;
  real(54, std::sqrt(squares / double(v.values.size())));
  word(55, 1);
  const char label[] = "Written by Topological_simplification";
  std::memcpy(h + 224, label, sizeof(label) - 1);
  write_header_and_samples(r, path, std::string(reinterpret_cast<const char*>(h), sizeof h), path,
                           [&](Output_file& f) { write_payload(f, v, l, false); });
  return r;
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_MRC_H
