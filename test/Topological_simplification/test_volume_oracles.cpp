// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The NIfTI and TIFF readers and writers against independent implementations:
// Debian's nibabel and tifffile, run by /usr/bin/python3 (the Debian Python
// that has them, not whatever python3 is first on PATH). Files written by
// them are read by the package and must give what they say (values, affine,
// spacing); files written by the package are read by them and must give the
// package's values and frame; NIfTI files read and written again keep their
// header fields. A missing oracle is a failure, never a skip: the README's
// scripts/install-dependencies installs both.

#include <CGAL/Topological_simplification/shapes/io/read_volume.h>
#include <CGAL/Topological_simplification/shapes/io/write_volume.h>

#include "support/volume_fixtures.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace TS = CGAL::Topological_simplification;
using json = nlohmann::json;

namespace {

// The oracle: `write-nifti DIR` and `write-tiff DIR` make the test files and
// list them in DIR/cases.json; `dump-nifti` and `dump-tiff` take pairs FILE
// PREFIX and write what the library reads from FILE: PREFIX.npy (float64
// values, x fastest in memory) and PREFIX.json (frame, tags, header fields).
const char* const oracle_script = R"PY(
import json, os, sys

def need(name):
    try:
        return __import__(name)
    except ImportError as e:
        print("ORACLE MISSING: %s cannot import %s (%s); install python3-nibabel and python3-tifffile "
              "(scripts/install-dependencies)" % (sys.executable, name, e))
        sys.exit(3)

np = need("numpy")
DTYPES = ["uint8", "int8", "int16", "uint16", "int32", "uint32", "int64", "uint64", "float32", "float64"]

def num(x):
    x = float(x)
    return None if x != x else x

def data(dtype, shape):
    dt = np.dtype(dtype)
    n = int(np.prod(shape))
    if dt.kind in "iu":
        a = (np.arange(n, dtype=np.int64) * 37 % 101).astype(dt)
        a[0], a[1] = np.iinfo(dt).min, np.iinfo(dt).max if dt.itemsize < 8 else 2 ** 62  # doubles hold 2^62
    else:
        a = (np.arange(n) * 0.37 - 5).astype(dt)
        a[0], a[1] = np.finfo(dt).max / 3, -np.finfo(dt).tiny
    return a.reshape(shape)

def affine(degrees, zooms, offset):
    t = np.radians(degrees)
    r = np.array([[np.cos(t), -np.sin(t), 0], [np.sin(t), np.cos(t), 0], [0, 0, 1]])
    a = np.eye(4)
    a[:3, :3] = r @ np.diag(zooms)
    a[:3, 3] = offset
    return a

def write_nifti(d):
    nib = need("nibabel")
    cases = []
    A = affine(30, [-0.5, 0.75, 2.0], [10, -20, 5])
    def image(cls, a, aff, header=None):  # an explicit dtype: nibabel refuses int64 data without one
        return cls(a, aff, header=header, dtype=a.dtype)
    def save(img, name, qcode=1, scode=2, aff=A):
        img.header.set_qform(aff if qcode else None, code=qcode)
        img.header.set_sform(aff if scode else None, code=scode)
        nib.save(img, os.path.join(d, name))
        cases.append(name)
    for dt in DTYPES:
        save(image(nib.Nifti1Image, data(dt, (5, 4, 3)), A), "nb1_%s.nii" % dt)
    save(image(nib.Nifti1Image, data("int16", (5, 4, 3)), A), "nb1_gz.nii.gz")
    save(image(nib.Nifti1Pair, data("float32", (5, 4, 3)), A), "nb1_pair.img")
    save(image(nib.Nifti1Pair, data("uint8", (5, 4, 3)), A), "nb1_pairgz.img.gz")
    save(image(nib.Nifti2Image, data("float64", (5, 4, 3)), A), "nb2_float64.nii")
    save(image(nib.Nifti2Image, data("int32", (5, 4, 3)), A), "nb2_gz.nii.gz")
    save(image(nib.Nifti1Image, data("int16", (5, 4, 3)), A, header=nib.Nifti1Header(endianness=">")), "nb1_big.nii")
    save(image(nib.Nifti2Image, data("uint16", (5, 4, 3)), A, header=nib.Nifti2Header(endianness=">")), "nb2_big.nii")
    left = A.copy()
    left[:3, 2] *= -1
    save(image(nib.Nifti1Image, data("uint8", (5, 4, 3)), left), "nb1_qonly.nii", qcode=1, scode=0, aff=left)
    save(image(nib.Nifti1Image, data("int8", (5, 4, 3)), A), "nb1_nocodes.nii", qcode=0, scode=0)
    with open(os.path.join(d, "nb1_nocodes.nii"), "r+b") as f:  # nibabel sets codes from the affine on save
        f.seek(252)
        f.write(np.array([0, 0], "<i2").tobytes())
    save(image(nib.Nifti1Image, data("float32", (6, 5)), A), "nb1_2d.nii")
    save(image(nib.Nifti1Image, data("uint16", (5, 4, 3, 1)), A), "nb1_4d.nii")
    shear = A.copy()
    shear[0, 1] += 0.3
    save(image(nib.Nifti1Image, data("float32", (5, 4, 3)), shear), "nb1_shear.nii", qcode=0, scode=1, aff=shear)
    img = image(nib.Nifti1Image, data("int16", (5, 4, 3)), A)
    img.header["intent_code"] = 1002
    img.header["descrip"] = b"oracle label map"
    img.header.set_xyzt_units("mm", "sec")
    save(img, "nb1_scaled.nii")
    with open(os.path.join(d, "nb1_scaled.nii"), "r+b") as f:  # scaling patched in: nibabel rescales on save
        f.seek(112)
        f.write(np.array([0.5, -3.25], "<f4").tobytes())
    json.dump(cases, open(os.path.join(d, "cases.json"), "w"))

def dump_nifti(pairs):
    nib = need("nibabel")
    for path, prefix in pairs:
        img = nib.load(path)
        h = img.header
        a = img.get_fdata(dtype=np.float64)
        if a.ndim == 4:
            a = a[:, :, :, 0]
        np.save(prefix + ".npy", np.asfortranarray(a))
        fields = {"affine": img.affine.tolist(), "shape": list(a.shape), "dtype": str(h.get_data_dtype().newbyteorder("=")),
                  "version": 2 if isinstance(h, nib.Nifti2Header) else 1,
                  "qform_code": int(h["qform_code"]), "sform_code": int(h["sform_code"]),
                  "quatern": [num(h[k]) for k in ("quatern_b", "quatern_c", "quatern_d")],
                  "qoffset": [num(h[k]) for k in ("qoffset_x", "qoffset_y", "qoffset_z")],
                  "pixdim": [num(x) for x in h["pixdim"]],
                  "srow": [num(x) for k in ("srow_x", "srow_y", "srow_z") for x in h[k]],
                  "xyzt_units": int(h["xyzt_units"]), "intent_code": int(h["intent_code"]),
                  "intent_p": [num(h[k]) for k in ("intent_p1", "intent_p2", "intent_p3")],
                  "intent_name": h["intent_name"].item().decode(), "descrip": h["descrip"].item().decode(),
                  "scl_slope": num(h["scl_slope"]), "scl_inter": num(h["scl_inter"])}
        json.dump(fields, open(prefix + ".json", "w"))

def write_tiff(d):
    tf = need("tifffile")
    cases = []
    def save(name, a, **kw):
        kw.setdefault("photometric", "minisblack")
        tf.imwrite(os.path.join(d, name), a, **kw)
        cases.append(name)
    for dt in DTYPES:
        save("ts_%s.tif" % dt, data(dt, (3, 20, 17)), rowsperstrip=3)
    save("tt_uint16_zlib.tif", data("uint16", (3, 40, 37)), tile=(16, 16), compression="zlib")
    save("tt_float32.tif", data("float32", (2, 33, 20)), tile=(16, 32))
    save("ts_int8_zlib.tif", data("int8", (4, 9, 11)), compression="zlib", rowsperstrip=2)
    save("t2d_uint16.tif", data("uint16", (9, 11)))
    save("tij_uint16.tif", data("uint16", (4, 6, 5)), imagej=True, resolution=(2.0, 4.0),
         metadata={"spacing": 2.5, "unit": "um", "axes": "ZYX"})
    save("tij_float32.tif", data("float32", (3, 6, 5)), imagej=True, resolution=(0.5, 0.5),
         metadata={"spacing": 0.75, "axes": "ZYX"})
    save("tcm_float32.tif", data("float32", (2, 5, 6)), resolution=(2.0, 4.0), resolutionunit="CENTIMETER")
    save("tinch_uint8.tif", data("uint8", (2, 5, 6)), resolution=(72.0, 72.0), resolutionunit="INCH")
    save("tbe_uint16.tif", data("uint16", (2, 5, 6)), byteorder=">")
    save("tbig_int16.tif", data("int16", (2, 5, 6)), bigtiff=True)
    json.dump(cases, open(os.path.join(d, "cases.json"), "w"))

def dump_tiff(pairs):
    tf = need("tifffile")
    for path, prefix in pairs:
        t = tf.TiffFile(path)
        a = t.asarray()
        p = t.pages[0]
        np.save(prefix + ".npy", np.ascontiguousarray(a).astype(np.float64))
        tags = p.tags
        def rational(name):
            return list(tags[name].value) if name in tags else None
        ij = t.imagej_metadata or {}
        fields = {"shape": list(a.shape), "dtype": str(a.dtype.newbyteorder("=")), "pages": len(t.pages),
                  "compression": int(p.compression), "tiled": bool(p.is_tiled),
                  "xres": rational("XResolution"), "yres": rational("YResolution"),
                  "unit": int(tags["ResolutionUnit"].value) if "ResolutionUnit" in tags else 2,
                  "imagej": t.is_imagej, "spacing": num(ij["spacing"]) if "spacing" in ij else None,
                  "description": p.description}
        json.dump(fields, open(prefix + ".json", "w"))

mode, args = sys.argv[1], sys.argv[2:]
if mode == "write-nifti":
    write_nifti(args[0])
elif mode == "write-tiff":
    write_tiff(args[0])
elif mode in ("dump-nifti", "dump-tiff"):
    pairs = list(zip(args[0::2], args[1::2]))
    (dump_nifti if mode == "dump-nifti" else dump_tiff)(pairs)
)PY";

