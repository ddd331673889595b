// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading a polygon mesh file (OFF, OBJ, PLY, STL) into a Triangle_soup.
//
// The readers are our own rather than CGAL::IO::read_polygon_soup(): CGAL's
// readers return a bare `false` on failure (we must say which file and what
// is wrong), take a binary STL whose header begins with "solid" for ASCII,
// and cannot read OFF BINARY files that omit the per-face colour count (as
// real files do). Every reader works on the whole file in memory, checks every
// count against the bytes left before reserving anything, checks every index
// and coordinate, and throws Mesh_read_error naming the file and the problem.
// Polygons of more than three vertices are triangulated: convex ones by a fan,
// others by ear clipping in the best-fitting plane (Newell's normal).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_MESH_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_MESH_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/io/Triangle_soup.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Thrown by `read_mesh()`. `what()` is one line naming the file and the problem, for example
/// `Topological_simplification: cube.off: face 3: vertex index 12 out of range (8 vertices)`.
class Mesh_read_error : public File_read_error
{
public:
  /// An error reading `file`: `problem` says what is wrong.
  Mesh_read_error(const std::string& file, const std::string& problem) : File_read_error(file, problem) {}
};

/// \ingroup PkgTopologicalSimplificationShapes
/// What `read_mesh()` read.
struct Mesh_read_report
{
  /// "OFF", "OFF BINARY", "OBJ", "PLY ascii", "PLY binary_little_endian",
  /// "PLY binary_big_endian", "STL ascii" or "STL binary".
  std::string format;
  std::size_t vertices_read = 0;          ///< vertices in the file (STL: 3 per facet)
  std::size_t polygons_read = 0;          ///< faces in the file
  std::size_t polygons_triangulated = 0;  ///< faces of more than 3 vertices, split into triangles
  std::size_t nonconvex_polygons = 0;     ///< of those, the ones ear-clipped rather than fanned
  std::size_t polygons_dropped = 0;       ///< faces of fewer than 3 vertices, ignored
  std::size_t stl_vertices_merged = 0;    ///< STL: facet corners merged into identical points
  std::size_t triangles = 0;              ///< triangles returned

  /// One line: format and counts.
  std::string to_string() const
  {
    std::string s = format + ": " + std::to_string(vertices_read) + " vertices, " + std::to_string(polygons_read) +
                    " polygons, " + std::to_string(triangles) + " triangles";
    if(polygons_triangulated)
      s += ", " + std::to_string(polygons_triangulated) + " polygons triangulated (" +
           std::to_string(nonconvex_polygons) + " non-convex)";
    if(polygons_dropped)
      s += ", " + std::to_string(polygons_dropped) + " polygons of fewer than 3 vertices dropped";
    if(stl_vertices_merged)
      s += ", " + std::to_string(stl_vertices_merged) + " STL corners merged";
    return s;
  }
};

