// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The NIfTI and TIFF readers on files of the independent fixture writers of
// support/format_fixtures.h (every type, both byte orders, both NIfTI
// versions, the frame rule, scaling) and on bad inputs of every kind; the
// volume writers: every format and type written and read back, the sample
// type rule, NIfTI metadata written back unchanged, and their errors.

#include "support/format_fixtures.h"

#include <CGAL/Topological_simplification/shapes/io/read_volume.h>
#include <CGAL/Topological_simplification/shapes/io/write_volume.h>

#include <catch2/catch.hpp>

#include <tiffio.h>

#include <cmath>
#include <filesystem>
#include <random>

namespace TS = CGAL::Topological_simplification;
using fixtures::Kind;

namespace {

const Kind nifti_kinds[] = {Kind::int8,  Kind::uint8,  Kind::int16,   Kind::uint16, Kind::int32,
                            Kind::uint32, Kind::int64, Kind::uint64, Kind::float32, Kind::float64};

std::string in_dir(const std::string& dir, const std::string& name) { return dir + "/" + name; }

std::string written(const std::string& dir, const std::string& name, const std::string& bytes)
{
  fixtures::write_file(in_dir(dir, name), bytes);
  return in_dir(dir, name);
}

std::size_t wrong_values(const TS::Scalar_volume& v, const std::vector<double>& values)
{
  if(v.values.size() != values.size())
    return values.size() + 1;
  std::size_t wrong = 0;
  for(std::size_t n = 0; n < values.size(); ++n)
    wrong += !(v.values[n] == values[n]) || std::signbit(v.values[n]) != std::signbit(values[n]);
  return wrong;
}

// `f()` throws an exception of type E whose one-line message names `file`
// and contains `needle`.
template <class E, class F>
void check_throws(F&& f, const std::string& file, const std::string& needle)
{
  INFO("file " << file << ", expecting '" << needle << "'");
  try {
    f();
    FAIL("no error");
  } catch(const E& e) {
    const std::string m = e.what();
    INFO("message: " << m);
    CHECK(m.rfind("Topological_simplification: ", 0) == 0);
    CHECK(m.find(std::filesystem::path(file).filename().string()) != std::string::npos);
    CHECK(m.find('\n') == std::string::npos);
    CHECK(m.find(needle) != std::string::npos);
  }
}

void check_read_error(const std::string& path, const std::string& needle, const TS::Volume_read_options& o = {})
{
  check_throws<TS::Volume_read_error>([&] { TS::read_volume(path, o); }, path, needle);
}

// Truncations and random damage of a valid file: a volume or a
// Volume_read_error naming the file, never another exception or a crash.
void damage(const std::string& dir, const std::string& name, const std::string& bytes, int flips = 120)
{
  const std::string path = in_dir(dir, name);
  auto read = [&] {
    try {
      const TS::Scalar_volume v = TS::read_volume(path);
      CHECK(v.values.size() == v.number_of_voxels());
    } catch(const TS::Volume_read_error& e) {
      const std::string m = e.what();
      if(m.find(name) == std::string::npos || m.find('\n') != std::string::npos)
        FAIL("bad message: " << m);
    }
  };
  for(std::size_t c = 0; c < 24; ++c) {
    fixtures::write_file(path, bytes.substr(0, bytes.size() * c / 24));
    read();
  }
  std::mt19937 rng(2026);
  for(int t = 0; t < flips; ++t) {
    std::string b = bytes;
    for(int i = 0, n = 1 + int(rng() % 4); i < n; ++i)
      b[rng() % std::min<std::size_t>(b.size(), 600)] = char(rng());
    fixtures::write_file(path, b);
    read();
  }
}

} // namespace

// ============================================================== NIfTI reader

