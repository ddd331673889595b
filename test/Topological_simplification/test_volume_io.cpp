// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The volume readers: every format read back from files written by the
// independent fixture writers of support/volume_fixtures.h (every type, both
// byte orders, compression, detached headers, axis orders), bad inputs of
// every kind (always a Volume_read_error naming the file, never a crash), and
// the shared data volumes (tag [data], skipped when the folder is absent).

#include "support/volume_fixtures.h"

#include <CGAL/Topological_simplification/persistence/Persistence_diagram_svg.h>
#include <CGAL/Topological_simplification/shapes/io/read_volume.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numeric>
#include <random>
#include <sstream>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace TS = CGAL::Topological_simplification;
using fixtures::Kind;

namespace {

const Kind all_kinds[] = {Kind::int8,  Kind::uint8,  Kind::int16,   Kind::uint16,  Kind::int32,  Kind::uint32,
                          Kind::int64, Kind::uint64, Kind::float16, Kind::float32, Kind::float64};

std::string join(const std::string& dir, const std::string& name) { return dir + "/" + name; }

// What a reader must return for a fixture of `dims` (x fastest) of `values`.
void check_volume(const TS::Scalar_volume& v, std::array<std::uint64_t, 3> dims, const std::vector<double>& values,
                  const std::string& type, int dimension = 3)
{
  CHECK(v.dimension == dimension);
  CHECK(v.size == dims);
  CHECK(v.source_type == type);
  REQUIRE(v.number_of_voxels() == values.size());
  REQUIRE(v.values.size() == values.size());
  std::size_t wrong = 0;
  for(std::size_t n = 0; n < values.size(); ++n)
    wrong += !(v.values[n] == values[n]);
  CHECK(wrong == 0);
}

// `read_volume(path)` must throw a Volume_read_error whose one-line message
// names the file and contains `needle`.
void check_error(const std::string& path, const std::string& needle, const TS::Volume_read_options& o = {})
{
  INFO("file " << path);
  try {
    TS::read_volume(path, o);
    FAIL("no error for " << path);
  } catch(const TS::Volume_read_error& e) {
    const std::string m = e.what();
    INFO("message: " << m);
    const TS::File_read_error& base = e; // the same one-line form as the mesh reader's errors
    // "Topological_simplification: FILE: PROBLEM", control characters shown as '?'.
    CHECK(m.rfind("Topological_simplification: ", 0) == 0);
    CHECK(m.size() == std::string("Topological_simplification: ").size() + base.file().size() + 2 + base.problem().size());
    CHECK(m.find(std::filesystem::path(path).filename().string()) != std::string::npos);
    CHECK(m.find('\n') == std::string::npos);
    CHECK(m.find(needle) != std::string::npos);
  }
}

// Reading a damaged file either succeeds or throws a Volume_read_error naming
// the file: never another exception, a crash or a hang.
void read_or_clean_error(const std::string& path, const TS::Volume_read_options& o = {})
{
  try {
    const TS::Scalar_volume v = TS::read_volume(path, o);
    CHECK(v.values.size() == v.number_of_voxels());
  } catch(const TS::Volume_read_error& e) {
    const std::string m = e.what();
    if(m.find(std::filesystem::path(path).filename().string()) == std::string::npos || m.find('\n') != std::string::npos)
      FAIL("bad message: " << m);
  }
}

// Truncations at many lengths and random byte damage of a valid file.
void damage(const std::string& dir, const std::string& name, const std::string& bytes,
            const TS::Volume_read_options& o = {}, int flips = 150)
{
  const std::string path = join(dir, name);
  std::vector<std::size_t> cuts = {0, 1, 2, 5, 8, 10, 11, 16, 40, 100, 200, 500, 1023, 1024, 1025};
  for(std::size_t c = 1; c < 16; ++c)
    cuts.push_back(bytes.size() * c / 16);
  cuts.push_back(bytes.size() - 1);
  for(std::size_t c : cuts) {
    if(c >= bytes.size())
      continue;
    fixtures::write_file(path, bytes.substr(0, c));
    read_or_clean_error(path, o);
  }
  std::mt19937 rng(12345);
  const std::size_t head = std::min<std::size_t>(bytes.size(), 1100);
  for(int t = 0; t < flips; ++t) {
    std::string b = bytes;
    const int n = 1 + int(rng() % 4);
    for(int i = 0; i < n; ++i) {
      const std::size_t at = rng() % head; // mostly headers: that is where parsing happens
      b[at] = char(rng() % 3 == 0 ? "0123456789 -\n:=("[rng() % 16] : char(rng()));
    }
    fixtures::write_file(path, b);
    read_or_clean_error(path, o);
  }
}

std::string nrrd_header(const std::string& type, const std::string& encoding, const std::string& endian,
                        const std::string& sizes, const std::string& extra = "")
{
  std::string h = "NRRD0004\n# Complete NRRD file format specification at:\n"
                  "# http://teem.sourceforge.net/nrrd/format.html\ntype: " +
                  type + "\ndimension: 3\nsizes: " + sizes + "\nencoding: " + encoding + "\n";
  if(!endian.empty())
    h += "endian: " + endian + "\n";
  return h + extra;
}

std::string metaimage_header(const std::string& type, bool msb, const std::string& dims, const std::string& data_file,
                             const std::string& extra = "")
{
  return "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = " +
         std::string(msb ? "True" : "False") + "\n" + extra + "DimSize = " + dims + "\nElementType = " + type +
         "\nElementDataFile = " + data_file + "\n";
}

} // namespace

// ============================================================== NRRD

TEST_CASE("NRRD: every type, both byte orders, raw and gzip, attached", "[io]")
{
  const std::string dir = fixtures::scratch_dir("nrrd_types");
  const std::array<std::uint64_t, 3> dims{{5, 3, 4}};
  for(Kind k : all_kinds) {
    if(k == Kind::float16)
      continue; // NRRD has no half type
    for(bool big : {false, true})
      for(const char* enc : {"raw", "gzip", "gz"})
        for(int variant : {0, 1}) {
          const std::vector<double> values = fixtures::pattern(k, 60);
          std::string data = fixtures::encode(k, values, big);
          if(std::string(enc) != "raw")
            data = fixtures::deflate_bytes(data, true);
          const std::string path = join(dir, std::string("v_") + fixtures::kind_name(k) + enc + ".nrrd");
          fixtures::write_file(path, nrrd_header(fixtures::nrrd_type_spelling(k, variant), enc,
                                                 fixtures::kind_bytes(k) > 1 ? (big ? "big" : "little") : "",
                                                 "5 3 4") + "\n" + data);
          INFO(path << " big " << big << " variant " << variant);
          check_volume(TS::read_volume(path), dims, values, fixtures::kind_name(k));
        }
  }
}

TEST_CASE("NRRD: detached header, geometry, skips, text encoding", "[io]")
{
  const std::string dir = fixtures::scratch_dir("nrrd_detached");
  const std::vector<double> values = fixtures::pattern(Kind::int16, 2 * 3 * 4);
  const std::array<std::uint64_t, 3> dims{{2, 3, 4}};
  const std::string raw = fixtures::encode(Kind::int16, values, true);

  SECTION("data file, raw and gzip, relative to the header's folder")
  {
    std::filesystem::create_directories(join(dir, "sub"));
    fixtures::write_file(join(dir, "sub/d.raw"), raw);
    fixtures::write_file(join(dir, "sub/d.raw.gz"), fixtures::deflate_bytes(raw, true));
    fixtures::write_file(join(dir, "a.nhdr"), nrrd_header("short", "raw", "big", "2 3 4", "data file: sub/d.raw\n"));
    fixtures::write_file(join(dir, "b.nhdr"), nrrd_header("short", "gzip", "big", "2 3 4", "datafile: sub/d.raw.gz\n"));
    check_volume(TS::read_volume(join(dir, "a.nhdr")), dims, values, "int16");
    check_volume(TS::read_volume(join(dir, "b.nhdr")), dims, values, "int16");
    // The data file is missing: the message names the header and the data file.
    fixtures::write_file(join(dir, "c.nhdr"), nrrd_header("short", "raw", "big", "2 3 4", "data file: nothere.raw\n"));
    check_error(join(dir, "c.nhdr"), "nothere.raw");
    // A detached header without data file.
    fixtures::write_file(join(dir, "e.nhdr"), nrrd_header("short", "raw", "big", "2 3 4"));
    check_error(join(dir, "e.nhdr"), "no data");
  }
  SECTION("space directions and origin; spacings with nan")
  {
    fixtures::write_file(join(dir, "g.nrrd"),
                         nrrd_header("short", "raw", "big", "2 3 4",
                                     "space: right-anterior-superior\nspace directions: (0.5,0,0) (0,-2,0) (0,0,3)\n"
                                     "space origin: (1.5,-2,10)\nkinds: domain domain domain\n") +
                           "\n" + raw);
    // The y axis points backwards: its 3 points come back in reverse order, from y = -2 - 2 * 2.
    TS::Scalar_volume v = TS::read_volume(join(dir, "g.nrrd"));
    CHECK(v.spacing == std::array<double, 3>{{0.5, 2, 3}});
    CHECK(v.origin == std::array<double, 3>{{1.5, -6, 10}});
    std::size_t wrong = 0;
    for(std::uint64_t k = 0; k < 4; ++k)
      for(std::uint64_t j = 0; j < 3; ++j)
        for(std::uint64_t i = 0; i < 2; ++i)
          wrong += v.value(i, 2 - j, k) != values[std::size_t(i + 2 * (j + 3 * k))];
    CHECK(wrong == 0);
    fixtures::write_file(join(dir, "h.nrrd"),
                         nrrd_header("short", "raw", "big", "2 3 4", "spacings: 0.25 nan 4\naxis mins: 1 2 3\n") + "\n" +
                           raw);
    v = TS::read_volume(join(dir, "h.nrrd"));
    CHECK(v.spacing == std::array<double, 3>{{0.25, 1, 4}});
    CHECK(v.origin == std::array<double, 3>{{1, 2, 3}});
    // A rotated frame: spacing = length of each axis vector, direction = its unit vector.
    fixtures::write_file(join(dir, "r.nrrd"),
                         nrrd_header("short", "raw", "big", "2 3 4",
                                     "space directions: (0.6,0.8,0) (-0.8,0.6,0) (0,0,1)\n") + "\n" + raw);
    v = TS::read_volume(join(dir, "r.nrrd"));
    CHECK(v.spacing[0] == Approx(1.0));
    CHECK(v.spacing[1] == Approx(1.0));
    CHECK(!v.has_identity_direction());
    const std::array<double, 9> rotation{{0.6, -0.8, 0, 0.8, 0.6, 0, 0, 0, 1}};
    for(std::size_t e = 0; e < 9; ++e)
      CHECK(v.direction[e] == Approx(rotation[e]).margin(1e-15));
  }
  SECTION("byte skip, line skip, byte skip -1, key/value pairs and CRLF")
  {
    fixtures::write_file(join(dir, "s.raw"), "junk line\nmore junk\nXYZ" + raw);
    fixtures::write_file(join(dir, "s.nhdr"),
                         nrrd_header("short", "raw", "big", "2 3 4", "line skip: 2\nbyte skip: 3\ndata file: s.raw\n"));
    check_volume(TS::read_volume(join(dir, "s.nhdr")), dims, values, "int16");
    fixtures::write_file(join(dir, "t.raw"), std::string(77, '#') + raw);
    fixtures::write_file(join(dir, "t.nhdr"),
                         nrrd_header("short", "raw", "big", "2 3 4", "byte skip: -1\ndata file: t.raw\nmy key:=a: b\n"));
    check_volume(TS::read_volume(join(dir, "t.nhdr")), dims, values, "int16");
    std::string crlf;
    for(char c : nrrd_header("short", "raw", "big", "2 3 4"))
      crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    fixtures::write_file(join(dir, "w.nrrd"), crlf + "\r\n" + raw);
    check_volume(TS::read_volume(join(dir, "w.nrrd")), dims, values, "int16");
  }
  SECTION("text encoding")
  {
    std::string text;
    for(double x : values)
      text += std::to_string(int(x)) + (text.size() % 3 ? "\n" : " ");
    fixtures::write_file(join(dir, "x.nrrd"), nrrd_header("short", "ascii", "", "2 3 4") + "\n" + text);
    check_volume(TS::read_volume(join(dir, "x.nrrd")), dims, values, "int16");
  }
}

// Rotated, permuted, sheared and flipped frames: every sample keeps its world
// position. The oracle is the header's own definition, point (i, j, k) of the
// file at o + i u0 + j u1 + k u2, computed here; each sample is found by its
// value (all distinct).
namespace {

struct Frame
{
  std::array<std::array<double, 3>, 3> axes; // world step of index axes 0, 1, 2
  std::array<double, 3> origin;
};

void check_frame(const TS::Scalar_volume& v, const Frame& f, const std::array<std::uint64_t, 3>& dims)
{
  REQUIRE(v.size == dims);
  std::size_t wrong = 0;
  double worst = 0;
  for(std::uint64_t k = 0; k < dims[2]; ++k)
    for(std::uint64_t j = 0; j < dims[1]; ++j)
      for(std::uint64_t i = 0; i < dims[0]; ++i) {
        const double x = v.value(i, j, k);
        // File sample n = i0 + d0 (j0 + d1 k0) has value n.
        const std::uint64_t n = std::uint64_t(x);
        const std::uint64_t fi = n % dims[0], fj = (n / dims[0]) % dims[1], fk = n / (dims[0] * dims[1]);
        std::array<double, 3> expected = f.origin;
        for(std::size_t c = 0; c < 3; ++c)
          expected[c] += double(fi) * f.axes[0][c] + double(fj) * f.axes[1][c] + double(fk) * f.axes[2][c];
        const std::array<double, 3> got =
          v.world_point({{v.origin[0] + double(i) * v.spacing[0], v.origin[1] + double(j) * v.spacing[1],
                          v.origin[2] + double(k) * v.spacing[2]}});
        for(std::size_t c = 0; c < 3; ++c)
          worst = std::max(worst, std::fabs(got[c] - expected[c]));
        wrong += x != double(n) ? 1 : 0;
      }
  CHECK(wrong == 0);
  CHECK(worst < 1e-12);
  for(int a = 0; a < 3; ++a)
    CHECK(v.spacing[std::size_t(a)] > 0);
}

std::string nrrd_vector(const std::array<double, 3>& u)
{
  char b[128];
  std::snprintf(b, sizeof b, "(%.17g,%.17g,%.17g)", u[0], u[1], u[2]);
  return b;
}

std::string numbers(const double* x, std::size_t n)
{
  std::string s;
  for(std::size_t i = 0; i < n; ++i) {
    char b[40];
    std::snprintf(b, sizeof b, "%s%.17g", i ? " " : "", x[i]);
    s += b;
  }
  return s;
}

} // namespace

