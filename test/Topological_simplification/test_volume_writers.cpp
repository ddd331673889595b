// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// write_volume(): every format and every sample type it has written and read
// back with the same values and, where the format holds it, the same
// geometry; the sample type rule; NIfTI metadata and voxel order written back
// unchanged; what each format reports lost; the writers' errors.

#include "support/format_fixtures.h"

#include <CGAL/Topological_simplification/shapes/io/read_volume.h>
#include <CGAL/Topological_simplification/shapes/io/write_volume.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

namespace TS = CGAL::Topological_simplification;
using fixtures::Kind;

namespace {

std::string in(const std::string& dir, const std::string& name) { return dir + "/" + name; }

// A volume of every kind's interesting values, with a frame that every
// float32 field holds exactly: spacing, origin, and a permuted direction
// (index x along world y, index y along world -x).
TS::Scalar_volume framed_volume(Kind k, std::array<std::uint64_t, 3> size = {{5, 4, 3}})
{
  TS::Scalar_volume v;
  v.size = size;
  v.dimension = size[2] == 1 ? 2 : 3;
  v.values = fixtures::pattern(k, std::size_t(size[0] * size[1] * size[2]));
  v.source_type = fixtures::kind_name(k);
  v.spacing = {{0.5, 2, 1.25}};
  v.origin = {{1, -2, 3.5}};
  v.direction = {{0, -1, 0, 1, 0, 0, 0, 0, 1}};
  return v;
}

struct Format
{
  const char* name;
  std::vector<Kind> kinds;
  bool origin, spacing, direction, two_d;
};

const std::vector<Kind> all_but_half = {Kind::int8,  Kind::uint8,  Kind::int16,   Kind::uint16, Kind::int32,
                                        Kind::uint32, Kind::int64, Kind::uint64, Kind::float32, Kind::float64};

std::vector<Format> formats()
{
  std::vector<Kind> npy = all_but_half;
  npy.push_back(Kind::float16);
  const std::vector<Kind> tiff = all_but_half;
  return {{".nrrd", all_but_half, true, true, true, false},
          {".nhdr", all_but_half, true, true, true, false},
          {".mha", all_but_half, true, true, true, false},
          {".mhd", all_but_half, true, true, true, false},
          {".npy", npy, false, false, false, true},
          {".mrc", {Kind::int8, Kind::int16, Kind::uint16, Kind::float32, Kind::float16}, true, true, false, false},
          {".vti", all_but_half, true, true, true, false},
          {".vtk", all_but_half, true, true, false, false},
          {".nii", all_but_half, true, true, true, true},
          {".nii.gz", all_but_half, true, true, true, true},
          {".hdr", all_but_half, true, true, true, true},
          {".hdr.gz", all_but_half, true, true, true, true},
          {".tif", tiff, false, true, false, true}};
}

std::size_t wrong_values(const TS::Scalar_volume& v, const std::vector<double>& values)
{
  if(v.values.size() != values.size())
    return values.size() + 1;
  std::size_t wrong = 0;
  for(std::size_t n = 0; n < values.size(); ++n)
    wrong += !(v.values[n] == values[n]);
  return wrong;
}

template <class F>
void check_write_error(F&& write, const std::string& path, const std::string& needle)
{
  INFO(path << ": expecting '" << needle << "'");
  try {
    write();
    FAIL("no error");
  } catch(const TS::Volume_write_error& e) {
    const std::string m = e.what();
    INFO("message: " << m);
    CHECK(m.find(std::filesystem::path(path).filename().string()) != std::string::npos);
    CHECK(m.find(needle) != std::string::npos);
    CHECK(m.find('\n') == std::string::npos);
  }
  CHECK(!std::filesystem::exists(path));
}

} // namespace