TEST_CASE("NIfTI: every type, both byte orders, versions 1 and 2, .nii .nii.gz .hdr/.img", "[io][nifti]")
{
  const std::string dir = fixtures::scratch_dir("nifti_types");
  for(Kind k : nifti_kinds)
    for(int version : {1, 2})
      for(bool big : {false, true}) {
        const std::vector<double> values = fixtures::pattern(k, 24);
        const std::string data = fixtures::encode(k, values, big);
        fixtures::Nifti_fixture h;
        h.version = version;
        h.big = big;
        h.datatype = fixtures::nifti_code(k);
        h.bitpix = 8 * fixtures::kind_bytes(k);
        const std::string name = std::string("v") + std::to_string(version) + (big ? "be_" : "le_") + fixtures::kind_name(k);
        INFO(name);
        const std::string single = written(dir, name + ".nii", h.file(data));
        written(dir, name + "z.nii.gz", fixtures::deflate_bytes(h.file(data), true));
        h.magic = version == 2 ? std::string("ni2\0\r\n\032\n", 8) : std::string("ni1\0", 4);
        h.vox_offset = 0;
        written(dir, name + "p.hdr", h.header());
        written(dir, name + "p.img", data);
        written(dir, name + "q.hdr.gz", fixtures::deflate_bytes(h.header(), true));
        written(dir, name + "q.img.gz", fixtures::deflate_bytes(data, true));
        for(const std::string& f : {name + ".nii", name + "z.nii.gz", name + "p.hdr", name + "p.img", name + "q.hdr.gz",
                                    name + "q.img.gz"}) {
          INFO(f);
          const TS::Scalar_volume v = TS::read_volume(in_dir(dir, f));
          CHECK(v.size == std::array<std::uint64_t, 3>{{4, 3, 2}});
          CHECK(v.dimension == 3);
          CHECK(v.source_type == fixtures::kind_name(k));
          CHECK(wrong_values(v, values) == 0);
          REQUIRE(v.nifti);
          CHECK(v.nifti->version == version);
          CHECK(v.nifti->descrip == "fixture");
          CHECK(v.nifti->xyzt_units == 10);
        }
      }
  // 2D images, and a fourth axis of size 1.
  fixtures::Nifti_fixture h;
  h.dim = {2, 5, 3, 1, 1, 1, 1, 1};
  h.datatype = 2;
  const std::vector<double> values = fixtures::pattern(Kind::uint8, 15);
  TS::Scalar_volume flat = TS::read_volume(written(dir, "flat.nii", h.file(fixtures::encode(Kind::uint8, values, false))));
  CHECK(flat.dimension == 2);
  CHECK(flat.size == std::array<std::uint64_t, 3>{{5, 3, 1}});
  CHECK(wrong_values(flat, values) == 0);
  h.dim = {4, 5, 3, 1, 1, 1, 1, 1};
  CHECK(TS::read_volume(written(dir, "fourd.nii", h.file(fixtures::encode(Kind::uint8, values, false)))).dimension == 3);
}