TEST_CASE("volume frames: rotated, permuted, sheared and flipped axes in NRRD, MetaImage and VTK XML", "[io]")
{
  const std::string dir = fixtures::scratch_dir("frames");
  const std::array<std::uint64_t, 3> dims{{3, 4, 5}};
  std::vector<double> values(60);
  std::iota(values.begin(), values.end(), 0.0);
  const std::string raw = fixtures::encode(Kind::int16, values, true);
  const double c = std::cos(0.3), s = std::sin(0.3);
  const std::vector<Frame> frames = {
    {{{{{0.5, 0, 0}}, {{0, 2, 0}}, {{0, 0, 3}}}}, {{1, 2, 3}}},                // axis-aligned
    {{{{{0.5 * c, 0.5 * s, 0}}, {{-2 * s, 2 * c, 0}}, {{0, 0, 3}}}}, {{1, -2, 0.5}}}, // rotated about z
    {{{{{0, 0.5, 0}}, {{2, 0, 0}}, {{0, 0, 3}}}}, {{-1, 0, 4}}},               // x and y swapped: left-handed
    {{{{{-0.5, 0, 0}}, {{0, -2 * c, 2 * s}}, {{0, 0, 3}}}}, {{0, 0, 0}}},       // flipped, and flipped and rotated
    {{{{{0.5, 0, 0}}, {{0, 2, 0}}, {{1.5, 0, 3}}}}, {{2, 2, 2}}},              // sheared
    {{{{{-0.3, -0.4, 0}}, {{0.8, -0.6, 0}}, {{0, 0, -1}}}}, {{5, 5, 5}}},       // LPS-like with a rotation
  };
  for(std::size_t t = 0; t < frames.size(); ++t) {
    const Frame& f = frames[t];
    INFO("frame " << t);
    // NRRD: the axis vectors themselves.
    const std::string nrrd = join(dir, "f" + std::to_string(t) + ".nrrd");
    fixtures::write_file(nrrd, nrrd_header("short", "raw", "big", "3 4 5",
                                           "space: 3D-right-handed\nspace directions: " + nrrd_vector(f.axes[0]) + " " +
                                             nrrd_vector(f.axes[1]) + " " + nrrd_vector(f.axes[2]) +
                                             "\nspace origin: " + nrrd_vector(f.origin) + "\n") +
                                 "\n" + raw);
    check_frame(TS::read_volume(nrrd), f, dims);
    // MetaImage: lengths as ElementSpacing, unit vectors one after another in TransformMatrix.
    double length[3], unit[9];
    for(std::size_t a = 0; a < 3; ++a) {
      length[a] = std::sqrt(f.axes[a][0] * f.axes[a][0] + f.axes[a][1] * f.axes[a][1] + f.axes[a][2] * f.axes[a][2]);
      for(std::size_t q = 0; q < 3; ++q)
        unit[3 * a + q] = f.axes[a][q] / length[a];
    }
    const std::string mha = join(dir, "f" + std::to_string(t) + ".mha");
    fixtures::write_file(mha, metaimage_header("MET_SHORT", true, "3 4 5", "LOCAL",
                                               "TransformMatrix = " + numbers(unit, 9) + "\nOffset = " +
                                                 numbers(f.origin.data(), 3) + "\nElementSpacing = " +
                                                 numbers(length, 3) + "\n") +
                              raw);
    check_frame(TS::read_volume(mha), f, dims);
    // VTK XML: Direction row-major (column a = unit vector of axis a), and an
    // extent that starts at (1, -2, 3): point (i, j, k) of the file is at
    // Origin + Direction (Spacing * (index + start)).
    double row_major[9];
    for(std::size_t r = 0; r < 3; ++r)
      for(std::size_t a = 0; a < 3; ++a)
        row_major[3 * r + a] = unit[3 * a + r];
    const std::array<long, 6> whole{{1, 3, -2, 1, 3, 7}};
    Frame g = f; // the Origin attribute is where index 0 would be
    for(std::size_t q = 0; q < 3; ++q)
      g.origin[q] = f.origin[q] - 1 * f.axes[0][q] + 2 * f.axes[1][q] - 3 * f.axes[2][q];
    std::string vti = fixtures::vti_file(
      Kind::int16, whole, {whole},
      [&](long i, long j, long k) { return values[std::size_t(i + 3 * (j + 4 * k))]; }, fixtures::Vti_options{},
      numbers(length, 3), numbers(g.origin.data(), 3));
    const std::string identity = "Direction=\"1 0 0 0 1 0 0 0 1\"";
    REQUIRE(vti.find(identity) != std::string::npos); // the fixture's, replaced
    vti.replace(vti.find(identity), identity.size(), "Direction=\"" + numbers(row_major, 9) + "\"");
    const std::string vti_path = join(dir, "f" + std::to_string(t) + ".vti");
    fixtures::write_file(vti_path, vti);
    check_frame(TS::read_volume(vti_path), f, dims);
  }
  // The conventions spelled out: axis 0 along world y, axis 1 along world -x.
  // MetaImage lists the axis directions one after another; VTK XML's
  // Direction is row-major, its columns the axis directions.
  {
    fixtures::write_file(join(dir, "literal.mha"),
                         metaimage_header("MET_SHORT", true, "3 4 5", "LOCAL",
                                          "TransformMatrix = 0 1 0 -1 0 0 0 0 1\nElementSpacing = 2 3 4\n") + raw);
    std::string vti = fixtures::vti_file(
      Kind::int16, {{0, 2, 0, 3, 0, 4}}, {{{0, 2, 0, 3, 0, 4}}},
      [&](long i, long j, long k) { return values[std::size_t(i + 3 * (j + 4 * k))]; }, fixtures::Vti_options{},
      "2 3 4", "0 0 0");
    const std::string identity = "Direction=\"1 0 0 0 1 0 0 0 1\"";
    vti.replace(vti.find(identity), identity.size(), "Direction=\"0 -1 0 1 0 0 0 0 1\"");
    fixtures::write_file(join(dir, "literal.vti"), vti);
    for(const std::string name : {"literal.mha", "literal.vti"}) {
      INFO(name);
      const TS::Scalar_volume v = TS::read_volume(join(dir, name));
      // Sample n of the file, at index (i, j, k) = (n % 3, n / 3 % 4, n / 12), is at (-3 j, 2 i, 4 k).
      std::size_t wrong = 0;
      for(std::uint64_t k = 0; k < 5; ++k)
        for(std::uint64_t j = 0; j < 4; ++j)
          for(std::uint64_t i = 0; i < 3; ++i) {
            const std::uint64_t n = std::uint64_t(v.value(i, j, k));
            const std::array<double, 3> w =
              v.world_point({{v.origin[0] + double(i) * v.spacing[0], v.origin[1] + double(j) * v.spacing[1],
                              v.origin[2] + double(k) * v.spacing[2]}});
            wrong += w != std::array<double, 3>{{-3.0 * double(n / 3 % 4), 2.0 * double(n % 3), 4.0 * double(n / 12)}};
          }
      CHECK(wrong == 0);
    }
  }
  // A frame that is only flipped comes out as the identity, a rotated one not.
  CHECK(TS::read_volume(join(dir, "f3.nrrd")).direction[0] == 1.0);
  CHECK(TS::read_volume(join(dir, "f0.nrrd")).has_identity_direction());
  CHECK(!TS::read_volume(join(dir, "f1.mha")).has_identity_direction());
  // Linearly dependent axes and a zero direction are errors naming the file.
  fixtures::write_file(join(dir, "dep.nrrd"),
                       nrrd_header("short", "raw", "big", "3 4 5",
                                   "space directions: (1,0,0) (2,0,0) (0,0,1)\n") + "\n" + raw);
  check_error(join(dir, "dep.nrrd"), "linearly dependent");
  fixtures::write_file(join(dir, "zero.mha"), metaimage_header("MET_SHORT", true, "3 4 5", "LOCAL",
                                                               "TransformMatrix = 1 0 0 0 0 0 0 0 1\n") + raw);
  check_error(join(dir, "zero.mha"), "zero vector");
  fixtures::write_file(join(dir, "short.mha"), metaimage_header("MET_SHORT", true, "3 4 5", "LOCAL",
                                                                "TransformMatrix = 1 0 0 0 1 0\n") + raw);
  check_error(join(dir, "short.mha"), "TransformMatrix");
}

TEST_CASE("NRRD: bad inputs", "[io]")
{
  const std::string dir = fixtures::scratch_dir("nrrd_bad");
  const std::string raw = fixtures::encode(Kind::uint16, fixtures::pattern(Kind::uint16, 24), false);
  const std::string good = nrrd_header("ushort", "raw", "little", "2 3 4") + "\n" + raw;
  auto file = [&](const std::string& name, const std::string& bytes) {
    fixtures::write_file(join(dir, name), bytes);
    return join(dir, name);
  };
  check_error(file("trunc.nrrd", good.substr(0, good.size() - 10)), "data is truncated: 48 bytes expected, 38 found");
  check_error(file("magic.nrrd", "NRRX0004\n" + good.substr(9)), "not a NRRD file");
  check_error(file("huge.nrrd", nrrd_header("ushort", "raw", "little", "1000000 1000000 1000000") + "\n" + raw),
              "more than the limit");
  check_error(file("overflow.nrrd", nrrd_header("ushort", "raw", "little", "4294967296 4294967296 4294967296") + "\n"),
              "overflow");
  check_error(file("toobig.nrrd", nrrd_header("ushort", "raw", "little", "1000 1000 1000") + "\n" + raw),
              "data is truncated: 2000000000 bytes expected");
  check_error(file("zero.nrrd", nrrd_header("ushort", "raw", "little", "2 0 4") + "\n" + raw), "is 0");
  check_error(file("neg.nrrd", nrrd_header("ushort", "raw", "little", "2 -3 4") + "\n" + raw), "not a non-negative");
  check_error(file("nsizes.nrrd", nrrd_header("ushort", "raw", "little", "2 3") + "\n" + raw), "3 values expected");
  check_error(file("dim2.nrrd", "NRRD0004\ntype: ushort\ndimension: 2\nsizes: 2 3\nencoding: raw\nendian: little\n\n" + raw),
              "dimension 2 is not supported");
  check_error(file("type.nrrd", nrrd_header("block", "raw", "little", "2 3 4") + "\n" + raw), "unsupported type");
  check_error(file("enc.nrrd", nrrd_header("ushort", "bzip2", "little", "2 3 4") + "\n" + raw), "unsupported encoding");
  check_error(file("endian.nrrd", nrrd_header("ushort", "raw", "", "2 3 4") + "\n" + raw), "missing 'endian'");
  check_error(file("noenc.nrrd", "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 2 3 4\nendian: little\n\n" + raw),
              "missing 'encoding'");
  check_error(file("nodim.nrrd", "NRRD0004\ntype: ushort\nsizes: 2 3 4\nencoding: raw\nendian: little\n\n" + raw),
              "missing 'dimension'");
  check_error(file("nonl.nrrd", "NRRD0004"), "missing");
  check_error(file("garbage.nrrd", "NRRD0004\n\x01\x02\x03\xff\xfe binary\n\n"), "binary data");
  check_error(file("notfield.nrrd", "NRRD0004\nthis is not a field\n\n"), "not a 'field: value' line");
  check_error(file("kinds.nrrd", nrrd_header("ushort", "raw", "little", "2 3 4", "kinds: vector domain domain\n") + "\n" + raw),
              "axis kind 'vector'");
  check_error(file("gztrunc.nrrd", nrrd_header("ushort", "gzip", "little", "2 3 4") + "\n" +
                                     fixtures::deflate_bytes(raw, true).substr(0, 20)),
              "compressed data");
  check_error(file("gzbad.nrrd", nrrd_header("ushort", "gzip", "little", "2 3 4") + "\nthis is not gzip at all"),
              "compressed data");
  check_error(file("gzlong.nrrd", nrrd_header("ushort", "gzip", "little", "2 3 4") + "\n" +
                                    fixtures::deflate_bytes(raw + raw, true)),
              "longer than the 48 bytes");
  {
    // A damaged sample in a gzip stream: the CRC at its end catches it.
    std::string gz = fixtures::deflate_bytes(std::string(300, 'a') + raw, true);
    CHECK(TS::read_volume(file("crc0.nrrd", nrrd_header("uchar", "gzip", "", "2 2 87") + "\n" + gz)).values[299] == 'a');
    std::string bad = gz;
    bad[bad.size() - 6] = char(bad[bad.size() - 6] ^ 0x55); // in the CRC32 trailer
    check_error(file("crc.nrrd", nrrd_header("uchar", "gzip", "", "2 2 87") + "\n" + bad), "corrupt");
  }
  // A gzip bomb: 64 MB of zeros in a small stream, declared as 64 MB; and
  // declared as 1 TB, refused before any allocation.
  const std::string zeros = fixtures::deflate_bytes(std::string(64u << 20, '\0'), true);
  check_error(file("bomb.nrrd", nrrd_header("uchar", "gzip", "", "1024 1024 1024") + "\n" + zeros),
              "compressed data is truncated");
  check_error(file("bomb2.nrrd", nrrd_header("uchar", "gzip", "", "10000 10000 10000") + "\n" + zeros), "");
  std::string nan_data = raw;
  {
    std::string f;
    for(int i = 0; i < 24; ++i)
      fixtures::put_sample(f, Kind::float32, i == 7 ? 1.0 : 2.0, false);
    f[7 * 4 + 0] = 0; f[7 * 4 + 1] = 0; f[7 * 4 + 2] = char(0xC0); f[7 * 4 + 3] = char(0x7F); // quiet NaN
    check_error(file("nan.nrrd", nrrd_header("float", "raw", "little", "2 3 4") + "\n" + f), "(1,0,1) is NaN");
  }
  check_error(join(dir, "missing.nrrd"), "file not found");
  check_error(dir, "is a directory");
  damage(dir, "damaged.nrrd", good);
  damage(dir, "damagedgz.nrrd", nrrd_header("ushort", "gzip", "little", "2 3 4") + "\n" + fixtures::deflate_bytes(raw, true));
}