TEST_CASE("write_volume: every format, every type, values and geometry read back", "[io][write]")
{
  const std::string dir = fixtures::scratch_dir("write_roundtrip");
  for(const Format& f : formats())
    for(Kind k : f.kinds)
      for(TS::Volume_compression c : {TS::Volume_compression::none, TS::Volume_compression::deflate}) {
        const bool flat = k == Kind::uint16 && f.two_d; // a 2D volume where the format keeps it 2D
        const TS::Scalar_volume v = framed_volume(k, flat ? std::array<std::uint64_t, 3>{{6, 5, 1}}
                                                          : std::array<std::uint64_t, 3>{{5, 4, 3}});
        const std::string path = in(dir, std::string("w_") + fixtures::kind_name(k) + (c == TS::Volume_compression::none ? "" : "_z") + f.name);
        INFO(path);
        TS::Volume_write_options o;
        o.compression = c;
        const TS::Volume_write_report r = TS::write_volume(path, v, o);
        CHECK(TS::sample_type_name(r.type) == std::string(fixtures::kind_name(k)));
        const TS::Scalar_volume w = TS::read_volume(path);
        CHECK(w.source_type == fixtures::kind_name(k));
        CHECK(w.size == v.size);
        CHECK(w.dimension == (f.two_d ? v.dimension : 3));
        CHECK(wrong_values(w, v.values) == 0);
        CHECK(w.origin == (f.origin ? v.origin : std::array<double, 3>{{0, 0, 0}}));
        CHECK(w.spacing == (f.spacing ? v.spacing : std::array<double, 3>{{1, 1, 1}}));
        CHECK(w.direction == (f.direction ? v.direction : std::array<double, 9>{{1, 0, 0, 0, 1, 0, 0, 0, 1}}));
        // The report names exactly what the format dropped.
        std::vector<std::string> lost;
        if(!f.origin)
          lost.push_back("origin");
        if(!f.spacing)
          lost.push_back("spacing");
        if(!f.direction)
          lost.push_back("direction");
        CHECK(r.lost == lost);
      }
}

TEST_CASE("write_volume: rotated frames and doubles that float32 does not hold", "[io][write]")
{
  const std::string dir = fixtures::scratch_dir("write_frames");
  TS::Scalar_volume v = framed_volume(Kind::float64);
  const double c = std::cos(0.3), s = std::sin(0.3);
  v.direction = {{c, -s, 0, s, c, 0, 0, 0, 1}};
  v.spacing = {{0.3, 1.1, 2.7}};
  v.origin = {{-17.123456789, 0.1, 1e-3}};
  for(const char* name : {"r.nrrd", "r.mha", "r.vti"}) {
    INFO(name);
    TS::write_volume(in(dir, name), v);
    const TS::Scalar_volume w = TS::read_volume(in(dir, name));
    CHECK(w.origin == v.origin);
    for(std::size_t i = 0; i < 3; ++i)
      CHECK(w.spacing[i] == Approx(v.spacing[i]).epsilon(1e-15));
    for(std::size_t i = 0; i < 9; ++i)
      CHECK(w.direction[i] == Approx(v.direction[i]).epsilon(1e-15).margin(1e-16));
    CHECK(wrong_values(w, v.values) == 0);
  }
  // NIfTI-2 holds doubles; NIfTI-1 rounds the frame to float32.
  for(int version : {1, 2}) {
    TS::Volume_write_options o;
    o.nifti_version = version;
    const std::string path = in(dir, "r" + std::to_string(version) + ".nii");
    TS::write_volume(path, v, o);
    const TS::Scalar_volume w = TS::read_volume(path);
    CHECK(w.nifti->version == version);
    const double tol = version == 2 ? 1e-14 : 1e-6;
    for(std::size_t i = 0; i < 3; ++i) {
      CHECK(w.spacing[i] == Approx(v.spacing[i]).epsilon(tol));
      CHECK(w.origin[i] == Approx(v.origin[i]).epsilon(tol).margin(tol));
    }
    for(std::size_t i = 0; i < 9; ++i)
      CHECK(w.direction[i] == Approx(v.direction[i]).epsilon(tol).margin(tol));
    CHECK(w.nifti->qform_code == 1); // a rotation: the qform holds it too
    CHECK(w.nifti->sform_code == 1);
    CHECK(wrong_values(w, v.values) == 0);
  }
  // A sheared frame: the sform only.
  v.direction = {{1, 0.5, 0, 0, 1, 0, 0, 0, 1}};
  TS::write_volume(in(dir, "shear.nii"), v);
  const TS::Scalar_volume w = TS::read_volume(in(dir, "shear.nii"));
  CHECK(w.nifti->qform_code == 0);
  CHECK(w.nifti->sform_code == 1);
  CHECK(w.direction[1] == Approx(0.5 / std::hypot(1.0, 0.5)).epsilon(1e-6)); // the columns come back unit
  CHECK(w.spacing[1] == Approx(1.1 * std::hypot(1.0, 0.5)).epsilon(1e-6));
}