TEST_CASE("NIfTI: scl_slope and scl_inter, the sform > qform > pixdim frame rule", "[io][nifti]")
{
  const std::string dir = fixtures::scratch_dir("nifti_frame");
  const std::vector<double> values = fixtures::pattern(Kind::int16, 24);
  const std::string data = fixtures::encode(Kind::int16, values, false);
  SECTION("scaling")
  {
    fixtures::Nifti_fixture h;
    h.slope = 0.5;
    h.inter = -3.25;
    const TS::Scalar_volume v = TS::read_volume(written(dir, "s.nii", h.file(data)));
    std::vector<double> scaled;
    for(double x : values)
      scaled.push_back(x * 0.5 - 3.25);
    CHECK(wrong_values(v, scaled) == 0);
    CHECK(v.source_type == "int16");
    CHECK(v.nifti->scl_slope == 0.5);
    h.slope = 0; // no scaling, whatever the intercept
    h.inter = 7;
    CHECK(wrong_values(TS::read_volume(written(dir, "s0.nii", h.file(data))), values) == 0);
  }
  SECTION("pixdim only: along the world axes from the world origin")
  {
    fixtures::Nifti_fixture h;
    h.pixdim = {{1, 0.5, 2, -3, 1, 1, 1, 1}}; // a pixdim that is not positive counts as 1
    h.srow = {{9, 0, 0, 1, 0, 9, 0, 2, 0, 0, 9, 3}}; // ignored: sform_code 0
    const TS::Scalar_volume v = TS::read_volume(written(dir, "p.nii", h.file(data)));
    CHECK(v.spacing == std::array<double, 3>{{0.5, 2, 1}});
    CHECK(v.origin == std::array<double, 3>{{0, 0, 0}});
    CHECK(v.has_identity_direction());
  }
  SECTION("qform: quaternion, qoffset, pixdim, qfac")
  {
    fixtures::Nifti_fixture h;
    h.qform_code = 1;
    h.quatern = {{0, 0, 1}}; // 180 degrees about z: x and y point backwards
    h.qoffset = {{10, 20, 30}};
    h.pixdim = {{-1, 0.5, 2, 4, 1, 1, 1, 1}}; // qfac -1: z points backwards
    const TS::Scalar_volume v = TS::read_volume(written(dir, "q.nii", h.file(data)));
    // Every axis points backwards: reversed, so the frame is the identity from the far corner.
    CHECK(v.has_identity_direction());
    CHECK(v.spacing == std::array<double, 3>{{0.5, 2, 4}});
    CHECK(v.origin == std::array<double, 3>{{10 - 3 * 0.5, 20 - 2 * 2, 30 - 1 * 4}});
    CHECK(v.value(3, 2, 1) == values[0]);
    CHECK(v.nifti->qform_code == 1);
    CHECK(v.nifti->pixdim[0] == -1);
  }
  SECTION("sform first, even with a qform; a rotated sform gives a direction")
  {
    fixtures::Nifti_fixture h;
    h.qform_code = 1;
    h.qoffset = {{100, 100, 100}};
    h.sform_code = 2;
    h.srow = {{0, 2, 0, 1, 0.5, 0, 0, 2, 0, 0, 3, 3}}; // index x along world y, index y along world x
    const TS::Scalar_volume v = TS::read_volume(written(dir, "sf.nii", h.file(data)));
    CHECK(v.spacing == std::array<double, 3>{{0.5, 2, 3}});
    CHECK(v.origin == std::array<double, 3>{{1, 2, 3}});
    CHECK(v.direction == std::array<double, 9>{{0, 1, 0, 1, 0, 0, 0, 0, 1}});
    CHECK(v.nifti->sform_code == 2);
    CHECK(v.nifti->srow[1] == 2);
  }
}