// ============================================================== MetaImage

TEST_CASE("MetaImage: every type, both byte orders, LOCAL, data file, compressed", "[io]")
{
  const std::string dir = fixtures::scratch_dir("mha_types");
  const std::array<std::uint64_t, 3> dims{{4, 2, 3}};
  for(Kind k : all_kinds) {
    if(k == Kind::float16)
      continue;
    for(bool msb : {false, true}) {
      const std::vector<double> values = fixtures::pattern(k, 24);
      const std::string data = fixtures::encode(k, values, msb);
      const std::string name = std::string("v_") + fixtures::kind_name(k) + (msb ? "_be" : "_le");
      INFO(name);
      fixtures::write_file(join(dir, name + ".mha"), metaimage_header(fixtures::met_type(k), msb, "4 2 3", "LOCAL") + data);
      check_volume(TS::read_volume(join(dir, name + ".mha")), dims, values, fixtures::kind_name(k));
      fixtures::write_file(join(dir, name + ".raw"), data);
      fixtures::write_file(join(dir, name + ".mhd"), metaimage_header(fixtures::met_type(k), msb, "4 2 3", name + ".raw"));
      check_volume(TS::read_volume(join(dir, name + ".mhd")), dims, values, fixtures::kind_name(k));
      const std::string z = fixtures::deflate_bytes(data, false);
      fixtures::write_file(join(dir, name + ".zraw"), z);
      fixtures::write_file(join(dir, name + "_z.mhd"),
                           metaimage_header(fixtures::met_type(k), msb, "4 2 3", name + ".zraw",
                                            "CompressedData = True\nCompressedDataSize = " + std::to_string(z.size()) + "\n"));
      check_volume(TS::read_volume(join(dir, name + "_z.mhd")), dims, values, fixtures::kind_name(k));
      fixtures::write_file(join(dir, name + "_z.mha"),
                           metaimage_header(fixtures::met_type(k), msb, "4 2 3", "LOCAL", "CompressedData = True\n") + z);
      check_volume(TS::read_volume(join(dir, name + "_z.mha")), dims, values, fixtures::kind_name(k));
    }
  }
}

TEST_CASE("MetaImage: geometry, ElementByteOrderMSB, HeaderSize, text data", "[io]")
{
  const std::string dir = fixtures::scratch_dir("mha_geometry");
  const std::vector<double> values = fixtures::pattern(Kind::float32, 24);
  const std::array<std::uint64_t, 3> dims{{4, 2, 3}};
  const std::string be = fixtures::encode(Kind::float32, values, true);
  fixtures::write_file(join(dir, "a.mha"), "NDims = 3\nDimSize = 4 2 3\nElementSize = 2 3 4\nOffset = -1 0.5 7\n"
                                           "ElementByteOrderMSB = True\nElementNumberOfChannels = 1\n"
                                           "TransformMatrix = 1 0 0 0 1 0 0 0 1\nElementType = MET_FLOAT\n"
                                           "ElementDataFile = LOCAL\n" + be);
  TS::Scalar_volume v = TS::read_volume(join(dir, "a.mha"));
  check_volume(v, dims, values, "float32");
  CHECK(v.spacing == std::array<double, 3>{{2, 3, 4}});
  CHECK(v.origin == std::array<double, 3>{{-1, 0.5, 7}});
  // ElementSpacing wins over ElementSize.
  fixtures::write_file(join(dir, "b.mha"), metaimage_header("MET_FLOAT", true, "4 2 3", "LOCAL",
                                                            "ElementSize = 9 9 9\nElementSpacing = 1 1 1.5\nOrigin = 1 2 3\n") + be);
  v = TS::read_volume(join(dir, "b.mha"));
  CHECK(v.spacing == std::array<double, 3>{{1, 1, 1.5}});
  CHECK(v.origin == std::array<double, 3>{{1, 2, 3}});
  // HeaderSize skips bytes of the data file; -1 means the data ends the file.
  fixtures::write_file(join(dir, "c.raw"), std::string(13, 'h') + be);
  fixtures::write_file(join(dir, "c.mhd"), metaimage_header("MET_FLOAT", true, "4 2 3", "c.raw", "HeaderSize = 13\n"));
  check_volume(TS::read_volume(join(dir, "c.mhd")), dims, values, "float32");
  fixtures::write_file(join(dir, "d.mhd"), metaimage_header("MET_FLOAT", true, "4 2 3", "c.raw", "HeaderSize = -1\n"));
  check_volume(TS::read_volume(join(dir, "d.mhd")), dims, values, "float32");
  // BinaryData = False: text samples.
  std::string text;
  for(double x : values) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g ", x);
    text += buf;
  }
  fixtures::write_file(join(dir, "e.mha"), "NDims = 3\nBinaryData = False\nDimSize = 4 2 3\nElementType = MET_FLOAT\n"
                                           "ElementDataFile = LOCAL\n" + text);
  check_volume(TS::read_volume(join(dir, "e.mha")), dims, values, "float32");
}

TEST_CASE("MetaImage: bad inputs", "[io]")
{
  const std::string dir = fixtures::scratch_dir("mha_bad");
  const std::string data = fixtures::encode(Kind::int16, fixtures::pattern(Kind::int16, 24), false);
  const std::string good = metaimage_header("MET_SHORT", false, "4 2 3", "LOCAL") + data;
  auto file = [&](const std::string& name, const std::string& bytes) {
    fixtures::write_file(join(dir, name), bytes);
    return join(dir, name);
  };
  check_error(file("trunc.mha", good.substr(0, good.size() - 1)), "data is truncated: 48 bytes expected, 47 found");
  check_error(file("huge.mha", metaimage_header("MET_SHORT", false, "100000 100000 100000", "LOCAL") + data),
              "more than the limit");
  check_error(file("big.mha", metaimage_header("MET_SHORT", false, "1000 1000 100", "LOCAL") + data), "truncated");
  check_error(file("dims.mha", metaimage_header("MET_SHORT", false, "4 2", "LOCAL") + data), "3 values expected");
  check_error(file("ndims.mha", "NDims = 4\nDimSize = 4 2 3 1\nElementType = MET_SHORT\nElementDataFile = LOCAL\n"),
              "NDims 4 is not supported");
  check_error(file("type.mha", metaimage_header("MET_FLOAT_MATRIX", false, "4 2 3", "LOCAL") + data),
              "unsupported ElementType");
  check_error(file("chan.mha", metaimage_header("MET_SHORT", false, "4 2 3", "LOCAL", "ElementNumberOfChannels = 3\n") + data),
              "ElementNumberOfChannels 3");
  check_error(file("nofile.mha", "NDims = 3\nDimSize = 4 2 3\nElementType = MET_SHORT\n"), "missing 'ElementDataFile'");
  check_error(file("notype.mha", "NDims = 3\nDimSize = 4 2 3\nElementDataFile = LOCAL\n" + data), "missing 'ElementType'");
  check_error(file("list.mhd", metaimage_header("MET_SHORT", false, "4 2 3", "LIST")), "not supported");
  check_error(file("missing.mhd", metaimage_header("MET_SHORT", false, "4 2 3", "gone.raw")), "gone.raw: file not found");
  check_error(file("garbage.mha", std::string("\x7f\x45\x4c\x46\x02\x01\x01\0\0\0", 10)), "");
  check_error(file("notkv.mha", "hello world\n"), "not a 'Key = Value' line");
  check_error(file("bool.mha", metaimage_header("MET_SHORT", false, "4 2 3", "LOCAL", "CompressedData = maybe\n") + data),
              "not True or False");
  check_error(file("z.mha", metaimage_header("MET_SHORT", false, "4 2 3", "LOCAL", "CompressedData = True\n") + data),
              "compressed data is corrupt");
  check_error(file("zsize.mha", metaimage_header("MET_SHORT", false, "4 2 3", "LOCAL",
                                                 "CompressedData = True\nCompressedDataSize = 100000\n") +
                                  fixtures::deflate_bytes(data, false)),
              "compressed data is truncated");
  check_error(file("spacing.mha", metaimage_header("MET_SHORT", false, "4 2 3", "LOCAL", "ElementSpacing = 1 0 1\n") + data),
              "spacing");
  damage(dir, "damaged.mha", good);
  damage(dir, "damagedz.mha",
         metaimage_header("MET_SHORT", false, "4 2 3", "LOCAL", "CompressedData = True\n") + fixtures::deflate_bytes(data, false));
}

// ============================================================== NumPy

TEST_CASE("NumPy: every dtype, byte orders, C and Fortran order, 2D and 3D, versions 1-3", "[io]")
{
  const std::string dir = fixtures::scratch_dir("npy_types");
  for(Kind k : all_kinds)
    for(char bo : {'<', '>', '|'}) {
      if((bo == '|') != (fixtures::kind_bytes(k) == 1))
        continue;
      for(bool fortran : {false, true})
        for(int rank : {2, 3})
          for(int major : {1, 2, 3}) {
            // x = 5, y = 3, z = 2 (2D: no z). Memory holds x fastest in both orders.
            const std::array<std::uint64_t, 3> dims{{5, 3, rank == 3 ? 2u : 1u}};
            const std::vector<double> values = fixtures::pattern(k, dims[0] * dims[1] * dims[2]);
            std::vector<std::uint64_t> shape = {5, 3};
            if(rank == 3)
              shape.push_back(2);
            if(!fortran)
              std::reverse(shape.begin(), shape.end()); // C order: (Z, Y, X)
            const std::string path = join(dir, std::string("a_") + fixtures::kind_name(k) + ".npy");
            fixtures::write_file(path, fixtures::npy_file(major, std::string(1, bo) + fixtures::npy_code(k), fortran,
                                                          shape, fixtures::encode(k, values, bo == '>')));
            INFO(fixtures::kind_name(k) << " " << bo << " fortran " << fortran << " rank " << rank << " v" << major);
            check_volume(TS::read_volume(path), dims, values, fixtures::kind_name(k), rank);
          }
    }
}

TEST_CASE("NumPy: the axis convention, spelled out", "[io]")
{
  // a[z][y][x] = 100 z + 10 y + x, saved in C order with shape (Z, Y, X) = (2, 3, 4):
  // value(i, j, k) must be a[k][j][i].
  const std::string dir = fixtures::scratch_dir("npy_axes");
  std::string data;
  for(int z = 0; z < 2; ++z)
    for(int y = 0; y < 3; ++y)
      for(int x = 0; x < 4; ++x)
        fixtures::put_sample(data, Kind::int16, 100 * z + 10 * y + x, false);
  fixtures::write_file(join(dir, "c.npy"), fixtures::npy_file(1, "<i2", false, {2, 3, 4}, data));
  const TS::Scalar_volume c = TS::read_volume(join(dir, "c.npy"));
  CHECK(c.size == std::array<std::uint64_t, 3>{{4, 3, 2}});
  CHECK(c.value(3, 0, 0) == 3);
  CHECK(c.value(0, 2, 0) == 20);
  CHECK(c.value(1, 2, 1) == 121);
  // b[x][y][z] = 100 z + 10 y + x with shape (X, Y, Z) = (4, 3, 2) in Fortran order
  // (first axis fastest): the same bytes, value(i, j, k) == b[i][j][k].
  fixtures::write_file(join(dir, "f.npy"), fixtures::npy_file(1, "<i2", true, {4, 3, 2}, data));
  const TS::Scalar_volume f = TS::read_volume(join(dir, "f.npy"));
  CHECK(f.size == std::array<std::uint64_t, 3>{{4, 3, 2}});
  CHECK(f.values == c.values);
  // 2D C order (Y, X) = (3, 4): x is the last axis.
  fixtures::write_file(join(dir, "d.npy"), fixtures::npy_file(1, "<i2", false, {3, 4}, data.substr(0, 24)));
  const TS::Scalar_volume d = TS::read_volume(join(dir, "d.npy"));
  CHECK(d.dimension == 2);
  CHECK(d.size == std::array<std::uint64_t, 3>{{4, 3, 1}});
  CHECK(d.value(2, 1) == 12);
}

