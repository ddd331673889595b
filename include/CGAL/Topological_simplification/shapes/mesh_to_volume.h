// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The cubical path from a mesh: a signed distance grid of a triangle soup,
// ready for simplify_volume() with iso 0 and Inside::below.
//
// The grid covers the soup's bounding box enlarged by a margin of a few
// cells; its longest side has `resolution` cells and its points are in the
// mesh's coordinates. The sign is the generalized winding number's
// (Fast_winding_number): negative where w >= 1/2, so open, self-intersecting
// and non-manifold soups still give a sensible solid. The magnitude is the
// exact unsigned distance (CGAL AABB tree) in a narrow band: the points
// within `band_cells` cells of some triangle's bounding box, found by
// rasterizing the boxes. Farther points get a chamfer (3x3x3, two passes)
// propagation of the band distances, never below the band width: the set
// {value < 0} is exactly the winding-number solid sampled at the grid
// points, and the values stay a good approximation of the distance for the
// geometric measures of the simplification.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_MESH_TO_VOLUME_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_MESH_TO_VOLUME_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>
#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/Triangle_soup.h>
#include <CGAL/Topological_simplification/shapes/winding_number.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Options of `signed_distance_volume()`.
struct Signed_distance_options
{
  std::uint64_t resolution = 128; ///< cells along the longest side of the soup's bounding box (2 to 4096)
  std::uint64_t margin_cells = 3; ///< cells of outside added on every side of the box (at least 1)
  double beta = 2;                ///< accuracy of the fast winding number (see `Fast_winding_number`)
  /// Exact distances for the points within this many cells of a triangle's bounding box;
  /// chamfer propagation beyond. A negative value computes exact distances everywhere.
  double band_cells = 2;
};

/// \ingroup PkgTopologicalSimplificationShapes
/// What `signed_distance_volume()` did.
struct Signed_distance_report
{
  std::uint64_t points = 0;          ///< grid points
  std::uint64_t exact_distances = 0; ///< points of the band (exact distance queries)
  std::uint64_t inside_points = 0;   ///< points of winding number at least 1/2
  std::size_t degenerate_triangles = 0; ///< zero-area triangles left out of the distance tree
  double seconds_winding = 0;        ///< evaluating the winding numbers
  double seconds_distance = 0;       ///< exact distances and chamfer propagation
};

/// \ingroup PkgTopologicalSimplificationShapes
/// The signed distance grid of `soup`: a `Scalar_volume` of `float64` values, negative inside
/// (generalized winding number at least 1/2, never exactly 0 there) and positive or zero
/// outside, whose points are in the soup's coordinates. Pass it to `simplify_volume()` with
/// `iso = 0` and `Inside::below`.
/// \param soup the triangles (any soup; see `repair_triangle_soup()` to orient it first)
/// \param options grid resolution and margin, winding number accuracy, band width
/// \param report if not null, receives counts and timings
/// \throws Invalid_input when the soup has no non-degenerate triangle, an index is out of
/// range, a coordinate is not finite, or the options are out of range.
inline Scalar_volume signed_distance_volume(const Triangle_soup& soup, const Signed_distance_options& options = {},
                                            Signed_distance_report* report = nullptr);

