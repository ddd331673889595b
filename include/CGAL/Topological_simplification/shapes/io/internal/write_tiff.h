// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Multi-page TIFF writer through libtiff: one page per z slice in strips,
// uncompressed, LZW or deflate; the spacing as resolution tags and, for z, a
// description of this library's (BigTIFF when the samples need more than
// 4 GB). Not an ImageJ description: tifffile (and ImageJ) may take a file
// that says "ImageJ=" to hold its pages' data contiguously (tifffile does
// when the data of all pages would end before the second directory: always
// for two slices), and libtiff writes each page's directory after its data,
// so they would read a directory as samples.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_TIFF_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_TIFF_H

#include <CGAL/Topological_simplification/shapes/io/Staged_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/tiff_handle.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_writing.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

// Writes the pages of a volume into an open TIFF file.
class Tiff_writer
{
public:
  Tiff_writer(const std::string& path, const Scalar_volume& v, const Sample_layout& l, std::uint16_t compression)
    : path_(path), v_(v), l_(l), compression_(compression), staged_(path), tiff_(staged_.temporary(), mode(v, l))
  {
    if(!tiff_.ok())
      fail("cannot open the file for writing");
  }
  ~Tiff_writer()
  {
    if(!done_) // an exception is on its way: staged_ removes the partial file
      tiff_.close();
  }

  void operator()()
  {
    for(std::uint64_t k = 0; k < v_.size[2]; ++k) {
      tags(k);
      strips(k);
      if(!TIFFWriteDirectory(tiff_.get()))
        fail("page " + std::to_string(k) + " could not be written");
    }
    if(!tiff_.close())
      fail("the file could not be completed");
    done_ = true;
    if(!staged_.commit())
      throw Volume_write_error(path_, std::string("cannot replace the file: ") + std::strerror(errno));
  }

private:
  [[noreturn]] void fail(const std::string& what) const
  {
    throw Volume_write_error(path_, what + ": " + tiff_.error("libtiff failed"));
  }

  static const char* mode(const Scalar_volume& v, const Sample_layout& l)
  {
    const double bytes = double(v.number_of_voxels()) * double(sample_type_size(l.type));
    return bytes > 4.0e9 - 6.4e7 ? "w8" : "w";
  }

  void tags(std::uint64_t k)
  {
    TIFF* t = tiff_.get();
    const std::uint16_t bits = std::uint16_t(8 * sample_type_size(l_.type));
    const std::uint16_t format = l_.type == Sample_type::float32 || l_.type == Sample_type::float64 ? SAMPLEFORMAT_IEEEFP
                                 : l_.type == Sample_type::int8 || l_.type == Sample_type::int16 ||
                                     l_.type == Sample_type::int32 || l_.type == Sample_type::int64
                                   ? SAMPLEFORMAT_INT
                                   : SAMPLEFORMAT_UINT;
    TIFFSetField(t, TIFFTAG_IMAGEWIDTH, std::uint32_t(v_.size[0]));
    TIFFSetField(t, TIFFTAG_IMAGELENGTH, std::uint32_t(v_.size[1]));
    TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, std::uint16_t(1));
    TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, bits);
    TIFFSetField(t, TIFFTAG_SAMPLEFORMAT, format);
    TIFFSetField(t, TIFFTAG_PHOTOMETRIC, std::uint16_t(PHOTOMETRIC_MINISBLACK));
    TIFFSetField(t, TIFFTAG_PLANARCONFIG, std::uint16_t(PLANARCONFIG_CONTIG));
    TIFFSetField(t, TIFFTAG_COMPRESSION, compression_);
    TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, rows_per_strip());
    TIFFSetField(t, TIFFTAG_XRESOLUTION, 1.0 / v_.spacing[0]);
    TIFFSetField(t, TIFFTAG_YRESOLUTION, 1.0 / v_.spacing[1]);
    TIFFSetField(t, TIFFTAG_RESOLUTIONUNIT, std::uint16_t(RESUNIT_NONE));
    if(v_.size[2] > 1) {
      TIFFSetField(t, TIFFTAG_SUBFILETYPE, std::uint32_t(FILETYPE_PAGE));
      TIFFSetField(t, TIFFTAG_PAGENUMBER, std::uint16_t(std::min<std::uint64_t>(k, 65535)),
                   std::uint16_t(std::min<std::uint64_t>(v_.size[2], 65535)));
    }
    if(k == 0) {
      const std::string d = "Topological_simplification\nimages=" + std::to_string(v_.size[2]) +
                            "\nslices=" + std::to_string(v_.size[2]) + "\nspacing=" + number_text(v_.spacing[2]) +
                            "\nloop=false\n";
      TIFFSetField(t, TIFFTAG_IMAGEDESCRIPTION, d.c_str());
    }
  }

  // About 64 KB per strip, at least one row.
  std::uint32_t rows_per_strip() const
  {
    const std::uint64_t row = v_.size[0] * sample_type_size(l_.type);
    return std::uint32_t(std::clamp<std::uint64_t>((std::uint64_t(1) << 16) / row, 1, v_.size[1]));
  }

  void strips(std::uint64_t k)
  {
    const std::uint64_t nx = v_.size[0], ny = v_.size[1], rows = rows_per_strip();
    const std::size_t w = sample_type_size(l_.type);
    const Byte_order host = host_is_little_endian() ? Byte_order::little : Byte_order::big;
    std::vector<unsigned char> strip(std::size_t(rows * nx) * w);
    for(std::uint64_t y0 = 0, s = 0; y0 < ny; y0 += rows, ++s) {
      const std::uint64_t n = std::min(rows, ny - y0) * nx;
      encode_samples(v_.values.data() + v_.index(0, y0, k), std::size_t(n), l_.type, host, l_.scaling, strip.data());
      if(TIFFWriteEncodedStrip(tiff_.get(), std::uint32_t(s), strip.data(), tmsize_t(n * w)) < 0)
        fail("page " + std::to_string(k) + ", strip " + std::to_string(s) + " could not be written");
    }
  }

  std::string path_;
  const Scalar_volume& v_;
  Sample_layout l_;
  std::uint16_t compression_;
  Staged_file staged_; // before tiff_, which opens its temporary file
  Tiff_handle tiff_;
  bool done_ = false;
};

inline Volume_write_report write_tiff(const std::string& path, const Scalar_volume& v, const Volume_write_options& o)
{
  Volume_write_report r;
  for(std::size_t a = 0; a < 2; ++a)
    if(v.size[a] > std::numeric_limits<std::uint32_t>::max())
      throw Volume_write_error(path, "TIFF pages are at most 2^32 - 1 pixels wide and high");
  std::vector<Sample_type> types = all_but_float16();
  const Sample_layout l{choose_sample_type(path, v, o, types, "TIFF")};
  r.type = l.type;
  const std::uint16_t compression = o.compression == Volume_compression::lzw       ? COMPRESSION_LZW
                                    : o.compression == Volume_compression::deflate ? COMPRESSION_ADOBE_DEFLATE
                                                                                   : COMPRESSION_NONE;
  Tiff_writer(path, v, l, compression)();
  r.files.push_back(path);
  return r;
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_WRITE_TIFF_H