TEST_CASE("NumPy: bad inputs", "[io]")
{
  const std::string dir = fixtures::scratch_dir("npy_bad");
  const std::string data = fixtures::encode(Kind::float64, fixtures::pattern(Kind::float64, 12), false);
  const std::string good = fixtures::npy_file(1, "<f8", false, {3, 4}, data);
  auto file = [&](const std::string& name, const std::string& bytes) {
    fixtures::write_file(join(dir, name), bytes);
    return join(dir, name);
  };
  check_error(file("trunc.npy", good.substr(0, good.size() - 8)), "data is truncated: 96 bytes expected, 88 found");
  check_error(file("magic.npy", "NUMPY!" + good.substr(6)), "magic");
  check_error(file("version.npy", good.substr(0, 6) + char(9) + good.substr(7)), "version 9");
  check_error(file("hdrlen.npy", good.substr(0, 8) + "\xff\xff" + good.substr(10)), "header");
  check_error(file("rank1.npy", fixtures::npy_file(1, "<f8", false, {12}, data)), "rank 1");
  check_error(file("rank4.npy", fixtures::npy_file(1, "<f8", false, {1, 1, 3, 4}, data)), "rank 4");
  check_error(file("empty.npy", fixtures::npy_file(1, "<f8", false, {0, 4}, "")), "is 0");
  check_error(file("huge.npy", fixtures::npy_file(1, "<f8", false, {100000, 100000, 100000}, data)), "limit");
  check_error(file("ovf.npy", fixtures::npy_file(1, "<f8", false, {4294967296ull, 4294967296ull, 16}, data)), "overflow");
  check_error(file("complex.npy", fixtures::npy_file(1, "<c16", false, {3, 4}, data)), "unsupported dtype");
  check_error(file("str.npy", fixtures::npy_file(1, "<U8", false, {3, 4}, data)), "unsupported dtype");
  check_error(file("nobo.npy", fixtures::npy_file(1, "|f8", false, {3, 4}, data)), "no byte order");
  {
    std::string s = "\x93NUMPY";
    s += char(1);
    s += char(0);
    const std::string dict = "{'descr': [('a', '<f4')], 'fortran_order': False, 'shape': (3, 4), }\n";
    fixtures::put_int(s, dict.size(), 2, false);
    check_error(file("struct.npy", s + dict + data), "structured");
    std::string t = "\x93NUMPY";
    t += char(1);
    t += char(0);
    const std::string bad = "{'descr': '<f8', 'fortran_order': Maybe, 'shape': (3, 4), }\n";
    fixtures::put_int(t, bad.size(), 2, false);
    check_error(file("dict.npy", t + bad + data), "True or False");
  }
  {
    std::string nan = data;
    nan[8 * 5 + 6] = char(0xF8);
    nan[8 * 5 + 7] = char(0x7F);
    check_error(file("nan.npy", fixtures::npy_file(1, "<f8", false, {3, 4}, nan)), "value at point (1,1,0) is NaN");
    std::string inf = data;
    for(int b = 0; b < 6; ++b)
      inf[b] = 0;
    inf[6] = char(0xF0);
    inf[7] = char(0x7F);
    check_error(file("inf.npy", fixtures::npy_file(1, "<f8", false, {3, 4}, inf)), "(0,0,0) is infinite");
  }
  check_error(join(dir, "missing.npy"), "file not found");
  damage(dir, "damaged.npy", good);
  damage(dir, "damaged3.npy", fixtures::npy_file(3, ">f8", true, {2, 3, 2}, fixtures::encode(Kind::float64, fixtures::pattern(Kind::float64, 12), true)));
}

// ============================================================== MRC / CCP4

TEST_CASE("MRC: modes 0, 1, 2, 6, 12, both byte orders, with and without stamp", "[io]")
{
  const std::string dir = fixtures::scratch_dir("mrc_modes");
  const std::pair<int, Kind> modes[] = {{0, Kind::int8}, {1, Kind::int16}, {2, Kind::float32}, {6, Kind::uint16},
                                        {12, Kind::float16}};
  for(const auto& [mode, kind] : modes)
    for(bool big : {false, true})
      for(bool stamp : {true, false}) {
        fixtures::Mrc_header h;
        h.n[0] = 4; h.n[1] = 3; h.n[2] = 5;
        h.mode = mode;
        h.big = big;
        h.stamp = stamp;
        h.nsymbt = 80;
        const std::vector<double> values = fixtures::pattern(kind, 60);
        const std::string path = join(dir, "m" + std::to_string(mode) + ".mrc");
        fixtures::write_file(path, fixtures::mrc_header_bytes(h) + std::string(80, 'E') + fixtures::encode(kind, values, big));
        INFO("mode " << mode << " big " << big << " stamp " << stamp);
        check_volume(TS::read_volume(path), {{4, 3, 5}}, values, fixtures::kind_name(kind));
      }
}

TEST_CASE("MRC: axis order, cell dimensions and origin", "[io]")
{
  const std::string dir = fixtures::scratch_dir("mrc_axes");
  // Columns are z, rows are x, sections are y (MAPC 3, MAPR 1, MAPS 2):
  // file sample (c, r, s) is point x = r, y = s, z = c.
  fixtures::Mrc_header h;
  h.n[0] = 2; h.n[1] = 3; h.n[2] = 4; // 2 columns (z), 3 rows (x), 4 sections (y)
  h.map[0] = 3; h.map[1] = 1; h.map[2] = 2;
  h.mode = 1;
  h.m[0] = 3; h.m[1] = 4; h.m[2] = 2; // samplings along X, Y, Z
  h.cell[0] = 6; h.cell[1] = 2; h.cell[2] = 5;
  h.start[0] = 10; h.start[1] = 20; h.start[2] = 30; // columns (z), rows (x), sections (y)
  std::string data;
  for(int s = 0; s < 4; ++s)
    for(int r = 0; r < 3; ++r)
      for(int c = 0; c < 2; ++c)
        fixtures::put_sample(data, Kind::int16, 100 * r + 10 * s + c, false); // 100 x + 10 y + z
  fixtures::write_file(join(dir, "p.map"), fixtures::mrc_header_bytes(h) + data);
  const TS::Scalar_volume v = TS::read_volume(join(dir, "p.map"));
  REQUIRE(v.size == std::array<std::uint64_t, 3>{{3, 4, 2}});
  bool all = true;
  for(int x = 0; x < 3; ++x)
    for(int y = 0; y < 4; ++y)
      for(int z = 0; z < 2; ++z)
        all = all && v.value(x, y, z) == 100 * x + 10 * y + z;
  CHECK(all);
  CHECK(v.spacing == std::array<double, 3>{{2, 0.5, 2.5}});
  CHECK(v.origin == std::array<double, 3>{{20 * 2, 30 * 0.5, 10 * 2.5}});
  // MRC2000 origin words win when non-zero.
  h.origin[0] = 1.5f; h.origin[1] = -3; h.origin[2] = 0;
  fixtures::write_file(join(dir, "o.ccp4"), fixtures::mrc_header_bytes(h) + data);
  CHECK(TS::read_volume(join(dir, "o.ccp4")).origin == std::array<double, 3>{{1.5, -3, 0}});
}

TEST_CASE("MRC: bad inputs", "[io]")
{
  const std::string dir = fixtures::scratch_dir("mrc_bad");
  fixtures::Mrc_header h;
  h.n[0] = 4; h.n[1] = 3; h.n[2] = 2;
  const std::string data = fixtures::encode(Kind::float32, fixtures::pattern(Kind::float32, 24), false);
  auto file = [&](const std::string& name, const fixtures::Mrc_header& hh, const std::string& d) {
    fixtures::write_file(join(dir, name), fixtures::mrc_header_bytes(hh) + d);
    return join(dir, name);
  };
  const std::string good = fixtures::mrc_header_bytes(h) + data;
  check_error(file("trunc.mrc", h, data.substr(0, 50)), "data is truncated: 96 bytes expected, 50 found");
  fixtures::write_file(join(dir, "short.mrc"), good.substr(0, 500));
  check_error(join(dir, "short.mrc"), "shorter than the 1024-byte");
  fixtures::Mrc_header b = h;
  b.mode = 4;
  check_error(file("mode.mrc", b, data), "unsupported mode 4");
  b = h; b.n[1] = -3;
  check_error(file("neg.mrc", b, data), "NY is -3");
  b = h; b.n[0] = b.n[1] = b.n[2] = 2000000000;
  check_error(file("huge.mrc", b, data), "overflow 64 bits");
  b = h; b.n[0] = b.n[1] = 10000; b.n[2] = 1000;
  check_error(file("big.mrc", b, data), "bytes of memory");
  b = h; b.n[0] = b.n[1] = 1000; b.n[2] = 100;
  check_error(file("big2.mrc", b, data), "data is truncated: 400000000 bytes expected, 96 found");
  b = h; b.map[0] = 1; b.map[1] = 1; b.map[2] = 3;
  check_error(file("map.mrc", b, data), "not a permutation");
  b = h; b.nsymbt = -5;
  check_error(file("nsym.mrc", b, data), "NSYMBT -5");
  b = h; b.nsymbt = 1000000;
  check_error(file("nsym2.mrc", b, data), "truncated");
  fixtures::write_file(join(dir, "noise.mrc"), std::string(2048, '\xA5'));
  check_error(join(dir, "noise.mrc"), "");
  check_error(join(dir, "missing.mrc"), "file not found");
  damage(dir, "damaged.mrc", good);
}

// ============================================================== legacy VTK

TEST_CASE("VTK: binary (big-endian) of every type and ASCII", "[io]")
{
  const std::string dir = fixtures::scratch_dir("vtk_types");
  const std::pair<const char*, Kind> types[] = {
    {"unsigned_char", Kind::uint8}, {"char", Kind::int8},     {"unsigned_short", Kind::uint16},
    {"short", Kind::int16},         {"unsigned_int", Kind::uint32}, {"int", Kind::int32},
    {"vtktypeint64", Kind::int64},  {"float", Kind::float32}, {"double", Kind::float64}};
  const std::array<std::uint64_t, 3> dims{{3, 4, 2}};
  for(const auto& [name, kind] : types) {
    const std::vector<double> values = fixtures::pattern(kind, 24);
    const std::string head = std::string("# vtk DataFile Version 3.0\ntest volume\nBINARY\nDATASET STRUCTURED_POINTS\n"
                                         "DIMENSIONS 3 4 2\nSPACING 0.5 1 2\nORIGIN 1 2 3\nPOINT_DATA 24\nSCALARS v ") +
                             name + "\nLOOKUP_TABLE default\n";
    const std::string path = join(dir, std::string("b_") + name + ".vtk");
    fixtures::write_file(path, head + fixtures::encode(kind, values, true) + "\n");
    INFO(name);
    const TS::Scalar_volume v = TS::read_volume(path);
    check_volume(v, dims, values, fixtures::kind_name(kind));
    CHECK(v.spacing == std::array<double, 3>{{0.5, 1, 2}});
    CHECK(v.origin == std::array<double, 3>{{1, 2, 3}});
  }
  // ASCII, version 1.0 layout with blank lines and ASPECT_RATIO, one component given.
  const std::vector<double> values = fixtures::pattern(Kind::float64, 24);
  std::string text = "# vtk DataFile Version 1.0\nascii test\n\nASCII\n\nDATASET STRUCTURED_POINTS\nDIMENSIONS 3 4 2\n"
                     "ASPECT_RATIO 2 2 2\nORIGIN 0 0 0\n\nPOINT_DATA 24\nSCALARS s double 1\nLOOKUP_TABLE default\n";
  for(std::size_t n = 0; n < values.size(); ++n) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g%s", values[n], n % 5 == 4 ? "\n" : " ");
    text += buf;
  }
  fixtures::write_file(join(dir, "a.vtk"), text);
  const TS::Scalar_volume v = TS::read_volume(join(dir, "a.vtk"));
  check_volume(v, dims, values, "float64");
  CHECK(v.spacing == std::array<double, 3>{{2, 2, 2}});
  // Negative spacings (flipped axes): every point keeps its position, point i of
  // a flipped axis of n points coming back as point n - 1 - i.
  {
    const std::vector<double> f = fixtures::pattern(Kind::int16, 24);
    const std::string path = join(dir, "flipped.vtk");
    fixtures::write_file(path, "# vtk DataFile Version 3.0\nflipped\nBINARY\nDATASET STRUCTURED_POINTS\n"
                               "DIMENSIONS 3 4 2\nSPACING -0.5 1 -2\nORIGIN 1 2 3\nPOINT_DATA 24\nSCALARS v short\n" +
                                 fixtures::encode(Kind::int16, f, true));
    const TS::Scalar_volume v = TS::read_volume(path);
    CHECK(v.spacing == std::array<double, 3>{{0.5, 1, 2}});
    CHECK(v.origin == std::array<double, 3>{{1 - 0.5 * 2, 2, 3 - 2 * 1}});
    std::size_t wrong = 0;
    for(std::uint64_t k = 0; k < 2; ++k)
      for(std::uint64_t j = 0; j < 4; ++j)
        for(std::uint64_t i = 0; i < 3; ++i)
          wrong += v.value(2 - i, j, 1 - k) != f[std::size_t(i + 3 * (j + 4 * k))];
    CHECK(wrong == 0);
  }
  // Without LOOKUP_TABLE (ASCII).
  const std::size_t lt = text.find("LOOKUP_TABLE default\n");
  fixtures::write_file(join(dir, "n.vtk"), text.substr(0, lt) + text.substr(lt + 21));
  check_volume(TS::read_volume(join(dir, "n.vtk")), dims, values, "float64");
}

TEST_CASE("VTK: bad inputs", "[io]")
{
  const std::string dir = fixtures::scratch_dir("vtk_bad");
  const std::string data = fixtures::encode(Kind::int16, fixtures::pattern(Kind::int16, 24), true);
  auto head = [](const std::string& dims, const std::string& pd, const std::string& scalars,
                 const std::string& dataset = "STRUCTURED_POINTS") {
    return "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET " + dataset + "\nDIMENSIONS " + dims +
           "\nPOINT_DATA " + pd + "\nSCALARS v " + scalars + "\nLOOKUP_TABLE default\n";
  };
  auto file = [&](const std::string& name, const std::string& bytes) {
    fixtures::write_file(join(dir, name), bytes);
    return join(dir, name);
  };
  const std::string good = head("3 4 2", "24", "short") + data;
  check_error(file("trunc.vtk", good.substr(0, good.size() - 3)), "data is truncated: 48 bytes expected, 45 found");
  check_error(file("magic.vtk", "# not vtk\n" + good.substr(27)), "not a legacy VTK file");
  check_error(file("grid.vtk", head("3 4 2", "24", "short", "STRUCTURED_GRID") + data), "not supported");
  check_error(file("pd.vtk", head("3 4 2", "25", "short") + data), "POINT_DATA 25 is not the number of points 24");
  check_error(file("comp.vtk", head("3 4 2", "24", "short 3") + data), "3 components");
  check_error(file("type.vtk", head("3 4 2", "24", "bit") + data), "unsupported SCALARS type");
  check_error(file("huge.vtk", head("100000 100000 100000", "1000000000000000", "short") + data), "limit");
  check_error(file("dims.vtk", head("3 4", "12", "short") + data), "3 values expected");
  check_error(file("negdims.vtk", head("3 -4 2", "24", "short") + data), "not a non-negative");
  check_error(file("nodims.vtk", "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET STRUCTURED_POINTS\nPOINT_DATA 24\n"
                                 "SCALARS v short\nLOOKUP_TABLE default\n" + data),
              "missing DIMENSIONS");
  check_error(file("vectors.vtk", "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 3 4 2\n"
                                  "POINT_DATA 24\nVECTORS v float\n" + data),
              "not supported");
  check_error(file("enc.vtk", "# vtk DataFile Version 3.0\nt\nXML\n"), "not ASCII or BINARY");
  check_error(file("short.vtk", "# vtk DataFile Version 3.0\n"), "truncated");
  check_error(file("ascii.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 3 4 2\n"
                                "POINT_DATA 24\nSCALARS v float\nLOOKUP_TABLE default\n1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23\n"),
              "data is truncated");
  check_error(file("asciibad.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 1 1 2\n"
                                   "POINT_DATA 2\nSCALARS v float\n1 x2\n"),
              "is not a number");
  check_error(file("asciinan.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 1 1 2\n"
                                   "POINT_DATA 2\nSCALARS v float\n1 nan\n"),
              "(0,0,1) is NaN");
  damage(dir, "damaged.vtk", good);
}