// Runs the oracle; a failure (a missing Python or module) fails the test with its output.
void run_oracle(const std::string& dir, const std::string& args)
{
  const std::string script = dir + "/oracle.py", log = dir + "/oracle.log";
  fixtures::write_file(script, oracle_script);
  const std::string command = "/usr/bin/python3 " + script + " " + args + " > " + log + " 2>&1";
  const int rc = std::system(command.c_str());
  INFO("oracle: " << command << "\n" << fixtures::read_file(log));
  REQUIRE(rc == 0);
}

json read_json(const std::string& path) { return json::parse(fixtures::read_file(path)); }

double number(const json& j) { return j.is_null() ? std::nan("") : j.get<double>(); }

// Our volume against the oracle's view of a NIfTI file (values in the file's
// index order, and its affine): the same value at every world position. Our
// readers reverse axes that point backwards, so each axis of ours is the
// file's axis, or that axis reversed. Without a known affine, the same value
// at every index.
void check_against_affine(const TS::Scalar_volume& ours, const std::string& prefix, bool affine_known = true,
                          double tolerance = 1e-9)
{
  const json j = read_json(prefix + ".json");
  const TS::Scalar_volume file = TS::read_volume(prefix + ".npy");
  REQUIRE(file.size == ours.size);
  std::array<bool, 3> flip{};
  double scale = 1;
  for(const auto& row : j["affine"])
    for(const auto& x : row)
      scale = std::max(scale, std::fabs(x.get<double>()));
  for(std::size_t a = 0; a < 3; ++a) {
    std::array<double, 3> step, mine;
    for(std::size_t c = 0; c < 3; ++c) {
      step[c] = j["affine"][c][a].get<double>();
      mine[c] = ours.direction[3 * c + a] * ours.spacing[a];
    }
    flip[a] = affine_known && step[0] * mine[0] + step[1] * mine[1] + step[2] * mine[2] < 0;
    if(affine_known)
      for(std::size_t c = 0; c < 3; ++c)
        CHECK(std::fabs((flip[a] ? -step[c] : step[c]) - mine[c]) <= tolerance * scale);
  }
  if(affine_known)
    for(std::size_t c = 0; c < 3; ++c) {
      double o = j["affine"][c][3].get<double>();
      for(std::size_t a = 0; a < 3; ++a)
        if(flip[a])
          o += j["affine"][c][a].get<double>() * double(ours.size[a] - 1);
      CHECK(std::fabs(o - ours.origin[c]) <= tolerance * scale * 100);
    }
  std::size_t wrong = 0;
  for(std::uint64_t k = 0; k < ours.size[2]; ++k)
    for(std::uint64_t jj = 0; jj < ours.size[1]; ++jj)
      for(std::uint64_t i = 0; i < ours.size[0]; ++i) {
        const std::uint64_t fi = flip[0] ? ours.size[0] - 1 - i : i, fj = flip[1] ? ours.size[1] - 1 - jj : jj,
                            fk = flip[2] ? ours.size[2] - 1 - k : k;
        wrong += !(ours.value(fi, fj, fk) == file.value(i, jj, k));
      }
  CHECK(wrong == 0);
}