TEST_CASE("NIfTI: bad inputs", "[io][nifti]")
{
  const std::string dir = fixtures::scratch_dir("nifti_bad");
  const std::string data = fixtures::encode(Kind::int16, fixtures::pattern(Kind::int16, 24), false);
  const fixtures::Nifti_fixture good;
  auto with = [&](auto change) {
    fixtures::Nifti_fixture h = good;
    change(h);
    return h;
  };
  check_read_error(written(dir, "trunc.nii", good.file(data).substr(0, 352 + 40)), "data is truncated: 48 bytes expected, 40 found");
  check_read_error(written(dir, "short.nii", good.file(data).substr(0, 200)), "header is truncated: 348 bytes expected, 200 found");
  check_read_error(written(dir, "tiny.nii", "ab"), "not a NIfTI file");
  check_read_error(written(dir, "size.nii", std::string(4, '\x7f') + good.file(data).substr(4)), "sizeof_hdr");
  check_read_error(written(dir, "analyze.hdr", with([](auto& h) { h.magic = std::string(4, '\0'); }).header()),
                   "Analyze 7.5");
  check_read_error(written(dir, "magic2.nii", with([](auto& h) { h.version = 2; h.magic = std::string("n+2\0\r\r\032\n", 8); }).file(data)),
                   "magic is damaged");
  check_read_error(written(dir, "rank0.nii", with([](auto& h) { h.dim[0] = 0; }).file(data)), "dim[0] = 0");
  check_read_error(written(dir, "rank8.nii", with([](auto& h) { h.dim[0] = 8; }).file(data)), "dim[0] = 8");
  check_read_error(written(dir, "rank1.nii", with([](auto& h) { h.dim[0] = 1; }).file(data)), "1D images");
  check_read_error(written(dir, "neg.nii", with([](auto& h) { h.dim[2] = -3; }).file(data)), "dim[2] = -3 is not a positive");
  check_read_error(written(dir, "zero.nii", with([](auto& h) { h.dim[3] = 0; }).file(data)), "dim[3] = 0");
  check_read_error(written(dir, "time.nii", with([](auto& h) { h.dim[0] = 4; h.dim[4] = 10; }).file(data)),
                   "dim[4] = 10: images of more than 3 dimensions");
  check_read_error(written(dir, "complex.nii", with([](auto& h) { h.datatype = 32; }).file(data)), "(complex) is not supported");
  check_read_error(written(dir, "c128.nii", with([](auto& h) { h.datatype = 1792; }).file(data)), "complex");
  check_read_error(written(dir, "rgb.nii", with([](auto& h) { h.datatype = 128; }).file(data)), "(RGB) is not supported");
  check_read_error(written(dir, "rgba.nii", with([](auto& h) { h.datatype = 2304; }).file(data)), "RGB");
  check_read_error(written(dir, "bit.nii", with([](auto& h) { h.datatype = 1; }).file(data)), "1-bit");
  check_read_error(written(dir, "f128.nii", with([](auto& h) { h.datatype = 1536; }).file(data)), "float128");
  check_read_error(written(dir, "unknown.nii", with([](auto& h) { h.datatype = 77; }).file(data)), "datatype 77 is not a NIfTI");
  check_read_error(written(dir, "type0.nii", with([](auto& h) { h.datatype = 0; }).file(data)), "datatype 0");
  check_read_error(written(dir, "inside.nii", with([](auto& h) { h.vox_offset = 100; }).file(data)), "vox_offset");
  check_read_error(written(dir, "frac.nii", with([](auto& h) { h.vox_offset = 352.5; }).file(data)), "not a whole number");
  check_read_error(written(dir, "negoff.hdr", with([](auto& h) { h.magic = std::string("ni1\0", 4); h.vox_offset = -8; }).header()),
                   "vox_offset");
  check_read_error(written(dir, "huge.nii", with([](auto& h) { h.dim = {3, 30000, 30000, 30000}; }).file(data)),
                   "more than the limit");
  check_read_error(written(dir, "big.nii", with([](auto& h) { h.dim = {3, 1000, 1000, 100}; }).file(data)),
                   "data is truncated: 200000000 bytes expected");
  check_read_error(written(dir, "overflow.nii", with([](auto& h) { h.version = 2; h.dim = {3, std::int64_t(1) << 40, std::int64_t(1) << 40, 2}; }).file(data)),
                   "overflow");
  check_read_error(written(dir, "gzbomb.nii.gz", fixtures::deflate_bytes(with([](auto& h) { h.dim = {3, 1000, 1000, 1000}; }).file(std::string(1 << 20, '\0')), true)),
                   "compressed data is truncated");
  check_read_error(written(dir, "gztrunc.nii.gz", fixtures::deflate_bytes(good.file(data), true).substr(0, 40)), "compressed data");
  {
    std::string gz = fixtures::deflate_bytes(good.file(data), true);
    gz[gz.size() - 6] = char(gz[gz.size() - 6] ^ 0x5A); // in the CRC32 trailer
    check_read_error(written(dir, "gzcrc.nii.gz", gz), "corrupt");
  }
  check_read_error(written(dir, "gzjunk.nii.gz", "\x1f\x8b this is not gzip"), "compressed data");
  check_read_error(written(dir, "sing.nii", with([](auto& h) { h.sform_code = 1; }).file(data)), "the sform (sform_code 1) is singular");
  {
    std::string f;
    for(int i = 0; i < 24; ++i)
      fixtures::put_sample(f, Kind::float32, i == 5 ? std::nan("") : 1.0, false);
    check_read_error(written(dir, "nan.nii", with([](auto& h) { h.datatype = 16; h.bitpix = 32; }).file(f)), "(1,1,0) is NaN");
    // Scaling that overflows (NIfTI-2 has a double slope) is refused as the infinite value it gives.
    std::string g;
    for(int i = 0; i < 24; ++i)
      fixtures::put_sample(g, Kind::float64, i == 7 ? 1e300 : 1.0, false);
    check_read_error(written(dir, "inf.nii", with([](auto& h) { h.version = 2; h.datatype = 64; h.bitpix = 64; h.slope = 1e300; }).file(g)),
                     "(3,1,0) is infinite");
  }
  // The data file of a pair is missing: the message names the header and the data file.
  written(dir, "alone.hdr", with([](auto& h) { h.magic = std::string("ni1\0", 4); h.vox_offset = 0; }).header());
  check_read_error(in_dir(dir, "alone.hdr"), "alone.img");
  check_read_error(in_dir(dir, "missing.nii"), "file not found");
  damage(dir, "damaged.nii", good.file(data));
  damage(dir, "damaged.nii.gz", fixtures::deflate_bytes(good.file(data), true));
  damage(dir, "damaged2.nii", with([](auto& h) { h.version = 2; h.big = true; }).file(data));
}