// ============================================================== RAW

// ============================================================== VTK XML image data

namespace {

const Kind vti_kinds[] = {Kind::int8,  Kind::uint8,  Kind::int16, Kind::uint16,  Kind::int32,
                          Kind::uint32, Kind::int64, Kind::uint64, Kind::float32, Kind::float64};

// The values of a fixture over `dims` samples, x fastest: value(i, j, k).
std::vector<double> vti_values(Kind k, std::array<std::uint64_t, 3> dims)
{
  return fixtures::pattern(k, std::size_t(dims[0] * dims[1] * dims[2]));
}

} // namespace

TEST_CASE("VTK XML: every type, every encoding, compression, header widths, byte orders", "[io]")
{
  const std::string dir = fixtures::scratch_dir("vti_types");
  const std::array<long, 6> whole{{0, 2, 0, 3, 0, 1}};
  const std::array<std::uint64_t, 3> dims{{3, 4, 2}};
  std::vector<fixtures::Vti_options> layouts(1);
  layouts[0].format = "ascii";
  for(const char* format : {"binary", "appended raw", "appended base64"})
    for(int bits = 0; bits < 64; ++bits) {
      fixtures::Vti_options o;
      const std::string f = format;
      o.format = f.substr(0, f.find(' '));
      o.encoding = f.find("base64") != std::string::npos ? "base64" : "raw";
      o.compressed = bits & 1;
      o.header64 = bits & 2;
      o.big = bits & 4;
      o.active_scalars = !(bits & 8);
      const int variant = bits >> 4; // uncompressed: one or two base64 streams; compressed: the block size
      if(!o.compressed && variant > 1)
        continue;
      if(o.compressed && variant > 2)
        continue;
      o.split_streams = !o.compressed && variant == 1;
      // Blocks of 10 bytes split samples; blocks of 8 bytes divide every array (last block full: size 0).
      o.block_bytes = !o.compressed || variant == 0 ? 32768 : variant == 1 ? 10 : 8;
      layouts.push_back(o);
    }
  REQUIRE(layouts.size() == 1 + 3 * (16 + 24));
  std::size_t files = 0;
  for(Kind kind : vti_kinds)
    for(const fixtures::Vti_options& o : layouts) {
      const std::vector<double> values = vti_values(kind, dims);
      auto value = [&](long i, long j, long k) { return values[std::size_t(i + 3 * (j + 4 * k))]; };
      const std::string path = join(dir, "v" + std::to_string(files++) + ".vti");
      fixtures::write_file(path, fixtures::vti_file(kind, whole, {whole}, value, o));
      INFO(path << ": " << fixtures::kind_name(kind) << " " << o.format << " " << o.encoding << " compressed "
                << o.compressed << " blocks of " << o.block_bytes << " header64 " << o.header64 << " big " << o.big
                << " split streams " << o.split_streams << " active scalars " << o.active_scalars);
      const TS::Scalar_volume v = TS::read_volume(path);
      check_volume(v, dims, values, fixtures::kind_name(kind));
      CHECK(v.spacing == std::array<double, 3>{{0.5, 1, 2}});
      CHECK(v.origin == std::array<double, 3>{{1, 2, 3}});
    }
  CHECK(files == 10 * 121);
}

TEST_CASE("VTK XML: pieces, extents that do not start at 0, cell data", "[io]")
{
  const std::string dir = fixtures::scratch_dir("vti_pieces");
  const Kind kind = Kind::int16;
  // Point data over WholeExtent 2..6 x -1..2 x 0..1 in three pieces that share
  // their boundary points; the origin moves to Origin + Spacing * start.
  const std::array<long, 6> whole{{2, 6, -1, 2, 0, 1}};
  const std::array<std::uint64_t, 3> dims{{5, 4, 2}};
  const std::vector<double> values = vti_values(kind, dims);
  auto value = [&](long i, long j, long k) { return values[std::size_t(i + 5 * (j + 4 * k))]; };
  const std::vector<std::array<long, 6>> pieces = {
    {{2, 4, -1, 2, 0, 1}}, {{4, 6, -1, 0, 0, 1}}, {{4, 6, 0, 2, 0, 1}}};
  for(const char* format : {"binary", "appended", "appended base64", "ascii"}) {
    fixtures::Vti_options o;
    const std::string f = format;
    o.format = f.substr(0, f.find(' '));
    o.encoding = f.find("base64") != std::string::npos ? "base64" : "raw";
    o.compressed = o.format == "appended";
    const std::string path = join(dir, "p_" + std::to_string(f.size()) + ".vti");
    fixtures::write_file(path, fixtures::vti_file(kind, whole, pieces, value, o));
    INFO(path);
    const TS::Scalar_volume v = TS::read_volume(path);
    check_volume(v, dims, values, "int16");
    CHECK(v.origin == std::array<double, 3>{{1 + 0.5 * 2, 2 - 1, 3}});
  }
  // Pieces that leave a gap.
  {
    fixtures::Vti_options o;
    const std::string path = join(dir, "gap.vti");
    fixtures::write_file(path, fixtures::vti_file(kind, whole, {pieces[0], pieces[1]}, value, o));
    check_error(path, "do not cover the WholeExtent");
    fixtures::write_file(path, fixtures::vti_file(kind, whole, {pieces[0]}, value, o));
    check_error(path, "do not cover the WholeExtent");
  }
  // Cell data: one sample per cell, at the cell centres; a flat axis keeps one layer.
  for(const std::array<long, 6>& w : {std::array<long, 6>{{0, 3, 0, 4, 0, 2}}, std::array<long, 6>{{0, 3, 0, 4, 5, 5}}}) {
    const bool flat = w[4] == w[5];
    const std::array<std::uint64_t, 3> cells{{3, 4, flat ? 1u : 2u}};
    const std::vector<double> cv = vti_values(Kind::float32, cells);
    auto cvalue = [&](long i, long j, long k) { return cv[std::size_t(i + 3 * (j + 4 * k))]; };
    fixtures::Vti_options o;
    o.cell_data = true;
    o.compressed = true;
    const std::string path = join(dir, flat ? "cells_flat.vti" : "cells.vti");
    fixtures::write_file(path, fixtures::vti_file(Kind::float32, w, {w}, cvalue, o, "1 2 4", "0 0 0"));
    INFO(path);
    const TS::Scalar_volume v = TS::read_volume(path);
    check_volume(v, cells, cv, "float32");
    CHECK(v.origin == std::array<double, 3>{{0.5, 1, flat ? 20.0 : 2.0}});
    CHECK(v.spacing == std::array<double, 3>{{1, 2, 4}});
  }
  // Cell data in two pieces (they share no cell), and a piece flat along an axis
  // along which the whole extent is not: it has no cells.
  {
    const std::array<long, 6> w{{0, 3, 0, 4, 0, 2}};
    const std::array<std::uint64_t, 3> cells{{3, 4, 2}};
    const std::vector<double> cv = vti_values(Kind::uint8, cells);
    auto cvalue = [&](long i, long j, long k) { // 0 for the flat piece's cell beyond the volume
      const std::size_t n = std::size_t(i + 3 * (j + 4 * k));
      return n < cv.size() ? cv[n] : 0.0;
    };
    fixtures::Vti_options o;
    o.cell_data = true;
    o.format = "appended";
    o.encoding = "base64";
    const std::string path = join(dir, "cells2.vti");
    fixtures::write_file(path, fixtures::vti_file(Kind::uint8, w, {{{0, 3, 0, 4, 0, 1}}, {{0, 3, 0, 4, 1, 2}}}, cvalue, o));
    check_volume(TS::read_volume(path), cells, cv, "uint8");
    fixtures::write_file(path, fixtures::vti_file(Kind::uint8, w, {w, {{0, 3, 0, 4, 2, 2}}}, cvalue, o));
    check_error(path, "is flat along axis 2: no cells there");
  }
}

TEST_CASE("VTK XML: bad inputs", "[io]")
{
  const std::string dir = fixtures::scratch_dir("vti_bad");
  const std::array<long, 6> whole{{0, 2, 0, 3, 0, 1}};
  const std::vector<double> values = vti_values(Kind::uint16, {{3, 4, 2}});
  auto value = [&](long i, long j, long k) { return values[std::size_t(i + 3 * (j + 4 * k))]; };
  fixtures::Vti_options o;
  o.compressed = true;
  o.format = "appended";
  const std::string good = fixtures::vti_file(Kind::uint16, whole, {whole}, value, o);
  auto file = [&](const std::string& name, const std::string& text) {
    fixtures::write_file(join(dir, name), text);
    return join(dir, name);
  };
  auto replaced = [&](std::string text, const std::string& from, const std::string& to) {
    const std::size_t p = text.find(from);
    REQUIRE(p != std::string::npos);
    return text.replace(p, from.size(), to);
  };
  CHECK(TS::read_volume(file("good.vti", good)).values == values);
  CHECK(TS::read_volume(file("good.dat", good)).values == values); // by magic bytes
  // The AppendedData tag across the reader's 4 MiB chunks: its '>' or the '_'
  // after it in the next chunk.
  {
    const std::size_t tag = good.find("<AppendedData"), underscore = good.find("   _") + 3;
    for(const std::size_t before : {std::size_t(5), std::size_t(20), underscore - tag, underscore - tag + 1}) {
      INFO("the chunk ends " << before << " bytes after the tag starts");
      const std::string padded = good.substr(0, tag) + std::string((std::size_t(1) << 22) - before - tag, ' ') +
                                 good.substr(tag);
      CHECK(TS::read_volume(file("padded.vti", padded)).values == values);
    }
  }
  check_error(file("poly.vti", replaced(good, "type=\"ImageData\"", "type=\"PolyData\"")), "ImageData expected");
  check_error(file("lz4.vti", replaced(good, "vtkZLibDataCompressor", "vtkLZ4DataCompressor")), "not supported");
  check_error(file("order.vti", replaced(good, "LittleEndian", "MiddleEndian")), "byte_order");
  check_error(file("htype.vti", replaced(good, "header_type=\"UInt32\"", "header_type=\"Int16\"")), "header_type");
  check_error(file("xml.vti", replaced(good, "<Piece ", "<Piece <")), "malformed XML");
  check_error(file("noxml.vti", "hello"), "malformed XML");
  check_error(file("root.vti", "<?xml version=\"1.0\"?>\n<VTKFil type=\"ImageData\"/>\n"), "no VTKFile element");
  check_error(file("extent.vti", replaced(good, "WholeExtent=\"0 2", "WholeExtent=\"2 0")), "below its start");
  check_error(file("inside.vti", replaced(good, "Extent=\"0 2 0 3 0 1\">", "Extent=\"0 3 0 3 0 1\">")),
              "not inside the WholeExtent");
  check_error(file("type.vti", replaced(good, "type=\"UInt16\" Name=\"v\"", "type=\"Bit\" Name=\"v\"")),
              "type 'Bit' is not supported");
  check_error(file("name.vti", replaced(good, "Scalars=\"v\"", "Scalars=\"w\"")), "no DataArray named");
  check_error(file("comp.vti", replaced(good, "Name=\"v\"", "Name=\"v\" NumberOfComponents=\"2\"")), "components");
  check_error(file("noapp.vti", good.substr(0, good.find("<AppendedData")) + "</VTKFile>\n"), "no AppendedData");
  check_error(file("enc.vti", replaced(good, "encoding=\"raw\"", "encoding=\"ascii85\"")), "encoding 'ascii85'");
  check_error(file("self.vti", good.substr(0, good.find("<AppendedData")) + "<AppendedData encoding=\"raw\"/>\n</VTKFile>\n"),
              "no AppendedData");
  {
    const std::string key = "Name=\"v\" format=\"appended\" offset=\"";
    const std::size_t at = good.find(key) + key.size();
    std::string far = good;
    far.replace(at, good.find('"', at) - at, "18446744073709551600");
    check_error(file("offset.vti", far), "beyond the end of the file");
  }
  check_error(file("far.vti", replaced(good, "WholeExtent=\"0 2", "WholeExtent=\"-9223372036854775807 2")),
              "beyond +-2^62");
  check_error(file("under.vti", replaced(good, "   _", "   #")), "does not start with '_'");
  check_error(file("trunc.vti", good.substr(0, good.size() - 40)), "truncated");
  {
    // A compression header that declares another size, and a damaged block.
    const std::string key = "Name=\"v\" format=\"appended\" offset=\"";
    const std::size_t data = good.find("   _") + 4 + std::stoul(good.substr(good.find(key) + key.size()));
    std::string bad = good;
    bad[data + 8] = char(bad[data + 8] + 1); // the size of the last block
    check_error(file("csize.vti", bad), "compression header");
    bad = good;
    bad[data + 16 + 4] = char(bad[data + 16 + 4] ^ 0x55); // inside the first zlib block
    check_error(file("zlib.vti", bad), "compressed data");
  }
  {
    fixtures::Vti_options b;
    const std::string binary = fixtures::vti_file(Kind::uint16, whole, {whole}, value, b);
    CHECK(TS::read_volume(file("b.vti", binary)).values == values);
    check_error(file("b64.vti", replaced(binary, "Name=\"v\" format=\"binary\">\n        ",
                                                        "Name=\"v\" format=\"binary\">\n        A")),
                "base64");
    check_error(file("count.vti", replaced(binary, "Name=\"v\" format=\"binary\"", "Name=\"v\" format=\"base85\"")), "format");
    fixtures::Vti_options a;
    a.format = "ascii";
    const std::string ascii = fixtures::vti_file(Kind::uint16, whole, {whole}, value, a);
    CHECK(TS::read_volume(file("a.vti", ascii)).values == values);
    check_error(file("few.vti", replaced(ascii, "</DataArray>\n    </PointData>", "7 </DataArray>\n    </PointData>")),
                "25 values, 24 expected");
    check_error(file("range.vti", replaced(ascii, "Name=\"v\" format=\"ascii\">\n        0",
                                           "Name=\"v\" format=\"ascii\">\n        65536")),
                "'65536', is not a uint16");
    check_error(file("frac.vti", replaced(ascii, "Name=\"v\" format=\"ascii\">\n        0",
                                          "Name=\"v\" format=\"ascii\">\n        0.5")),
                "'0.5', is not a uint16");
    check_error(file("nan.vti", replaced(ascii, "Name=\"v\" format=\"ascii\">\n        0",
                                         "Name=\"v\" format=\"ascii\">\n        nan")),
                "value 0 is NaN");
  }
  // Damage anywhere: a clean error or a volume, never a crash.
  for(std::size_t cut = 0; cut < good.size(); cut += 7)
    read_or_clean_error(file("cut.vti", good.substr(0, cut)));
  for(std::size_t at = 0; at < good.size(); at += 5) {
    std::string bad = good;
    bad[at] = char(bad[at] ^ 0x21);
    read_or_clean_error(file("flip.vti", bad));
  }
}