// A scaling the oracle reports: none is NaN or 0.
bool same_scaling(const json& a, const json& b)
{
  const double x = number(a), y = number(b);
  return (std::isnan(x) || x == 0) ? (std::isnan(y) || y == 0) : x == y;
}

// Volumes the package writes for an oracle to read, and the dump arguments naming them.
struct Written_files
{
  std::string dir, dump;
  std::vector<std::pair<std::string, TS::Scalar_volume>> files;

  void add(const std::string& name, const TS::Scalar_volume& v, const TS::Volume_write_options& o = {})
  {
    TS::write_volume(dir + "/" + name, v, o);
    dump += " " + dir + "/" + name + " " + dir + "/o_" + name;
    files.emplace_back(name, v);
  }
};

TS::Scalar_volume flat_volume(fixtures::Kind k)
{
  TS::Scalar_volume flat;
  flat.dimension = 2;
  flat.size = {{7, 3, 1}};
  flat.values = fixtures::pattern(k, 21);
  flat.source_type = fixtures::kind_name(k);
  return flat;
}

} // namespace

TEST_CASE("oracle nibabel: NIfTI files it writes read as it reads them", "[io][nifti][oracle]")
{
  const std::string dir = fixtures::scratch_dir("oracle_nibabel");
  run_oracle(dir, "write-nifti " + dir);
  const json cases = read_json(dir + "/cases.json");
  REQUIRE(cases.size() == 23);
  std::string dump;
  for(const auto& c : cases)
    dump += " " + dir + "/" + c.get<std::string>() + " " + dir + "/o_" + c.get<std::string>();
  run_oracle(dir, "dump-nifti" + dump);
  // Each file read by us, then written by us (as .nii, and as the same kind of file) and read by nibabel.
  std::string again;
  for(const auto& c : cases) {
    const std::string name = c.get<std::string>();
    INFO(name);
    const TS::Scalar_volume v = TS::read_volume(dir + "/" + name);
    const bool codes = name != "nb1_nocodes.nii"; // nibabel's affine without codes is not the standard's
    check_against_affine(v, dir + "/o_" + name, codes);
    if(!codes) {
      CHECK(v.has_identity_direction());
      CHECK(v.origin == std::array<double, 3>{{0, 0, 0}});
      CHECK(v.spacing[1] == double(float(0.75)));
    }
    const json j = read_json(dir + "/o_" + name + ".json");
    CHECK(v.nifti->qform_code == j["qform_code"].get<int>());
    CHECK(v.nifti->sform_code == j["sform_code"].get<int>());
    CHECK(v.nifti->version == j["version"].get<int>());
    CHECK(v.nifti->descrip == j["descrip"].get<std::string>());
    CHECK(v.dimension == int(j["shape"].size()));
    TS::write_volume(dir + "/rw_" + name + ".nii", v);
    TS::write_volume(dir + "/rx_" + name, v);
    again += " " + dir + "/rw_" + name + ".nii " + dir + "/orw_" + name + " " + dir + "/rx_" + name + " " + dir +
             "/orx_" + name;
  }
  run_oracle(dir, "dump-nifti" + again);
  for(const auto& c : cases) {
    const std::string name = c.get<std::string>();
    INFO(name);
    const TS::Scalar_volume v = TS::read_volume(dir + "/" + name);
    const json o = read_json(dir + "/o_" + name + ".json");
    for(const std::string prefix : {"/orw_", "/orx_"}) {
      check_against_affine(v, dir + prefix + name, name != "nb1_nocodes.nii");
      const json w = read_json(dir + prefix + name + ".json");
      for(const char* field : {"qform_code", "sform_code", "quatern", "qoffset", "pixdim", "srow", "xyzt_units",
                               "intent_code", "intent_p", "intent_name", "descrip", "dtype", "version"}) {
        INFO(prefix << " field " << field);
        CHECK(w[field] == o[field]);
      }
      CHECK(same_scaling(w["scl_slope"], o["scl_slope"]));
    }
  }
}

