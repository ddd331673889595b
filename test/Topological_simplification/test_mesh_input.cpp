// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Mesh input: the readers on files written byte by byte here (every format
// variant, bad inputs of every kind), the repairs on constructed soups, the
// fast winding number against a brute-force solid-angle sum by L'Huilier's
// theorem (an independent formula), and the signed distance grid, whose
// solid must have the Betti numbers of generated solids (torus, genus-2 voxel
// plate). The shared data meshes (tag [data]) are skipped when absent.

#include <CGAL/Topological_simplification/shapes/io/read_mesh.h>
#include <CGAL/Topological_simplification/shapes/mesh_to_volume.h>
#include <CGAL/Topological_simplification/shapes/repair_triangle_soup.h>
#include <CGAL/Topological_simplification/shapes/simplify_volume.h>
#include <CGAL/Topological_simplification/shapes/winding_number.h>

#include <catch2/catch.hpp>

#include "support/soup_fixtures.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using Soup = TS::Triangle_soup;
using P = Soup::Point;

namespace {

std::string temp_dir()
{
  const auto d = std::filesystem::temp_directory_path() / "toposimp_mesh_input_test";
  std::filesystem::create_directories(d);
  return d.string();
}

std::string write_file(const std::string& name, const std::string& bytes)
{
  const std::string path = temp_dir() + "/" + name;
  std::ofstream f(path, std::ios::binary);
  f.write(bytes.data(), std::streamsize(bytes.size()));
  return path;
}

// Byte writers, both orders.
void put_u32(std::string& s, std::uint32_t x, bool big)
{
  for(int i = 0; i < 4; ++i)
    s += char((x >> (8 * (big ? 3 - i : i))) & 0xff);
}
void put_u16(std::string& s, std::uint16_t x, bool big)
{
  for(int i = 0; i < 2; ++i)
    s += char((x >> (8 * (big ? 1 - i : i))) & 0xff);
}
void put_f32(std::string& s, float f, bool big)
{
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  put_u32(s, u, big);
}
void put_f64(std::string& s, double f, bool big)
{
  std::uint64_t u;
  std::memcpy(&u, &f, 8);
  for(int i = 0; i < 8; ++i)
    s += char((u >> (8 * (big ? 7 - i : i))) & 0xff);
}

// The unit cube [0,1]^3 as 6 quads, counterclockwise seen from outside.
const double cube_v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const int cube_q[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};

double signed_volume(const Soup& s)
{
  double v = 0;
  for(const auto& t : s.triangles) {
    const P &a = s.points[t[0]], &b = s.points[t[1]], &c = s.points[t[2]];
    v += (a.x() * (b.y() * c.z() - b.z() * c.y()) - a.y() * (b.x() * c.z() - b.z() * c.x()) +
          a.z() * (b.x() * c.y() - b.y() * c.x())) / 6;
  }
  return v;
}

double total_area(const Soup& s)
{
  double a = 0;
  for(const auto& t : s.triangles)
    a += std::sqrt(CGAL::squared_area(s.points[t[0]], s.points[t[1]], s.points[t[2]]));
  return a;
}

// A read cube: 8 points at the cube's corners, 12 triangles, outward.
void check_cube(const Soup& s, std::size_t points = 8)
{
  CHECK(s.points.size() == points);
  CHECK(s.triangles.size() == 12);
  CHECK(std::abs(total_area(s) - 6) < 1e-12);
  CHECK(std::abs(signed_volume(s) - 1) < 1e-12);
  for(const P& p : s.points)
    for(int a = 0; a < 3; ++a)
      CHECK((p[a] == 0 || p[a] == 1));
}

std::string cube_off_ascii()
{
  std::ostringstream o;
  o << "OFF\n# a comment\n8 6 12\n";
  for(auto& v : cube_v)
    o << v[0] << " " << v[1] << " " << v[2] << "  0.5 0.5 0.5\n"; // extra per-vertex values
  for(auto& q : cube_q)
    o << "4 " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << " 255 0 0\n";
  return o.str();
}

std::string cube_off_binary(bool colour_count)
{
  std::string s = "OFF BINARY\n";
  put_u32(s, 8, true);
  put_u32(s, 6, true);
  put_u32(s, 12, true);
  for(auto& v : cube_v)
    for(double x : v)
      put_f32(s, float(x), true);
  for(auto& q : cube_q) {
    put_u32(s, 4, true);
    for(int i : q)
      put_u32(s, std::uint32_t(i), true);
    if(colour_count) {
      put_u32(s, 3, true);
      for(int k = 0; k < 3; ++k)
        put_f32(s, 0.5f, true);
    }
  }
  return s;
}

std::string cube_obj()
{
  std::ostringstream o;
  o << "# cube\nmtllib x.mtl\no cube\n";
  for(auto& v : cube_v)
    o << "v " << v[0] << " " << v[1] << " " << v[2] << "\n";
  o << "vt 0 0\nvn 0 0 1\ng faces\nusemtl m\ns off\n";
  int n = 0;
  for(auto& q : cube_q) {
    o << "f";
    for(int k = 0; k < 4; ++k) {
      const int i = q[k] + 1;
      switch((n++) % 4) {
      case 0: o << " " << i; break;
      case 1: o << " " << i << "/1"; break;
      case 2: o << " " << i << "/1/1"; break;
      default: o << " " << (i - 9) << "//1"; break; // negative: -1 is the last vertex
      }
    }
    o << "\n";
  }
  return o.str();
}

// PLY cube. encoding 0 ascii, 1 LE, 2 BE; `dbl`: double coordinates,
// `count` the list count type, `index` the list index type.
std::string cube_ply(int encoding, bool dbl, const std::string& count, const std::string& index)
{
  const bool big = encoding == 2;
  std::string s = "ply\nformat ";
  s += encoding == 0 ? "ascii" : encoding == 1 ? "binary_little_endian" : "binary_big_endian";
  s += " 1.0\ncomment hand made\nelement vertex 8\n";
  s += std::string("property ") + (dbl ? "double" : "float") + " x\nproperty uchar red\n";
  s += std::string("property ") + (dbl ? "double" : "float") + " y\n";
  s += std::string("property ") + (dbl ? "double" : "float") + " z\nproperty short extra\n";
  s += "element face 6\nproperty list " + count + " " + index + " vertex_indices\nproperty float quality\n";
  s += "element edge 1\nproperty int vertex1\nproperty list uchar int stuff\nend_header\n";
  auto put_index = [&](const std::string& t, std::uint32_t x) {
    if(t == "uchar" || t == "uint8") s += char(x);
    else if(t == "ushort" || t == "short") put_u16(s, std::uint16_t(x), big);
    else put_u32(s, x, big);
  };
  for(auto& v : cube_v) {
    if(encoding == 0) {
      std::ostringstream o;
      o << v[0] << " 7 " << v[1] << " " << v[2] << " -3\n";
      s += o.str();
      continue;
    }
    auto put = [&](double x) { dbl ? put_f64(s, x, big) : put_f32(s, float(x), big); };
    put(v[0]);
    s += char(7);
    put(v[1]);
    put(v[2]);
    put_u16(s, 0xfffd, big);
  }
  for(auto& q : cube_q) {
    if(encoding == 0) {
      std::ostringstream o;
      o << "4 " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << " 0.5\n";
      s += o.str();
      continue;
    }
    put_index(count, 4);
    for(int i : q)
      put_index(index, std::uint32_t(i));
    put_f32(s, 0.5f, big);
  }
  if(encoding == 0)
    s += "0 2 1 2\n";
  else {
    put_u32(s, 0, big);
    s += char(2);
    put_u32(s, 1, big);
    put_u32(s, 2, big);
  }
  return s;
}

std::string cube_stl_ascii()
{
  std::ostringstream o;
  o << "solid cube\n";
  for(auto& q : cube_q)
    for(int t = 0; t < 2; ++t) {
      const int c[3] = {q[0], q[1 + t], q[2 + t]};
      o << "  facet normal 0 0 0\n    outer loop\n";
      for(int i : c)
        o << "      vertex " << cube_v[i][0] << " " << cube_v[i][1] << " " << cube_v[i][2] << "\n";
      o << "    endloop\n  endfacet\n";
    }
  o << "endsolid cube\n";
  return o.str();
}

std::string cube_stl_binary(const std::string& header)
{
  std::string s = header;
  s.resize(80, ' ');
  put_u32(s, 12, false);
  for(auto& q : cube_q)
    for(int t = 0; t < 2; ++t) {
      const int c[3] = {q[0], q[1 + t], q[2 + t]};
      for(int k = 0; k < 3; ++k)
        put_f32(s, 0, false);
      for(int i : c)
        for(double x : cube_v[i])
          put_f32(s, float(x), false);
      put_u16(s, 0, false);
    }
  return s;
}

// `read_mesh(path)` must throw a Mesh_read_error (a File_read_error) whose
// one-line message names the file and contains `needle`.
void check_error(const std::string& path, const std::string& needle)
{
  INFO("file " << path);
  try {
    TS::read_mesh(path);
    FAIL("no error for " << path);
  } catch(const TS::File_read_error& e) {
    const std::string m = e.what();
    INFO("message: " << m);
    CHECK(dynamic_cast<const TS::Mesh_read_error*>(&e) != nullptr);
    CHECK(e.file() == path);
    // "Topological_simplification: FILE: PROBLEM", control characters shown as '?'.
    CHECK(m.rfind("Topological_simplification: ", 0) == 0);
    CHECK(m.size() == std::string("Topological_simplification: ").size() + e.file().size() + 2 + e.problem().size());
    CHECK(m.find(std::filesystem::path(path).filename().string()) != std::string::npos);
    CHECK(m.find('\n') == std::string::npos);
    CHECK(m.find(needle) != std::string::npos);
  }
}

// Damaged files: success or a clean Invalid_input naming the file, never
// another exception, a crash or a hang.
void damage(const std::string& name, const std::string& bytes)
{
  std::mt19937 g(7);
  std::vector<std::string> variants;
  for(std::size_t n = 0; n < bytes.size(); n += std::max<std::size_t>(1, bytes.size() / 97))
    variants.push_back(bytes.substr(0, n));
  for(int k = 0; k < 100; ++k) {
    std::string b = bytes;
    for(int e = 0; e < 3; ++e)
      b[std::uniform_int_distribution<std::size_t>(0, b.size() - 1)(g)] = char(g());
    variants.push_back(b);
  }
  std::size_t errors = 0;
  for(const std::string& v : variants) {
    const std::string path = write_file(name, v);
    try {
      const Soup s = TS::read_mesh(path);
      CHECK(!s.triangles.empty());
      for(const auto& t : s.triangles)
        for(auto i : t)
          REQUIRE(i < s.points.size());
    } catch(const TS::Invalid_input& e) {
      ++errors;
      const std::string m = e.what();
      if(m.find(name) == std::string::npos || m.find('\n') != std::string::npos)
        FAIL("bad message: " << m);
    }
  }
  CHECK(errors > 0);
}

// The boundary of a union of unit voxels, outward, on a shared vertex grid.
Soup voxel_surface(int nx, int ny, int nz, const std::vector<char>& in)
{
  Soup s;
  for(int k = 0; k <= nz; ++k)
    for(int j = 0; j <= ny; ++j)
      for(int i = 0; i <= nx; ++i)
        s.points.emplace_back(i, j, k);
  auto vid = [&](int i, int j, int k) { return std::uint32_t(i + (nx + 1) * (j + (ny + 1) * k)); };
  auto inside = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && in[std::size_t(i + nx * (j + ny * k))];
  };
  for(int k = 0; k < nz; ++k)
    for(int j = 0; j < ny; ++j)
      for(int i = 0; i < nx; ++i) {
        if(!inside(i, j, k))
          continue;
        for(int a = 0; a < 3; ++a)
          for(int side = 0; side < 2; ++side) {
            int c[3] = {i, j, k};
            int nb[3] = {i, j, k};
            nb[a] += side ? 1 : -1;
            if(inside(nb[0], nb[1], nb[2]))
              continue;
            c[a] += side;
            const int b = (a + 1) % 3, e = (a + 2) % 3;
            const int off[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            std::uint32_t q[4];
            for(int t = 0; t < 4; ++t) {
              int p[3] = {c[0], c[1], c[2]};
              p[b] += off[t][0];
              p[e] += off[t][1];
              q[t] = vid(p[0], p[1], p[2]);
            }
            if(side) {
              s.triangles.push_back({{q[0], q[1], q[2]}});
              s.triangles.push_back({{q[0], q[2], q[3]}});
            } else {
              s.triangles.push_back({{q[0], q[2], q[1]}});
              s.triangles.push_back({{q[0], q[3], q[2]}});
            }
          }
      }
  // Drop the unused grid points (an independent compaction, not the repair's).
  std::vector<std::uint32_t> id(s.points.size(), std::uint32_t(-1));
  Soup out;
  for(auto& t : s.triangles) {
    for(auto& v : t) {
      if(id[v] == std::uint32_t(-1)) {
        id[v] = std::uint32_t(out.points.size());
        out.points.push_back(s.points[v]);
      }
      v = id[v];
    }
    out.triangles.push_back(t);
  }
  return out;
}

// A 5 x 3 x 1 plate of voxels with two holes: genus 2.
Soup genus2_plate()
{
  std::vector<char> in(15, 1);
  in[1 + 5 * 1] = 0;
  in[3 + 5 * 1] = 0;
  return voxel_surface(5, 3, 1, in);
}

// Solid angle by L'Huilier's theorem (independent of Van Oosterom-Strackee).
double lhuilier_solid_angle(const P& q, const P& A, const P& B, const P& C)
{
  const CGAL::Epick::Vector_3 a = A - q, b = B - q, c = C - q;
  auto angle = [](const CGAL::Epick::Vector_3& u, const CGAL::Epick::Vector_3& v) {
    return std::atan2(std::sqrt(CGAL::cross_product(u, v).squared_length()), u * v);
  };
  const double x = angle(b, c), y = angle(c, a), z = angle(a, b);
  const double s = (x + y + z) / 2;
  const double t = std::tan(s / 2) * std::tan((s - x) / 2) * std::tan((s - y) / 2) * std::tan((s - z) / 2);
  const double e = 4 * std::atan(std::sqrt(std::max(0.0, t)));
  const double det = a * CGAL::cross_product(b, c);
  return det > 0 ? e : det < 0 ? -e : 0;
}

double brute_winding(const Soup& s, const P& q)
{
  double w = 0;
  for(const auto& t : s.triangles)
    w += lhuilier_solid_angle(q, s.points[t[0]], s.points[t[1]], s.points[t[2]]);
  return w / (4 * 3.14159265358979323846);
}

std::array<std::size_t, 3> cubical_betti(const Soup& s, std::uint64_t resolution)
{
  TS::Signed_distance_options o;
  o.resolution = resolution;
  const TS::Scalar_volume v = TS::signed_distance_volume(s, o);
  TS::Shape_simplification_options vo;
  vo.simplify = false;
  vo.contour = false;
  const auto r = TS::simplify_volume(v, TS::Level_set{}, vo);
  REQUIRE(r.input_betti.size() == 3);
  return {{r.input_betti[0], r.input_betti[1], r.input_betti[2]}};
}

} // namespace