TEST_CASE("write_volume: the sample type rule and forced types", "[io][write]")
{
  const std::string dir = fixtures::scratch_dir("write_types");
  TS::Scalar_volume mask = framed_volume(Kind::uint8);
  for(double& x : mask.values)
    x = x > 100 ? 1 : 0;
  // A uint8 mask stays uint8 wherever the format has uint8; MRC has int8.
  CHECK(TS::write_volume(in(dir, "m.nrrd"), mask).type == TS::Sample_type::uint8);
  CHECK(TS::write_volume(in(dir, "m.tif"), mask).type == TS::Sample_type::uint8);
  CHECK(TS::write_volume(in(dir, "m.mrc"), mask).type == TS::Sample_type::int8);
  // A volume without a source type: the narrowest type that holds the values.
  TS::Scalar_volume v = mask;
  v.source_type.clear();
  for(std::size_t i = 0; i < v.values.size(); ++i)
    v.values[i] = double(i) * 100.0 - 2000.0;
  CHECK(TS::write_volume(in(dir, "i.nrrd"), v).type == TS::Sample_type::int16);
  v.values[3] = 0.5;
  CHECK(TS::write_volume(in(dir, "f.nrrd"), v).type == TS::Sample_type::float32);
  v.values[3] = 0.1;
  CHECK(TS::write_volume(in(dir, "d.nrrd"), v).type == TS::Sample_type::float64);
  check_write_error([&] { TS::write_volume(in(dir, "d.mrc"), v); }, in(dir, "d.mrc"), "holds every value exactly");
  // A source type that cannot hold the values gives way to one that can.
  v.source_type = "uint8";
  CHECK(TS::write_volume(in(dir, "g.nrrd"), v).type == TS::Sample_type::float64);
  // Forced types: integers must hold the values; float32 rounds.
  TS::Volume_write_options o;
  o.type = TS::Sample_type::float32;
  CHECK(TS::write_volume(in(dir, "d.mrc"), v, o).type == TS::Sample_type::float32);
  CHECK(TS::read_volume(in(dir, "d.mrc")).values[3] == double(0.1f));
  o.type = TS::Sample_type::int16;
  check_write_error([&] { TS::write_volume(in(dir, "bad.nrrd"), v, o); }, in(dir, "bad.nrrd"),
                    "the value 0.1 at point (3,0,0) is not a int16");
  o.type = TS::Sample_type::float16;
  check_write_error([&] { TS::write_volume(in(dir, "half.nrrd"), mask, o); }, in(dir, "half.nrrd"), "NRRD has no float16");
  mask.values[0] = 1e300;
  o.type = TS::Sample_type::float32;
  check_write_error([&] { TS::write_volume(in(dir, "range.tif"), mask, o); }, in(dir, "range.tif"), "beyond the float32 range");
  // NumPy keeps booleans.
  TS::Scalar_volume b = framed_volume(Kind::uint8);
  for(double& x : b.values)
    x = x > 100 ? 1 : 0;
  b.source_type = "bool";
  TS::write_volume(in(dir, "b.npy"), b);
  CHECK(TS::read_volume(in(dir, "b.npy")).source_type == "bool");
}

TEST_CASE("write_volume: NIfTI metadata, scaling and voxel order written back unchanged", "[io][write][nifti]")
{
  const std::string dir = fixtures::scratch_dir("write_nifti_back");
  const std::vector<double> values = fixtures::pattern(Kind::int16, 24);
  const std::string data = fixtures::encode(Kind::int16, values, false);
  // A left-handed (LAS) sform with a flipped x axis, a qform, units, intent, scaling.
  fixtures::Nifti_fixture h;
  h.qform_code = 1;
  h.sform_code = 4;
  h.srow = {{-0.5, 0, 0, 40, 0, 2, 0, -10, 0, 0, 3, 5}};
  h.pixdim = {{-1, 0.5, 2, 3, 1, 1, 1, 1}};
  h.quatern = {{0, 1, 0}};
  h.qoffset = {{40, -10, 5}};
  h.slope = 0.5;
  h.inter = -3.25;
  h.intent_code = 1002;
  h.descrip = "a label map";
  const std::string original = h.file(data);
  fixtures::write_file(in(dir, "orig.nii"), original);
  const TS::Scalar_volume v = TS::read_volume(in(dir, "orig.nii"));
  CHECK(v.has_identity_direction()); // the x axis was reversed on reading
  TS::write_volume(in(dir, "back.nii"), v);
  const std::string back = fixtures::read_file(in(dir, "back.nii"));
  REQUIRE(back.size() == original.size());
  // Every field but the header's own bytes that the writer sets (bitpix, regular) is the
  // same, and the samples are the original bytes in the original order.
  for(auto [offset, length] : std::vector<std::pair<std::size_t, std::size_t>>{
        {40, 16}, {56, 14}, {70, 2}, {76, 32}, {108, 4}, {112, 8}, {123, 1}, {148, 80}, {252, 92}, {344, 4}})
    CHECK(back.compare(offset, length, original, offset, length) == 0);
  CHECK(back.compare(352, data.size(), data) == 0);
  // A changed grid gets a new frame with the same codes.
  TS::Scalar_volume moved = v;
  moved.origin[0] += 100;
  TS::write_volume(in(dir, "moved.nii"), moved);
  const TS::Scalar_volume m = TS::read_volume(in(dir, "moved.nii"));
  CHECK(m.origin == moved.origin);
  CHECK(m.nifti->sform_code == 4);
  CHECK(m.nifti->qform_code == 1);
  CHECK(m.nifti->intent_code == 1002);
  CHECK(wrong_values(m, v.values) == 0);
  // Values the scaling cannot store exactly are written unscaled.
  TS::Scalar_volume mask = v;
  for(double& x : mask.values)
    x = x > 0 ? 1 : 0;
  mask.source_type = "uint8";
  TS::write_volume(in(dir, "mask.nii.gz"), mask);
  const TS::Scalar_volume mk = TS::read_volume(in(dir, "mask.nii.gz"));
  CHECK(mk.source_type == "uint8");
  CHECK(mk.nifti->scl_slope == 0);
  CHECK(wrong_values(mk, mask.values) == 0);
  CHECK(mk.nifti->descrip == "a label map");
  // A pair and NIfTI-2 keep it all too.
  TS::Volume_write_options two;
  two.nifti_version = 2;
  const TS::Volume_write_report r = TS::write_volume(in(dir, "pair.hdr.gz"), v, two);
  CHECK(r.files == std::vector<std::string>{in(dir, "pair.hdr.gz"), in(dir, "pair.img.gz")});
  const TS::Scalar_volume p = TS::read_volume(in(dir, "pair.img.gz"));
  CHECK(p.nifti->version == 2);
  CHECK(p.nifti->srow == v.nifti->srow);
  CHECK(p.nifti->quatern == v.nifti->quatern);
  CHECK(p.nifti->scl_slope == 0.5);
  CHECK(wrong_values(p, v.values) == 0);
  CHECK(p.origin == v.origin);
}

