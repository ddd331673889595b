// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A picture of a mesh from several sides, cuts and fills in their colours:
// the figure people put in papers and issue trackers, drawn without Python
// or a GPU (orthographic views, flat shading, a z-buffer, supersampled).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_RENDER_MESH_VIEWS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_RENDER_MESH_VIEWS_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/internal/rasterizer.h>
#include <CGAL/Topological_simplification/shapes/internal/vec3.h>
#include <CGAL/Topological_simplification/shapes/io/Rgb_image.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// A direction of view, in the convention of matplotlib's `view_init()`: the
/// camera looks at the mesh's centre from `elevation` degrees above the xy
/// plane and `azimuth` degrees around the z axis from +x; z points up.
struct Mesh_view
{
  double elevation = 30; ///< degrees above the xy plane
  double azimuth = 45;   ///< degrees around z, from +x towards +y
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Options of `render_mesh_views()`. Colours are RGB in [0, 1].
struct Mesh_views_options
{
  /// The views, laid out two per row; by default the four of
  /// `render_mesh.py`: a three-quarter view, from (nearly) above, from the
  /// front (+x) and from behind.
  std::vector<Mesh_view> views = {{30, 45}, {85, 0}, {0, 0}, {30, 225}};
  int view_size = 400;                                ///< width and height of each view, in pixels (16 to 4096)
  int supersampling = 3;                              ///< samples per pixel along each axis (1 to 4)
  std::array<double, 3> surface = {0.75, 0.75, 0.75}; ///< faces labelled 0 (unchanged)
  std::array<double, 3> cut = {0.9, 0.2, 0.2};        ///< faces labelled 1 (cuts)
  std::array<double, 3> fill = {0.2, 0.4, 0.95};      ///< faces labelled 2 (fills)
  std::array<double, 3> background = {1, 1, 1};       ///< where no face is
  /// The light, fixed in the mesh's frame; each face is shaded
  /// 0.35 + 0.65 |n . light| (two-sided, so open or inward faces show).
  std::array<double, 3> light = {0.3, 0.5, 0.8};
};

namespace internal {

inline std::array<std::uint8_t, 3> to_rgb8(const std::array<double, 3>& c, double shade = 1)
{
  std::array<std::uint8_t, 3> out{};
  for(int k = 0; k < 3; ++k)
    out[k] = std::uint8_t(std::lround(std::clamp(c[k] * shade, 0.0, 1.0) * 255));
  return out;
}

// The camera of one view: screen right, screen up and towards the camera,
// a right-handed frame (right x up = towards).
struct View_frame
{
  std::array<double, 3> right, up, towards;