TEST_CASE("read_mesh reads every format variant of a hand-built cube", "[mesh]")
{
  TS::Mesh_read_report r;
  SECTION("OFF ascii")
  {
    check_cube(TS::read_mesh(write_file("cube.off", cube_off_ascii()), &r));
    CHECK(r.format == "OFF");
    CHECK(r.polygons_read == 6);
    CHECK(r.polygons_triangulated == 6);
  }
  SECTION("OFF BINARY, with and without the per-face colour count")
  {
    check_cube(TS::read_mesh(write_file("cube_bin.OFF", cube_off_binary(true)), &r));
    CHECK(r.format == "OFF BINARY");
    check_cube(TS::read_mesh(write_file("cube_bin2.off", cube_off_binary(false)), &r));
    CHECK(r.format == "OFF BINARY");
  }
  SECTION("OBJ with v/vt/vn syntax and negative indices")
  {
    check_cube(TS::read_mesh(write_file("cube.obj", cube_obj()), &r));
    CHECK(r.format == "OBJ");
  }
  SECTION("PLY ascii, little and big endian, float and double, several list types")
  {
    check_cube(TS::read_mesh(write_file("cube_a.ply", cube_ply(0, false, "uchar", "int")), &r));
    CHECK(r.format == "PLY ascii");
    for(int enc : {1, 2})
      for(bool dbl : {false, true})
        for(const char* count : {"uchar", "int", "uint"})
          for(const char* index : {"int", "uint"}) {
            INFO(enc << " " << dbl << " " << count << " " << index);
            check_cube(TS::read_mesh(write_file("cube_b.PLY", cube_ply(enc, dbl, count, index)), &r));
            CHECK(r.format == (enc == 1 ? "PLY binary_little_endian" : "PLY binary_big_endian"));
          }
  }
  SECTION("STL ascii, binary, and binary whose header starts with solid")
  {
    check_cube(TS::read_mesh(write_file("cube_a.stl", cube_stl_ascii()), &r));
    CHECK(r.format == "STL ascii");
    CHECK(r.stl_vertices_merged == 28);
    check_cube(TS::read_mesh(write_file("cube_b.stl", cube_stl_binary("binary cube")), &r));
    CHECK(r.format == "STL binary");
    check_cube(TS::read_mesh(write_file("cube_c.StL", cube_stl_binary("solid cube, but binary")), &r));
    CHECK(r.format == "STL binary");
  }
}