TEST_CASE("oracle nibabel: NIfTI files the package writes", "[io][nifti][oracle]")
{
  Written_files written{fixtures::scratch_dir("oracle_nibabel_ours"), "", {}};
  const std::string& dir = written.dir;
  const double c = std::cos(0.4), s = std::sin(0.4);
  for(fixtures::Kind k : {fixtures::Kind::int8, fixtures::Kind::uint8, fixtures::Kind::int16, fixtures::Kind::uint16,
                          fixtures::Kind::int32, fixtures::Kind::uint32, fixtures::Kind::int64, fixtures::Kind::uint64,
                          fixtures::Kind::float32, fixtures::Kind::float64})
    for(const char* ext : {".nii", ".nii.gz", ".hdr", ".hdr.gz"}) {
      TS::Scalar_volume v;
      v.size = {{5, 4, 3}};
      v.values = fixtures::pattern(k, 60);
      v.source_type = fixtures::kind_name(k);
      v.spacing = {{0.5, 1.5, 2.25}};
      v.origin = {{-3, 4.5, 1}};
      v.direction = {{c, 0, s, 0, 1, 0, -s, 0, c}};
      TS::Volume_write_options o;
      o.nifti_version = std::string(ext) == ".nii.gz" ? 2 : 1;
      written.add(std::string("ours_") + fixtures::kind_name(k) + ext, v, o);
    }
  written.add("flat.nii", flat_volume(fixtures::Kind::float32));
  run_oracle(dir, "dump-nifti" + written.dump);
  for(const auto& [name, v] : written.files) {
    INFO(name);
    const json j = read_json(dir + "/o_" + name + ".json");
    // Our frame in doubles against the one NIfTI-1 stores in float32.
    check_against_affine(v, dir + "/o_" + name, true, j["version"].get<int>() == 1 ? 1e-6 : 1e-12);
    CHECK(j["dtype"].get<std::string>() == v.source_type);
    CHECK(j["shape"].size() == std::size_t(v.dimension));
    CHECK(j["sform_code"].get<int>() == 1);
    CHECK(j["qform_code"].get<int>() == 1);
  }
}

