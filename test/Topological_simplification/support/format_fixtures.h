// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Independent writers of NIfTI and TIFF files for the reader tests, spelled
// from the specifications byte by byte (never the package's header tables):
// a NIfTI-1 or NIfTI-2 header of any field values and byte order, and a
// minimal baseline TIFF of uncompressed strips with any tag values, so that
// damaged and unsupported files can be made too.

#ifndef TOPOSIMP_TEST_SUPPORT_FORMAT_FIXTURES_H
#define TOPOSIMP_TEST_SUPPORT_FORMAT_FIXTURES_H

#include "volume_fixtures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace fixtures {

// Writes `bytes` of a value at `offset` of `h`.
inline void place(std::string& h, std::size_t offset, const std::string& bytes) { h.replace(offset, bytes.size(), bytes); }

inline std::string float_bytes(double x, int bytes, bool big)
{
  std::string s;
  put_sample(s, bytes == 4 ? Kind::float32 : Kind::float64, x, big);
  return s;
}

inline std::string int_bytes(std::int64_t x, int bytes, bool big)
{
  std::string s;
  put_int(s, x, bytes, big);
  return s;
}

// The fields of a NIfTI header, as a test sets them.
struct Nifti_fixture
{
  int version = 1;
  bool big = false;
  std::vector<std::int64_t> dim{3, 4, 3, 2, 1, 1, 1, 1};
  int datatype = 4; // int16
  int bitpix = 16;
  double vox_offset = std::nan(""); // NaN: right after the header and its 4 extension bytes
  double slope = 0, inter = 0;
  int qform_code = 0, sform_code = 0;
  std::array<double, 3> quatern{{0, 0, 0}}, qoffset{{0, 0, 0}};
  std::array<double, 8> pixdim{{1, 1, 1, 1, 1, 1, 1, 1}};
  std::array<double, 12> srow{{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}};
  int xyzt_units = 10, intent_code = 0;
  std::string descrip = "fixture", magic; // magic: "" for n+1 / n+2

  // NIfTI-1 (348 bytes) offsets and widths, or NIfTI-2 (540 bytes).
  std::string header() const
  {
    const bool two = version == 2;
    std::string h(two ? 540 : 348, '\0');
    const int fi = two ? 8 : 4; // floats
    place(h, 0, int_bytes(two ? 540 : 348, 4, big));
    place(h, two ? 4 : 344, magic.empty() ? (two ? std::string("n+2\0\r\n\032\n", 8) : std::string("n+1\0", 4)) : magic);
    for(std::size_t i = 0; i < 8; ++i)
      place(h, (two ? 16 : 40) + i * (two ? 8 : 2), int_bytes(i < dim.size() ? dim[i] : 1, two ? 8 : 2, big));
    place(h, two ? 12 : 70, int_bytes(datatype, 2, big));
    place(h, two ? 14 : 72, int_bytes(bitpix, 2, big));
    for(std::size_t i = 0; i < 8; ++i)
      place(h, (two ? 104 : 76) + i * std::size_t(fi), float_bytes(pixdim[i], fi, big));
    const double offset = std::isnan(vox_offset) ? (two ? 544 : 352) : vox_offset;
    place(h, two ? 168 : 108, two ? int_bytes(std::int64_t(offset), 8, big) : float_bytes(offset, 4, big));
    place(h, two ? 176 : 112, float_bytes(slope, fi, big));
    place(h, two ? 184 : 116, float_bytes(inter, fi, big));
    place(h, two ? 240 : 148, descrip);
    place(h, two ? 344 : 252, int_bytes(qform_code, two ? 4 : 2, big));
    place(h, two ? 348 : 254, int_bytes(sform_code, two ? 4 : 2, big));
    for(std::size_t i = 0; i < 3; ++i) {
      place(h, (two ? 352 : 256) + i * std::size_t(fi), float_bytes(quatern[i], fi, big));
      place(h, (two ? 376 : 268) + i * std::size_t(fi), float_bytes(qoffset[i], fi, big));
    }
    for(std::size_t i = 0; i < 12; ++i)
      place(h, (two ? 400 : 280) + i * std::size_t(fi), float_bytes(srow[i], fi, big));
    if(two) {
      place(h, 500, int_bytes(xyzt_units, 4, big));
      place(h, 504, int_bytes(intent_code, 4, big));
    } else {
      h[123] = char(xyzt_units);
      place(h, 68, int_bytes(intent_code, 2, big));
    }
    return h;
  }

  // A single-file image: header, extension bytes, padding, data.
  std::string file(const std::string& data) const
  {
    const std::string h = header();
    const std::size_t offset = std::isnan(vox_offset) ? h.size() + 4 : std::size_t(std::max(vox_offset, 0.0));
    std::string f = h + std::string(offset > h.size() ? offset - h.size() : 0, '\0');
    return f.substr(0, std::max(offset, h.size())) + data;
  }
};