namespace internal {

using Mesh_point = Triangle_soup::Point;

// Triangulates the polygon `poly` (indices into `pts`) into `out`. Convex
// polygons (in the plane of Newell's normal) become fans; others are ear
// clipped, and whatever ear clipping cannot split (self-overlapping or
// degenerate polygons) is fanned. Returns true when the polygon was convex.
inline bool triangulate_polygon(const std::vector<Mesh_point>& pts, const std::vector<std::uint32_t>& poly,
                                std::vector<Triangle_soup::Triangle>& out, std::vector<std::array<double, 2>>& uv,
                                std::vector<std::uint32_t>& ring)
{
  const std::size_t n = poly.size();
  if(n == 3) {
    out.push_back({{poly[0], poly[1], poly[2]}});
    return true;
  }
  // Newell's normal and a 2D projection along its largest component.
  double nx = 0, ny = 0, nz = 0;
  for(std::size_t i = 0; i < n; ++i) {
    const Mesh_point& a = pts[poly[i]];
    const Mesh_point& b = pts[poly[(i + 1) % n]];
    nx += (a.y() - b.y()) * (a.z() + b.z());
    ny += (a.z() - b.z()) * (a.x() + b.x());
    nz += (a.x() - b.x()) * (a.y() + b.y());
  }
  int drop = 2;
  if(std::abs(nx) >= std::abs(ny) && std::abs(nx) >= std::abs(nz))
    drop = 0;
  else if(std::abs(ny) >= std::abs(nz))
    drop = 1;
  const double sign = (drop == 0 ? nx : drop == 1 ? ny : nz) >= 0 ? 1.0 : -1.0;
  uv.resize(n);
  for(std::size_t i = 0; i < n; ++i) {
    const Mesh_point& p = pts[poly[i]];
    // Keep a right-handed (u, v) so that the polygon is counterclockwise.
    if(drop == 0)
      uv[i] = {{p.y(), p.z()}};
    else if(drop == 1)
      uv[i] = {{p.z(), p.x()}};
    else
      uv[i] = {{p.x(), p.y()}};
    uv[i][1] *= sign;
  }
  auto cross = [&](std::size_t a, std::size_t b, std::size_t c) {
    return (uv[b][0] - uv[a][0]) * (uv[c][1] - uv[a][1]) - (uv[b][1] - uv[a][1]) * (uv[c][0] - uv[a][0]);
  };
  bool convex = true;
  for(std::size_t i = 0; i < n && convex; ++i)
    convex = cross(i, (i + 1) % n, (i + 2) % n) >= 0;
  if(convex) {
    for(std::size_t i = 1; i + 1 < n; ++i)
      out.push_back({{poly[0], poly[i], poly[i + 1]}});
    return true;
  }
  // Ear clipping over the ring of local indices.
  ring.resize(n);
  std::iota(ring.begin(), ring.end(), std::uint32_t(0));
  std::size_t guard = 0;
  std::size_t i = 0;
  while(ring.size() > 3 && guard < 2 * ring.size() + 2) {
    const std::size_t m = ring.size();
    const std::uint32_t a = ring[(i + m - 1) % m], b = ring[i % m], c = ring[(i + 1) % m];
    bool ear = cross(a, b, c) > 0;
    for(std::size_t k = 0; ear && k < m; ++k) {
      const std::uint32_t p = ring[k];
      if(p == a || p == b || p == c)
        continue;
      if(cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0)
        ear = false;
    }
    if(ear) {
      out.push_back({{poly[a], poly[b], poly[c]}});
      ring.erase(ring.begin() + std::ptrdiff_t(i % m));
      guard = 0;
      if(i >= ring.size())
        i = 0;
    } else {
      i = (i + 1) % m;
      ++guard;
    }
  }
  // What is left: a triangle, or a degenerate remainder that we fan.
  for(std::size_t k = 1; k + 1 < ring.size(); ++k)
    out.push_back({{poly[ring[0]], poly[ring[k]], poly[ring[k + 1]]}});
  return false;
}

// Collects polygons, checks their indices and triangulates them.
class Soup_builder
{
public:
  Soup_builder(const std::string& file, Triangle_soup& soup, Mesh_read_report& report)
    : file_(file), soup_(soup), r_(report)
  {}

  void add_point(double x, double y, double z)
  {
    if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw Mesh_read_error(file_, "vertex " + std::to_string(soup_.points.size()) + " has a non-finite coordinate");
    soup_.points.emplace_back(x, y, z);
  }

  // `poly_` holds the face's indices (already made 0-based and non-negative).
  std::vector<std::uint64_t>& polygon() { return poly_; }

  void end_polygon()
  {
    ++r_.polygons_read;
    const std::size_t face = r_.polygons_read - 1;
    for(std::uint64_t v : poly_)
      if(v >= soup_.points.size())
        throw Mesh_read_error(file_, "face " + std::to_string(face) + ": vertex index " + std::to_string(v) +
                                       " out of range (" + std::to_string(soup_.points.size()) + " vertices)");
    if(poly_.size() < 3) {
      ++r_.polygons_dropped;
      poly_.clear();
      return;
    }
    local_.assign(poly_.begin(), poly_.end());
    poly_.clear();
    if(local_.size() > 3) {
      ++r_.polygons_triangulated;
      if(!triangulate_polygon(soup_.points, local_, soup_.triangles, uv_, ring_))
        ++r_.nonconvex_polygons;
    } else
      soup_.triangles.push_back({{local_[0], local_[1], local_[2]}});
  }

  void finish()
  {
    r_.vertices_read = std::max(r_.vertices_read, soup_.points.size());
    r_.triangles = soup_.triangles.size();
    if(soup_.points.size() > std::numeric_limits<std::uint32_t>::max())
      throw Mesh_read_error(file_, "more than 2^32 - 1 vertices");
    if(soup_.triangles.empty())
      throw Mesh_read_error(file_, "no faces (" + std::to_string(soup_.points.size()) + " vertices, " +
                                     std::to_string(r_.polygons_read) + " polygons read)");
  }

private:
  const std::string& file_;
  Triangle_soup& soup_;
  Mesh_read_report& r_;
  std::vector<std::uint64_t> poly_;
  std::vector<std::uint32_t> local_;
  std::vector<std::array<double, 2>> uv_;
  std::vector<std::uint32_t> ring_;
};

// A cursor over the file's bytes, for text and binary formats. `data` is
// null-terminated (a std::string), so strtod never reads past the end.
class Byte_cursor
{
public:
  Byte_cursor(const std::string& file, const std::string& data) : file_(file), d_(data), p_(0) {}

