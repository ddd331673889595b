// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What every volume writer shares: the samples written raw or through zlib
// into a file, the names of detached data files, and the report of what a
// format could not hold.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VOLUME_WRITING_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VOLUME_WRITING_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/Volume_write_options.h>
#include <CGAL/Topological_simplification/shapes/io/internal/deflate.h>
#include <CGAL/Topological_simplification/shapes/io/internal/output_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/sample_encoding.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>

#include <array>
#include <filesystem>
#include <string>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

// How the samples of a volume are written.
struct Sample_layout
{
  explicit Sample_layout(Sample_type t = Sample_type::uint8, Byte_order o = Byte_order::little) : type(t), order(o) {}

  Sample_type type = Sample_type::uint8;
  Byte_order order = Byte_order::little;
  std::array<bool, 3> flips{{false, false, false}};
  Value_scaling scaling;
};

// Numbers separated by blanks.
inline std::string numbers_text(const double* x, std::size_t n)
{
  std::string s;
  for(std::size_t i = 0; i < n; ++i)
    s += (i ? " " : "") + number_text(x[i]);
  return s;
}

// The sample types of the formats that have no float16.
inline std::vector<Sample_type> all_but_float16()
{
  return {Sample_type::int8,   Sample_type::uint8, Sample_type::int16,  Sample_type::uint16,  Sample_type::int32,
          Sample_type::uint32, Sample_type::int64, Sample_type::uint64, Sample_type::float32, Sample_type::float64};
}

// The samples appended to `out`, raw or as one zlib (or gzip) stream.
inline void write_payload(Output_file& out, const Scalar_volume& v, const Sample_layout& l, bool compress,
                          bool gzip = false)
{
  if(!compress) {
    write_samples(v, l.type, l.order, [&](const unsigned char* p, std::size_t n) { out.write(p, n); }, l.flips,
                  l.scaling);
    return;
  }
  Deflate_stream z(out.path(), gzip, [&](const unsigned char* p, std::size_t n) { out.write(p, n); });
  write_samples(v, l.type, l.order, [&](const unsigned char* p, std::size_t n) { z.write(p, n); }, l.flips, l.scaling);
  z.finish();
}

// The samples as one zlib stream in memory (formats that give its size first).
inline std::vector<unsigned char> deflated_payload(const std::string& path, const Scalar_volume& v,
                                                   const Sample_layout& l)
{
  std::vector<unsigned char> out;
  Deflate_stream z(path, false, [&](const unsigned char* p, std::size_t n) { out.insert(out.end(), p, p + n); });
  write_samples(v, l.type, l.order, [&](const unsigned char* p, std::size_t n) { z.write(p, n); }, l.flips, l.scaling);
  z.finish();
  return out;
}

// The data file of a detached header: the header's name with `extension`
// instead of its own.
inline std::string detached_data_file(const std::string& header, const std::string& extension)
{
  return header.substr(0, header.size() - lower_extension(header).size()) + extension;
}

inline std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// Whether to compress: LZW is TIFF's, other formats deflate instead.
inline bool compressed(const Volume_write_options& o) { return o.compression != Volume_compression::none; }

// A header and then the samples `payload(file)` writes: after the header in
// its file, or in the detached file `data` when that is another file.
template <class Payload>
void write_header_and_samples(Volume_write_report& r, const std::string& path, const std::string& header,
                              const std::string& data, Payload&& payload)
{
  Output_file out(path);
  out.write(header);
  r.files.push_back(path);
  if(data != path) {
    Output_file samples(data);
    payload(samples);
    samples.close();
    r.files.push_back(data);
  } else
    payload(out);
  out.close();
}

// What a format holds of a volume besides its values.
struct Format_holds
{
  bool origin = true, spacing = true, direction = true, two_d = false, nifti = false;
};

// The report's list of what `holds` drops from `v`.
inline void note_lost(Volume_write_report& r, const Scalar_volume& v, const Format_holds& holds)
{
  if(!holds.origin && v.origin != std::array<double, 3>{{0, 0, 0}})
    r.lost.push_back("origin");
  if(!holds.spacing && v.spacing != std::array<double, 3>{{1, 1, 1}})
    r.lost.push_back("spacing");
  if(!holds.direction && !v.has_identity_direction())
    r.lost.push_back("direction");
  if(!holds.two_d && v.dimension == 2)
    r.lost.push_back("2D");
  if(!holds.nifti && v.nifti)
    r.lost.push_back("NIfTI metadata");
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VOLUME_WRITING_H