TEST_CASE("oracle tifffile: TIFF files it writes read as it reads them", "[io][tiff][oracle]")
{
  const std::string dir = fixtures::scratch_dir("oracle_tifffile");
  run_oracle(dir, "write-tiff " + dir);
  const json cases = read_json(dir + "/cases.json");
  REQUIRE(cases.size() == 20);
  std::string dump;
  for(const auto& c : cases)
    dump += " " + dir + "/" + c.get<std::string>() + " " + dir + "/o_" + c.get<std::string>();
  run_oracle(dir, "dump-tiff" + dump);
  for(const auto& c : cases) {
    const std::string name = c.get<std::string>();
    INFO(name);
    const TS::Scalar_volume v = TS::read_volume(dir + "/" + name);
    const TS::Scalar_volume file = TS::read_volume(dir + "/o_" + name + ".npy");
    REQUIRE(file.size == v.size);
    CHECK(file.values == v.values);
    const json j = read_json(dir + "/o_" + name + ".json");
    CHECK(j["dtype"].get<std::string>() == v.source_type);
    CHECK(v.dimension == int(j["shape"].size()));
    // Spacing: the resolutions (ImageJ files, or a unit other than inch), ImageJ's spacing.
    std::array<double, 3> spacing{{1, 1, 1}};
    if(j["imagej"].get<bool>() || j["unit"].get<int>() != 2) {
      if(!j["xres"].is_null())
        spacing[0] = j["xres"][1].get<double>() / j["xres"][0].get<double>();
      if(!j["yres"].is_null())
        spacing[1] = j["yres"][1].get<double>() / j["yres"][0].get<double>();
    }
    if(!j["spacing"].is_null())
      spacing[2] = j["spacing"].get<double>();
    CHECK(v.spacing == spacing);
  }
  CHECK(TS::read_volume(dir + "/tij_uint16.tif").spacing == std::array<double, 3>{{0.5, 0.25, 2.5}});
  CHECK(TS::read_volume(dir + "/tcm_float32.tif").spacing == std::array<double, 3>{{0.5, 0.25, 1}});
  CHECK(TS::read_volume(dir + "/tinch_uint8.tif").spacing == std::array<double, 3>{{1, 1, 1}});
}

