// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// OBJ reader: `v` vertices and `f`/`fo` polygons (v, v/vt, v/vt/vn or v//vn
// corners; negative indices count back from the last vertex); every other
// statement is ignored.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_OBJ_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_OBJ_H

#include <CGAL/Topological_simplification/shapes/io/Mesh_read_report.h>
#include <CGAL/Topological_simplification/shapes/io/Triangle_soup.h>
#include <CGAL/Topological_simplification/shapes/io/internal/mesh_cursor.h>
#include <CGAL/Topological_simplification/shapes/io/internal/triangle_soup_builder.h>

#include <cstdint>
#include <cstdlib>
#include <string>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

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

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_OBJ_H