TEST_CASE("write_volume: bad volumes, options and paths", "[io][write]")
{
  const std::string dir = fixtures::scratch_dir("write_bad");
  const TS::Scalar_volume good = framed_volume(Kind::int16);
  auto bad = [&](auto change) {
    TS::Scalar_volume v = good;
    change(v);
    return v;
  };
  auto fails = [&](const std::string& name, const TS::Scalar_volume& v, const std::string& needle,
                   const TS::Volume_write_options& o = {}) {
    check_write_error([&] { TS::write_volume(in(dir, name), v, o); }, in(dir, name), needle);
  };
  fails("x.xyz", good, "unknown volume format");
  fails("nan.nrrd", bad([](auto& v) { v.values[7] = std::nan(""); }), "the value at point (2,1,0) is not finite");
  fails("size.nrrd", bad([](auto& v) { v.values.pop_back(); }), "59 values for 60 points");
  fails("zero.nrrd", bad([](auto& v) { v.size[1] = 0; }), "sizes");
  fails("spacing.nrrd", bad([](auto& v) { v.spacing[2] = 0; }), "spacing or origin along axis 2");
  fails("dir.nrrd", bad([](auto& v) { v.direction = {{1, 0, 0, 1, 0, 0, 0, 0, 1}}; }), "singular");
  fails("flat.nrrd", bad([](auto& v) { v.dimension = 2; }), "size[2] = 3");
  TS::Volume_write_options o;
  o.format = "jpeg";
  fails("x.nrrd", good, "unknown format option", o);
  o = {};
  o.nifti_version = 3;
  fails("v3.nii", good, "NIfTI version 3", o);
  o.nifti_version = 1;
  fails("wide.nii", bad([](auto& v) { v.size = {{40000, 1, 1}}; v.dimension = 2; v.values.assign(40000, 1); }),
        "at most 32767", o);
  check_write_error([&] { TS::write_volume(in(dir, "no/such/folder/x.nrrd"), good); }, in(dir, "no/such/folder/x.nrrd"),
                    "cannot open the file for writing");
  check_write_error([&] { TS::write_volume(in(dir, "no/such/folder/x.tif"), good); }, in(dir, "no/such/folder/x.tif"),
                    "cannot open the file for writing");
  // Large sizes go to NIfTI-2 by themselves.
  const TS::Scalar_volume wide = bad([](auto& v) { v.size = {{40000, 1, 1}}; v.dimension = 2; v.values.assign(40000, 1); });
  TS::write_volume(in(dir, "wide.nii"), wide);
  CHECK(TS::read_volume(in(dir, "wide.nii")).nifti->version == 2);
  // The format option overrides the extension; LZW deflates outside TIFF.
  o = {};
  o.format = "metaimage";
  o.compression = TS::Volume_compression::lzw;
  TS::write_volume(in(dir, "meta.dat"), good, o);
  TS::Volume_read_options ro;
  ro.format = "metaimage";
  CHECK(wrong_values(TS::read_volume(in(dir, "meta.dat"), ro), good.values) == 0);
  CHECK(fixtures::read_file(in(dir, "meta.dat")).find("CompressedData = True") != std::string::npos);
}
