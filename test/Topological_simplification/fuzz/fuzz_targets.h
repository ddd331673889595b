// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fuzz targets, one per reader, one round trip per writer, one for the
// mesh repair and winding numbers on random soups. Each takes the fuzzer's
// bytes; the library's documented exceptions (Invalid_input and its
// subclasses, std::bad_alloc) are the only accepted failure, anything else
// aborts, and a successful read is checked for sane sizes, finite values
// and valid indices. fuzz_main.cpp runs them under libFuzzer, the seed
// generator (make_seeds.cpp) lists them too.

#ifndef TOPOSIMP_FUZZ_TARGETS_H
#define TOPOSIMP_FUZZ_TARGETS_H

#include <CGAL/Topological_simplification/shapes/io/read_mesh.h>
#include <CGAL/Topological_simplification/shapes/io/read_volume.h>
#include <CGAL/Topological_simplification/shapes/io/write_mesh.h>
#include <CGAL/Topological_simplification/shapes/io/write_volume.h>
#include <CGAL/Topological_simplification/shapes/mesh_to_volume.h>
#include <CGAL/Topological_simplification/shapes/repair_triangle_soup.h>
#include <CGAL/Topological_simplification/shapes/winding_number.h>

#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace toposimp_fuzz {

namespace TS = CGAL::Topological_simplification;

// A finding: what went wrong, then abort() (libFuzzer keeps the input).
[[noreturn]] inline void finding(const std::string& what)
{
  std::fprintf(stderr, "toposimp fuzz finding: %s\n", what.c_str());
  std::abort();
}

inline void check(bool ok, const std::string& what)
{
  if(!ok)
    finding(what);
}