TEST_CASE("read_mesh triangulates non-convex polygons inside the polygon", "[mesh]")
{
  // An L-shaped hexagon (area 3) in the plane x + y + z = const, and a
  // U-shaped octagon (area 5) in z = 0 written clockwise.
  std::ostringstream o;
  const double L[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const double U[8][2] = {{0, 0}, {0, 2}, {1, 2}, {1, 1}, {2, 1}, {2, 2}, {3, 2}, {3, 0}};
  for(auto& p : L) // a tilted plane: (u, v) -> (u, v, -0.3 u - 0.5 v)
    o << "v " << p[0] << " " << p[1] << " " << -0.3 * p[0] - 0.5 * p[1] << "\n";
  for(auto& p : U)
    o << "v " << p[0] << " " << p[1] << " 5\n";
  o << "f 1 2 3 4 5 6\nf 7 8 9 10 11 12 13 14\n";
  TS::Mesh_read_report r;
  const Soup s = TS::read_mesh(write_file("poly.obj", o.str()), &r);
  CHECK(r.polygons_triangulated == 2);
  CHECK(r.nonconvex_polygons == 2);
  REQUIRE(s.triangles.size() == 4 + 6);
  double areaL = 0, areaU = 0;
  for(std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& tr = s.triangles[t];
    const P& a = s.points[tr[0]];
    const P& b = s.points[tr[1]];
    const P& c = s.points[tr[2]];
    // Projected (x, y) area with sign: every triangle keeps the polygon's orientation.
    const double area2 = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    const double cx = (a.x() + b.x() + c.x()) / 3, cy = (a.y() + b.y() + c.y()) / 3;
    if(t < 4) {
      CHECK(area2 > 0);
      areaL += area2 / 2;
      CHECK(!(cx > 1 && cy > 1)); // centroid inside the L
    } else {
      CHECK(area2 < 0);
      areaU -= area2 / 2;
      CHECK(!(cx > 1 && cx < 2 && cy > 1)); // centroid inside the U
    }
  }
  CHECK(std::abs(areaL - 3) < 1e-12);
  CHECK(std::abs(areaU - 5) < 1e-12);
}

TEST_CASE("read_mesh refuses bad inputs with a message naming the file", "[mesh]")
{
  check_error(temp_dir() + "/does_not_exist.off", "cannot open");
  check_error(write_file("cube.xyz", cube_off_ascii()), "unknown mesh extension");
  check_error(write_file("noext", cube_off_ascii()), "unknown mesh extension");
  for(const char* e : {"empty.off", "empty.obj", "empty.ply", "empty.stl"})
    check_error(write_file(e, ""), "empty");
  // OFF.
  check_error(write_file("bad1.off", "COFFEE\n1 1 0\n"), "not an OFF file");
  check_error(write_file("bad2.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"), "out of range");
  check_error(write_file("bad3.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"), "non-finite");
  check_error(write_file("bad4.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n"), "not a number");
  check_error(write_file("bad5.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "no faces");
  check_error(write_file("bad6.off", "OFF\n3000000000 1 0\n0 0 0\n"), "truncated");
  check_error(write_file("bad7.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n"), "face indices");
  check_error(write_file("bad8.off", cube_off_binary(true).substr(0, 60)), "truncated");
  // OBJ.
  check_error(write_file("bad1.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n"), "out of range");
  check_error(write_file("bad2.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n"), "out of range");
  check_error(write_file("bad3.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n"), "out of range");
  check_error(write_file("bad4.obj", "v 0 0 0\nv 1 0 0\nv 0 1 inf\nf 1 2 3\n"), "non-finite");
  check_error(write_file("bad5.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x3\n"), "bad face vertex");
  check_error(write_file("bad6.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no faces");
  // PLY.
  check_error(write_file("bad1.ply", "plyx\n"), "not a PLY file");
  check_error(write_file("bad2.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"), "end_header");
  check_error(write_file("bad3.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                     "end_header\n0 0\n"),
              "no x, y and z");
  check_error(write_file("bad4.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quaternion x\nend_header\n"),
              "unknown type");
  check_error(write_file("bad5.ply", "ply\nformat xml 1.0\nend_header\n"), "unknown format");
  check_error(write_file("bad6.ply", cube_ply(2, false, "uchar", "int").substr(0, 400)), "truncated");
  {
    std::string b = cube_ply(1, false, "uchar", "int");
    const std::size_t f = b.find("end_header\n") + 11 + 8 * (3 * 4 + 1 + 2);
    b[f + 1] = char(9); // first index of the first face: 9 of 8 vertices
    check_error(write_file("bad7.ply", b), "out of range");
  }
  check_error(write_file("bad8.ply", "ply\nformat ascii 1.0\nelement vertex 3000000000\nproperty float x\n"
                                     "property float y\nproperty float z\nend_header\n0 0 0\n"),
              "truncated");
  // STL.
  check_error(write_file("bad1.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"),
              "truncated");
  check_error(write_file("bad2.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\nvertex 1 0 0\n"
                                     "vertex 0 1 0\nendloop\nendfacet\nendsolid\n"),
              "non-finite");
  check_error(write_file("bad3.stl", cube_stl_binary("garbage").substr(0, 300)), "truncated or garbled");
  check_error(write_file("bad4.stl", "nothing"), "neither");
  check_error(write_file("bad5.stl", "solid x\nendsolid x\n"), "no faces");
  check_error(write_file("bad6.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nverteks 1 0 0\n"),
              "unexpected word");
}

TEST_CASE("read_mesh survives truncated and damaged files of every format", "[mesh]")
{
  damage("dmg.off", cube_off_ascii());
  damage("dmg_bin.off", cube_off_binary(true));
  damage("dmg.obj", cube_obj());
  damage("dmg_a.ply", cube_ply(0, false, "uchar", "int"));
  damage("dmg_le.ply", cube_ply(1, true, "int", "uint"));
  damage("dmg_be.ply", cube_ply(2, false, "uchar", "int"));
  damage("dmg_a.stl", cube_stl_ascii());
  damage("dmg_b.stl", cube_stl_binary("solid but binary"));
}

TEST_CASE("repair_triangle_soup counts each repair on a constructed soup", "[mesh]")
{
  // The cube with every face on its own 4 points (24 points, 16 duplicates),
  // an unused point, a repeated-index face, a collinear face, a duplicate
  // face (reversed), 3 faces flipped, and the whole cube inward.
  Soup s;
  for(auto& q : cube_q) {
    const std::uint32_t b = std::uint32_t(s.points.size());
    for(int i = 3; i >= 0; --i) // reversed: inward
      s.points.emplace_back(cube_v[q[i]][0], cube_v[q[i]][1], cube_v[q[i]][2]);
    s.triangles.push_back({{b, b + 1, b + 2}});
    s.triangles.push_back({{b, b + 2, b + 3}});
  }
  for(std::size_t f : {1, 4, 7})
    std::swap(s.triangles[f][0], s.triangles[f][1]);
  s.points.emplace_back(5, 5, 5);           // unused
  s.points.emplace_back(0.5, 0, 0);         // on the edge (0,0,0)-(1,0,0)
  s.triangles.push_back({{0, 0, 1}});       // repeated index
  s.triangles.push_back({{0, 3, 25}});      // collinear: (1,0,0), (0,0,0), (0.5,0,0)
  s.triangles.push_back(s.triangles[2]);    // duplicate
  std::swap(s.triangles.back()[0], s.triangles.back()[2]);
  REQUIRE(CGAL::collinear(s.points[0], s.points[3], s.points[25]));
  const TS::Soup_repair_report r = TS::repair_triangle_soup(s);
  INFO(r.to_string());
  CHECK(r.vertices_welded == 16);
  CHECK(r.repeated_index_faces_removed == 1);
  CHECK(r.zero_area_faces_removed == 1);
  CHECK(r.duplicate_faces_removed == 1);
  CHECK(r.unused_vertices_removed == 16 + 2); // the welded copies, the unused point, the edge point
  CHECK(r.components == 1);
  CHECK(r.closed_components == 1);
  CHECK(r.non_orientable_components == 0);
  CHECK(r.boundary_edges == 0);
  CHECK(r.non_manifold_edges == 0);
  CHECK(r.components_reversed + r.faces_flipped_for_consistency > 0);
  CHECK(r.to_string().find("duplicate faces 1") != std::string::npos);
  check_cube(s);
}

TEST_CASE("repair_triangle_soup orients a void's shell inward and welds within a tolerance", "[mesh]")
{
  // Outer cube [0,3]^3 inward, inner cube [1,2]^3 outward: both must flip.
  Soup s;
  for(double scale : {3.0, 1.0}) {
    const double o = scale == 3.0 ? 0 : 1;
    const std::uint32_t b = std::uint32_t(s.points.size());
    for(auto& v : cube_v)
      s.points.emplace_back(o + scale * v[0] + 1e-9 * v[1], o + scale * v[1], o + scale * v[2]);
    for(auto& q : cube_q) {
      if(scale == 3.0) {
        s.triangles.push_back({{b + q[0], b + q[2], b + q[1]}});
        s.triangles.push_back({{b + q[0], b + q[3], b + q[2]}});
      } else {
        s.triangles.push_back({{b + q[0], b + q[1], b + q[2]}});
        s.triangles.push_back({{b + q[0], b + q[2], b + q[3]}});
      }
    }
  }
  // A near-duplicate of point 0 used by a separate open triangle.
  s.points.emplace_back(1e-7, 0, 0);
  s.points.emplace_back(-1, 0, 0);
  s.points.emplace_back(-1, -1, 0);
  s.triangles.push_back({{16, 17, 18}});
  Soup exact = s;
  const auto r0 = TS::repair_triangle_soup(exact);
  CHECK(r0.vertices_welded == 0);
  CHECK(r0.components == 3);
  CHECK(r0.closed_components == 2);
  CHECK(r0.inner_shells == 1);
  CHECK(r0.components_reversed == 2);
  CHECK(r0.boundary_edges == 3);
  // Volume of the two shells alone: 27 - 1.
  Soup shells = exact;
  shells.triangles.resize(24);
  CHECK(std::abs(signed_volume(shells) - 26) < 1e-6);
  const auto r1 = TS::repair_triangle_soup(s, TS::Soup_repair_options{1e-6, true, true});
  CHECK(r1.vertices_welded == 1);
  CHECK(r1.components == 3);
  CHECK_THROWS_AS(TS::repair_triangle_soup(s, TS::Soup_repair_options{-1, true, true}), TS::Invalid_input);
}

TEST_CASE("Fast_winding_number agrees with a brute-force solid-angle sum", "[mesh]")
{
  const Soup closed = fixtures::torus_soup(2, 0.75, 40, 24);
  Soup open = closed; // the torus with a band of faces removed
  open.triangles.erase(open.triangles.begin() + 100, open.triangles.begin() + 300);
  CHECK(std::abs(signed_volume(closed) - 2 * 3.14159265358979 * 3.14159265358979 * 2 * 0.75 * 0.75) < 0.5);
  std::mt19937 g(42);
  std::uniform_real_distribution<double> x(-3.5, 3.5), z(-1.5, 1.5);
  std::vector<P> q;
  for(int i = 0; i < 400; ++i)
    q.emplace_back(x(g), x(g), z(g));
  for(const Soup* s : std::vector<const Soup*>{&closed, &open}) {
    std::vector<double> exact(q.size());
    for(std::size_t i = 0; i < q.size(); ++i)
      exact[i] = brute_winding(*s, q[i]);
    // The default beta = 2: mean error below 1e-3, max below 1e-2.
    const TS::Fast_winding_number w2(*s);
    const std::vector<double> f2 = w2(q);
    double sum = 0, worst = 0;
    for(std::size_t i = 0; i < q.size(); ++i) {
      sum += std::abs(f2[i] - exact[i]);
      worst = std::max(worst, std::abs(f2[i] - exact[i]));
      CHECK(w2(q[i]) == f2[i]);
    }
    CHECK(sum / double(q.size()) < 1e-3);
    CHECK(worst < 1e-2);
    // beta = 4: every point below 1e-3.
    const TS::Fast_winding_number w4(*s, 4.0);
    worst = 0;
    for(std::size_t i = 0; i < q.size(); ++i)
      worst = std::max(worst, std::abs(w4(q[i]) - exact[i]));
    CHECK(worst < 1e-3);
    // A huge beta never approximates: agreement to rounding.
    const TS::Fast_winding_number wx(*s, 1e9);
    worst = 0;
    for(std::size_t i = 0; i < q.size(); ++i)
      worst = std::max(worst, std::abs(wx(q[i]) - exact[i]));
    CHECK(worst < 1e-9);
  }
  CHECK_THROWS_AS(TS::Fast_winding_number(closed, 0.0), TS::Invalid_input);
}

TEST_CASE("Fast_winding_number bisects long slivers and keeps the winding number", "[mesh]")
{
  // The unit cube, each face a fan from one corner to 31 points on each
  // edge: slivers up to 1.4 long, the median edge about 1/32.
  Soup fans;
  const int m = 32;
  for(int axis = 0; axis < 3; ++axis)
    for(int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      std::vector<std::array<double, 2>> ring; // counterclockwise in (u, v)
      for(int i = 0; i < m; ++i)
        ring.push_back({{double(i) / m, 0}});
      for(int i = 0; i < m; ++i)
        ring.push_back({{1, double(i) / m}});
      for(int i = 0; i < m; ++i)
        ring.push_back({{1 - double(i) / m, 1}});
      for(int i = 0; i < m; ++i)
        ring.push_back({{0, 1 - double(i) / m}});
      const std::uint32_t b = std::uint32_t(fans.points.size());
      for(const auto& r : ring) {
        double x[3];
        x[axis] = side;
        x[u] = r[0];
        x[v] = r[1];
        fans.points.emplace_back(x[0], x[1], x[2]);
      }
      for(std::uint32_t i = 1; i + 1 < ring.size(); ++i) // outward: (u, v, axis) is right-handed
        fans.triangles.push_back(side ? std::array<std::uint32_t, 3>{{b, b + i, b + i + 1}}
                                      : std::array<std::uint32_t, 3>{{b, b + i + 1, b + i}});
    }
  CHECK(TS::Fast_winding_number(fans).number_of_triangles() > fans.triangles.size());
  // With a finely meshed torus beside it, the median edge is about 0.2.
  const Soup torus = fixtures::torus_soup(2, 0.75, 80, 48);
  const std::uint32_t shift = std::uint32_t(fans.points.size());
  for(const P& p : torus.points)
    fans.points.emplace_back(p.x() + 6, p.y(), p.z());
  for(const auto& t : torus.triangles)
    fans.triangles.push_back({{t[0] + shift, t[1] + shift, t[2] + shift}});
  const TS::Fast_winding_number w(fans);
  CHECK(w.number_of_triangles() > torus.triangles.size() + 4 * (fans.triangles.size() - torus.triangles.size()));
  std::mt19937 g(7);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  double worst = 0;
  int in = 0;
  for(int i = 0; i < 300; ++i) {
    const P p(u(g), u(g), u(g));
    const double exact = brute_winding(fans, p);
    worst = std::max(worst, std::abs(w(p) - exact));
    in += exact > 0.5;
  }
  CHECK(worst < 1e-2);
  CHECK(in > 20);
  // A huge beta: every piece exact, so the sum of the pieces equals the
  // sum over the original triangles to rounding.
  const TS::Fast_winding_number wx(fans, 1e9);
  worst = 0;
  for(int i = 0; i < 100; ++i) {
    const P p(u(g), u(g), u(g));
    worst = std::max(worst, std::abs(wx(p) - brute_winding(fans, p)));
  }
  CHECK(worst < 1e-8);
  // Triangles of one size: nothing to bisect.
  CHECK(TS::Fast_winding_number(torus).number_of_triangles() == torus.triangles.size());
  // Mostly degenerate triangles (a median edge of 0) and one real one:
  // nothing is bisected, and the winding number is that of the real one.
  Soup points_only;
  points_only.points = {P(0, 0, 0), P(1, 0, 0), P(0, 1, 0)};
  for(int i = 0; i < 10; ++i)
    points_only.triangles.push_back({{0, 0, 0}});
  points_only.triangles.push_back({{0, 1, 2}});
  const TS::Fast_winding_number wd(points_only);
  CHECK(wd.number_of_triangles() == points_only.triangles.size());
  const P above(0.2, 0.2, 0.3);
  CHECK(std::abs(wd(above) - brute_winding(points_only, above)) < 1e-9);
}

TEST_CASE("Fast_winding_number is 1 inside and 0 outside closed surfaces", "[mesh]")
{
  Soup cube;
  for(auto& v : cube_v)
    cube.points.emplace_back(v[0], v[1], v[2]);
  for(auto& q : cube_q) {
    cube.triangles.push_back({{std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])}});
    cube.triangles.push_back({{std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])}});
  }
  const Soup torus = fixtures::torus_soup(2, 0.75, 64, 32);
  const TS::Fast_winding_number wc(cube), wt(torus);
  std::mt19937 g(3);
  std::uniform_real_distribution<double> u(-1, 2);
  int in = 0, out = 0;
  for(int i = 0; i < 500; ++i) {
    const P p(u(g), u(g), u(g));
    const bool inside = p.x() > 0.01 && p.x() < 0.99 && p.y() > 0.01 && p.y() < 0.99 && p.z() > 0.01 && p.z() < 0.99;
    const bool outside = p.x() < -0.01 || p.x() > 1.01 || p.y() < -0.01 || p.y() > 1.01 || p.z() < -0.01 ||
                         p.z() > 1.01;
    if(inside) {
      ++in;
      CHECK(std::abs(brute_winding(cube, p) - 1) < 1e-9);
      CHECK(std::abs(wc(p) - 1) < 1e-2);
      CHECK(wc.inside(p));
    } else if(outside) {
      ++out;
      CHECK(std::abs(brute_winding(cube, p)) < 1e-9);
      CHECK(std::abs(wc(p)) < 1e-2);
      CHECK(!wc.inside(p));
    }
  }
  CHECK(in > 10);
  CHECK(out > 200);
  // Torus: on the core circle 1, at the centre and far away 0 (the mesh is
  // inscribed in the analytic torus, so stay 0.05 from its surface); within
  // 1e-2 at the default beta = 2, 1e-3 at beta = 4.
  const TS::Fast_winding_number wt4(torus, 4.0);
  for(int i = 0; i < 16; ++i) {
    const double a = 0.4 * i;
    for(const auto* w : {&wt, &wt4}) {
      const double tol = w == &wt ? 1e-2 : 1e-3;
      CHECK(std::abs((*w)(P(2 * std::cos(a), 2 * std::sin(a), 0)) - 1) < tol);
      CHECK(std::abs((*w)(P(2.6 * std::cos(a), 2.6 * std::sin(a), 0.3)) - 1) < tol);
      CHECK(std::abs((*w)(P(0.5 * std::cos(a), 0.5 * std::sin(a), 0.1 * i))) < tol);
      CHECK(std::abs((*w)(P(20 * std::cos(a), 20 * std::sin(a), a))) < tol);
    }
  }
}

TEST_CASE("signed_distance_volume of generated solids has their Betti numbers", "[mesh]")
{
  const Soup torus = fixtures::torus_soup(2, 0.75, 48, 24);
  CHECK(cubical_betti(torus, 32) == std::array<std::size_t, 3>{{1, 1, 0}});
  const Soup plate = genus2_plate();
  CHECK(std::abs(signed_volume(plate) - 13) < 1e-12); // 15 voxels minus 2 holes: outward
  CHECK(cubical_betti(plate, 40) == std::array<std::size_t, 3>{{1, 2, 0}});
  // Two disjoint tori.
  Soup two = torus;
  const Soup other = fixtures::torus_soup(2, 0.75, 48, 24, 7);
  for(const auto& t : other.triangles)
    two.triangles.push_back({{t[0] + std::uint32_t(torus.points.size()), t[1] + std::uint32_t(torus.points.size()),
                              t[2] + std::uint32_t(torus.points.size())}});
  two.points.insert(two.points.end(), other.points.begin(), other.points.end());
  CHECK(cubical_betti(two, 64) == std::array<std::size_t, 3>{{2, 2, 0}});
  // An open cube (one face missing): the winding number still closes it.
  Soup open;
  for(auto& v : cube_v)
    open.points.emplace_back(v[0], v[1], v[2]);
  for(int f = 1; f < 6; ++f) {
    const auto& q = cube_q[f];
    open.triangles.push_back({{std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])}});
    open.triangles.push_back({{std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])}});
  }
  CHECK(cubical_betti(open, 16) == std::array<std::size_t, 3>{{1, 0, 0}});
}