inline int nifti_code(Kind k)
{
  static const int codes[] = {256, 2, 4, 512, 8, 768, 1024, 1280, 0, 16, 64};
  return codes[int(k)];
}

// ---------------------------------------------------------------- TIFF

// One tag of a TIFF directory: SHORT (3), LONG (4) or RATIONAL (5) values,
// or an ASCII (2) string.
struct Tiff_tag
{
  std::uint16_t tag, type;
  std::vector<std::uint32_t> values; // RATIONAL: numerator, denominator pairs
  std::string text;
};

// A page: its tags (StripOffsets, 273, are filled in) and its strips' bytes.
struct Tiff_page_fixture
{
  std::vector<Tiff_tag> tags;
  std::vector<std::string> strips;
};

// The tags of a page of `width` x `height` samples of `bits` and SampleFormat
// `format`, one strip per `rows_per_strip` rows (StripByteCounts from `strips`).
inline std::vector<Tiff_tag> tiff_basic_tags(std::uint32_t width, std::uint32_t height, std::uint16_t bits,
                                             std::uint16_t format, std::uint32_t rows_per_strip,
                                             const std::vector<std::string>& strips, std::uint16_t spp = 1)
{
  std::vector<std::uint32_t> counts;
  for(const std::string& s : strips)
    counts.push_back(std::uint32_t(s.size()));
  return {{256, 4, {width}, ""},         {257, 4, {height}, ""},         {258, 3, std::vector<std::uint32_t>(spp, bits), ""},
          {259, 3, {1}, ""},             {262, 3, {1}, ""},              {277, 3, {spp}, ""},
          {278, 4, {rows_per_strip}, ""}, {279, 4, counts, ""},          {339, 3, std::vector<std::uint32_t>(spp, format), ""}};
}

// A little-endian TIFF of `pages`: header, then each page's strips and its
// directory (tags sorted, values that do not fit in 4 bytes after it).
inline std::string tiff_file(const std::vector<Tiff_page_fixture>& pages)
{
  std::string f = "II*";
  f += '\0';
  f += int_bytes(0, 4, false); // first directory offset, set below
  std::size_t link = 4;        // where the offset of the next directory goes
  for(const Tiff_page_fixture& page : pages) {
    std::vector<std::uint32_t> offsets;
    for(const std::string& s : page.strips) {
      offsets.push_back(std::uint32_t(f.size()));
      f += s;
    }
    std::vector<Tiff_tag> tags = page.tags;
    tags.push_back({273, 4, offsets, ""});
    std::sort(tags.begin(), tags.end(), [](const Tiff_tag& a, const Tiff_tag& b) { return a.tag < b.tag; });
    if(f.size() % 2)
      f += '\0';
    place(f, link, int_bytes(std::int64_t(f.size()), 4, false));
    const std::size_t ifd = f.size(), after = ifd + 2 + 12 * tags.size() + 4;
    std::string entries = int_bytes(std::int64_t(tags.size()), 2, false), extra;
    for(const Tiff_tag& t : tags) {
      std::string value;
      std::uint32_t count = 0;
      if(t.type == 2) {
        value = t.text + '\0';
        count = std::uint32_t(value.size());
      } else {
        for(std::uint32_t v : t.values)
          value += int_bytes(v, t.type == 3 ? 2 : 4, false);
        count = std::uint32_t(t.type == 5 ? t.values.size() / 2 : t.values.size());
      }
      entries += int_bytes(t.tag, 2, false) + int_bytes(t.type, 2, false) + int_bytes(count, 4, false);
      if(value.size() <= 4)
        entries += value + std::string(4 - value.size(), '\0');
      else {
        entries += int_bytes(std::int64_t(after + extra.size()), 4, false);
        extra += value + (value.size() % 2 ? std::string(1, '\0') : std::string());
      }
    }
    f += entries;
    link = f.size();
    f += int_bytes(0, 4, false) + extra;
  }
  return f;
}

// A page of `values` of kind `k` (x fastest), in strips of `rows` rows.
inline Tiff_page_fixture tiff_page(Kind k, std::uint32_t width, std::uint32_t height, const std::vector<double>& values,
                                   std::uint32_t rows)
{
  Tiff_page_fixture p;
  const std::string all = encode(k, values, false);
  const std::size_t row = std::size_t(width) * std::size_t(kind_bytes(k));
  for(std::uint32_t y = 0; y < height; y += rows)
    p.strips.push_back(all.substr(y * row, std::min<std::size_t>(rows, height - y) * row));
  const std::uint16_t format = k == Kind::float16 || k == Kind::float32 || k == Kind::float64 ? 3
                               : (k == Kind::int8 || k == Kind::int16 || k == Kind::int32 || k == Kind::int64) ? 2
                                                                                                              : 1;
  p.tags = tiff_basic_tags(width, height, std::uint16_t(8 * kind_bytes(k)), format, rows, p.strips);
  return p;
}

} // namespace fixtures

#endif // TOPOSIMP_TEST_SUPPORT_FORMAT_FIXTURES_H
