// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The triangle soup a mesh reader fills: points checked finite, polygons
// checked against the points and triangulated (convex ones by a fan, others
// by ear clipping in the plane of Newell's normal), the report's counts kept.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_TRIANGLE_SOUP_BUILDER_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_TRIANGLE_SOUP_BUILDER_H

#include <CGAL/Topological_simplification/shapes/io/Mesh_read_report.h>
#include <CGAL/Topological_simplification/shapes/io/Triangle_soup.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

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

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_TRIANGLE_SOUP_BUILDER_H