  explicit View_frame(const Mesh_view& v)
  {
    const double pi = 3.14159265358979323846;
    const double el = v.elevation * pi / 180, az = v.azimuth * pi / 180;
    right = {-std::sin(az), std::cos(az), 0};
    up = {-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el)};
    towards = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  }
};

// Averages each k x k block of `big` into one pixel of `out` at (ox, oy).
inline void downsample_into(const Z_buffer_rasterizer& big, int k, Rgb_image& out, int ox, int oy)
{
  const int w = big.width() / k, h = big.height() / k;
  const auto& src = big.rgb();
  for(int y = 0; y < h; ++y)
    for(int x = 0; x < w; ++x)
      for(int c = 0; c < 3; ++c) {
        unsigned sum = 0;
        for(int dy = 0; dy < k; ++dy)
          for(int dx = 0; dx < k; ++dx)
            sum += src[3 * (std::size_t(y * k + dy) * big.width() + (x * k + dx)) + c];
        out.rgb[3 * (std::size_t(oy + y) * out.width + (ox + x)) + c] = std::uint8_t((sum + k * k / 2) / (k * k));
      }
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Draws `mesh` from each of `options.views` (orthographic, all at one
/// scale, so that the views compare) and lays them out two per row. Faces
/// take the colour of their `"f:label"` property (0 unchanged, 1 cut,
/// 2 filled; the property the pipelines' output meshes carry), or the surface
/// colour without it; polygons are drawn as fans. The mesh's bounding sphere
/// fills 92 % of each view.
///
/// \throws Invalid_input if a size or the supersampling is out of range, or
/// there is no view.
template <class Point>
Rgb_image render_mesh_views(const CGAL::Surface_mesh<Point>& mesh, const Mesh_views_options& options = {})
{
  using Mesh = CGAL::Surface_mesh<Point>;
  if(options.views.empty())
    throw Invalid_input("render_mesh_views: no view given");
  if(options.view_size < 16 || options.view_size > 4096)
    throw Invalid_input("render_mesh_views: the view size must be 16 to 4096 pixels, not " +
                        std::to_string(options.view_size));
  if(options.supersampling < 1 || options.supersampling > 4)
    throw Invalid_input("render_mesh_views: the supersampling must be 1 to 4, not " +
                        std::to_string(options.supersampling));

  // Points as doubles, and the bounding sphere (centre of the box).
  std::vector<std::array<double, 3>> p(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  std::array<double, 3> lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for(auto v : mesh.vertices()) {
    const auto& q = mesh.point(v);
    p[std::size_t(v)] = {CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())};
    for(int k = 0; k < 3; ++k)
      if(std::isfinite(p[std::size_t(v)][k])) {
        lo[k] = std::min(lo[k], p[std::size_t(v)][k]);
        hi[k] = std::max(hi[k], p[std::size_t(v)][k]);
      }
  }
  std::array<double, 3> centre{0, 0, 0};
  for(int k = 0; k < 3; ++k)
    if(lo[k] <= hi[k])
      centre[k] = (lo[k] + hi[k]) / 2;
  double radius = 0;
  for(auto v : mesh.vertices()) {
    const auto& q = p[std::size_t(v)];
    const double d2 = (q[0] - centre[0]) * (q[0] - centre[0]) + (q[1] - centre[1]) * (q[1] - centre[1]) +
                      (q[2] - centre[2]) * (q[2] - centre[2]);
    if(std::isfinite(d2))
      radius = std::max(radius, std::sqrt(d2));
  }
  if(!(radius > 0))
    radius = 1;

  // Each face's colour, shaded by its normal against the light.
  // (CGAL 5.5: a map and whether the property exists.)
  const auto labels = mesh.template property_map<typename Mesh::Face_index, std::uint8_t>("f:label");
  std::array<double, 3> light = options.light;
  const double light_norm = std::sqrt(internal::dot3(light, light));
  for(double& c : light)
    c = light_norm > 0 ? c / light_norm : 0;
  struct Face
  {
    std::array<std::size_t, 3> v;
    std::array<std::uint8_t, 3> colour;
  };
  std::vector<Face> faces;
  faces.reserve(mesh.number_of_faces());
  for(auto f : mesh.faces()) {
    std::vector<std::size_t> ring;
    for(auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      ring.push_back(std::size_t(v));
    const int label = labels.second ? int(labels.first[f]) : 0;
    const std::array<double, 3>& base = label == 1 ? options.cut : label == 2 ? options.fill : options.surface;
    for(std::size_t j = 1; j + 1 < ring.size(); ++j) {
      const auto &a = p[ring[0]], &b = p[ring[j]], &c = p[ring[j + 1]];
      const internal::Vec3 n = internal::cross3(internal::sub3(b, a), internal::sub3(c, a));
      const double len = std::sqrt(internal::dot3(n, n));
      const double shade = 0.35 + 0.65 * (len > 0 ? std::abs(internal::dot3(n, light)) / len : 0);
      faces.push_back({{ring[0], ring[j], ring[j + 1]}, internal::to_rgb8(base, shade)});
    }
  }

  const int k = options.supersampling, size = options.view_size;
  const int columns = options.views.size() == 1 ? 1 : 2;
  const int rows = int((options.views.size() + columns - 1) / columns);
  Rgb_image image;
  image.width = columns * size;
  image.height = rows * size;
  image.rgb.resize(std::size_t(image.width) * image.height * 3);
  const auto background = internal::to_rgb8(options.background);
  for(std::size_t i = 0; i < image.rgb.size(); ++i)
    image.rgb[i] = background[i % 3];

  const double scale = 0.46 * size * k / radius; // pixels per unit
  std::vector<internal::Screen_vertex> screen(p.size());
  for(std::size_t i = 0; i < options.views.size(); ++i) {
    const internal::View_frame frame(options.views[i]);
    for(auto v : mesh.vertices()) {
      const auto& q = p[std::size_t(v)];
      const internal::Vec3 d = internal::sub3(q, centre);
      screen[std::size_t(v)] = {size * k / 2.0 + scale * internal::dot3(d, frame.right),
                                size * k / 2.0 - scale * internal::dot3(d, frame.up), internal::dot3(d, frame.towards)};
    }
    internal::Z_buffer_rasterizer view(size * k, size * k, background);
    for(const Face& f : faces)
      view.draw(screen[f.v[0]], screen[f.v[1]], screen[f.v[2]], f.colour);
    internal::downsample_into(view, k, image, int(i % columns) * size, int(i / columns) * size);
  }
  return image;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_RENDER_MESH_VIEWS_H
