// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// STL reader: binary (a file of exactly 84 + 50 n bytes, whatever its header
// says) and ASCII; the identical corners of facets merged into one point.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_STL_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_STL_H

#include <CGAL/Topological_simplification/shapes/io/Mesh_read_report.h>
#include <CGAL/Topological_simplification/shapes/io/Triangle_soup.h>
#include <CGAL/Topological_simplification/shapes/io/internal/bytes.h>
#include <CGAL/Topological_simplification/shapes/io/internal/mesh_cursor.h>
#include <CGAL/Topological_simplification/shapes/io/internal/triangle_soup_builder.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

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
    n = load_in_order<std::uint32_t>(reinterpret_cast<const unsigned char*>(data.data()) + 80, false);
    binary = data.size() == 84 + 50 * n;
  }
  std::size_t b = byte_order_mark_length(data);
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
        out.add_point(load_in_order<float>(c, false), load_in_order<float>(c + 4, false),
                      load_in_order<float>(c + 8, false));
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

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_STL_H
