// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// OFF reader: the ASCII OFF family (OFF, COFF, NOFF, STOFF and their
// combinations, extras after the coordinates ignored) and OFF BINARY, with or
// without the per-face colour count.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_OFF_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_OFF_H

#include <CGAL/Topological_simplification/shapes/io/Mesh_read_report.h>
#include <CGAL/Topological_simplification/shapes/io/Triangle_soup.h>
#include <CGAL/Topological_simplification/shapes/io/internal/bytes.h>
#include <CGAL/Topological_simplification/shapes/io/internal/mesh_cursor.h>
#include <CGAL/Topological_simplification/shapes/io/internal/triangle_soup_builder.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

// OFF BINARY: big-endian int32 counts, float32 coordinates, faces as
// (n, n indices, k, k float32 colour components). Files that omit k exist;
// we try the standard layout first and the one without k when the standard
// one does not consume the file exactly.
inline bool read_off_binary_faces(Byte_cursor& in, std::uint64_t nv, std::uint64_t nf, bool with_colour_count,
                                  Soup_builder& out)
{
  try {
    for(std::uint64_t f = 0; f < nf; ++f) {
      const std::uint64_t n = load_in_order<std::uint32_t>(in.bytes(4, "a face size"), true);
      if(n > in.left() / 4)
        return false;
      auto& poly = out.polygon();
      poly.clear();
      for(std::uint64_t k = 0; k < n; ++k) {
        const std::uint64_t v = load_in_order<std::uint32_t>(in.bytes(4, "a face index"), true);
        if(v >= nv)
          return false;
        poly.push_back(v);
      }
      if(with_colour_count) {
        const std::uint64_t c = load_in_order<std::uint32_t>(in.bytes(4, "a face colour count"), true);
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

// The counts, vertices and faces after "OFF BINARY".
inline void read_off_binary(Byte_cursor& in, const std::string& file, Triangle_soup& soup, Mesh_read_report& r)
{
  r.format = "OFF BINARY";
  in.skip_line();
  const std::uint64_t nv = load_in_order<std::uint32_t>(in.bytes(4, "the vertex count"), true);
  const std::uint64_t nf = load_in_order<std::uint32_t>(in.bytes(4, "the face count"), true);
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
    out.add_point(load_in_order<float>(b, true), load_in_order<float>(b + 4, true), load_in_order<float>(b + 8, true));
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
}

// The counts, vertices and faces after "OFF" (or a prefixed magic word).
inline void read_off_text(Byte_cursor& in, const std::string& file, Triangle_soup& soup, Mesh_read_report& r)
{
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
  const std::size_t save = in.position();
  const std::string next = in.word();
  if(next == "BINARY") {
    if(magic != "OFF")
      in.fail("binary " + magic + " is not supported (only OFF BINARY)");
    read_off_binary(in, file, soup, r);
  } else {
    in.seek(save);
    read_off_text(in, file, soup, r);
  }
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_OFF_H