TEST_CASE("oracle tifffile: TIFF files the package writes", "[io][tiff][oracle]")
{
  Written_files written{fixtures::scratch_dir("oracle_tifffile_ours"), "", {}};
  const std::string& dir = written.dir;
  for(fixtures::Kind k : {fixtures::Kind::int8, fixtures::Kind::uint8, fixtures::Kind::int16, fixtures::Kind::uint16,
                          fixtures::Kind::int32, fixtures::Kind::uint32, fixtures::Kind::int64, fixtures::Kind::uint64,
                          fixtures::Kind::float32, fixtures::Kind::float64})
    for(TS::Volume_compression c : {TS::Volume_compression::none, TS::Volume_compression::deflate}) {
      TS::Scalar_volume v;
      v.size = {{300, 7, 3}}; // several strips per page
      v.values = fixtures::pattern(k, 6300);
      v.source_type = fixtures::kind_name(k);
      v.spacing = {{0.25, 0.5, 3.5}};
      TS::Volume_write_options o;
      o.compression = c;
      written.add(std::string("ours_") + fixtures::kind_name(k) + (c == TS::Volume_compression::none ? "" : "_z") + ".tif", v, o);
    }
  written.add("flat.tif", flat_volume(fixtures::Kind::uint16));
  // Two small slices: a reader that takes an ImageJ file's pages as one
  // block would read the first page's directory as the second page.
  TS::Scalar_volume two;
  two.size = {{4, 3, 2}};
  two.values = fixtures::pattern(fixtures::Kind::uint8, 24);
  two.source_type = "uint8";
  two.spacing = {{0.25, 0.5, 3.5}};
  written.add("two_slices.tif", two, TS::Volume_write_options{});
  run_oracle(dir, "dump-tiff" + written.dump);
  for(const auto& [name, v] : written.files) {
    INFO(name);
    const TS::Scalar_volume file = TS::read_volume(dir + "/o_" + name + ".npy");
    REQUIRE(file.size == v.size);
    CHECK(file.values == v.values);
    const json j = read_json(dir + "/o_" + name + ".json");
    CHECK(j["dtype"].get<std::string>() == v.source_type);
    CHECK(j["pages"].get<int>() == int(v.size[2]));
    CHECK(j["compression"].get<int>() == (name.find("_z") != std::string::npos ? 8 : 1));
    CHECK(j["xres"][1].get<double>() / j["xres"][0].get<double>() == v.spacing[0]);
    CHECK(j["yres"][1].get<double>() / j["yres"][0].get<double>() == v.spacing[1]);
    CHECK(j["unit"].get<int>() == 1);
    // Not an ImageJ file (its readers would take the pages as one block);
    // z's spacing is in the description that read_volume() reads.
    CHECK_FALSE(j["imagej"].get<bool>());
    if(v.size[2] > 1) {
      const std::string d = j["description"].get<std::string>();
      CHECK(d.rfind("Topological_simplification\n", 0) == 0);
      CHECK(TS::read_volume(dir + "/" + name).spacing[2] == v.spacing[2]);
    }
  }
}
