// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// NumPy `.npy` writer (format 1.0, or 2.0 for a longer header): a C-order
// array of shape (Z, Y, X), or (Y, X) in 2D, as read_npy() reads it back;
// no geometry.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_NPY_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_NPY_H

#include <CGAL/Topological_simplification/shapes/io/internal/volume_writing.h>

#include <algorithm>
#include <string>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

inline Volume_write_report write_npy(const std::string& path, const Scalar_volume& v, const Volume_write_options& o)
{
  Volume_write_report r;
  std::vector<Sample_type> types = all_but_float16();
  types.push_back(Sample_type::float16);
  const Sample_layout l{choose_sample_type(path, v, o, types, "NumPy")};
  r.type = l.type;
  static const char* kinds[] = {"i1", "u1", "i2", "u2", "i4", "u4", "i8", "u8", "f2", "f4", "f8"};
  const bool boolean = !o.type && l.type == Sample_type::uint8 && v.source_type == "bool" &&
                       std::all_of(v.values.begin(), v.values.end(), [](double x) { return x == 0 || x == 1; });
  const std::string descr = boolean ? "|b1" : std::string(sample_type_size(l.type) == 1 ? "|" : "<") +
                                                kinds[int(l.type)];
  const std::string shape = v.dimension == 2 ? "(" + std::to_string(v.size[1]) + ", " + std::to_string(v.size[0]) + ")"
                                             : "(" + std::to_string(v.size[2]) + ", " + std::to_string(v.size[1]) +
                                                 ", " + std::to_string(v.size[0]) + ")";
  std::string dict = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': " + shape + ", }";
  // Magic, version, length, dict and padding: a multiple of 64 bytes ending in '\n'.
  const bool v2 = dict.size() + 12 > 65535;
  const std::size_t prefix = v2 ? 12 : 10;
  dict.append((64 - (prefix + dict.size() + 1) % 64) % 64, ' ');
  dict += '\n';
  std::string head = "\x93NUMPY";
  head += v2 ? '\x02' : '\x01';
  head += '\0';
  unsigned char length[4];
  store_in_order(length, std::uint32_t(dict.size()), false);
  head.append(reinterpret_cast<const char*>(length), v2 ? 4 : 2);
  write_header_and_samples(r, path, head + dict, path, [&](Output_file& f) { write_payload(f, v, l, false); });
  return r;
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_NPY_H
