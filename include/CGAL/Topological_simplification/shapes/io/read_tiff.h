// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Multi-page TIFF reader through libtiff: one page per z slice, strips or
// tiles, any compression libtiff decodes, the spacing from the resolution
// tags and ImageJ's description.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_TIFF_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_TIFF_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/bytes.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/sample_decoding.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>
#include <CGAL/Topological_simplification/shapes/io/internal/tiff_handle.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_grid.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {
namespace io {

// How one page stores its samples.
struct Tiff_page
{
  std::uint32_t width = 0, height = 0;
  Sample_type type = Sample_type::uint8;
  std::uint16_t compression = COMPRESSION_NONE;
  bool tiled = false;
  bool operator==(const Tiff_page& o) const { return width == o.width && height == o.height && type == o.type; }
};

// The keys of an ImageJ description ("ImageJ=1.53t\nimages=10\nspacing=2.5\n..."), or of
// the same keys after "Topological_simplification", as write_volume() writes them.
struct Imagej_description
{
  bool present = false;
  std::optional<double> spacing;
  std::uint64_t images = 0, channels = 1, frames = 1;
};

inline Imagej_description parse_imagej_description(const std::string& text)
{
  Imagej_description d;
  if(text.compare(0, 7, "ImageJ=") != 0 && text.compare(0, 27, "Topological_simplification\n") != 0)
    return d;
  d.present = true;
  std::size_t pos = 0;
  while(pos < text.size()) {
    const std::size_t nl = std::min(text.find('\n', pos), text.size());
    const std::string_view line = std::string_view(text).substr(pos, nl - pos);
    pos = nl + 1;
    const std::size_t eq = line.find('=');
    if(eq == std::string_view::npos)
      continue;
    const std::string_view key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
    double x = 0;
    std::uint64_t n = 0;
    if(key == "spacing" && to_number(value, x) && std::isfinite(x) && x > 0)
      d.spacing = x;
    else if(key == "images" && to_number(value, n))
      d.images = n;
    else if(key == "channels" && to_number(value, n))
      d.channels = n;
    else if(key == "frames" && to_number(value, n))
      d.frames = n;
  }
  return d;
}

// Reads a TIFF file in steps: the pages' layout checked (all alike), the
// volume allocated once the data present can hold it, each page's strips or
// tiles decoded into it, the spacing.
class Tiff_reader
{
public:
  Tiff_reader(const std::string& path, const Volume_read_options& options)
    : file_(path), options_(options), tiff_(path, "r")
  {
    if(!tiff_.ok())
      file_.fail(tiff_.error("not a TIFF file"));
  }

  Scalar_volume operator()()
  {
    read_description();
    find_pages();
    std::vector<std::uint64_t> sizes{page_.width, page_.height};
    if(pages_.size() > 1)
      sizes.push_back(pages_.size());
    const Grid grid = check_grid(file_, sizes, page_.type, options_);
    check_data_present(grid);
    Scalar_volume v = make_volume(grid, page_.type);
    for(std::size_t k = 0; k < pages_.size(); ++k)
      read_page(v, k);
    set_geometry(file_, v, spacing(), {{0, 0, 0}});
    return v;
  }

private:
  [[noreturn]] void fail_libtiff(const std::string& what) const { file_.fail(what + ": " + tiff_.error("libtiff failed")); }

  void read_description()
  {
    char* text = nullptr;
    if(TIFFGetField(tiff_.get(), TIFFTAG_IMAGEDESCRIPTION, &text) == 1 && text)
      imagej_ = parse_imagej_description(text);
    if(imagej_.channels > 1 || imagej_.frames > 1)
      file_.fail("ImageJ hyperstack of " + std::to_string(imagej_.channels) + " channels and " +
                 std::to_string(imagej_.frames) + " frames: one channel and one time point expected");
  }

  Tiff_page page_layout(std::size_t index) const
  {
    TIFF* t = tiff_.get();
    const std::string page = "page " + std::to_string(index);
    Tiff_page p;
    std::uint16_t spp = 1, bits = 1, format = SAMPLEFORMAT_UINT;
    if(TIFFGetField(t, TIFFTAG_IMAGEWIDTH, &p.width) != 1 || TIFFGetField(t, TIFFTAG_IMAGELENGTH, &p.height) != 1)
      file_.fail(page + " has no ImageWidth or ImageLength");
    TIFFGetFieldDefaulted(t, TIFFTAG_SAMPLESPERPIXEL, &spp);
    TIFFGetFieldDefaulted(t, TIFFTAG_BITSPERSAMPLE, &bits);
    TIFFGetFieldDefaulted(t, TIFFTAG_SAMPLEFORMAT, &format);
    TIFFGetFieldDefaulted(t, TIFFTAG_COMPRESSION, &p.compression);
    if(spp != 1)
      file_.fail(page + " has " + std::to_string(spp) +
                 " samples per pixel (RGB or several channels): one sample per pixel expected");
    const std::optional<Sample_type> type = tiff_sample_type(format, bits);
    if(!type)
      file_.fail(page + ": " + std::to_string(bits) + "-bit samples of SampleFormat " + std::to_string(format) +
                 " are not supported (8, 16, 32 or 64-bit integers, 16, 32 or 64-bit floats expected)");
    p.type = *type;
    if(!TIFFIsCODECConfigured(p.compression))
      file_.fail(page + ": compression " + std::to_string(p.compression) + " is not supported by this libtiff");
    p.tiled = TIFFIsTiled(t) != 0;
    return p;
  }