// ============================================================== TIFF reader

namespace {

// A tiled file written with libtiff itself (tiles are not in the fixture writer).
void write_tiled_tiff(const std::string& path, const std::vector<double>& values, std::uint32_t w, std::uint32_t h,
                      std::uint32_t pages, std::uint16_t compression)
{
  TIFF* t = TIFFOpen(path.c_str(), "w");
  REQUIRE(t);
  for(std::uint32_t k = 0; k < pages; ++k) {
    TIFFSetField(t, TIFFTAG_IMAGEWIDTH, w);
    TIFFSetField(t, TIFFTAG_IMAGELENGTH, h);
    TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, 16);
    TIFFSetField(t, TIFFTAG_SAMPLEFORMAT, SAMPLEFORMAT_INT);
    TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, 1);
    TIFFSetField(t, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
    TIFFSetField(t, TIFFTAG_COMPRESSION, compression);
    TIFFSetField(t, TIFFTAG_TILEWIDTH, 16);
    TIFFSetField(t, TIFFTAG_TILELENGTH, 16);
    for(std::uint32_t y = 0; y < h; y += 16)
      for(std::uint32_t x = 0; x < w; x += 16) {
        std::vector<std::int16_t> tile(256, 0);
        for(std::uint32_t r = 0; r < 16 && y + r < h; ++r)
          for(std::uint32_t c = 0; c < 16 && x + c < w; ++c)
            tile[r * 16 + c] = std::int16_t(values[(k * h + y + r) * w + x + c]);
        TIFFWriteTile(t, tile.data(), x, y, 0, 0);
      }
    TIFFWriteDirectory(t);
  }
  TIFFClose(t);
}

} // namespace