TEST_CASE("signed_distance_volume: grid in the mesh's coordinates, exact distances in the band", "[mesh]")
{
  const Soup torus = fixtures::torus_soup(2, 0.75, 48, 24);
  TS::Signed_distance_options o;
  o.resolution = 40;
  TS::Signed_distance_report rep;
  const TS::Scalar_volume v = TS::signed_distance_volume(torus, o, &rep);
  CHECK(v.dimension == 3);
  CHECK(v.size[0] == 41 + 6);
  CHECK(v.spacing[0] == Approx(5.5 / 40));
  CHECK(v.origin[0] == Approx(-2.75 - 3 * 5.5 / 40));
  CHECK(rep.points == v.number_of_voxels());
  CHECK(rep.exact_distances < rep.points);
  // Against brute force: exact distance in the band, never below the band beyond, sign
  // of the brute-force winding number everywhere.
  o.band_cells = -1;
  const TS::Scalar_volume all = TS::signed_distance_volume(torus, o);
  std::size_t checked = 0;
  for(std::uint64_t k = 0; k < v.size[2]; k += 3)
    for(std::uint64_t j = 0; j < v.size[1]; j += 2)
      for(std::uint64_t i = 0; i < v.size[0]; i += 2) {
        const P p(v.origin[0] + double(i) * v.spacing[0], v.origin[1] + double(j) * v.spacing[1],
                  v.origin[2] + double(k) * v.spacing[2]);
        double d2 = 1e300;
        for(const auto& t : torus.triangles)
          d2 = std::min(d2, CGAL::to_double(CGAL::squared_distance(
                                p, CGAL::Epick::Triangle_3(torus.points[t[0]], torus.points[t[1]], torus.points[t[2]]))));
        const double d = std::sqrt(d2);
        const bool inside = brute_winding(torus, p) >= 0.5;
        const double x = v.value(i, j, k), y = all.value(i, j, k);
        CHECK((x < 0) == inside);
        CHECK(std::abs(std::abs(y) - d) < 1e-9 + (inside && d == 0 ? 1e-6 : 0));
        if(d <= 2 * v.spacing[0])
          CHECK(std::abs(std::abs(x) - d) < 1e-9);
        else
          CHECK(std::abs(x) >= 2 * v.spacing[0] * (1 - 1e-12));
        ++checked;
      }
  CHECK(checked > 1000);
  // Bad inputs.
  o.resolution = 1;
  CHECK_THROWS_AS(TS::signed_distance_volume(torus, o), TS::Invalid_input);
  o.resolution = 16;
  Soup flat;
  flat.points = {P(0, 0, 0), P(1, 0, 0), P(2, 0, 0)};
  flat.triangles = {{{0, 1, 2}}};
  CHECK_THROWS_AS(TS::signed_distance_volume(flat, o), TS::Invalid_input);
  Soup bad = torus;
  bad.triangles[0][1] = 1u << 30;
  CHECK_THROWS_AS(TS::signed_distance_volume(bad, o), TS::Invalid_input);
}