  static std::optional<Sample_type> tiff_sample_type(std::uint16_t format, std::uint16_t bits)
  {
    const bool is_signed = format == SAMPLEFORMAT_INT;
    if(format == SAMPLEFORMAT_UINT || format == SAMPLEFORMAT_INT)
      switch(bits) {
      case 8: return is_signed ? Sample_type::int8 : Sample_type::uint8;
      case 16: return is_signed ? Sample_type::int16 : Sample_type::uint16;
      case 32: return is_signed ? Sample_type::int32 : Sample_type::uint32;
      case 64: return is_signed ? Sample_type::int64 : Sample_type::uint64;
      default: return std::nullopt;
      }
    if(format == SAMPLEFORMAT_IEEEFP)
      switch(bits) {
      case 16: return Sample_type::float16;
      case 32: return Sample_type::float32;
      case 64: return Sample_type::float64;
      default: return std::nullopt;
      }
    return std::nullopt;
  }

  // Every page but reduced-resolution ones (thumbnails, pyramid levels), all
  // alike; the first is the layout.
  void find_pages()
  {
    TIFF* t = tiff_.get();
    std::uint64_t points = 0;
    for(std::size_t index = 0;; ++index) {
      std::uint32_t subfile = 0;
      TIFFGetFieldDefaulted(t, TIFFTAG_SUBFILETYPE, &subfile);
      if(!(subfile & FILETYPE_REDUCEDIMAGE)) {
        const Tiff_page p = page_layout(index);
        if(pages_.empty())
          page_ = p;
        else if(!(p == page_))
          file_.fail("page " + std::to_string(index) + " is " + std::to_string(p.width) + " x " +
                     std::to_string(p.height) + " " + sample_type_name(p.type) + ", page 0 is " +
                     std::to_string(page_.width) + " x " + std::to_string(page_.height) + " " +
                     sample_type_name(page_.type) + ": all pages must have the same size and type");
        pages_.push_back({TIFFCurrentDirectory(t), p.compression, p.tiled});
        points += std::uint64_t(p.width) * p.height;
        if(points > options_.max_voxels)
          file_.fail("the pages give more than the limit of " + std::to_string(options_.max_voxels) + " points");
      }
      if(!TIFFReadDirectory(t)) {
        if(tiff_.has_error())
          fail_libtiff("page " + std::to_string(index + 1));
        break;
      }
    }
    if(pages_.empty())
      file_.fail("no full-resolution page");
    if(imagej_.images > pages_.size())
      file_.fail("ImageJ description says " + std::to_string(imagej_.images) + " images, the file has " +
                 std::to_string(pages_.size()) + " pages (contiguous ImageJ stacks over 4 GB are not supported)");
  }

  // Compressed data cannot hold more than a bounded ratio of samples:
  // refused before the volume is allocated (deflate 1032:1, others 4096:1).
  void check_data_present(const Grid& grid) const
  {
    const double page_bytes = double(grid.bytes) / double(pages_.size());
    double needed = 0;
    for(const Stored_page& p : pages_)
      needed += page_bytes / (p.compression == COMPRESSION_NONE ? 1.0
                              : p.compression == COMPRESSION_ADOBE_DEFLATE || p.compression == COMPRESSION_DEFLATE
                                ? 1032.0
                                : 4096.0);
    if(needed > double(file_.size()) + 64.0 * double(pages_.size()))
      file_.fail("data is truncated: the " + std::to_string(file_.size()) + "-byte file cannot hold the " +
                 std::to_string(grid.bytes) + " bytes of samples its pages declare");
  }