TEST_CASE("TIFF: every type, pages, strips and tiles, compression, spacing", "[io][tiff]")
{
  const std::string dir = fixtures::scratch_dir("tiff_types");
  for(Kind k : {Kind::int8, Kind::uint8, Kind::int16, Kind::uint16, Kind::int32, Kind::uint32, Kind::int64,
                Kind::uint64, Kind::float32, Kind::float64}) {
    INFO(fixtures::kind_name(k));
    const std::vector<double> values = fixtures::pattern(k, 7 * 5 * 3);
    std::vector<fixtures::Tiff_page_fixture> pages;
    for(int z = 0; z < 3; ++z)
      pages.push_back(fixtures::tiff_page(k, 7, 5, std::vector<double>(values.begin() + 35 * z, values.begin() + 35 * (z + 1)), 2));
    const TS::Scalar_volume v = TS::read_volume(written(dir, std::string("t_") + fixtures::kind_name(k) + ".tif", fixtures::tiff_file(pages)));
    CHECK(v.size == std::array<std::uint64_t, 3>{{7, 5, 3}});
    CHECK(v.source_type == fixtures::kind_name(k));
    CHECK(wrong_values(v, values) == 0);
    CHECK(v.spacing == std::array<double, 3>{{1, 1, 1}});
    pages.resize(1);
    const TS::Scalar_volume flat = TS::read_volume(written(dir, std::string("f_") + fixtures::kind_name(k) + ".tiff", fixtures::tiff_file(pages)));
    CHECK(flat.dimension == 2);
    CHECK(wrong_values(flat, std::vector<double>(values.begin(), values.begin() + 35)) == 0);
  }
  // Half floats, read through the package's own half decoder.
  const std::vector<double> halves = fixtures::pattern(Kind::float16, 12);
  CHECK(wrong_values(TS::read_volume(written(dir, "h.tif", fixtures::tiff_file({fixtures::tiff_page(Kind::float16, 4, 3, halves, 1)}))), halves) == 0);
  // Tiles that overhang the page, uncompressed, LZW and deflate.
  const std::vector<double> values = fixtures::pattern(Kind::int16, 37 * 21 * 2);
  for(std::uint16_t c : {COMPRESSION_NONE, COMPRESSION_LZW, COMPRESSION_ADOBE_DEFLATE}) {
    const std::string path = in_dir(dir, "tiled" + std::to_string(c) + ".tif");
    write_tiled_tiff(path, values, 37, 21, 2, c);
    const TS::Scalar_volume v = TS::read_volume(path);
    CHECK(v.size == std::array<std::uint64_t, 3>{{37, 21, 2}});
    CHECK(wrong_values(v, values) == 0);
  }
  SECTION("spacing: resolution tags and ImageJ's spacing")
  {
    auto page = fixtures::tiff_page(Kind::uint8, 2, 2, {1, 2, 3, 4}, 2);
    const auto base = page.tags;
    auto file = [&](const std::string& name, std::vector<fixtures::Tiff_tag> extra) {
      page.tags = base;
      page.tags.insert(page.tags.end(), extra.begin(), extra.end());
      return TS::read_volume(written(dir, name, fixtures::tiff_file({page, page})));
    };
    const fixtures::Tiff_tag xres{282, 5, {4, 1}, ""}, yres{283, 5, {8, 2}, ""};
    CHECK(file("none.tif", {xres, yres, {296, 3, {1}, ""}}).spacing == std::array<double, 3>{{0.25, 0.25, 1}});
    CHECK(file("cm.tif", {xres, {283, 5, {2, 1}, ""}, {296, 3, {3}, ""}}).spacing == std::array<double, 3>{{0.25, 0.5, 1}});
    CHECK(file("inch.tif", {xres, yres, {296, 3, {2}, ""}}).spacing == std::array<double, 3>{{1, 1, 1}});
    CHECK(file("default.tif", {xres, yres}).spacing == std::array<double, 3>{{1, 1, 1}});
    const fixtures::Tiff_tag ij{270, 2, {}, "ImageJ=1.53t\nimages=2\nslices=2\nunit=micron\nspacing=2.5\nloop=false\n"};
    CHECK(file("ij.tif", {ij, xres, yres, {296, 3, {2}, ""}}).spacing == std::array<double, 3>{{0.25, 0.25, 2.5}});
  }
}