namespace {

std::string data_meshes()
{
#ifdef TOPOSIMP_SHARED_DATA_DIR
  const std::string d = std::string(TOPOSIMP_SHARED_DATA_DIR) + "/meshes";
  if(std::filesystem::is_directory(d))
    return d;
#endif
  return "";
}

} // namespace

TEST_CASE("data: closed meshes read and give their solids' Betti numbers", "[data][mesh]")
{
  const std::string d = data_meshes();
  if(d.empty()) {
    WARN("shared data folder absent: skipped");
    return;
  }
  struct Case
  {
    const char* file;
    std::uint64_t resolution; // 0: read and grid only (see below)
    std::array<std::size_t, 3> betti;
  };
  // Not checked for Betti numbers here (resolution too high for a unit test):
  // neptune.off (1,3,0) needs more than 280 cells (200: (2,3,0)); horse.ply and
  // lucy.ply (1,0,0) have thin parts that merge or break below 256 (horse at
  // 200: (1,3,0)); footbones.ply and stratocaster.ply are many touching parts
  // whose union's Betti numbers are not the per-part ones (stratocaster at 200:
  // (15,0,0) of 94 parts).
  const Case cases[] = {
      {"mushroom.off", 40, {{1, 0, 0}}},
      {"torus.off", 40, {{1, 1, 0}}},
      {"eight.off", 48, {{1, 2, 0}}},
      {"knot.off", 48, {{1, 1, 0}}},
      {"thepart_degenerated.off", 48, {{1, 2, 0}}},
      {"kitten_nf20k.off", 48, {{1, 1, 0}}},
      {"pinion.off", 64, {{1, 1, 0}}},
      {"fertility.off", 64, {{1, 4, 0}}},
      {"fertility_polygonal_binary.off", 64, {{1, 4, 0}}},
      {"gear_quads.obj", 64, {{1, 1, 0}}},
      {"rockerArm_polygonal.obj", 48, {{1, 1, 0}}},
      {"plate_holes.STL", 64, {{1, 5, 0}}},
      {"fixed_top.ply", 64, {{1, 7, 0}}},
      {"1002_tray_bottom.STL", 200, {{1, 23, 0}}},
      {"neptune.off", 0, {{1, 3, 0}}},
      {"horse.ply", 0, {{1, 0, 0}}},
      {"lucy.ply", 0, {{1, 0, 0}}},
      {"footbones.ply", 0, {{26, 0, 0}}},
      {"stratocaster.ply", 0, {{85 + 9, 9, 0}}},
  };
  for(const Case& c : cases) {
    INFO(c.file);
    TS::Mesh_read_report rr;
    Soup s = TS::read_mesh(d + "/closed/" + c.file, &rr);
    const auto rep = TS::repair_triangle_soup(s);
    INFO(rr.to_string() << "; " << rep.to_string());
    // Removing zero-area faces opens a closed mesh (thepart_degenerated.off:
    // 2 slivers, 6 boundary edges); the winding number does not change.
    if(rep.zero_area_faces_removed == 0)
      CHECK(rep.boundary_edges == 0);
    if(c.resolution == 0) {
      TS::Signed_distance_options o;
      o.resolution = 32;
      const TS::Scalar_volume v = TS::signed_distance_volume(s, o);
      CHECK(v.number_of_voxels() > 0);
      continue;
    }
    CHECK(cubical_betti(s, c.resolution) == c.betti);
  }
}