// ============================================================== VolVis SLC

TEST_CASE("SLC: run-length and raw slices, header, bad inputs", "[io]")
{
  const std::string dir = fixtures::scratch_dir("slc");
  const std::array<std::uint64_t, 3> dims{{37, 5, 4}};
  // Long runs and literal stretches, so that both codes and the 127 limit occur.
  std::vector<double> values(std::size_t(dims[0] * dims[1] * dims[2]));
  for(std::size_t n = 0; n < values.size(); ++n)
    values[n] = (n / 150) % 2 ? double((n * 37) % 256) : double(n < 300 ? 0 : 200);
  for(bool compressed : {true, false}) {
    const std::string path = join(dir, compressed ? "rle.slc" : "raw.slc");
    fixtures::write_file(path, fixtures::slc_file(dims, values, compressed));
    INFO(path);
    const TS::Scalar_volume v = TS::read_volume(path);
    check_volume(v, dims, values, "uint8");
    CHECK(v.spacing == std::array<double, 3>{{1, 2, 0.5}});
  }
  const std::string good = fixtures::slc_file(dims, values, true);
  auto file = [&](const std::string& name, const std::string& text) {
    fixtures::write_file(join(dir, name), text);
    return join(dir, name);
  };
  check_error(file("magic.slc", "11112" + good.substr(5)), "magic number 11111");
  check_error(file("bits.slc", "11111\n37 5 4 16" + good.substr(good.find('\n', 6))), "bits per voxel");
  check_error(file("comp.slc", "11111\n37 5 4 8\n1 1 1\n1 6 0 2\n4 3 X"), "compression 2");
  check_error(file("short.slc", "11111\n37 5"), "header is truncated");
  check_error(file("trunc.slc", good.substr(0, good.size() - 9)), "truncated");
  const std::string raw = fixtures::slc_file(dims, values, false);
  check_error(file("trunc_raw.slc", raw.substr(0, raw.size() - 1)), "slice 3 is truncated");
  check_error(file("spacing.slc", "11111\n37 5 4 8\n1 0 1\n1 6 0 1\n4 3 X"), "spacing");
  {
    // Slice 0 is 150 zeros then 35 other bytes: (127, 0), (23, 0), (0x80 | 35, ...), 0. One
    // more zero in the second run leaves no room for the literal run.
    std::string bad = good;
    const std::size_t first = bad.find('X', bad.find("4 3 X") + 5 + 36) + 1;
    REQUIRE(std::uint8_t(bad[first]) == 127);
    REQUIRE(std::uint8_t(bad[first + 2]) == 23);
    bad[first + 2] = char(24);
    check_error(file("over.slc", bad), "slice 0: the run-length data decode to more than the 185 bytes");
  }
  for(std::size_t cut = 0; cut < good.size(); cut += 11)
    read_or_clean_error(file("cut.slc", good.substr(0, cut)));
  // By magic bytes, whatever the extension.
  fixtures::write_file(join(dir, "s.dat"), good);
  CHECK(TS::read_volume(join(dir, "s.dat")).values == values);
}

TEST_CASE("RAW: every type, both byte orders, options", "[io]")
{
  const std::string dir = fixtures::scratch_dir("raw_types");
  for(Kind k : all_kinds)
    for(bool big : {false, true}) {
      const std::vector<double> values = fixtures::pattern(k, 30);
      const std::string path = join(dir, std::string("r_") + fixtures::kind_name(k) + ".raw");
      fixtures::write_file(path, std::string(7, 'H') + fixtures::encode(k, values, big));
      TS::Volume_read_options o;
      o.raw_dims = {{2, 5, 3}};
      o.raw_type = TS::sample_type_from_name(fixtures::kind_name(k));
      REQUIRE(o.raw_type);
      o.raw_endian = big ? TS::Byte_order::big : TS::Byte_order::little;
      o.raw_header_bytes = 7;
      o.raw_spacing = {{1, 2, 3}};
      o.raw_origin = {{-1, -2, -3}};
      INFO(fixtures::kind_name(k) << " big " << big);
      const TS::Scalar_volume v = TS::read_volume(path, o);
      check_volume(v, {{2, 5, 3}}, values, fixtures::kind_name(k));
      CHECK(v.spacing == o.raw_spacing);
      CHECK(v.origin == o.raw_origin);
    }
  // Another extension is RAW when raw options are given, or with format = "raw".
  TS::Volume_read_options o;
  o.raw_dims = {{2, 2, 2}};
  o.raw_type = TS::Sample_type::uint8;
  fixtures::write_file(join(dir, "v.bin"), "abcdefgh");
  CHECK(TS::read_volume(join(dir, "v.bin"), o).value(1, 1, 1) == 'h');
  o.format = "raw";
  fixtures::write_file(join(dir, "v.nrrd"), "abcdefgh");
  CHECK(TS::read_volume(join(dir, "v.nrrd"), o).value(0, 0, 0) == 'a');
}

TEST_CASE("RAW: bad inputs and missing options", "[io]")
{
  const std::string dir = fixtures::scratch_dir("raw_bad");
  fixtures::write_file(join(dir, "a.raw"), std::string(100, '\1'));
  check_error(join(dir, "a.raw"), "needs the options raw_dims X,Y,Z and raw_type");
  TS::Volume_read_options o;
  o.raw_dims = {{5, 5, 4}};
  check_error(join(dir, "a.raw"), "raw_type", o);
  o.raw_type = TS::Sample_type::uint16;
  check_error(join(dir, "a.raw"), "data is truncated: 200 bytes expected", o);
  o.raw_type = TS::Sample_type::uint8;
  o.raw_dims = {{5, 5, 3}};
  check_error(join(dir, "a.raw"), "more than the 75 bytes", o);
  o.raw_dims = {{1u << 20, 1u << 20, 1u << 20}};
  check_error(join(dir, "a.raw"), "limit", o);
  o.raw_dims = {{5, 5, 4}};
  o.raw_spacing = {{1, -0.0, 1}};
  check_error(join(dir, "a.raw"), "spacing", o);
  o.raw_spacing = {{1, 1, 1}};
  o.raw_type = TS::Sample_type::float32;
  o.raw_dims = {{5, 5, 1}};
  fixtures::write_file(join(dir, "n.raw"), std::string(96, '\0') + std::string("\0\0\xc0\x7f", 4));
  check_error(join(dir, "n.raw"), "(4,4,0) is NaN", o);
  check_error(join(dir, "missing.raw"), "file not found", o);
  o.format = "jpeg"; // (tiff is a format now)
  check_error(join(dir, "n.raw"), "unknown format option", o);
  CHECK_FALSE(TS::sample_type_from_name("uint12"));
  // Options from their command-line spellings.
  const TS::Volume_read_options c = TS::raw_read_options("68,41,59", "uint16", "big");
  CHECK(c.raw_dims == std::array<std::uint64_t, 3>{{68, 41, 59}});
  CHECK(c.raw_type == TS::Sample_type::uint16);
  CHECK(c.raw_endian == TS::Byte_order::big);
  CHECK(TS::raw_read_options("5, 7", "float32").raw_dims == std::array<std::uint64_t, 3>{{5, 7, 1}});
  CHECK_THROWS_WITH(TS::raw_read_options("5,x,7", "uint8"), Catch::Contains("--raw-dims"));
  CHECK_THROWS_WITH(TS::raw_read_options("5,0,7", "uint8"), Catch::Contains("--raw-dims"));
  CHECK_THROWS_WITH(TS::raw_read_options("5", "uint8"), Catch::Contains("--raw-dims"));
  CHECK_THROWS_WITH(TS::raw_read_options("1,2,3,4", "uint8"), Catch::Contains("--raw-dims"));
  CHECK_THROWS_WITH(TS::raw_read_options("1,2,3", "uint12"), Catch::Contains("--raw-type"));
  CHECK_THROWS_WITH(TS::raw_read_options("1,2,3", "uint8", "middle"), Catch::Contains("--raw-endian"));
}

TEST_CASE("read_volume: format by magic bytes, unknown formats", "[io]")
{
  const std::string dir = fixtures::scratch_dir("magic");
  const std::string data = fixtures::encode(Kind::uint8, fixtures::pattern(Kind::uint8, 8), false);
  fixtures::write_file(join(dir, "a.dat"), nrrd_header("uchar", "raw", "", "2 2 2") + "\n" + data);
  CHECK(TS::read_volume(join(dir, "a.dat")).size == std::array<std::uint64_t, 3>{{2, 2, 2}});
  fixtures::write_file(join(dir, "b.dat"), fixtures::npy_file(1, "|u1", false, {2, 4}, data));
  CHECK(TS::read_volume(join(dir, "b.dat")).dimension == 2);
  fixtures::write_file(join(dir, "c.dat"), "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET STRUCTURED_POINTS\n"
                                           "DIMENSIONS 2 2 2\nPOINT_DATA 8\nSCALARS v unsigned_char\n" + data);
  CHECK(TS::read_volume(join(dir, "c.dat")).number_of_voxels() == 8);
  fixtures::Mrc_header h;
  h.n[0] = 2; h.n[1] = 2; h.n[2] = 2;
  h.mode = 0;
  fixtures::write_file(join(dir, "d.dat"), fixtures::mrc_header_bytes(h) + data);
  CHECK(TS::read_volume(join(dir, "d.dat")).source_type == "int8");
  fixtures::write_file(join(dir, "e.xyz"), "hello");
  check_error(join(dir, "e.xyz"), "unknown volume format");
  fixtures::write_file(join(dir, "empty.nrrd"), "");
  check_error(join(dir, "empty.nrrd"), "not a NRRD file");
  fixtures::write_file(join(dir, "empty.mha"), "");
  check_error(join(dir, "empty.mha"), "missing");
  fixtures::write_file(join(dir, "empty.npy"), "");
  check_error(join(dir, "empty.npy"), "magic");
  fixtures::write_file(join(dir, "empty.vtk"), "");
  check_error(join(dir, "empty.vtk"), "not a legacy VTK");
  fixtures::write_file(join(dir, "empty.mrc"), "");
  check_error(join(dir, "empty.mrc"), "shorter");
}

TEST_CASE("every reader: random bytes, headers without newline, gzip members, limits", "[io]")
{
  const std::string dir = fixtures::scratch_dir("garbage");
  std::mt19937 rng(99);
  TS::Volume_read_options raw;
  raw.raw_dims = {{4, 4, 4}};
  raw.raw_type = TS::Sample_type::uint8;
  for(const char* ext : {".nrrd", ".nhdr", ".mha", ".mhd", ".npy", ".mrc", ".map", ".vtk", ".raw", ".bin"})
    for(std::size_t size : {0, 1, 7, 64, 1023, 1024, 1500, 5000}) {
      std::string b(size, '\0');
      for(char& c : b)
        c = char(rng());
      const std::string path = join(dir, std::string("g") + std::to_string(size) + ext);
      fixtures::write_file(path, b);
      read_or_clean_error(path);
      read_or_clean_error(path, raw);
    }
  // Headers cut before their first newline.
  for(const char* text : {"NRRD0004", "NRRD0004\ntype: uchar", "NDims = 3", "# vtk DataFile Version 3.0",
                          "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2"}) {
    for(const char* ext : {".nrrd", ".mha", ".vtk"}) {
      const std::string path = join(dir, std::string("h") + ext);
      fixtures::write_file(path, text);
      TS::Volume_read_options o;
      INFO(text << " as " << ext);
      CHECK_THROWS_AS(TS::read_volume(path, o), TS::Volume_read_error);
    }
  }
  // Concatenated gzip members are one stream.
  const std::vector<double> values = fixtures::pattern(Kind::uint8, 8);
  const std::string data = fixtures::encode(Kind::uint8, values, false);
  fixtures::write_file(join(dir, "m.nrrd"), nrrd_header("uchar", "gzip", "", "2 2 2") + "\n" +
                                              fixtures::deflate_bytes(data.substr(0, 3), true) +
                                              fixtures::deflate_bytes(data.substr(3), true));
  check_volume(TS::read_volume(join(dir, "m.nrrd")), {{2, 2, 2}}, values, "uint8");
  // The voxel limit of the options.
  TS::Volume_read_options small;
  small.max_voxels = 7;
  check_error(join(dir, "m.nrrd"), "more than the limit of 7", small);
  // Line skip across many lines.
  std::string lines;
  for(int i = 0; i < 5000; ++i)
    lines += "line " + std::to_string(i) + "\n";
  fixtures::write_file(join(dir, "ls.raw"), lines + data);
  fixtures::write_file(join(dir, "ls.nhdr"), nrrd_header("uchar", "raw", "", "2 2 2", "line skip: 5000\ndata file: ls.raw\n"));
  check_volume(TS::read_volume(join(dir, "ls.nhdr")), {{2, 2, 2}}, values, "uint8");
  fixtures::write_file(join(dir, "ls2.nhdr"), nrrd_header("uchar", "raw", "", "2 2 2", "line skip: 5001\ndata file: ls.raw\n"));
  check_error(join(dir, "ls2.nhdr"), "line skip 5001");
}