// A folder of this process for the files the targets read and write (in
// memory when /dev/shm exists), removed when the process exits normally.
inline const std::string& scratch()
{
  struct Folder
  {
    std::string path;
    Folder()
    {
      const std::string base =
        std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path().string();
      path = base + "/toposimp_fuzz_" + std::to_string(::getpid());
      std::filesystem::create_directories(path);
    }
    ~Folder()
    {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Folder folder;
  return folder.path;
}

inline std::string put_file(const std::string& name, const std::uint8_t* data, std::size_t size)
{
  const std::string path = scratch() + "/" + name;
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path;
}

// Bounds for the fuzzer's inputs: a claim above them is refused by the
// readers' options, not allocated (the limit is the readers' own check).
inline TS::Volume_read_options bounded_options()
{
  TS::Volume_read_options o;
  o.max_voxels = std::uint64_t(1) << 24;
  return o;
}

inline void check_volume(const TS::Scalar_volume& v, const std::string& what)
{
  check(v.dimension >= 1 && v.dimension <= 3, what + ": dimension " + std::to_string(v.dimension));
  std::uint64_t n = 1;
  for(int a = 0; a < 3; ++a) {
    check(v.size[std::size_t(a)] >= 1, what + ": a size of 0");
    check(std::isfinite(v.spacing[std::size_t(a)]) && v.spacing[std::size_t(a)] > 0, what + ": bad spacing");
    check(std::isfinite(v.origin[std::size_t(a)]), what + ": non-finite origin");
    n *= v.size[std::size_t(a)];
  }
  check(v.values.size() == n, what + ": " + std::to_string(v.values.size()) + " values for " + std::to_string(n) +
                                " voxels");
  for(double x : v.values)
    check(std::isfinite(x), what + ": a non-finite value");
}

inline void check_soup(const TS::Triangle_soup& s, const std::string& what)
{
  for(const auto& p : s.points)
    check(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()), what + ": a non-finite point");
  for(const auto& t : s.triangles)
    for(std::uint32_t i : t)
      check(i < s.points.size(), what + ": index " + std::to_string(i) + " of " + std::to_string(s.points.size()));
}

// Runs `body`; the library's documented failures are accepted, anything
// else is a finding.
template <class Body>
void guarded(const std::string& what, Body&& body)
{
  try {
    body();
  } catch(const TS::Invalid_input&) {
  } catch(const std::bad_alloc&) {
  } catch(const std::exception& e) {
    finding(what + ": undocumented exception: " + e.what());
  } catch(...) {
    finding(what + ": undocumented exception");
  }
}

// read_<ext>: the bytes as a file of that extension, read.
inline void read_volume_target(const std::string& ext, const std::uint8_t* data, std::size_t size)
{
  const std::string path = put_file("input" + ext, data, size);
  guarded("read " + ext, [&] { check_volume(TS::read_volume(path, bounded_options()), "read " + ext); });
}

inline void read_mesh_target(const std::string& ext, const std::uint8_t* data, std::size_t size)
{
  const std::string path = put_file("input" + ext, data, size);
  guarded("read " + ext, [&] { check_soup(TS::read_mesh(path), "read " + ext); });
}

// Bytes taken one field at a time, zeros once they run out.
class Byte_reader
{
public:
  Byte_reader(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}
  std::uint8_t byte() { return i_ < n_ ? p_[i_++] : 0; }
  template <class T>
  T value()
  {
    T x{};
    unsigned char b[sizeof(T)];
    for(unsigned char& c : b)
      c = byte();
    std::memcpy(&x, b, sizeof(T));
    return x;
  }
  bool done() const { return i_ >= n_; }
  std::size_t used() const { return i_; }

private:
  const std::uint8_t* p_;
  std::size_t n_, i_ = 0;
};

// read_raw: the RAW reader takes its layout from options, not the file, so
// the first 12 bytes choose them (sizes up to 2^16, one of them shifted up
// to 2^47 so that claims beyond the file and the bound occur; any sample
// type, byte order, header bytes; spacings and origins that include 0,
// negative and non-finite ones) and the rest is the file.
inline void read_raw_target(const std::uint8_t* data, std::size_t size)
{
  Byte_reader in(data, size);
  TS::Volume_read_options o = bounded_options();
  o.format = "raw";
  for(int a = 0; a < 3; ++a)
    o.raw_dims[std::size_t(a)] = in.value<std::uint16_t>() % 64;
  const int shifted = in.byte() % 4, shift = in.byte() % 32;
  if(shifted < 3)
    o.raw_dims[std::size_t(shifted)] <<= shift;
  const std::uint8_t type = in.byte();
  if(type % 12 < 11)
    o.raw_type = TS::Sample_type(type % 12);
  o.raw_endian = type & 0x80 ? TS::Byte_order::big : TS::Byte_order::little;
  o.raw_header_bytes = in.value<std::uint16_t>() % 512;
  static const double frames[] = {1.0, 0.5, 2.5, 0.0, -1.0, 1e300, std::nan(""), HUGE_VAL};
  const std::uint8_t frame = in.byte();
  o.raw_spacing[frame % 3] = frames[(frame >> 2) % 8];
  o.raw_origin[(frame >> 5) % 3] = frames[(frame >> 2) % 8];
  const std::size_t taken = std::min(size, in.used());
  const std::string path = put_file("input.raw", data + taken, size - taken);
  guarded("read .raw", [&] { check_volume(TS::read_volume(path, o), "read .raw"); });
}

// A small volume from the bytes: sizes 1..8, a sample type, values of it.
inline TS::Scalar_volume volume_of(const std::uint8_t* data, std::size_t size)
{
  Byte_reader in(data, size);
  TS::Scalar_volume v;
  for(int a = 0; a < 3; ++a)
    v.size[std::size_t(a)] = 1 + in.byte() % 8;
  static const char* types[] = {"int8",  "uint8",  "int16",   "uint16",  "int32",  "uint32",
                                "int64", "uint64", "float32", "float64", "uint8"};
  const int t = in.byte() % 11;
  v.source_type = types[t];
  v.spacing = {{0.5 + in.byte() / 64.0, 0.5 + in.byte() / 64.0, 0.5 + in.byte() / 64.0}};
  v.origin = {{double(std::int8_t(in.byte())), double(std::int8_t(in.byte())), 0.25 * std::int8_t(in.byte())}};
  v.values.resize(std::size_t(v.number_of_voxels()));
  for(double& x : v.values) {
    switch(t) {
    case 0: x = in.value<std::int8_t>(); break;
    case 1: case 10: x = in.value<std::uint8_t>(); break;
    case 2: x = in.value<std::int16_t>(); break;
    case 3: x = in.value<std::uint16_t>(); break;
    case 4: x = in.value<std::int32_t>(); break;
    case 5: x = in.value<std::uint32_t>(); break;
    case 6: x = double(in.value<std::int32_t>()) * 4096.0; break;  // integers that doubles hold
    case 7: x = double(in.value<std::uint32_t>()) * 4096.0; break;
    case 8: x = double(in.value<float>()); break;
    default: x = in.value<double>(); break;
    }
    if(!std::isfinite(x))
      x = 0;
  }
  return v;
}

// write_<ext>: a volume from the bytes written, read back, compared: the
// writer picks a sample type that holds every value, so values come back
// exactly, and the frame unless the report says the format lost it.
inline void write_volume_target(const std::string& ext, const std::uint8_t* data, std::size_t size)
{
  const TS::Scalar_volume v = volume_of(data, size);
  const std::string path = scratch() + "/output" + ext;
  guarded("write " + ext, [&] {
    const TS::Volume_write_report r = TS::write_volume(path, v);
    const TS::Scalar_volume back = TS::read_volume(path);
    check_volume(back, "write " + ext + " read back");
    check(back.values == v.values, "write " + ext + ": other values read back");
    bool lost_spacing = false, lost_origin = false;
    for(const std::string& l : r.lost) {
      lost_spacing = lost_spacing || l == "spacing";
      lost_origin = lost_origin || l == "origin";
    }
    for(int a = 0; a < 3; ++a) {
      if(!lost_spacing)
        check(std::abs(back.spacing[std::size_t(a)] - v.spacing[std::size_t(a)]) <= 1e-6 * v.spacing[std::size_t(a)],
              "write " + ext + ": other spacing read back");
      if(!lost_origin)
        check(std::abs(back.origin[std::size_t(a)] - v.origin[std::size_t(a)]) <= 1e-6 * (1 + std::abs(v.origin[std::size_t(a)])),
              "write " + ext + ": other origin read back");
    }
  });
}

// A soup from the bytes: up to 64 points on a coarse lattice (so that
// coincident and collinear points occur), up to 128 triangles.
inline TS::Triangle_soup soup_of(const std::uint8_t* data, std::size_t size)
{
  Byte_reader in(data, size);
  TS::Triangle_soup s;
  const std::size_t np = 3 + in.byte() % 62, nt = 1 + in.byte() % 128;
  for(std::size_t i = 0; i < np; ++i) {
    const double x = (in.byte() % 16) * 0.25, y = (in.byte() % 16) * 0.25, z = (in.byte() % 16) * 0.25;
    s.points.emplace_back(x, y, z);
  }
  for(std::size_t t = 0; t < nt && !in.done(); ++t)
    s.triangles.push_back({{std::uint32_t(in.byte() % np), std::uint32_t(in.byte() % np), std::uint32_t(in.byte() % np)}});
  return s;
}

// write_mesh_<ext>: a repaired soup as a mesh, written and read back: the
// same number of triangles, indices valid.
inline void write_mesh_target(const std::string& ext, const std::uint8_t* data, std::size_t size)
{
  TS::Triangle_soup s = soup_of(data, size);
  guarded("write mesh " + ext, [&] {
    TS::repair_triangle_soup(s);
    if(s.triangles.empty())
      return;
    CGAL::Surface_mesh<TS::Triangle_soup::Point> m;
    std::vector<CGAL::Surface_mesh<TS::Triangle_soup::Point>::Vertex_index> vs;
    for(const auto& p : s.points)
      vs.push_back(m.add_vertex(p));
    for(const auto& t : s.triangles)
      m.add_face(vs[t[0]], vs[t[1]], vs[t[2]]); // faces that break the manifold are left out
    if(m.number_of_faces() == 0)
      return;
    const std::string path = scratch() + "/output" + ext;
    TS::write_mesh(path, m);
    const TS::Triangle_soup back = TS::read_mesh(path);
    check_soup(back, "write mesh " + ext + " read back");
    check(back.triangles.size() == m.number_of_faces(), "write mesh " + ext + ": " + std::to_string(back.triangles.size()) +
                                                          " triangles read back of " + std::to_string(m.number_of_faces()));
  });
}

// repair_soup: the repair, then winding numbers (finite, and near 0 far
// away) of the repaired soup.
inline void repair_soup_target(const std::uint8_t* data, std::size_t size)
{
  TS::Triangle_soup s = soup_of(data, size);
  guarded("repair soup", [&] {
    TS::repair_triangle_soup(s);
    check_soup(s, "repair soup");
    if(s.triangles.empty())
      return;
    const TS::Fast_winding_number w(s);
    for(const auto& q : {TS::Triangle_soup::Point(1.9, 1.7, 1.3), TS::Triangle_soup::Point(100, -50, 70)}) {
      const double x = w(q);
      check(std::isfinite(x), "winding number not finite");
      if(q.x() > 50)
        check(std::abs(x) < 0.05, "winding number " + std::to_string(x) + " far from the soup");
    }
  });
}

// distance_soup: a coarse signed distance grid of the repaired soup (its
// first 16 triangles), its options from the last byte (2 to 4 cells, margin
// 1 or 2, exact distances everywhere or in a band of 0.5 or 2 cells, so the
// chamfer runs too). Apart from repair_soup and smaller, because one grid
// costs ~20 repairs: with 128 triangles and 6 cells, 60 executions per second
// under AddressSanitizer.
inline void distance_soup_target(const std::uint8_t* data, std::size_t size)
{
  TS::Triangle_soup s = soup_of(data, size);
  if(s.triangles.size() > 16)
    s.triangles.resize(16);
  const unsigned last = size ? data[size - 1] : 0u;
  guarded("distance soup", [&] {
    TS::repair_triangle_soup(s);
    if(s.triangles.empty())
      return;
    TS::Signed_distance_options o;
    o.resolution = 2 + last % 3;
    o.margin_cells = 1 + (last / 3) % 2;
    o.band_cells = std::array<double, 3>{-1, 0.5, 2}[(last / 6) % 3];
    check_volume(TS::signed_distance_volume(s, o), "signed distance grid");
  });
}

// The targets by name, as the fuzz binary's name says (fuzz_<name>).
struct Target
{
  const char* name;
  void (*run)(const std::uint8_t*, std::size_t);
};

#define TOPOSIMP_READ_VOLUME(n, e) {n, [](const std::uint8_t* d, std::size_t s) { read_volume_target(e, d, s); }}
#define TOPOSIMP_READ_MESH(n, e) {n, [](const std::uint8_t* d, std::size_t s) { read_mesh_target(e, d, s); }}
#define TOPOSIMP_WRITE_VOLUME(n, e) {n, [](const std::uint8_t* d, std::size_t s) { write_volume_target(e, d, s); }}
#define TOPOSIMP_WRITE_MESH(n, e) {n, [](const std::uint8_t* d, std::size_t s) { write_mesh_target(e, d, s); }}

inline const std::vector<Target>& targets()
{
  static const std::vector<Target> t = {
    TOPOSIMP_READ_VOLUME("read_nrrd", ".nrrd"),    TOPOSIMP_READ_VOLUME("read_mha", ".mha"),
    TOPOSIMP_READ_VOLUME("read_npy", ".npy"),      TOPOSIMP_READ_VOLUME("read_mrc", ".mrc"),
    TOPOSIMP_READ_VOLUME("read_vtk", ".vtk"),      TOPOSIMP_READ_VOLUME("read_vti", ".vti"),
    TOPOSIMP_READ_VOLUME("read_slc", ".slc"),      TOPOSIMP_READ_VOLUME("read_nii", ".nii"),
    TOPOSIMP_READ_VOLUME("read_nii_gz", ".nii.gz"), TOPOSIMP_READ_VOLUME("read_tif", ".tif"),
    {"read_raw", [](const std::uint8_t* d, std::size_t s) { read_raw_target(d, s); }},
    TOPOSIMP_READ_MESH("read_off", ".off"),        TOPOSIMP_READ_MESH("read_obj", ".obj"),
    TOPOSIMP_READ_MESH("read_ply", ".ply"),        TOPOSIMP_READ_MESH("read_stl", ".stl"),
    TOPOSIMP_WRITE_VOLUME("write_nrrd", ".nrrd"),  TOPOSIMP_WRITE_VOLUME("write_nhdr", ".nhdr"),
    TOPOSIMP_WRITE_VOLUME("write_mha", ".mha"),    TOPOSIMP_WRITE_VOLUME("write_mhd", ".mhd"),
    TOPOSIMP_WRITE_VOLUME("write_npy", ".npy"),    TOPOSIMP_WRITE_VOLUME("write_mrc", ".mrc"),
    TOPOSIMP_WRITE_VOLUME("write_vtk", ".vtk"),    TOPOSIMP_WRITE_VOLUME("write_vti", ".vti"),
    TOPOSIMP_WRITE_VOLUME("write_nii", ".nii"),    TOPOSIMP_WRITE_VOLUME("write_nii_gz", ".nii.gz"),
    TOPOSIMP_WRITE_VOLUME("write_tif", ".tif"),    TOPOSIMP_WRITE_MESH("write_off", ".off"),
    TOPOSIMP_WRITE_MESH("write_obj", ".obj"),      TOPOSIMP_WRITE_MESH("write_ply", ".ply"),
    TOPOSIMP_WRITE_MESH("write_stl", ".stl"),
    {"repair_soup", [](const std::uint8_t* d, std::size_t s) { repair_soup_target(d, s); }},
    {"distance_soup", [](const std::uint8_t* d, std::size_t s) { distance_soup_target(d, s); }}};
  return t;
}

#undef TOPOSIMP_READ_VOLUME
#undef TOPOSIMP_READ_MESH
#undef TOPOSIMP_WRITE_VOLUME
#undef TOPOSIMP_WRITE_MESH

inline const Target* target_named(const std::string& name)
{
  for(const Target& t : targets())
    if(name == t.name)
      return &t;
  return nullptr;
}

} // namespace toposimp_fuzz

#endif // TOPOSIMP_FUZZ_TARGETS_H