TEST_CASE("data: noisy and Thingi10K meshes read and give a signed distance grid", "[data][mesh]")
{
  const std::string d = data_meshes();
  if(d.empty()) {
    WARN("shared data folder absent: skipped");
    return;
  }
  std::size_t files = 0;
  for(const char* sub : {"/noisy", "/thingi10k"})
    for(const auto& e : std::filesystem::directory_iterator(d + sub)) {
      const std::string path = e.path().string();
      INFO(path);
      ++files;
      Soup s;
      try {
        s = TS::read_mesh(path);
      } catch(const TS::Invalid_input& x) {
        CHECK(std::string(x.what()).find(e.path().filename().string()) != std::string::npos);
        continue;
      }
      TS::repair_triangle_soup(s);
      TS::Signed_distance_options o;
      o.resolution = 32;
      const TS::Scalar_volume v = TS::signed_distance_volume(s, o);
      std::size_t inside = 0;
      for(double x : v.values) {
        REQUIRE(std::isfinite(x));
        inside += x < 0;
      }
      // 63451.stl: 30 parts thinner than a cell at 32 (checked at 64 below).
      if(e.path().filename() != "63451.stl")
        CHECK(inside > 0);
    }
  CHECK(files == 11 + 14);
  // Known solids among them (README): two tori, and 16 / 30 genus-0 parts.
  CHECK(cubical_betti(TS::read_mesh(d + "/thingi10k/132444.stl"), 64) == std::array<std::size_t, 3>{{2, 2, 0}});
  CHECK(cubical_betti(TS::read_mesh(d + "/thingi10k/63451.stl"), 64) == std::array<std::size_t, 3>{{30, 0, 0}});
  // 521599 (hollow, (1,0,1)) has walls thinner than a cell below about 200
  // cells (64: (1,6,0)); it gives (1,0,1) at 200 (about 28 s), too slow here.
}