TEST_CASE("TIFF: bad inputs", "[io][tiff]")
{
  const std::string dir = fixtures::scratch_dir("tiff_bad");
  const std::vector<double> values = fixtures::pattern(Kind::uint16, 12);
  const fixtures::Tiff_page_fixture page = fixtures::tiff_page(Kind::uint16, 4, 3, values, 1);
  const std::string good = fixtures::tiff_file({page, page});
  auto changed = [&](std::uint16_t tag, std::vector<std::uint32_t> v) {
    fixtures::Tiff_page_fixture p = page;
    for(auto& t : p.tags)
      if(t.tag == tag)
        t.values = v;
    return p;
  };
  check_read_error(written(dir, "notatiff.tif", "hello, this is not a TIFF file"), "notatiff.tif");
  check_read_error(written(dir, "empty.tif", ""), "empty.tif");
  check_read_error(written(dir, "trunc.tif", good.substr(0, 20)), "trunc.tif");
  check_read_error(written(dir, "rgb.tif", fixtures::tiff_file({changed(277, {3})})), "3 samples per pixel");
  check_read_error(written(dir, "bits12.tif", fixtures::tiff_file({changed(258, {12})})), "12-bit samples");
  check_read_error(written(dir, "bits1.tif", fixtures::tiff_file({changed(258, {1})})), "1-bit samples");
  check_read_error(written(dir, "complex.tif", fixtures::tiff_file({changed(339, {6})})), "SampleFormat 6");
  check_read_error(written(dir, "float8.tif", fixtures::tiff_file({changed(258, {8}), changed(339, {3})})), "");
  check_read_error(written(dir, "sizes.tif", fixtures::tiff_file({page, changed(256, {5})})),
                   "page 1 is 5 x 3 uint16, page 0 is 4 x 3 uint16: all pages must have the same size");
  check_read_error(written(dir, "types.tif", fixtures::tiff_file({page, fixtures::tiff_page(Kind::int16, 4, 3, values, 1)})),
                   "same size and type");
  check_read_error(written(dir, "huge.tif", fixtures::tiff_file({changed(256, {1u << 30}), changed(256, {1u << 30})})), "");
  {
    // A huge page declared in a tiny file: refused before anything is allocated.
    fixtures::Tiff_page_fixture p = changed(256, {20000});
    for(auto& t : p.tags)
      if(t.tag == 257 || t.tag == 278)
        t.values = {20000};
    p.tags.erase(std::remove_if(p.tags.begin(), p.tags.end(), [](const auto& t) { return t.tag == 279; }), p.tags.end());
    p.tags.push_back({279, 4, {24}, ""});
    p.strips = {p.strips[0] + p.strips[1] + p.strips[2]};
    check_read_error(written(dir, "claims.tif", fixtures::tiff_file({p})), "cannot hold the 800000000 bytes");
    TS::Volume_read_options small;
    small.max_voxels = 20;
    check_read_error(written(dir, "limit.tif", good), "more than the limit of 20", small);
  }
  {
    // Strips whose bytes are cut off.
    fixtures::Tiff_page_fixture p = page;
    for(auto& t : p.tags)
      if(t.tag == 279)
        t.values[2] = 3;
    p.strips[2].resize(3);
    check_read_error(written(dir, "strip.tif", fixtures::tiff_file({page, p})), "page 1");
  }
  {
    std::string f;
    for(int i = 0; i < 12; ++i)
      fixtures::put_sample(f, Kind::float32, i == 6 ? std::nan("") : 1.0, false);
    fixtures::Tiff_page_fixture p = fixtures::tiff_page(Kind::float32, 4, 3, std::vector<double>(12, 1.0), 3);
    p.strips = {f};
    check_read_error(written(dir, "nan.tif", fixtures::tiff_file({p})), "(2,1,0) is NaN");
  }
  {
    fixtures::Tiff_page_fixture p = page;
    p.tags.push_back({270, 2, {}, "ImageJ=1.53t\nimages=2\nchannels=2\nslices=1\nhyperstack=true\n"});
    check_read_error(written(dir, "hyper.tif", fixtures::tiff_file({p, page})), "2 channels");
    p.tags.back().text = "ImageJ=1.53t\nimages=40\nslices=40\n";
    check_read_error(written(dir, "contiguous.tif", fixtures::tiff_file({p, page})), "says 40 images, the file has 2 pages");
  }
  check_read_error(in_dir(dir, "missing.tif"), "missing.tif");
  damage(dir, "damaged.tif", good, 200);
}

TEST_CASE("read_volume: NIfTI and TIFF by magic bytes and by the format option", "[io][nifti][tiff]")
{
  const std::string dir = fixtures::scratch_dir("formats_magic");
  const std::vector<double> values = fixtures::pattern(Kind::int16, 24);
  const std::string data = fixtures::encode(Kind::int16, values, false);
  fixtures::Nifti_fixture one, two;
  two.version = 2;
  CHECK(wrong_values(TS::read_volume(written(dir, "a.dat", one.file(data))), values) == 0);
  CHECK(wrong_values(TS::read_volume(written(dir, "b.dat", two.file(data))), values) == 0);
  const std::string tiff = fixtures::tiff_file({fixtures::tiff_page(Kind::int16, 4, 6, values, 2)});
  CHECK(wrong_values(TS::read_volume(written(dir, "c.dat", tiff)), values) == 0);
  TS::Volume_read_options o;
  o.format = "tiff";
  CHECK(TS::read_volume(written(dir, "d.nrrd", tiff), o).size == std::array<std::uint64_t, 3>{{4, 6, 1}});
  o.format = "nifti";
  CHECK(TS::read_volume(written(dir, "e.raw", one.file(data)), o).size == std::array<std::uint64_t, 3>{{4, 3, 2}});
  // Upper-case pairs find their other file in the same case.
  fixtures::Nifti_fixture pair;
  pair.magic = std::string("ni1\0", 4);
  pair.vox_offset = 0;
  written(dir, "UP.HDR", pair.header());
  written(dir, "UP.IMG", data);
  CHECK(wrong_values(TS::read_volume(in_dir(dir, "UP.HDR")), values) == 0);
  CHECK(wrong_values(TS::read_volume(in_dir(dir, "UP.IMG")), values) == 0);
}