TEST_CASE("readers decode in chunks: volumes larger than a chunk, raw and compressed", "[io]")
{
  const std::string dir = fixtures::scratch_dir("chunks");
  // 1.5 M float64 samples = 12 MB: three chunks of 4 MB; a byte skip makes the pieces unaligned.
  const std::array<std::uint64_t, 3> dims{{125, 120, 100}};
  const std::vector<double> values = fixtures::pattern(Kind::float64, 1500000);
  const std::string data = fixtures::encode(Kind::float64, values, true);
  fixtures::write_file(join(dir, "big.raw"), std::string(5, 's') + data);
  fixtures::write_file(join(dir, "big.gz"), fixtures::deflate_bytes(std::string(5, 's') + data, true));
  fixtures::write_file(join(dir, "a.nhdr"), nrrd_header("double", "raw", "big", "125 120 100", "byte skip: 5\ndata file: big.raw\n"));
  fixtures::write_file(join(dir, "b.nhdr"), nrrd_header("double", "gzip", "big", "125 120 100", "byte skip: 5\ndata file: big.gz\n"));
  check_volume(TS::read_volume(join(dir, "a.nhdr")), dims, values, "float64");
  check_volume(TS::read_volume(join(dir, "b.nhdr")), dims, values, "float64");
  // A NaN in the third chunk is named by its point.
  std::string with_nan = data;
  const std::size_t at = 1234567; // = 67 + 125 * (36 + 120 * 82)
  with_nan.replace(8 * at, 8, std::string("\x7f\xf8\0\0\0\0\0\0", 8));
  fixtures::write_file(join(dir, "nan.raw"), std::string(5, 's') + with_nan);
  fixtures::write_file(join(dir, "nan.gz"), fixtures::deflate_bytes(std::string(5, 's') + with_nan, false));
  fixtures::write_file(join(dir, "c.nhdr"), nrrd_header("double", "raw", "big", "125 120 100", "byte skip: 5\ndata file: nan.raw\n"));
  fixtures::write_file(join(dir, "d.nhdr"), nrrd_header("double", "gzip", "big", "125 120 100", "byte skip: 5\ndata file: nan.gz\n"));
  check_error(join(dir, "c.nhdr"), "value at point (67,36,82) is NaN");
  check_error(join(dir, "d.nhdr"), "value at point (67,36,82) is NaN");
}

// ============================================================== shared data

namespace {

std::string shared_data_dir()
{
#ifdef TOPOSIMP_SHARED_DATA_DIR
  const std::string d = TOPOSIMP_SHARED_DATA_DIR;
  if(std::filesystem::exists(d + "/volumes"))
    return d;
#endif
  return std::string();
}

// Betti numbers (b0, b1, b2) of the fg6 pairing of {value >= iso}: the
// cubical complex spanned by inside voxels (6-connected foreground), from
// union-find over inside voxels for b0, 26-connected components of the
// padded outside for b2 (Alexander duality), and the Euler characteristic.
struct Union_find
{
  std::vector<std::uint32_t> parent;
  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t a)
  {
    while(parent[a] != a)
      a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

std::array<long, 3> fg6_betti(const TS::Scalar_volume& v, double iso, bool exact_label = false)
{
  auto inside = [&](long x, long y, long z) {
    const double val = v.value(std::uint64_t(x), std::uint64_t(y), std::uint64_t(z));
    return exact_label ? val == iso : val >= iso;
  };
  // Work in the bounding box of the inside voxels (it does not change the topology).
  std::array<long, 3> lo{{long(v.size[0]), long(v.size[1]), long(v.size[2])}}, hi{{-1, -1, -1}};
  for(long z = 0; z < long(v.size[2]); ++z)
    for(long y = 0; y < long(v.size[1]); ++y)
      for(long x = 0; x < long(v.size[0]); ++x)
        if(inside(x, y, z)) {
          const long p[3] = {x, y, z};
          for(int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], p[a]);
            hi[a] = std::max(hi[a], p[a]);
          }
        }
  if(hi[0] < 0)
    return {{0, 0, 0}};
  const long X = hi[0] - lo[0] + 1, Y = hi[1] - lo[1] + 1, Z = hi[2] - lo[2] + 1;
  const long PX = X + 2, PY = Y + 2, PZ = Z + 2; // one layer of outside around
  std::vector<char> in(std::size_t(PX * PY * PZ), 0);
  auto id = [&](long x, long y, long z) { return std::size_t(x + PX * (y + PY * z)); };
  for(long z = 0; z < Z; ++z)
    for(long y = 0; y < Y; ++y)
      for(long x = 0; x < X; ++x)
        in[id(x + 1, y + 1, z + 1)] = inside(x + lo[0], y + lo[1], z + lo[2]);
  Union_find fg(in.size()), bg(in.size());
  long chi = 0;
  for(long z = 0; z < PZ; ++z)
    for(long y = 0; y < PY; ++y)
      for(long x = 0; x < PX; ++x) {
        const std::size_t c = id(x, y, z);
        if(in[c]) {
          // Cells with lowest corner (x,y,z): count those whose corners are all inside.
          for(int m = 0; m < 8; ++m) {
            const long dx = m & 1, dy = (m >> 1) & 1, dz = (m >> 2) & 1;
            if(x + dx >= PX || y + dy >= PY || z + dz >= PZ)
              continue;
            bool all = true;
            for(int cx = 0; cx <= dx && all; ++cx)
              for(int cy = 0; cy <= dy && all; ++cy)
                for(int cz = 0; cz <= dz && all; ++cz)
                  all = in[id(x + cx, y + cy, z + cz)] != 0;
            if(all)
              chi += ((dx + dy + dz) % 2 == 0) ? 1 : -1;
          }
          if(x + 1 < PX && in[id(x + 1, y, z)]) fg.join(std::uint32_t(c), std::uint32_t(id(x + 1, y, z)));
          if(y + 1 < PY && in[id(x, y + 1, z)]) fg.join(std::uint32_t(c), std::uint32_t(id(x, y + 1, z)));
          if(z + 1 < PZ && in[id(x, y, z + 1)]) fg.join(std::uint32_t(c), std::uint32_t(id(x, y, z + 1)));
        } else {
          for(long dz = -1; dz <= 1; ++dz)
            for(long dy = -1; dy <= 1; ++dy)
              for(long dx = -1; dx <= 1; ++dx) {
                if(dz * 9 + dy * 3 + dx <= 0)
                  continue; // each of the 13 neighbour pairs once
                const long nx = x + dx, ny = y + dy, nz = z + dz;
                if(nx < 0 || ny < 0 || nz < 0 || nx >= PX || ny >= PY || nz >= PZ)
                  continue;
                if(!in[id(nx, ny, nz)])
                  bg.join(std::uint32_t(c), std::uint32_t(id(nx, ny, nz)));
              }
        }
      }
  long b0 = 0, bg_components = 0;
  for(std::size_t c = 0; c < in.size(); ++c)
    if(in[c] ? fg.find(std::uint32_t(c)) == c : bg.find(std::uint32_t(c)) == c)
      ++(in[c] ? b0 : bg_components);
  const long b2 = bg_components - 1;
  return {{b0, b0 + b2 - chi, b2}};
}

struct Stats
{
  double min = 1e300, max = -1e300, sum = 0;
};

Stats stats(const TS::Scalar_volume& v)
{
  Stats s;
  for(double x : v.values) {
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
    s.sum += x;
  }
  return s;
}

// RAW options from a name like "nut_68x41x59_uint8.raw" or "hydrogen_64x64x64_float32le.raw".
TS::Volume_read_options raw_options_from_name(const std::string& name)
{
  TS::Volume_read_options o;
  const std::size_t a = name.find('_'), b = name.rfind('_'), dot = name.rfind('.');
  const std::string dims = name.substr(a + 1, b - a - 1);
  std::string type = name.substr(b + 1, dot - b - 1);
  if(type.size() > 2 && (type.substr(type.size() - 2) == "le" || type.substr(type.size() - 2) == "be")) {
    o.raw_endian = type.substr(type.size() - 2) == "be" ? TS::Byte_order::big : TS::Byte_order::little;
    type.resize(type.size() - 2);
  }
  o.raw_type = TS::sample_type_from_name(type);
  std::sscanf(dims.c_str(), "%llux%llux%llu", reinterpret_cast<unsigned long long*>(&o.raw_dims[0]),
              reinterpret_cast<unsigned long long*>(&o.raw_dims[1]), reinterpret_cast<unsigned long long*>(&o.raw_dims[2]));
  return o;
}

} // namespace

TEST_CASE("shared data: original volumes", "[data]")
{
  const std::string d = shared_data_dir();
  if(d.empty()) {
    WARN("shared data folder absent: skipped");
    return;
  }
  SECTION("HeadMRVolume.mhd")
  {
    const TS::Scalar_volume v = TS::read_volume(d + "/volumes/HeadMRVolume.mhd");
    CHECK(v.size == std::array<std::uint64_t, 3>{{48, 62, 42}});
    CHECK(v.spacing == std::array<double, 3>{{4, 4, 4}});
    CHECK(v.source_type == "uint8");
    const Stats s = stats(v);
    CHECK(s.min == 0);
    CHECK(s.max == 255);
    // The sum of the raw bytes, read without the reader.
    double raw_sum = 0;
    for(unsigned char c : fixtures::read_file(d + "/volumes/HeadMRVolume.raw"))
      raw_sum += c;
    CHECK(raw_sum == 3058332);
    CHECK(s.sum == raw_sum);
    CHECK(fg6_betti(v, 150) == std::array<long, 3>{{167, 3, 0}});
    CHECK(fg6_betti(v, 50) == std::array<long, 3>{{210, 233, 20}});
  }
  SECTION("frogtissue.mhd (zlib-compressed labels)")
  {
    const TS::Scalar_volume v = TS::read_volume(d + "/volumes/frogtissue.mhd");
    CHECK(v.size == std::array<std::uint64_t, 3>{{500, 470, 136}});
    CHECK(v.spacing == std::array<double, 3>{{1, 1, 1.5}});
    const Stats s = stats(v);
    CHECK(s.min == 0);
    CHECK(s.max == 29);
    CHECK(fg6_betti(v, 2, true) == std::array<long, 3>{{1, 1, 0}});
  }
  SECTION("ironProt.vtk equals its converted RAW")
  {
    const TS::Scalar_volume v = TS::read_volume(d + "/volumes/ironProt.vtk");
    CHECK(v.size == std::array<std::uint64_t, 3>{{68, 68, 68}});
    const TS::Scalar_volume r =
      TS::read_volume(d + "/converted/ironProt_68x68x68_uint8.raw", raw_options_from_name("ironProt_68x68x68_uint8.raw"));
    CHECK(v.values == r.values);
    CHECK(fg6_betti(v, 128) == std::array<long, 3>{{25, 0, 0}});
  }
  SECTION("vase.vti, hydrogen.vti (zlib-compressed VTK XML) and nut.slc, neghip.slc (run-length SLC) equal their "
          "converted RAWs")
  {
    for(const auto& [original, converted] :
        {std::pair<const char*, const char*>{"vase.vti", "vase_115x101x75_uint8.raw"},
         {"hydrogen.vti", "hydrogen_64x64x64_float32le.raw"},
         {"nut.slc", "nut_68x41x59_uint8.raw"},
         {"neghip.slc", "neghip_66x66x66_uint8.raw"}}) {
      INFO(original);
      const TS::Volume_read_options o = raw_options_from_name(converted);
      const TS::Scalar_volume v = TS::read_volume(d + "/volumes/" + original);
      const TS::Scalar_volume r = TS::read_volume(d + "/converted/" + converted, o);
      CHECK(v.size == o.raw_dims);
      CHECK(v.source_type == r.source_type);
      CHECK(v.values == r.values);
      CHECK(v.spacing == std::array<double, 3>{{1, 1, 1}});
    }
    // The topology the data README gives for the originals.
    CHECK(fg6_betti(TS::read_volume(d + "/volumes/hydrogen.vti"), 0.1) == std::array<long, 3>{{3, 1, 0}});
    CHECK(fg6_betti(TS::read_volume(d + "/volumes/nut.slc"), 128) == std::array<long, 3>{{1, 1, 0}});
  }
}