TEST_CASE("read_mesh: a PLY element without properties costs nothing, whatever its count", "[mesh]")
{
  // Regression: its items hold no bytes, so the count was never checked
  // against the file and the loop ran 1.3e16 (or 2^64 - 1) empty times.
  check_error(write_file("noprop1.ply", "ply\nformat ascii 1.0\nelement edge 13333333333333333\nend_header\n"),
              "no vertex element");
  std::string cube = cube_ply(1, false, "uchar", "int");
  const std::size_t end = cube.find("end_header\n");
  REQUIRE(end != std::string::npos);
  cube.insert(end, "element junk 18446744073709551615\n");
  check_cube(TS::read_mesh(write_file("noprop2.ply", cube)));
  // A count is the whole word: an embedded NUL ends nothing.
  check_error(write_file("nulcount.ply", std::string("ply\nformat ascii 1.0\nelement vertex 3") + '\0' +
                                           "junk\nproperty float x\nproperty float y\nproperty float z\nend_header\n"),
              "bad count");
  check_error(write_file("signcount.ply", "ply\nformat ascii 1.0\nelement vertex -3\nend_header\n"), "bad count");
}

TEST_CASE("read_mesh: text formats with a UTF-8 byte order mark read like their clean twins", "[mesh]")
{
  const std::string bom = "\xEF\xBB\xBF";
  TS::Mesh_read_report r;
  check_cube(TS::read_mesh(write_file("bom.off", bom + cube_off_ascii()), &r));
  CHECK(r.format == "OFF");
  check_cube(TS::read_mesh(write_file("bom.obj", bom + cube_obj()), &r));
  CHECK(r.format == "OBJ");
  check_cube(TS::read_mesh(write_file("bom_a.ply", bom + cube_ply(0, false, "uchar", "int")), &r));
  CHECK(r.format == "PLY ascii");
  check_cube(TS::read_mesh(write_file("bom_b.ply", bom + cube_ply(1, false, "uchar", "int")), &r));
  CHECK(r.format == "PLY binary_little_endian");
  check_cube(TS::read_mesh(write_file("bom.stl", bom + cube_stl_ascii()), &r));
  CHECK(r.format == "STL ascii");
  // A binary STL's header is bytes, not text: one that starts with the
  // mark's bytes keeps all 80 of them.
  std::string b = cube_stl_binary("binary cube");
  b.replace(0, 3, bom);
  check_cube(TS::read_mesh(write_file("bom_b.stl", b), &r));
  CHECK(r.format == "STL binary");
}
