// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A mesh packed for the HTML report's viewer: triangles (polygons as fans),
// points quantized to 16 bits in the mesh's bounding cube, one label per
// triangle; above a face budget, decimated by clustering points on a grid,
// for display only.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_DISPLAY_MESH_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_DISPLAY_MESH_H

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

struct Display_mesh
{
  std::vector<std::uint16_t> points;     // 3 per point, 0..65535 across the bounding cube
  std::vector<std::uint32_t> triangles;  // 3 point indices per triangle
  std::vector<std::uint8_t> labels;      // per triangle: 0 unchanged, 1 cut, 2 filled
  std::array<double, 3> centre{0, 0, 0}; // of the bounding cube
  double half_size = 1;                  // of the bounding cube
  std::size_t mesh_triangles = 0;        // before decimation
  bool decimated = false;
};

// Every triangle of `mesh` (a fan per polygon) with its label, the points as
// doubles.
template <class Point>
void triangles_of(const CGAL::Surface_mesh<Point>& mesh, std::vector<std::array<double, 3>>& points,
                  std::vector<std::uint32_t>& triangles, std::vector<std::uint8_t>& labels)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  std::vector<std::uint32_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  for(auto v : mesh.vertices()) {
    index[std::size_t(v)] = std::uint32_t(points.size());
    const auto& q = mesh.point(v);
    points.push_back({CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())});
  }
  // (CGAL 5.5: a map and whether the property exists.)
  const auto label = mesh.template property_map<typename Mesh::Face_index, std::uint8_t>("f:label");
  std::vector<std::uint32_t> ring;
  for(auto f : mesh.faces()) {
    ring.clear();
    for(auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      ring.push_back(index[std::size_t(v)]);
    for(std::size_t j = 1; j + 1 < ring.size(); ++j) {
      triangles.insert(triangles.end(), {ring[0], ring[j], ring[j + 1]});
      labels.push_back(label.second ? std::min<std::uint8_t>(label.first[f], 3) : 0);
    }
  }
}

// Merges the points of each cell of a grid of `cells` per side of the
// bounding cube into their mean, dropping the triangles that collapse.
inline void cluster_points(std::vector<std::array<double, 3>>& points, std::vector<std::uint32_t>& triangles,
                           std::vector<std::uint8_t>& labels, const std::array<double, 3>& lo, double size,
                           std::uint32_t cells)
{
  std::unordered_map<std::uint64_t, std::uint32_t> cell_of;
  std::vector<std::uint32_t> cluster(points.size());
  std::vector<std::array<double, 4>> sum; // x, y, z, count
  for(std::size_t i = 0; i < points.size(); ++i) {
    std::uint64_t key = 0;
    for(int k = 0; k < 3; ++k) {
      const double t = size > 0 ? (points[i][k] - lo[k]) / size : 0;
      key = key * (std::uint64_t(cells) + 1) + std::uint64_t(std::clamp(t * cells, 0.0, double(cells)));
    }
    const auto [it, fresh] = cell_of.emplace(key, std::uint32_t(sum.size()));
    if(fresh)
      sum.push_back({0, 0, 0, 0});
    cluster[i] = it->second;
    for(int k = 0; k < 3; ++k)
      sum[it->second][k] += points[i][k];
    sum[it->second][3] += 1;
  }
  points.resize(sum.size());
  for(std::size_t c = 0; c < sum.size(); ++c)
    points[c] = {sum[c][0] / sum[c][3], sum[c][1] / sum[c][3], sum[c][2] / sum[c][3]};
  std::size_t kept = 0;
  for(std::size_t t = 0; t < labels.size(); ++t) {
    const std::uint32_t a = cluster[triangles[3 * t]], b = cluster[triangles[3 * t + 1]],
                        c = cluster[triangles[3 * t + 2]];
    if(a == b || b == c || a == c)
      continue;
    triangles[3 * kept] = a;
    triangles[3 * kept + 1] = b;
    triangles[3 * kept + 2] = c;
    labels[kept++] = labels[t];
  }
  triangles.resize(3 * kept);
  labels.resize(kept);
}

// `mesh` for display: at most `budget` triangles (clustering on grids ever
// coarser until they fit, or on the coarsest, 8 per side).
template <class Point>
Display_mesh display_mesh(const CGAL::Surface_mesh<Point>& mesh, std::size_t budget)
{
  Display_mesh out;
  std::vector<std::array<double, 3>> points;
  triangles_of(mesh, points, out.triangles, out.labels);
  out.mesh_triangles = out.labels.size();
  std::array<double, 3> lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for(const auto& p : points)
    for(int k = 0; k < 3; ++k)
      if(std::isfinite(p[k])) {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
  for(int k = 0; k < 3; ++k)
    if(lo[k] > hi[k]) // no finite coordinate (an empty mesh)
      lo[k] = hi[k] = 0;
  const double size = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  // A surface clustered on cells of side h keeps about as many triangles as
  // it had with edges of length h, so the first grid has cells of the mean
  // edge times sqrt(triangles / budget); each further try aims at the budget
  // from the last one's count (and shrinks by a tenth at least).
  double edge = 0;
  const std::size_t sampled = std::min<std::size_t>(out.labels.size(), 100000);
  for(std::size_t t = 0; t < sampled; ++t) {
    const auto& a = points[out.triangles[3 * t]];
    const auto& b = points[out.triangles[3 * t + 1]];
    edge += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  }
  edge = sampled ? edge / sampled : 0;
  double cells = 2048;
  if(edge > 0 && size > 0 && out.labels.size() > budget)
    cells = std::clamp(size / (edge * std::sqrt(double(out.labels.size()) / double(budget))), 8.0, 2048.0);
  while(out.labels.size() > budget) {
    std::vector<std::array<double, 3>> p = points;
    std::vector<std::uint32_t> t = out.triangles;
    std::vector<std::uint8_t> l = out.labels;
    cluster_points(p, t, l, lo, size, std::uint32_t(cells));
    out.decimated = true;
    const double next = cells * std::min(0.9, 0.97 * std::sqrt(double(budget) / double(std::max<std::size_t>(1, l.size()))));
    if(l.size() <= budget || next < 8) {
      points.swap(p);
      out.triangles.swap(t);
      out.labels.swap(l);
      break;
    }
    cells = next;
  }
  out.half_size = size > 0 ? size / 2 : 1;
  for(int k = 0; k < 3; ++k)
    out.centre[k] = (lo[k] + hi[k]) / 2;
  out.points.reserve(3 * points.size());
  for(const auto& p : points)
    for(int k = 0; k < 3; ++k) {
      const double t = (p[k] - out.centre[k]) / out.half_size; // in [-1, 1]
      out.points.push_back(std::uint16_t(std::lround(std::clamp((t + 1) / 2, 0.0, 1.0) * 65535)));
    }
  return out;
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_DISPLAY_MESH_H