  std::size_t position() const { return p_; }
  void seek(std::size_t p) { p_ = std::min(p, d_.size()); }
  std::size_t left() const { return d_.size() - p_; }
  bool at_end() const { return p_ >= d_.size(); }
  [[noreturn]] void fail(const std::string& what) const { throw Mesh_read_error(file_, what); }

  // Text: skips spaces and tabs (not newlines).
  void skip_blanks()
  {
    while(p_ < d_.size() && (d_[p_] == ' ' || d_[p_] == '\t' || d_[p_] == '\r' || d_[p_] == '\f' || d_[p_] == '\v'))
      ++p_;
  }
  // Text: skips all white space and `comment`-started comments to end of line.
  void skip_space(char comment = 0)
  {
    while(p_ < d_.size()) {
      const char c = d_[p_];
      if(std::isspace(static_cast<unsigned char>(c)))
        ++p_;
      else if(comment && c == comment)
        skip_line();
      else
        break;
    }
  }
  void skip_line()
  {
    while(p_ < d_.size() && d_[p_] != '\n')
      ++p_;
    if(p_ < d_.size())
      ++p_;
  }
  bool at_line_end()
  {
    skip_blanks();
    return p_ >= d_.size() || d_[p_] == '\n';
  }
  // The rest of the current line (without the newline), and moves past it.
  std::string line()
  {
    const std::size_t b = p_;
    while(p_ < d_.size() && d_[p_] != '\n')
      ++p_;
    std::string s = d_.substr(b, p_ - b);
    if(p_ < d_.size())
      ++p_;
    while(!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t'))
      s.pop_back();
    return s;
  }
  // A white-space separated word (empty at the end).
  std::string word(char comment = 0)
  {
    skip_space(comment);
    const std::size_t b = p_;
    while(p_ < d_.size() && !std::isspace(static_cast<unsigned char>(d_[p_])))
      ++p_;
    return d_.substr(b, p_ - b);
  }
  // A number in text; `newlines` allows skipping line ends before it.
  double number(const char* what, bool newlines = true, char comment = 0)
  {
    if(newlines)
      skip_space(comment);
    else
      skip_blanks();
    if(p_ >= d_.size())
      fail("unexpected end of file reading " + std::string(what));
    const char* b = d_.c_str() + p_;
    char* e = nullptr;
    const double x = std::strtod(b, &e);
    if(e == b || (*e && !std::isspace(static_cast<unsigned char>(*e)) && *e != '/'))
      fail("not a number reading " + std::string(what) + ": \"" + d_.substr(p_, std::min<std::size_t>(12, left())) +
           "\"");
    p_ += std::size_t(e - b);
    return x;
  }
  // A non-negative integer count in text.
  std::uint64_t count(const char* what, bool newlines = true, char comment = 0)
  {
    const double x = number(what, newlines, comment);
    if(!(x >= 0) || x != std::floor(x) || x > 1e15)
      fail(std::string(what) + " is not a non-negative integer");
    return std::uint64_t(x);
  }

  // Binary: `n` bytes, or fails naming `what`.
  const unsigned char* bytes(std::size_t n, const char* what)
  {
    if(left() < n)
      fail("file is truncated reading " + std::string(what));
    const unsigned char* b = reinterpret_cast<const unsigned char*>(d_.data()) + p_;
    p_ += n;
    return b;
  }

private:
  const std::string& file_;
  const std::string& d_;
  std::size_t p_;
};

// Decoding of binary numbers.
inline std::uint64_t load_uint(const unsigned char* b, int n, bool big)
{
  std::uint64_t x = 0;
  for(int i = 0; i < n; ++i)
    x |= std::uint64_t(b[big ? n - 1 - i : i]) << (8 * i);
  return x;
}
inline float load_float(const unsigned char* b, bool big)
{
  const std::uint32_t u = std::uint32_t(load_uint(b, 4, big));
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}
inline double load_double(const unsigned char* b, bool big)
{
  const std::uint64_t u = load_uint(b, 8, big);
  double f;
  std::memcpy(&f, &u, 8);
  return f;
}

// Reserves at most what the remaining bytes can hold.
template <class V>
void reserve_bounded(V& v, std::uint64_t count, std::size_t bytes_left, std::size_t min_bytes_each)
{
  v.reserve(std::size_t(std::min<std::uint64_t>(count, bytes_left / std::max<std::size_t>(1, min_bytes_each) + 1)));
}

inline std::string lower(std::string s)
{
  for(char& c : s)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// OFF BINARY: big-endian int32 counts, float32 coordinates, faces as
// (n, n indices, k, k float32 colour components). Files that omit k exist;
// we try the standard layout first and the one without k when the standard
// one does not consume the file exactly.
inline bool read_off_binary_faces(Byte_cursor& in, std::uint64_t nv, std::uint64_t nf, bool with_colour_count,
                                  Soup_builder& out)
{
  try {
    for(std::uint64_t f = 0; f < nf; ++f) {
      const std::uint64_t n = load_uint(in.bytes(4, "a face size"), 4, true);
      if(n > in.left() / 4)
        return false;
      auto& poly = out.polygon();
      poly.clear();
      for(std::uint64_t k = 0; k < n; ++k) {
        const std::uint64_t v = load_uint(in.bytes(4, "a face index"), 4, true);
        if(v >= nv)
          return false;
        poly.push_back(v);
      }
      if(with_colour_count) {
        const std::uint64_t c = load_uint(in.bytes(4, "a face colour count"), 4, true);
        if(c > 4)
          return false;
        in.bytes(std::size_t(4 * c), "a face colour");
      }
      out.end_polygon();
    }
  } catch(const Mesh_read_error&) {
    return false;
  }
  return in.at_end();
}

inline void read_off(const std::string& file, const std::string& data, Triangle_soup& soup, Mesh_read_report& r)
{
  Byte_cursor in(file, data);
  in.skip_space('#');
  std::string magic = in.word();
  // Prefixes of the OFF family we accept: ST, C, N, 4 are per-vertex extras
  // that follow the coordinates on the line (texture, colour, normal); "4OFF"
  // (homogeneous) and "nOFF" are refused.
  std::string m = magic;
  for(const char* pre : {"ST", "C", "N"})
    if(m.rfind(pre, 0) == 0 && m.size() > std::strlen(pre))
      m = m.substr(std::strlen(pre));
  if(m != "OFF")
    in.fail("not an OFF file (first word \"" + magic.substr(0, 16) + "\")");
  in.skip_blanks();
  std::size_t save = in.position();
  const std::string next = in.word();
  if(next == "BINARY") {
    if(magic != "OFF")
      in.fail("binary " + magic + " is not supported (only OFF BINARY)");
    r.format = "OFF BINARY";
    in.skip_line();
    const std::uint64_t nv = load_uint(in.bytes(4, "the vertex count"), 4, true);
    const std::uint64_t nf = load_uint(in.bytes(4, "the face count"), 4, true);
    in.bytes(4, "the edge count");
    if(nv > in.left() / 12)
      in.fail("file is truncated: " + std::to_string(nv) + " vertices announced, room for " +
              std::to_string(in.left() / 12));
    if(nf > in.left() / 4)
      in.fail("file is truncated: " + std::to_string(nf) + " faces announced");
    Soup_builder out(file, soup, r);
    soup.points.reserve(std::size_t(nv));
    for(std::uint64_t v = 0; v < nv; ++v) {
      const unsigned char* b = in.bytes(12, "vertices");
      out.add_point(load_float(b, true), load_float(b + 4, true), load_float(b + 8, true));
    }
    const std::size_t faces_at = in.position();
    Mesh_read_report r0 = r;
    if(!read_off_binary_faces(in, nv, nf, true, out)) {
      soup.triangles.clear();
      r = r0;
      in.seek(faces_at);
      Soup_builder out2(file, soup, r);
      if(!read_off_binary_faces(in, nv, nf, false, out2))
        in.fail("the binary faces are truncated, garbled or have indices out of range");
    }
    r.vertices_read = std::size_t(nv);
    out.finish();
    return;
  }
  in.seek(save);
  r.format = "OFF";
  const std::uint64_t nv = in.count("the vertex count", true, '#');
  const std::uint64_t nf = in.count("the face count", true, '#');
  if(!in.at_line_end())
    in.count("the edge count", false);
  in.skip_line();
  if(nv > in.left() / 6 + 1)
    in.fail("file is truncated: " + std::to_string(nv) + " vertices announced");
  if(nf > in.left() / 6 + 1)
    in.fail("file is truncated: " + std::to_string(nf) + " faces announced");
  Soup_builder out(file, soup, r);
  soup.points.reserve(std::size_t(nv));
  for(std::uint64_t v = 0; v < nv; ++v) {
    const double x = in.number("vertices", true, '#');
    const double y = in.number("vertices", false);
    const double z = in.number("vertices", false);
    out.add_point(x, y, z);
    in.skip_line(); // colours, normals, texture coordinates
  }
  reserve_bounded(soup.triangles, nf, in.left(), 6);
  for(std::uint64_t f = 0; f < nf; ++f) {
    const std::uint64_t n = in.count("a face size", true, '#');
    if(n > in.left())
      in.fail("face " + std::to_string(f) + " announces " + std::to_string(n) + " vertices: file is truncated");
    auto& poly = out.polygon();
    for(std::uint64_t k = 0; k < n; ++k) {
      const double x = in.number("face indices", false);
      if(!(x >= 0) || x != std::floor(x) || x > 4e9)
        in.fail("face " + std::to_string(f) + ": bad vertex index");
      poly.push_back(std::uint64_t(x));
    }
    out.end_polygon();
    in.skip_line(); // face colour
  }
  r.vertices_read = std::size_t(nv);
  out.finish();
}

inline void read_obj(const std::string& file, const std::string& data, Triangle_soup& soup, Mesh_read_report& r)
{
  r.format = "OBJ";
  Byte_cursor in(file, data);
  Soup_builder out(file, soup, r);
  reserve_bounded(soup.points, data.size() / 40, data.size(), 1);
  std::size_t line_no = 0;
  while(!in.at_end()) {
    ++line_no;
    in.skip_blanks();
    if(in.at_line_end()) {
      in.skip_line();
      continue;
    }
    const std::string key = in.word();
    if(key == "v") {
      const double x = in.number("a vertex", false);
      const double y = in.number("a vertex", false);
      const double z = in.number("a vertex", false);
      out.add_point(x, y, z);
    } else if(key == "f" || key == "fo") {
      auto& poly = out.polygon();
      const std::int64_t nv = std::int64_t(soup.points.size());
      while(!in.at_line_end()) {
        const std::string w = in.word();
        // v, v/vt, v/vt/vn or v//vn: the vertex index is before the first '/'.
        const std::string head = w.substr(0, w.find('/'));
        char* e = nullptr;
        const long long i = std::strtoll(head.c_str(), &e, 10);
        if(head.empty() || *e)
          in.fail("line " + std::to_string(line_no) + ": bad face vertex \"" + w.substr(0, 24) + "\"");
        const std::int64_t idx = i > 0 ? std::int64_t(i) - 1 : nv + std::int64_t(i);
        if(i == 0 || idx < 0 || idx >= nv)
          in.fail("line " + std::to_string(line_no) + ": vertex index " + std::to_string(i) + " out of range (" +
                  std::to_string(nv) + " vertices so far)");
        poly.push_back(std::uint64_t(idx));
      }
      out.end_polygon();
    }
    // vt, vn, vp, g, o, s, l, p, usemtl, mtllib, comments: ignored.
    in.skip_line();
  }
  out.finish();
}

// PLY property types.
enum class Ply_type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

inline bool ply_type(const std::string& s, Ply_type& t)
{
  static const std::pair<const char*, Ply_type> names[] = {
      {"char", Ply_type::int8},     {"int8", Ply_type::int8},       {"uchar", Ply_type::uint8},
      {"uint8", Ply_type::uint8},   {"short", Ply_type::int16},     {"int16", Ply_type::int16},
      {"ushort", Ply_type::uint16}, {"uint16", Ply_type::uint16},   {"int", Ply_type::int32},
      {"int32", Ply_type::int32},   {"uint", Ply_type::uint32},     {"uint32", Ply_type::uint32},
      {"float", Ply_type::float32}, {"float32", Ply_type::float32}, {"double", Ply_type::float64},
      {"float64", Ply_type::float64}};
  for(const auto& n : names)
    if(s == n.first) {
      t = n.second;
      return true;
    }
  return false;
}

inline int ply_size(Ply_type t)
{
  switch(t) {
  case Ply_type::int8: case Ply_type::uint8: return 1;
  case Ply_type::int16: case Ply_type::uint16: return 2;
  case Ply_type::int32: case Ply_type::uint32: case Ply_type::float32: return 4;
  case Ply_type::float64: return 8;
  }
  return 1;
}

struct Ply_property
{
  std::string name;
  bool list = false;
  Ply_type count_type = Ply_type::uint8;
  Ply_type type = Ply_type::float32;
};

struct Ply_element
{
  std::string name;
  std::uint64_t count = 0;
  std::vector<Ply_property> properties;
};

// One value of type `t`, binary or text.
inline double ply_value(Byte_cursor& in, Ply_type t, int encoding /* 0 ascii, 1 LE, 2 BE */, const char* what)
{
  if(encoding == 0)
    return in.number(what);
  const bool big = encoding == 2;
  const unsigned char* b = in.bytes(std::size_t(ply_size(t)), what);
  switch(t) {
  case Ply_type::int8: return double(std::int8_t(b[0]));
  case Ply_type::uint8: return double(b[0]);
  case Ply_type::int16: return double(std::int16_t(std::uint16_t(load_uint(b, 2, big))));
  case Ply_type::uint16: return double(load_uint(b, 2, big));
  case Ply_type::int32: return double(std::int32_t(std::uint32_t(load_uint(b, 4, big))));
  case Ply_type::uint32: return double(load_uint(b, 4, big));
  case Ply_type::float32: return double(load_float(b, big));
  case Ply_type::float64: return load_double(b, big);
  }
  return 0;
}

inline void read_ply(const std::string& file, const std::string& data, Triangle_soup& soup, Mesh_read_report& r)
{
  Byte_cursor in(file, data);
  if(in.line() != "ply")
    in.fail("not a PLY file (no \"ply\" first line)");
  int encoding = -1;
  std::vector<Ply_element> elements;
  for(;;) {
    if(in.at_end())
      in.fail("header has no end_header");
    const std::string l = in.line();
    std::vector<std::string> w;
    for(std::size_t b = 0; b < l.size();) {
      while(b < l.size() && std::isspace(static_cast<unsigned char>(l[b])))
        ++b;
      std::size_t e = b;
      while(e < l.size() && !std::isspace(static_cast<unsigned char>(l[e])))
        ++e;
      if(e > b)
        w.push_back(l.substr(b, e - b));
      b = e;
    }
    if(w.empty() || w[0] == "comment" || w[0] == "obj_info")
      continue;
    if(w[0] == "end_header")
      break;
    if(w[0] == "format") {
      if(w.size() < 2)
        in.fail("header: bad format line");
      if(w[1] == "ascii")
        encoding = 0;
      else if(w[1] == "binary_little_endian")
        encoding = 1;
      else if(w[1] == "binary_big_endian")
        encoding = 2;
      else
        in.fail("header: unknown format \"" + w[1].substr(0, 24) + "\"");
      r.format = "PLY " + w[1];
    } else if(w[0] == "element") {
      if(w.size() != 3)
        in.fail("header: bad element line");
      Ply_element e;
      e.name = w[1];
      char* end = nullptr;
      const unsigned long long c = std::strtoull(w[2].c_str(), &end, 10);
      if(*end || w[2][0] == '-')
        in.fail("header: bad count for element " + e.name.substr(0, 24));
      e.count = c;
      elements.push_back(e);
    } else if(w[0] == "property") {
      if(elements.empty())
        in.fail("header: property before any element");
      Ply_property p;
      if(w.size() == 5 && w[1] == "list") {
        p.list = true;
        if(!ply_type(w[2], p.count_type) || !ply_type(w[3], p.type))
          in.fail("header: unknown list type in \"" + l.substr(0, 48) + "\"");
        p.name = w[4];
      } else if(w.size() == 3) {
        if(!ply_type(w[1], p.type))
          in.fail("header: unknown type \"" + w[1].substr(0, 24) + "\"");
        p.name = w[2];
      } else
        in.fail("header: bad property line \"" + l.substr(0, 48) + "\"");
      elements.back().properties.push_back(p);
    } else
      in.fail("header: unknown line \"" + l.substr(0, 48) + "\"");
  }
  if(encoding < 0)
    in.fail("header has no format line");
  Soup_builder out(file, soup, r);
  bool have_vertices = false;
  for(const Ply_element& e : elements) {
    std::size_t min_bytes = 0;
    for(const Ply_property& p : e.properties)
      min_bytes += encoding == 0 ? 2 : std::size_t(ply_size(p.list ? p.count_type : p.type));
    if(min_bytes && e.count > in.left() / min_bytes)
      in.fail("file is truncated: element " + e.name.substr(0, 24) + " announces " + std::to_string(e.count) +
              " items");
    const bool is_vertex = e.name == "vertex";
    const bool is_face = e.name == "face";
    int ix = -1, iy = -1, iz = -1, ifaces = -1;
    for(std::size_t k = 0; k < e.properties.size(); ++k) {
      const Ply_property& p = e.properties[k];
      if(is_vertex && !p.list && p.name == "x") ix = int(k);
      if(is_vertex && !p.list && p.name == "y") iy = int(k);
      if(is_vertex && !p.list && p.name == "z") iz = int(k);
      if(is_face && p.list && (p.name == "vertex_indices" || p.name == "vertex_index") && ifaces < 0) ifaces = int(k);
    }
    if(is_vertex) {
      if(ix < 0 || iy < 0 || iz < 0)
        in.fail("element vertex has no x, y and z properties");
      have_vertices = true;
      soup.points.reserve(std::size_t(e.count));
    }
    if(is_face) {
      if(ifaces < 0)
        in.fail("element face has no vertex_indices list");
      if(!have_vertices)
        in.fail("element face comes before element vertex");
      if(e.properties[std::size_t(ifaces)].type == Ply_type::float32 ||
         e.properties[std::size_t(ifaces)].type == Ply_type::float64)
        in.fail("face indices are floating point");
      reserve_bounded(soup.triangles, e.count, in.left(), min_bytes);
    }
    double xyz[3] = {0, 0, 0};
    for(std::uint64_t item = 0; item < e.count; ++item) {
      for(std::size_t k = 0; k < e.properties.size(); ++k) {
        const Ply_property& p = e.properties[k];
        if(p.list) {
          const double c = ply_value(in, p.count_type, encoding, "a list size");
          if(!(c >= 0) || c != std::floor(c) || c > double(in.left()))
            in.fail("element " + e.name.substr(0, 24) + " " + std::to_string(item) + ": bad list size");
          const std::uint64_t n = std::uint64_t(c);
          const bool keep = is_face && int(k) == ifaces;
          if(!keep && encoding != 0) {
            in.bytes(std::size_t(n) * std::size_t(ply_size(p.type)), "a list");
            continue;
          }
          for(std::uint64_t j = 0; j < n; ++j) {
            const double v = ply_value(in, p.type, encoding, "a list value");
            if(keep) {
              if(!(v >= 0) || v != std::floor(v) || v > 4.3e9)
                in.fail("face " + std::to_string(item) + ": bad vertex index " + std::to_string(v));
              out.polygon().push_back(std::uint64_t(v));
            }
          }
          if(keep)
            out.end_polygon();
        } else {
          const double v = ply_value(in, p.type, encoding, "a property");
          if(is_vertex) {
            if(int(k) == ix) xyz[0] = v;
            if(int(k) == iy) xyz[1] = v;
            if(int(k) == iz) xyz[2] = v;
          }
        }
      }
      if(is_vertex)
        out.add_point(xyz[0], xyz[1], xyz[2]);
    }
  }
  if(!have_vertices)
    in.fail("no vertex element");
  out.finish();
}

// Merges the identical corners of STL facets (STL has no shared vertices).
inline std::size_t merge_identical_points(Triangle_soup& soup)
{
  const std::size_t n = soup.points.size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), std::uint32_t(0));
  auto less = [&](std::uint32_t a, std::uint32_t b) {
    const Mesh_point &p = soup.points[a], &q = soup.points[b];
    if(p.x() != q.x()) return p.x() < q.x();
    if(p.y() != q.y()) return p.y() < q.y();
    if(p.z() != q.z()) return p.z() < q.z();
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<std::uint32_t> id(n);
  std::vector<Mesh_point> pts;
  pts.reserve(n);
  for(std::size_t k = 0; k < n; ++k) {
    if(k == 0 || soup.points[order[k]] != soup.points[order[k - 1]])
      pts.push_back(soup.points[order[k]]);
    id[order[k]] = std::uint32_t(pts.size() - 1);
  }
  for(auto& t : soup.triangles)
    for(auto& v : t)
      v = id[v];
  const std::size_t merged = n - pts.size();
  soup.points.swap(pts);
  return merged;
}

inline void read_stl(const std::string& file, const std::string& data, Triangle_soup& soup, Mesh_read_report& r)
{
  Byte_cursor in(file, data);
  Soup_builder out(file, soup, r);
  // Binary when the size is exactly 84 + 50 n, whatever the header says
  // (many binary files start their header with "solid").
  bool binary = false;
  std::uint64_t n = 0;
  if(data.size() >= 84) {
    n = load_uint(reinterpret_cast<const unsigned char*>(data.data()) + 80, 4, false);
    binary = data.size() == 84 + 50 * n;
  }
  std::size_t b = 0;
  while(b < data.size() && std::isspace(static_cast<unsigned char>(data[b])))
    ++b;
  const bool solid = data.compare(b, 5, "solid") == 0;
  if(binary) {
    r.format = "STL binary";
    in.seek(84);
    soup.points.reserve(std::size_t(3 * n));
    soup.triangles.reserve(std::size_t(n));
    for(std::uint64_t f = 0; f < n; ++f) {
      const unsigned char* p = in.bytes(50, "facets");
      for(int k = 0; k < 3; ++k) {
        const unsigned char* c = p + 12 + 12 * k;
        out.add_point(load_float(c, false), load_float(c + 4, false), load_float(c + 8, false));
        out.polygon().push_back(soup.points.size() - 1);
      }
      out.end_polygon();
    }
  } else if(solid) {
    r.format = "STL ascii";
    in.seek(b);
    in.word();
    in.line(); // the solid's name
    bool in_facet = false;
    for(;;) {
      const std::string w = in.word();
      if(w.empty())
        break;
      if(w == "facet") {
        if(in_facet)
          in.fail("facet " + std::to_string(r.polygons_read) + " has no endfacet");
        in_facet = true;
        in.line(); // normal
      } else if(w == "vertex") {
        if(!in_facet)
          in.fail("vertex outside a facet");
        const double x = in.number("a vertex", false);
        const double y = in.number("a vertex", false);
        const double z = in.number("a vertex", false);
        out.add_point(x, y, z);
        out.polygon().push_back(soup.points.size() - 1);
      } else if(w == "endfacet") {
        if(!in_facet)
          in.fail("endfacet without facet");
        in_facet = false;
        out.end_polygon();
      } else if(w == "outer" || w == "loop" || w == "endloop") {
      } else if(w == "endsolid" || w == "solid") {
        in.line();
      } else
        in.fail("unexpected word \"" + w.substr(0, 24) + "\" after facet " + std::to_string(r.polygons_read));
    }
    if(in_facet)
      in.fail("file is truncated inside facet " + std::to_string(r.polygons_read));
  } else if(data.size() >= 84)
    in.fail("binary STL of " + std::to_string(data.size()) + " bytes, but its header announces " +
            std::to_string(n) + " facets (" + std::to_string(84 + 50 * n) + " bytes): truncated or garbled");
  else
    in.fail("neither an ASCII STL (no \"solid\") nor a binary STL (shorter than 84 bytes)");
  r.vertices_read = soup.points.size();
  out.finish();
  r.stl_vertices_merged = merge_identical_points(soup);
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Reads a polygon mesh file into a triangle soup, choosing the format by the file's
/// extension (case-insensitive): `.off` (ASCII, and "OFF BINARY"), `.obj` (polygons,
/// `v/vt/vn` face syntax, negative indices), `.ply` (ASCII, binary little and big endian; any
/// numeric property types; other elements and properties skipped) and `.stl` (ASCII and
/// binary; a file of exactly 84 + 50 n bytes is binary even when its header starts with
/// "solid"). Polygons of more than three vertices are triangulated (convex ones by a fan,
/// others by ear clipping in their best-fitting plane); faces of fewer than three vertices
/// are dropped. STL facet corners at identical positions are merged into one point. Nothing
/// else is repaired (see `repair_triangle_soup()`).
/// \param path the file
/// \param report if not null, receives the format and the counts
/// \throws Mesh_read_error (an `Invalid_input`) naming the file, for a missing file, an
/// unknown extension, a truncated or garbled file, an index out of range, a non-finite
/// coordinate, or a file without faces.
inline Triangle_soup read_mesh(const std::string& path, Mesh_read_report* report = nullptr)
{
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of("/\\");
  const std::string ext =
      dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : internal::lower(path.substr(dot + 1));
  if(ext != "off" && ext != "obj" && ext != "ply" && ext != "stl")
    throw Mesh_read_error(path, "unknown mesh extension \"" + ext + "\" (expected .off, .obj, .ply or .stl)");
  std::ifstream f(path, std::ios::binary);
  if(!f)
    throw Mesh_read_error(path, "cannot open the file");
  std::string data;
  f.seekg(0, std::ios::end);
  const std::streamoff size = f.tellg();
  if(size < 0)
    throw Mesh_read_error(path, "cannot read the file");
  f.seekg(0, std::ios::beg);
  data.resize(std::size_t(size));
  if(size > 0 && !f.read(&data[0], size))
    throw Mesh_read_error(path, "cannot read the file");
  if(data.empty())
    throw Mesh_read_error(path, "the file is empty");
  Triangle_soup soup;
  Mesh_read_report r;
  if(ext == "off")
    internal::read_off(path, data, soup, r);
  else if(ext == "obj")
    internal::read_obj(path, data, soup, r);
  else if(ext == "ply")
    internal::read_ply(path, data, soup, r);
  else
    internal::read_stl(path, data, soup, r);
  if(report)
    *report = r;
  return soup;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_MESH_H