/// \ingroup PkgTopologicalSimplificationShapes
/// As `signed_distance_volume(soup, options, report)`, with a winding number hierarchy of
/// `soup` built by the caller (e.g. shared with another inside test); `options.beta` is
/// then not used.
/// \param soup the triangles
/// \param winding the generalized winding number of `soup`
/// \param options grid resolution and margin, band width
/// \param report if not null, receives counts and timings
/// \throws Invalid_input as `signed_distance_volume(soup, options, report)`.
inline Scalar_volume signed_distance_volume(const Triangle_soup& soup, const Fast_winding_number& winding,
                                            const Signed_distance_options& options = {},
                                            Signed_distance_report* report = nullptr)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = K::Point_3;
  using Triangle = K::Triangle_3;
  using Iterator = std::vector<Triangle>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  using Clock = std::chrono::steady_clock;

  if(options.resolution < 2 || options.resolution > 4096)
    throw Invalid_input("signed_distance_volume: resolution " + std::to_string(options.resolution) +
                        " is not between 2 and 4096");
  if(options.margin_cells < 1 || options.margin_cells > 1024)
    throw Invalid_input("signed_distance_volume: margin_cells must be between 1 and 1024");
  if(!std::isfinite(options.band_cells))
    throw Invalid_input("signed_distance_volume: band_cells is not finite");
  Signed_distance_report rep;
  std::vector<Triangle> triangles;
  triangles.reserve(soup.triangles.size());
  double lo[3] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                  std::numeric_limits<double>::max()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  for(const auto& t : soup.triangles) {
    for(std::uint32_t v : t) {
      if(v >= soup.points.size())
        throw Invalid_input("signed_distance_volume: vertex index " + std::to_string(v) + " out of range");
      const Point& p = soup.points[v];
      for(int a = 0; a < 3; ++a) {
        if(!std::isfinite(p[a]))
          throw Invalid_input("signed_distance_volume: vertex " + std::to_string(v) + " is not finite");
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    }
    const Triangle tr(soup.points[t[0]], soup.points[t[1]], soup.points[t[2]]);
    if(tr.is_degenerate())
      ++rep.degenerate_triangles;
    else
      triangles.push_back(tr);
  }
  if(triangles.empty())
    throw Invalid_input("signed_distance_volume: the soup has no triangle of non-zero area");
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if(!(extent > 0) || !std::isfinite(extent))
    throw Invalid_input("signed_distance_volume: the soup's bounding box is degenerate");

  // The grid, centred on the box.
  const double h = extent / double(options.resolution);
  Scalar_volume vol;
  vol.dimension = 3;
  vol.source_type = "float64";
  for(int a = 0; a < 3; ++a) {
    const std::uint64_t cells = std::uint64_t(std::ceil((hi[a] - lo[a]) / h - 1e-9)) + 2 * options.margin_cells;
    vol.size[std::size_t(a)] = cells + 1;
    vol.spacing[std::size_t(a)] = h;
    vol.origin[std::size_t(a)] = (lo[a] + hi[a]) / 2 - double(cells) * h / 2;
  }
  const std::uint64_t n0 = vol.size[0], n1 = vol.size[1], n2 = vol.size[2];
  const std::uint64_t np = n0 * n1 * n2;
  rep.points = np;
  vol.values.assign(std::size_t(np), std::numeric_limits<double>::infinity());
  auto point = [&](std::uint64_t i, std::uint64_t j, std::uint64_t k) {
    return Point(vol.origin[0] + double(i) * h, vol.origin[1] + double(j) * h, vol.origin[2] + double(k) * h);
  };

  // Winding numbers.
  auto t0 = Clock::now();
  std::vector<char> inside(std::size_t(np), 0);
  {
    // Slices of k on two threads on large grids (each point independent).
    const Fast_winding_number& W = winding;
    std::atomic<std::uint64_t> counted(0);
    internal::for_two_halves(internal::use_second_thread(np, 0, 1u << 14), std::size_t(n2),
                             [&](std::size_t k0, std::size_t k1) {
                               std::uint64_t count = 0;
                               std::size_t v = std::size_t(k0 * n0 * n1);
                               for(std::uint64_t k = k0; k < k1; ++k)
                                 for(std::uint64_t j = 0; j < n1; ++j)
                                   for(std::uint64_t i = 0; i < n0; ++i, ++v) {
                                     inside[v] = W(point(i, j, k)) >= 0.5;
                                     count += std::uint64_t(inside[v]);
                                   }
                               counted += count;
                             });
    rep.inside_points += counted;
  }
  rep.seconds_winding = std::chrono::duration<double>(Clock::now() - t0).count();
  t0 = Clock::now();

  // The band: grid points near a triangle's box.
  const bool everywhere = options.band_cells < 0;
  const double band = everywhere ? 0 : options.band_cells * h;
  std::vector<char> in_band(std::size_t(np), everywhere ? 1 : 0);
  if(!everywhere)
    for(const Triangle& t : triangles) {
      const auto b = t.bbox();
      std::uint64_t from[3], to[3];
      for(int a = 0; a < 3; ++a) {
        const double l = (b.min(a) - band - vol.origin[std::size_t(a)]) / h;
        const double u = (b.max(a) + band - vol.origin[std::size_t(a)]) / h;
        from[a] = std::uint64_t(std::max(0.0, std::ceil(l)));
        to[a] = std::uint64_t(std::min(double(vol.size[std::size_t(a)] - 1), std::floor(u)));
      }
      for(std::uint64_t k = from[2]; k <= to[2]; ++k)
        for(std::uint64_t j = from[1]; j <= to[1]; ++j)
          for(std::uint64_t i = from[0]; i <= to[0]; ++i)
            in_band[std::size_t(i + n0 * (j + n1 * k))] = 1;
    }
  Tree tree(triangles.begin(), triangles.end());
  tree.accelerate_distance_queries();
  {
    Point hint = triangles.front().vertex(0);
    std::size_t v = 0;
    for(std::uint64_t k = 0; k < n2; ++k)
      for(std::uint64_t j = 0; j < n1; ++j)
        for(std::uint64_t i = 0; i < n0; ++i, ++v)
          if(in_band[v]) {
            const Point q = point(i, j, k);
            const auto cp = tree.closest_point_and_primitive(q, std::make_pair(hint, triangles.begin()));
            hint = cp.first;
            vol.values[v] = std::sqrt(CGAL::squared_distance(q, cp.first));
            ++rep.exact_distances;
          }
  }
  // Chamfer propagation outside the band (forward and backward passes over
  // the 13 neighbours before / after each point), clamped below by the band.
  if(!everywhere) {
    const double w[3] = {h, h * std::sqrt(2.0), h * std::sqrt(3.0)};
    auto pass = [&](bool forward) {
      const std::int64_t s0 = 1, s1 = std::int64_t(n0), s2 = std::int64_t(n0 * n1);
      for(std::uint64_t kk = 0; kk < n2; ++kk)
        for(std::uint64_t jj = 0; jj < n1; ++jj)
          for(std::uint64_t ii = 0; ii < n0; ++ii) {
            const std::uint64_t i = forward ? ii : n0 - 1 - ii, j = forward ? jj : n1 - 1 - jj,
                                k = forward ? kk : n2 - 1 - kk;
            const std::size_t v = std::size_t(i + n0 * (j + n1 * k));
            if(in_band[v])
              continue;
            double best = vol.values[v];
            const int sg = forward ? -1 : 1;
            // Neighbours earlier in this pass's order: dz = sg, or dz = 0 and dy = sg,
            // or dz = dy = 0 and dx = sg.
            for(int dz = 0; dz <= 1; ++dz)
              for(int dy = -1; dy <= 1; ++dy)
                for(int dx = -1; dx <= 1; ++dx) {
                  if(dz == 0 && (dy < 0 || (dy == 0 && dx <= 0)))
                    continue;
                  const std::int64_t ni = std::int64_t(i) + sg * dx, nj = std::int64_t(j) + sg * dy,
                                     nk = std::int64_t(k) + sg * dz;
                  if(ni < 0 || nj < 0 || nk < 0 || ni >= std::int64_t(n0) || nj >= std::int64_t(n1) ||
                     nk >= std::int64_t(n2))
                    continue;
                  const double c = vol.values[std::size_t(ni * s0 + nj * s1 + nk * s2)] +
                                   w[std::abs(dx) + std::abs(dy) + std::abs(dz) - 1];
                  best = std::min(best, c);
                }
            vol.values[v] = best;
          }
    };
    pass(true);
    pass(false);
    for(std::size_t v = 0; v < vol.values.size(); ++v)
      if(!in_band[v])
        vol.values[v] = std::max(vol.values[v], band);
  }
  // Signs.
  const double tiny = h * 1e-9;
  for(std::size_t v = 0; v < vol.values.size(); ++v)
    if(inside[v])
      vol.values[v] = -std::max(vol.values[v], tiny);
  rep.seconds_distance = std::chrono::duration<double>(Clock::now() - t0).count();
  if(report)
    *report = rep;
  return vol;
}

inline Scalar_volume signed_distance_volume(const Triangle_soup& soup, const Signed_distance_options& options,
                                            Signed_distance_report* report)
{
  const auto t0 = std::chrono::steady_clock::now();
  const Fast_winding_number W(soup, options.beta);
  const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Signed_distance_report rep;
  Scalar_volume vol = signed_distance_volume(soup, W, options, &rep);
  rep.seconds_winding += build;
  if(report)
    *report = rep;
  return vol;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_MESH_TO_VOLUME_H
