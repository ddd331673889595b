// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The seed corpora of the fuzz targets, generated (nothing binary is
// committed): for each reader, files of its format from the test fixtures
// (support/*.h, independent of the library's writers) and from the
// library's writers, small volumes and meshes of several types and
// layouts; for the writers and the soup repair, byte strings of the shapes
// their targets decode. Usage: toposimp_fuzz_seeds OUT_DIR (one folder per
// target), or --list for the targets' names.

#include "../support/format_fixtures.h"
#include "../support/soup_fixtures.h"
#include "../support/volume_fixtures.h"
#include "fuzz_targets.h"

#include <filesystem>
#include <iostream>
#include <random>

namespace {

namespace TS = CGAL::Topological_simplification;
using fixtures::Kind;

std::string out_dir;
int written = 0;

void seed(const std::string& target, const std::string& name, const std::string& bytes)
{
  const std::string dir = out_dir + "/" + target;
  std::filesystem::create_directories(dir);
  fixtures::write_file(dir + "/" + name, bytes);
  ++written;
}

// A small volume of the library, of a type, with a pattern of its values.
TS::Scalar_volume small_volume(const std::string& type, std::array<std::uint64_t, 3> size, unsigned salt)
{
  TS::Scalar_volume v;
  v.size = size;
  v.source_type = type;
  v.spacing = {{0.5, 1.25, 2}};
  v.origin = {{-1, 0, 3.5}};
  v.values.resize(std::size_t(size[0] * size[1] * size[2]));
  for(std::size_t i = 0; i < v.values.size(); ++i)
    v.values[i] = double((i * 7 + salt) % 23) - (type[0] == 'u' ? 0 : 11);
  return v;
}

// The library's writer as a seed source for reader `target` of extension `ext`.
void written_by_library(const std::string& target, const std::string& ext, const TS::Volume_write_options& o,
                        const std::string& name, const TS::Scalar_volume& v)
{
  const std::string tmp = out_dir + "/tmp" + ext;
  TS::write_volume(tmp, v, o);
  seed(target, name, fixtures::read_file(tmp));
  std::filesystem::remove(tmp);
}

void volume_seeds()
{
  const std::vector<std::pair<std::string, std::string>> readers = {
    {"read_nrrd", ".nrrd"}, {"read_mha", ".mha"}, {"read_npy", ".npy"}, {"read_mrc", ".mrc"},
    {"read_vtk", ".vtk"},   {"read_vti", ".vti"}, {"read_nii", ".nii"}, {"read_nii_gz", ".nii.gz"},
    {"read_tif", ".tif"}};
  unsigned salt = 0;
  for(const auto& [target, ext] : readers)
    for(const std::string type : {"uint8", "int16", "float32"})
      for(bool compressed : {false, true}) {
        TS::Volume_write_options o;
        o.compression = compressed ? TS::Volume_compression::deflate : TS::Volume_compression::none;
        written_by_library(target, ext, o, type + (compressed ? "_z" : ""), small_volume(type, {{4, 3, 2}}, ++salt));
      }
  // The fixtures' own files.
  const std::vector<double> values = fixtures::pattern(Kind::uint16, 24);
  seed("read_npy", "fixture_fortran", fixtures::npy_file(1, "<u2", true, {2, 3, 4}, fixtures::encode(Kind::uint16, values, false)));
  seed("read_npy", "fixture_v2_be", fixtures::npy_file(2, ">u2", false, {4, 6}, fixtures::encode(Kind::uint16, values, true)));
  fixtures::Vti_options vo;
  for(const char* format : {"ascii", "binary", "appended"})
    for(bool z : {false, true}) {
      vo.format = format;
      vo.compressed = z;
      const std::array<long, 6> whole{{0, 3, 0, 2, 0, 1}};
      seed("read_vti", std::string("fixture_") + format + (z ? "_z" : ""),
           fixtures::vti_file(Kind::int16, whole, {whole}, [](long i, long j, long k) { return double(i - j + 2 * k); },
                              vo));
    }
  // RAW: the 12 bytes of options that read_raw_target decodes, then samples.
  for(const auto& [type, big] : std::vector<std::pair<TS::Sample_type, bool>>{
        {TS::Sample_type::uint8, false}, {TS::Sample_type::int16, true}, {TS::Sample_type::float32, false}}) {
    const std::uint16_t header = type == TS::Sample_type::int16 ? 5 : 0;
    std::string bytes;
    for(std::uint16_t n : {std::uint16_t(4), std::uint16_t(3), std::uint16_t(2), header})
      bytes += {char(n & 0xff), char(n >> 8)};
    bytes.insert(6, {char(3), char(0), char(int(type) | (big ? 0x80 : 0))}); // no shift; type and order
    bytes += char(0);                                                      // spacing and origin 1
    const TS::Scalar_volume v = small_volume(TS::sample_type_name(type), {{4, 3, 2}}, ++salt);
    bytes += std::string(header, 'h');
    for(double x : v.values)
      for(std::size_t b = 0, w = TS::sample_type_size(type); b < w; ++b) {
        const float f = float(x);
        const std::int64_t i = std::int64_t(x);
        const unsigned char* p = type == TS::Sample_type::float32 ? reinterpret_cast<const unsigned char*>(&f)
                                                                  : reinterpret_cast<const unsigned char*>(&i);
        bytes += char(p[big ? w - 1 - b : b]);
      }
    seed("read_raw", TS::sample_type_name(type), bytes);
  }
  const std::vector<double> slc_values(60, 7.0);
  for(bool rle : {false, true})
    seed("read_slc", rle ? "fixture_rle" : "fixture_raw", fixtures::slc_file({{5, 4, 3}}, slc_values, rle));
}

void mesh_seeds()
{
  const TS::Triangle_soup torus = fixtures::torus_soup(2, 0.75, 8, 6);
  CGAL::Surface_mesh<TS::Triangle_soup::Point> m;
  std::vector<CGAL::Surface_mesh<TS::Triangle_soup::Point>::Vertex_index> vs;
  for(const auto& p : torus.points)
    vs.push_back(m.add_vertex(p));
  for(const auto& t : torus.triangles)
    m.add_face(vs[t[0]], vs[t[1]], vs[t[2]]);
  for(const std::string ext : {".off", ".obj", ".ply", ".stl"}) {
    for(bool binary : {true, false}) {
      if(!binary && ext != ".ply")
        continue; // the PLY writer alone has an ASCII variant
      TS::Mesh_writer_options o;
      o.ply_binary = binary;
      const std::string tmp = out_dir + "/tmp" + ext;
      TS::write_mesh(tmp, m, o);
      seed("read_" + ext.substr(1), binary ? "torus" : "torus_ascii", fixtures::read_file(tmp));
      std::filesystem::remove(tmp);
    }
  }
  seed("read_stl", "ascii", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                            "endloop\nendfacet\nendsolid t\n");
  seed("read_obj", "quad", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1 -1/1/1\n");
}

// Byte strings for the targets that decode bytes (writers, repair).
void byte_seeds()
{
  std::mt19937_64 rng(3);
  for(const auto& t : toposimp_fuzz::targets()) {
    const std::string name = t.name;
    if(name.rfind("write_", 0) != 0 && name != "repair_soup" && name != "distance_soup")
      continue;
    for(int k = 0; k < 4; ++k) {
      std::string bytes(std::size_t(64 + 96 * k), '\0');
      for(char& c : bytes)
        c = char(rng());
      bytes[3] = char(k * 3); // the sample type of the volume targets
      seed(name, "random" + std::to_string(k), bytes);
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  if(argc == 2 && std::string(argv[1]) == "--list") { // the targets, for run_fuzzers.sh
    for(const auto& t : toposimp_fuzz::targets())
      std::cout << t.name << "\n";
    return 0;
  }
  if(argc != 2) {
    std::cerr << "usage: toposimp_fuzz_seeds OUT_DIR | --list\n";
    return 2;
  }
  out_dir = argv[1];
  std::filesystem::create_directories(out_dir);
  volume_seeds();
  mesh_seeds();
  byte_seeds();
  for(const auto& t : toposimp_fuzz::targets())
    if(!std::filesystem::exists(out_dir + "/" + t.name)) {
      std::cerr << "toposimp_fuzz_seeds: no seed for " << t.name << "\n";
      return 1;
    }
  std::cout << written << " seeds in " << out_dir << "\n";
  return 0;
}
