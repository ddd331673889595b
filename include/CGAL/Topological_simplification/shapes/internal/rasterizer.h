// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A z-buffered triangle rasterizer for flat-coloured triangles already in
// screen coordinates (x right, y down, in pixels; larger depth is nearer),
// sampled at pixel centres. What render_mesh_views() draws each view with.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_RASTERIZER_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_RASTERIZER_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

struct Screen_vertex
{
  double x, y, depth;
};

class Z_buffer_rasterizer
{
public:
  Z_buffer_rasterizer(int width, int height, std::array<std::uint8_t, 3> background)
    : width_(width), height_(height), depth_(std::size_t(width) * height, -std::numeric_limits<double>::infinity()),
      rgb_(std::size_t(width) * height * 3)
  {
    for(std::size_t i = 0; i < depth_.size(); ++i)
      std::copy(background.begin(), background.end(), rgb_.begin() + 3 * i);
  }

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::uint8_t>& rgb() const { return rgb_; }

  // Fills the pixels whose centres lie in the triangle (edges included, so
  // that neighbouring triangles leave no cracks), where it is nearer than
  // what is drawn there.
  void draw(const Screen_vertex& a, const Screen_vertex& b, const Screen_vertex& c, std::array<std::uint8_t, 3> colour)
  {
    const double area = edge(a, b, c.x, c.y);
    if(!(std::abs(area) > 0) || !std::isfinite(area)) // degenerate on screen, or not finite
      return;
    // The pixel box, clamped in double before it becomes an int.
    const auto pixel = [](double v, int last) { return int(std::clamp(v, 0.0, double(last))); };
    const int x0 = pixel(std::floor(std::min({a.x, b.x, c.x})), width_ - 1);
    const int x1 = pixel(std::ceil(std::max({a.x, b.x, c.x})), width_ - 1);
    const int y0 = pixel(std::floor(std::min({a.y, b.y, c.y})), height_ - 1);
    const int y1 = pixel(std::ceil(std::max({a.y, b.y, c.y})), height_ - 1);
    const double inv = 1.0 / area;
    for(int y = y0; y <= y1; ++y)
      for(int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        // Barycentric weights, all of the sign of the area inside.
        const double wa = edge(b, c, px, py) * inv, wb = edge(c, a, px, py) * inv, wc = edge(a, b, px, py) * inv;
        if(wa < 0 || wb < 0 || wc < 0)
          continue;
        const double depth = wa * a.depth + wb * b.depth + wc * c.depth;
        const std::size_t i = std::size_t(y) * width_ + x;
        if(depth <= depth_[i])
          continue;
        depth_[i] = depth;
        std::copy(colour.begin(), colour.end(), rgb_.begin() + 3 * i);
      }
  }

private:
  // Twice the signed area of (p, q, (x, y)).
  static double edge(const Screen_vertex& p, const Screen_vertex& q, double x, double y)
  {
    return (q.x - p.x) * (y - p.y) - (q.y - p.y) * (x - p.x);
  }

  int width_, height_;
  std::vector<double> depth_;
  std::vector<std::uint8_t> rgb_;
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_RASTERIZER_H
