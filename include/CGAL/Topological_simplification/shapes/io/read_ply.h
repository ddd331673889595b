// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// PLY reader: ASCII, binary little and big endian; any numeric property
// types; the x, y, z of element vertex and the vertex_indices list of element
// face are kept, other elements and properties skipped.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_PLY_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_PLY_H

#include <CGAL/Topological_simplification/shapes/io/Mesh_read_report.h>
#include <CGAL/Topological_simplification/shapes/io/Triangle_soup.h>
#include <CGAL/Topological_simplification/shapes/io/internal/bytes.h>
#include <CGAL/Topological_simplification/shapes/io/internal/mesh_cursor.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>
#include <CGAL/Topological_simplification/shapes/io/internal/triangle_soup_builder.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

// PLY property types.
enum class Ply_type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

inline std::optional<Ply_type> ply_type(std::string_view s)
{
  static const Spelling<Ply_type> names[] = {
      {"char", Ply_type::int8},     {"int8", Ply_type::int8},       {"uchar", Ply_type::uint8},
      {"uint8", Ply_type::uint8},   {"short", Ply_type::int16},     {"int16", Ply_type::int16},
      {"ushort", Ply_type::uint16}, {"uint16", Ply_type::uint16},   {"int", Ply_type::int32},
      {"int32", Ply_type::int32},   {"uint", Ply_type::uint32},     {"uint32", Ply_type::uint32},
      {"float", Ply_type::float32}, {"float32", Ply_type::float32}, {"double", Ply_type::float64},
      {"float64", Ply_type::float64}};
  return spelled(s, names);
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

// 0 ascii, 1 binary little endian, 2 binary big endian.
struct Ply_header
{
  int encoding = -1;
  std::vector<Ply_element> elements;
};

// One value of type `t`, binary or text.
inline double ply_value(Byte_cursor& in, Ply_type t, int encoding, const char* what)
{
  if(encoding == 0)
    return in.number(what);
  const bool big = encoding == 2;
  const unsigned char* b = in.bytes(std::size_t(ply_size(t)), what);
  switch(t) {
  case Ply_type::int8: return double(std::int8_t(b[0]));
  case Ply_type::uint8: return double(b[0]);
  case Ply_type::int16: return double(load_in_order<std::int16_t>(b, big));
  case Ply_type::uint16: return double(load_in_order<std::uint16_t>(b, big));
  case Ply_type::int32: return double(load_in_order<std::int32_t>(b, big));
  case Ply_type::uint32: return double(load_in_order<std::uint32_t>(b, big));
  case Ply_type::float32: return double(load_in_order<float>(b, big));
  case Ply_type::float64: return load_in_order<double>(b, big);
  }
  return 0;
}

// The "property" line `w` (`l` as written) of the last element.
inline Ply_property ply_property(Byte_cursor& in, const std::vector<std::string_view>& w, const std::string& l)
{
  Ply_property p;
  if(w.size() == 5 && w[1] == "list") {
    p.list = true;
    const std::optional<Ply_type> count_type = ply_type(w[2]), type = ply_type(w[3]);
    if(!count_type || !type)
      in.fail("header: unknown list type in \"" + l.substr(0, 48) + "\"");
    p.count_type = *count_type;
    p.type = *type;
    p.name = std::string(w[4]);
  } else if(w.size() == 3) {
    const std::optional<Ply_type> type = ply_type(w[1]);
    if(!type)
      in.fail("header: unknown type \"" + std::string(w[1].substr(0, 24)) + "\"");
    p.type = *type;
    p.name = std::string(w[2]);
  } else
    in.fail("header: bad property line \"" + l.substr(0, 48) + "\"");
  return p;
}

// The header, from "ply" to "end_header"; the report gets the format.
inline Ply_header read_ply_header(Byte_cursor& in, Mesh_read_report& r)
{
  if(in.line() != "ply")
    in.fail("not a PLY file (no \"ply\" first line)");
  Ply_header h;
  for(;;) {
    if(in.at_end())
      in.fail("header has no end_header");
    const std::string l = in.line();
    const std::vector<std::string_view> w = split_words(l, white_space);
    if(w.empty() || w[0] == "comment" || w[0] == "obj_info")
      continue;
    if(w[0] == "end_header")
      break;
    if(w[0] == "format") {
      if(w.size() < 2)
        in.fail("header: bad format line");
      if(w[1] == "ascii")
        h.encoding = 0;
      else if(w[1] == "binary_little_endian")
        h.encoding = 1;
      else if(w[1] == "binary_big_endian")
        h.encoding = 2;
      else
        in.fail("header: unknown format \"" + std::string(w[1].substr(0, 24)) + "\"");
      r.format = "PLY " + std::string(w[1]);
    } else if(w[0] == "element") {
      if(w.size() != 3)
        in.fail("header: bad element line");
      Ply_element e;
      e.name = std::string(w[1]);
      // The whole word, digits only (a NUL or a sign in it is no count).
      if(!to_number(w[2], e.count))
        in.fail("header: bad count " + shown(w[2]) + " for element " + shown(e.name));
      h.elements.push_back(e);
    } else if(w[0] == "property") {
      if(h.elements.empty())
        in.fail("header: property before any element");
      h.elements.back().properties.push_back(ply_property(in, w, l));
    } else
      in.fail("header: unknown line \"" + l.substr(0, 48) + "\"");
  }
  if(h.encoding < 0)
    in.fail("header has no format line");
  return h;
}

// The items of element `e`: vertices give points, faces give polygons, the
// values of any other element or property are read past.
inline void read_ply_element(Byte_cursor& in, const Ply_element& e, int encoding, Triangle_soup& soup,
                             Soup_builder& out, bool& have_vertices)
{
  const bool is_vertex = e.name == "vertex";
  const bool is_face = e.name == "face";
  std::size_t min_bytes = 0;
  for(const Ply_property& p : e.properties)
    min_bytes += encoding == 0 ? 2 : std::size_t(ply_size(p.list ? p.count_type : p.type));
  if(e.properties.empty() && !is_vertex && !is_face)
    return; // items without properties hold no bytes, whatever their count
  if(min_bytes && e.count > in.left() / min_bytes)
    in.fail("file is truncated: element " + e.name.substr(0, 24) + " announces " + std::to_string(e.count) +
            " items");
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

inline void read_ply(const std::string& file, const std::string& data, Triangle_soup& soup, Mesh_read_report& r)
{
  Byte_cursor in(file, data);
  const Ply_header h = read_ply_header(in, r);
  Soup_builder out(file, soup, r);
  bool have_vertices = false;
  for(const Ply_element& e : h.elements)
    read_ply_element(in, e, h.encoding, soup, out, have_vertices);
  if(!have_vertices)
    in.fail("no vertex element");
  out.finish();
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_PLY_H