  void read_page(Scalar_volume& v, std::size_t k)
  {
    TIFF* t = tiff_.get();
    if(!TIFFSetDirectory(t, pages_[k].directory))
      fail_libtiff("page " + std::to_string(k));
    const std::size_t w = page_.width, h = page_.height, size = sample_type_size(page_.type);
    std::uint32_t bw = page_.width, bh = 0; // block: a strip (full rows) or a tile
    if(pages_[k].tiled) {
      TIFFGetField(t, TIFFTAG_TILEWIDTH, &bw);
      TIFFGetField(t, TIFFTAG_TILELENGTH, &bh);
    } else
      TIFFGetFieldDefaulted(t, TIFFTAG_ROWSPERSTRIP, &bh);
    bh = std::min<std::uint32_t>(std::max<std::uint32_t>(bh, 1), page_.height);
    if(bw == 0)
      file_.fail("page " + std::to_string(k) + " has a tile width of 0");
    const tmsize_t block_bytes = pages_[k].tiled ? TIFFTileSize(t) : TIFFStripSize(t);
    if(block_bytes <= 0 || std::uint64_t(block_bytes) < std::uint64_t(bw) * bh * size)
      fail_libtiff("page " + std::to_string(k) + ": bad strip or tile size");
    std::vector<unsigned char> block(static_cast<std::size_t>(block_bytes));
    std::vector<double> row(bw);
    const Byte_order host = host_is_little_endian() ? Byte_order::little : Byte_order::big;
    double* page = v.values.data() + k * w * h;
    for(std::uint32_t y0 = 0; y0 < h; y0 += bh)
      for(std::uint32_t x0 = 0; x0 < w; x0 += bw) {
        const tmsize_t got = pages_[k].tiled
                               ? TIFFReadEncodedTile(t, TIFFComputeTile(t, x0, y0, 0, 0), block.data(), block_bytes)
                               : TIFFReadEncodedStrip(t, TIFFComputeStrip(t, y0, 0), block.data(), block_bytes);
        const std::uint32_t rows = std::min<std::uint32_t>(bh, std::uint32_t(h - y0));
        const std::uint32_t cols = std::min<std::uint32_t>(bw, std::uint32_t(w - x0));
        // A strip holds its rows only; a tile always its full size.
        const std::uint64_t needed = std::uint64_t(pages_[k].tiled ? bh : rows) * bw * size;
        if(got < 0 || std::uint64_t(got) < needed)
          fail_libtiff("page " + std::to_string(k) + ": the " + (pages_[k].tiled ? "tile" : "strip") + " at (" +
                       std::to_string(x0) + "," + std::to_string(y0) + ") cannot be read");
        for(std::uint32_t r = 0; r < rows; ++r) {
          const std::size_t bad = decode_samples(block.data() + std::size_t(r) * bw * size, cols, page_.type, host,
                                                 page + std::size_t(y0 + r) * w + x0);
          if(bad < cols)
            check_finite(file_, v, k * w * h + std::size_t(y0 + r) * w + x0 + bad);
        }
      }
  }

  // 1/XResolution and 1/YResolution in the file's unit (in an ImageJ file,
  // or when the unit is not inch: dots per inch are a print size), ImageJ's
  // spacing between pages; 1 otherwise.
  std::array<double, 3> spacing()
  {
    TIFF* t = tiff_.get();
    TIFFSetDirectory(t, pages_[0].directory);
    std::array<double, 3> s{{1, 1, 1}};
    std::uint16_t unit = RESUNIT_INCH;
    TIFFGetFieldDefaulted(t, TIFFTAG_RESOLUTIONUNIT, &unit);
    if(imagej_.present || unit != RESUNIT_INCH) {
      float r = 0;
      if(TIFFGetField(t, TIFFTAG_XRESOLUTION, &r) == 1 && std::isfinite(r) && r > 0)
        s[0] = 1.0 / double(r);
      if(TIFFGetField(t, TIFFTAG_YRESOLUTION, &r) == 1 && std::isfinite(r) && r > 0)
        s[1] = 1.0 / double(r);
    }
    if(imagej_.spacing)
      s[2] = *imagej_.spacing;
    return s;
  }

  struct Stored_page
  {
    tdir_t directory;
    std::uint16_t compression;
    bool tiled;
  };

  Input_file file_;
  const Volume_read_options& options_;
  Tiff_handle tiff_;
  Imagej_description imagej_;
  Tiff_page page_;
  std::vector<Stored_page> pages_;
};

} // namespace io
} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Reads a TIFF image or multi-page stack (`.tif`, `.tiff`, BigTIFF too) with libtiff: page
/// `k` is the slice `z = k`, row `j` of a page is `y = j` (the first row stored is `y = 0`;
/// the Orientation tag is not applied, as in ImageJ and tifffile), column `i` is `x = i`. One
/// page gives a 2D volume. Samples: 8, 16, 32 and 64-bit unsigned and signed integers, 16, 32
/// and 64-bit floats, one sample per pixel (RGB and multi-channel pages are refused), any
/// photometric interpretation (the stored values are returned, never a palette's colours),
/// in strips or tiles, with any compression this libtiff decodes (none, LZW, deflate,
/// PackBits, ...). Reduced-resolution pages (thumbnails) are skipped; the other pages must
/// all have the same size and sample type.
///
/// Spacing: x and y are 1/XResolution and 1/YResolution, in the file's unit and not converted,
/// when the file is an ImageJ file (ImageDescription starting with `ImageJ=`, or
/// `Topological_simplification` as `write_volume()` writes it) or its ResolutionUnit is not
/// inch (a resolution in dots per inch, the TIFF default, is a print size and is ignored); z
/// is the `spacing=` of such a description; 1 otherwise. The origin
/// is 0 and the direction the identity (TIFF has neither). ImageJ hyperstacks of several
/// channels or frames are refused.
///
/// \throws Volume_read_error, naming the file, on anything libtiff refuses (its message is
/// given), pages that differ, unsupported samples, data that cannot hold the declared pages,
/// NaN or infinite values.
inline Scalar_volume read_tiff(const std::string& path, const Volume_read_options& options = {})
{
  return internal::io::Tiff_reader(path, options)();
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_TIFF_H