TEST_CASE("shared data: converted RAW volumes", "[data]")
{
  const std::string d = shared_data_dir();
  if(d.empty()) {
    WARN("shared data folder absent: skipped");
    return;
  }
  struct Case { const char* name; double iso; std::array<long, 3> fg6; };
  const Case cases[] = {{"nut_68x41x59_uint8.raw", 128, {{1, 1, 0}}},
                        {"vase_115x101x75_uint8.raw", 100, {{1, 1, 0}}},
                        {"hydrogen_64x64x64_float32le.raw", 0.1, {{3, 1, 0}}},
                        {"hydrogen_64x64x64_float32le.raw", 0.3, {{2, 0, 0}}},
                        {"neghip_66x66x66_uint8.raw", 128, {{19, 6, 0}}},
                        {"neghip_66x66x66_uint8.raw", 40, {{35, 5, 0}}},
                        {"ironProt_68x68x68_uint8.raw", 128, {{25, 0, 0}}}};
  for(const Case& c : cases) {
    INFO(c.name << " iso " << c.iso);
    const TS::Volume_read_options o = raw_options_from_name(c.name);
    const TS::Scalar_volume v = TS::read_volume(d + "/converted/" + c.name, o);
    CHECK(v.size == o.raw_dims);
    CHECK(v.number_of_voxels() * TS::sample_type_size(*o.raw_type) ==
          std::filesystem::file_size(d + "/converted/" + c.name));
    const Stats s = stats(v);
    CHECK(s.min >= 0);
    CHECK(s.max <= (std::string(c.name).find("float") != std::string::npos ? 1.0 : 255.0));
    CHECK(fg6_betti(v, c.iso) == c.fg6);
  }
  // A wrong type for a file is caught by the size check.
  TS::Volume_read_options o = raw_options_from_name("nut_68x41x59_uint8.raw");
  o.raw_type = TS::Sample_type::uint16;
  check_error(d + "/converted/nut_68x41x59_uint8.raw", "data is truncated", o);
}

// ============================================================== SVG persistence diagram

namespace {

std::size_t count_of(const std::string& s, const std::string& what)
{
  std::size_t n = 0;
  for(std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1))
    ++n;
  return n;
}

// Tags balance: every <name ...> is closed by </name> or is self-closing, in order.
bool balanced_tags(const std::string& s)
{
  std::vector<std::string> stack;
  for(std::size_t p = s.find('<'); p != std::string::npos; p = s.find('<', p + 1)) {
    const std::size_t e = s.find('>', p);
    if(e == std::string::npos)
      return false;
    const std::string tag = s.substr(p + 1, e - p - 1);
    if(tag.empty() || tag[0] == '?' || tag[0] == '!')
      continue;
    if(tag.find('<') != std::string::npos)
      return false;
    if(tag[0] == '/') {
      if(stack.empty() || stack.back() != tag.substr(1))
        return false;
      stack.pop_back();
    } else if(tag.back() != '/')
      stack.push_back(tag.substr(0, tag.find_first_of(" \n")));
  }
  return stack.empty();
}

std::vector<TS::Diagram_point> random_diagram(std::size_t n, int dims, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  std::exponential_distribution<double> e(2);
  std::vector<TS::Diagram_point> pts;
  for(std::size_t i = 0; i < n; ++i) {
    const int d = int(i % std::size_t(dims));
    const double b = g(rng) + 0.5 * d;
    pts.push_back({d, b, i % 997 == 0 ? std::numeric_limits<double>::infinity() : b + e(rng)});
  }
  return pts;
}

} // namespace

TEST_CASE("SVG diagram: circles, legend, essential classes, quadrant", "[io][svg]")
{
  std::vector<TS::Diagram_point> pts = random_diagram(3000, 3, 7);
  pts.push_back({0, -2.5, std::numeric_limits<double>::infinity()});
  pts.push_back({1, std::nan(""), 1.0}); // omitted
  std::ostringstream os;
  TS::Diagram_svg_options o;
  o.title = "Test <diagram> & co";
  TS::write_persistence_diagram_svg(os, pts, o);
  const std::string svg = os.str();
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(balanced_tags(svg));
  CHECK(count_of(svg, "<circle") == 3001 + 3); // the points and the three legend marks
  CHECK(svg.find(">H0<") != std::string::npos);
  CHECK(svg.find(">H1<") != std::string::npos);
  CHECK(svg.find(">H2<") != std::string::npos);
  CHECK(svg.find(">H3<") == std::string::npos);
  CHECK(svg.find("&#8734;") != std::string::npos);
  CHECK(svg.find("active: birth &lt; 0 &lt; death") != std::string::npos);
  CHECK(svg.find("Test &lt;diagram&gt; &amp; co") != std::string::npos);
  CHECK(svg.find("1 invalid points omitted") != std::string::npos);
  CHECK(svg.find(">birth<") != std::string::npos);
  CHECK(svg.find(">death<") != std::string::npos);
  CHECK(svg.find("nan") == std::string::npos);
  CHECK(svg.find("inf") == std::string::npos);
  // Only the dimensions present get a legend entry.
  std::ostringstream one;
  TS::write_persistence_diagram_svg(one, {{2, 0.5, 1.0}, {2, -1.0, 3.0}});
  CHECK(one.str().find(">H2<") != std::string::npos);
  CHECK(one.str().find(">H0<") == std::string::npos);
  CHECK(balanced_tags(one.str()));
  // Empty and degenerate inputs stay well formed.
  std::ostringstream none, same;
  TS::write_persistence_diagram_svg(none, {});
  TS::write_persistence_diagram_svg(same, {{0, 0, 0}, {0, 0, std::numeric_limits<double>::infinity()}});
  CHECK(balanced_tags(none.str()));
  CHECK(none.str().find("no points") != std::string::npos);
  CHECK(balanced_tags(same.str()));
  CHECK(same.str().find("nan") == std::string::npos);
}

TEST_CASE("SVG diagram: density binning at 10^6 points, bounded size", "[io][svg]")
{
  const std::vector<TS::Diagram_point> pts = random_diagram(1000000, 3, 11);
  std::ostringstream os;
  TS::write_persistence_diagram_svg(os, pts);
  const std::string svg = os.str();
  CHECK(balanced_tags(svg));
  CHECK(count_of(svg, "<circle") == 0); // binned: squares only
  CHECK(count_of(svg, "<rect") <= TS::Diagram_svg_options().point_budget + 100);
  CHECK(svg.find("density") != std::string::npos);
  CHECK(svg.size() < std::size_t(3) << 20);
  CHECK(svg.find(">H2<") != std::string::npos);
  // A small budget: circles up to it, binning beyond.
  TS::Diagram_svg_options o;
  o.point_budget = 500;
  std::ostringstream below, above;
  TS::write_persistence_diagram_svg(below, random_diagram(500, 2, 3), o);
  TS::write_persistence_diagram_svg(above, random_diagram(501, 2, 3), o);
  CHECK(count_of(below.str(), "<circle") == 500 + 2);
  CHECK(count_of(above.str(), "<circle") == 0);
  CHECK(count_of(above.str(), "<rect") <= 500 + 100);
  // Writing samples to look at: TOPOSIMP_DIAGRAM_SAMPLES=folder.
  if(const char* dir = std::getenv("TOPOSIMP_DIAGRAM_SAMPLES")) {
    fixtures::write_file(std::string(dir) + "/binned.svg", svg);
    std::ostringstream small;
    TS::Diagram_svg_options t;
    t.title = "Sample diagram (3000 points)";
    std::vector<TS::Diagram_point> p = random_diagram(3000, 3, 7);
    p.push_back({0, -2.5, std::numeric_limits<double>::infinity()});
    TS::write_persistence_diagram_svg(small, p, t);
    fixtures::write_file(std::string(dir) + "/circles.svg", small.str());
  }
}

namespace {

// The resident memory that fn adds at its peak, measured in a child process
// (the test process's own peak would hide it); fn's exceptions end the child
// normally. Negative if the child died of a signal.
long long peak_growth_bytes(const std::function<void()>& fn)
{
  long long pages = 0, resident = 0;
  {
    std::ifstream statm("/proc/self/statm");
    statm >> pages >> resident;
  }
  const long long before = resident * sysconf(_SC_PAGESIZE);
  const pid_t pid = fork();
  if(pid == 0) {
    try {
      fn();
    } catch(...) {
    }
    _exit(0);
  }
  int status = 0;
  struct rusage ru;
  REQUIRE(wait4(pid, &status, 0, &ru) == pid);
  if(!WIFEXITED(status))
    return -1;
  return ru.ru_maxrss * 1024LL - before;
}

} // namespace

TEST_CASE("readers allocate what the file can hold and read what they need", "[io]")
{
  // Regressions: the SLC and VTK XML readers allocated the claimed grid
  // (3e8 samples, 2.35 GB) before finding that the data were missing; a text
  // NRRD read its detached data file whole (twice) for one value.
  const std::string dir = fixtures::scratch_dir("claims");
  const long long bound = 256LL << 20;
  const std::string slc = join(dir, "claim.slc");
  fixtures::write_file(slc, "11111 1000 1000 300 8\n1 1 1 0 0 0 1\n0 0X");
  check_error(slc, "cannot be stored");
  CHECK(peak_growth_bytes([&] { TS::read_volume(slc); }) < bound);
  const std::string vti = join(dir, "claim.vti");
  fixtures::write_file(vti, "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" "
                            "byte_order=\"LittleEndian\">\n<ImageData WholeExtent=\"0 999 0 999 0 299\" "
                            "Origin=\"0 0 0\" Spacing=\"1 1 1\"><Piece Extent=\"0 999 0 999 0 299\"><PointData "
                            "Scalars=\"s\"><DataArray type=\"Float64\" Name=\"s\" format=\"ascii\">0 1</DataArray>"
                            "</PointData></Piece></ImageData></VTKFile>\n");
  check_error(vti, "cannot be stored");
  CHECK(peak_growth_bytes([&] { TS::read_volume(vti); }) < bound);
  // A gzip stream of 300 KB claiming 3e8 samples (within zlib's ratio,
  // which the header check allows): the values grow as the stream gives
  // them, so its end comes at 300 KB of samples, not after allocating 2.4 GB.
  std::mt19937_64 rng(5);
  std::string noise(300 << 10, '\0');
  for(char& c : noise)
    c = char(rng());
  const std::string gz = join(dir, "claim.nrrd");
  fixtures::write_file(gz, "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 1000 1000 300\nencoding: gzip\n\n" +
                             fixtures::deflate_bytes(noise, true));
  check_error(gz, "truncated");
  CHECK(peak_growth_bytes([&] { TS::read_volume(gz); }) < bound);
  // One text value, and a data file of 1 GiB (sparse: no disk used).
  const std::string nhdr = join(dir, "one.nhdr"), data = join(dir, "long.txt");
  fixtures::write_file(nhdr, "NRRD0004\ntype: float\ndimension: 3\nsizes: 1 1 1\nencoding: text\n"
                             "data file: long.txt\n\n");
  fixtures::write_file(data, "1.5\n");
  std::filesystem::resize_file(data, std::uintmax_t(1) << 30);
  const TS::Scalar_volume one = TS::read_volume(nhdr);
  REQUIRE(one.values.size() == 1);
  CHECK(one.values[0] == 1.5);
  CHECK(peak_growth_bytes([&] { TS::read_volume(nhdr); }) < bound);
  std::filesystem::remove(data);
}

TEST_CASE("VTK XML: nesting is bounded before parsing, comments and quotes are not tags", "[io]")
{
  // Regression: 22,000 nested elements (9,000 under ASan) overflowed the
  // stack of the recursive XML parser (signal 11).
  const std::string dir = fixtures::scratch_dir("vti_deep");
  std::string deep = "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\">";
  for(int k = 0; k < 30000; ++k)
    deep += "<a>";
  for(int k = 0; k < 30000; ++k)
    deep += "</a>";
  deep += "</VTKFile>\n";
  fixtures::write_file(join(dir, "deep.vti"), deep);
  check_error(join(dir, "deep.vti"), "nest deeper than 64");
  const std::array<long, 6> whole{{0, 2, 0, 3, 0, 1}};
  const std::vector<double> values = vti_values(Kind::uint16, {{3, 4, 2}});
  auto value = [&](long i, long j, long k) { return values[std::size_t(i + 3 * (j + 4 * k))]; };
  fixtures::Vti_options o;
  o.format = "ascii";
  std::string good = fixtures::vti_file(Kind::uint16, whole, {whole}, value, o);
  // Markup-like text where it is not markup: 100 "<b>" in a comment and in a
  // quoted attribute value.
  std::string fake;
  for(int k = 0; k < 100; ++k)
    fake += "<b>";
  const std::size_t root = good.find("<VTKFile");
  REQUIRE(root != std::string::npos);
  good.insert(root, "<!-- " + fake + " -->\n");
  const std::size_t image = good.find("<ImageData");
  REQUIRE(image != std::string::npos);
  good.insert(image + 10, " Note='" + fake + "'");
  fixtures::write_file(join(dir, "fake_tags.vti"), good);
  check_volume(TS::read_volume(join(dir, "fake_tags.vti")), {{3, 4, 2}}, values, "uint16");
}

TEST_CASE("text headers with a UTF-8 byte order mark read like their clean twins", "[io]")
{
  const std::string dir = fixtures::scratch_dir("bom");
  const std::string bom = "\xEF\xBB\xBF";
  const std::string nrrd = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 1 1\nencoding: text\n\n3 4\n";
  const std::string mhd = "ObjectType = Image\nNDims = 3\nDimSize = 2 1 1\nElementType = MET_UCHAR\n"
                          "ElementDataFile = LOCAL\n";
  const std::string vtk = "# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 1 1\n"
                          "ORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA 2\nSCALARS s unsigned_char 1\nLOOKUP_TABLE default\n"
                          "3 4\n";
  const struct
  {
    const char* name;
    std::string text;
  } files[] = {{"v.nrrd", nrrd}, {"v.mha", mhd + std::string("\x03\x04", 2)}, {"v.vtk", vtk}};
  for(const auto& f : files) {
    INFO(f.name);
    fixtures::write_file(join(dir, std::string("clean_") + f.name), f.text);
    fixtures::write_file(join(dir, std::string("bom_") + f.name), bom + f.text);
    const TS::Scalar_volume clean = TS::read_volume(join(dir, std::string("clean_") + f.name));
    const TS::Scalar_volume marked = TS::read_volume(join(dir, std::string("bom_") + f.name));
    CHECK(clean.values == std::vector<double>{3, 4});
    CHECK(marked.values == clean.values);
    CHECK(marked.size == clean.size);
  }
}
