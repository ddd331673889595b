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
#include <CGAL/Topological_simplification/internal/phase_clock.h>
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

namespace internal {

// The steps of `signed_distance_volume()`, in the order of operator().
class Signed_distance_grid
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = K::Point_3;
  using Triangle = K::Triangle_3;
  using Iterator = std::vector<Triangle>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

public:
  Signed_distance_grid(const Triangle_soup& soup, const Fast_winding_number& winding,
                       const Signed_distance_options& options)
    : soup_(soup), winding_(winding), options_(options)
  {}

  Scalar_volume operator()(Signed_distance_report& rep)
  {
    check_options();
    collect_triangles(rep);
    make_grid(rep);
    Phase_clock clock;
    winding_signs(rep);
    rep.seconds_winding = clock.lap();
    mark_band();
    exact_distances(rep);
    if(!everywhere_)
      chamfer_beyond_band();
    // Signs.
    const double tiny = h_ * 1e-9;
    for(std::size_t v = 0; v < vol_.values.size(); ++v)
      if(inside_[v])
        vol_.values[v] = -std::max(vol_.values[v], tiny);
    rep.seconds_distance = clock.lap();
    return std::move(vol_);
  }

private:
  void check_options() const
  {
    if(options_.resolution < 2 || options_.resolution > 4096)
      throw Invalid_input("signed_distance_volume: resolution " + std::to_string(options_.resolution) +
                          " is not between 2 and 4096");
    if(options_.margin_cells < 1 || options_.margin_cells > 1024)
      throw Invalid_input("signed_distance_volume: margin_cells must be between 1 and 1024");
    if(!std::isfinite(options_.band_cells))
      throw Invalid_input("signed_distance_volume: band_cells is not finite");
  }

  // The triangles of non-zero area (the distance primitives) and the box of
  // all the soup's triangles.
  void collect_triangles(Signed_distance_report& rep)
  {
    triangles_.reserve(soup_.triangles.size());
    for(int a = 0; a < 3; ++a) {
      lo_[a] = std::numeric_limits<double>::max();
      hi_[a] = -lo_[a];
    }
    for(const auto& t : soup_.triangles) {
      for(std::uint32_t v : t) {
        if(v >= soup_.points.size())
          throw Invalid_input("signed_distance_volume: vertex index " + std::to_string(v) + " out of range");
        const Point& p = soup_.points[v];
        for(int a = 0; a < 3; ++a) {
          if(!std::isfinite(p[a]))
            throw Invalid_input("signed_distance_volume: vertex " + std::to_string(v) + " is not finite");
          lo_[a] = std::min(lo_[a], p[a]);
          hi_[a] = std::max(hi_[a], p[a]);
        }
      }
      const Triangle tr(soup_.points[t[0]], soup_.points[t[1]], soup_.points[t[2]]);
      if(tr.is_degenerate())
        ++rep.degenerate_triangles;
      else
        triangles_.push_back(tr);
    }
    if(triangles_.empty())
      throw Invalid_input("signed_distance_volume: the soup has no triangle of non-zero area");
  }

  // The grid, centred on the box, its values at infinity.
  void make_grid(Signed_distance_report& rep)
  {
    const double extent = std::max({hi_[0] - lo_[0], hi_[1] - lo_[1], hi_[2] - lo_[2]});
    if(!(extent > 0) || !std::isfinite(extent))
      throw Invalid_input("signed_distance_volume: the soup's bounding box is degenerate");
    h_ = extent / double(options_.resolution);
    vol_.dimension = 3;
    vol_.source_type = "float64";
    for(int a = 0; a < 3; ++a) {
      const std::uint64_t cells = std::uint64_t(std::ceil((hi_[a] - lo_[a]) / h_ - 1e-9)) + 2 * options_.margin_cells;
      vol_.size[std::size_t(a)] = cells + 1;
      vol_.spacing[std::size_t(a)] = h_;
      vol_.origin[std::size_t(a)] = (lo_[a] + hi_[a]) / 2 - double(cells) * h_ / 2;
    }
    n0_ = vol_.size[0];
    n1_ = vol_.size[1];
    n2_ = vol_.size[2];
    rep.points = n0_ * n1_ * n2_;
    vol_.values.assign(std::size_t(rep.points), std::numeric_limits<double>::infinity());
  }

  Point point(std::uint64_t i, std::uint64_t j, std::uint64_t k) const
  {
    return Point(vol_.origin[0] + double(i) * h_, vol_.origin[1] + double(j) * h_, vol_.origin[2] + double(k) * h_);
  }

  // Inside: winding number at least 1/2; slices of k on two threads on
  // large grids (each point independent).
  void winding_signs(Signed_distance_report& rep)
  {
    const std::uint64_t np = n0_ * n1_ * n2_;
    inside_.assign(std::size_t(np), 0);
    std::atomic<std::uint64_t> counted(0);
    for_two_halves(use_second_thread(np, 0, 1u << 14), std::size_t(n2_), [&](std::size_t k0, std::size_t k1) {
      std::uint64_t count = 0;
      std::size_t v = std::size_t(k0 * n0_ * n1_);
      for(std::uint64_t k = k0; k < k1; ++k)
        for(std::uint64_t j = 0; j < n1_; ++j)
          for(std::uint64_t i = 0; i < n0_; ++i, ++v) {
            inside_[v] = winding_(point(i, j, k)) >= 0.5;
            count += std::uint64_t(inside_[v]);
          }
      counted += count;
    });
    rep.inside_points += counted;
  }

  // The band: grid points near a triangle's box (all of them when
  // band_cells is negative).
  void mark_band()
  {
    everywhere_ = options_.band_cells < 0;
    band_ = everywhere_ ? 0 : options_.band_cells * h_;
    in_band_.assign(vol_.values.size(), everywhere_ ? 1 : 0);
    if(everywhere_)
      return;
    for(const Triangle& t : triangles_) {
      const auto b = t.bbox();
      std::uint64_t from[3], to[3];
      for(int a = 0; a < 3; ++a) {
        const double l = (b.min(a) - band_ - vol_.origin[std::size_t(a)]) / h_;
        const double u = (b.max(a) + band_ - vol_.origin[std::size_t(a)]) / h_;
        from[a] = std::uint64_t(std::max(0.0, std::ceil(l)));
        to[a] = std::uint64_t(std::min(double(vol_.size[std::size_t(a)] - 1), std::floor(u)));
      }
      for(std::uint64_t k = from[2]; k <= to[2]; ++k)
        for(std::uint64_t j = from[1]; j <= to[1]; ++j)
          for(std::uint64_t i = from[0]; i <= to[0]; ++i)
            in_band_[std::size_t(i + n0_ * (j + n1_ * k))] = 1;
    }
  }

  // The exact distances in the band (AABB tree, the last closest point as hint).
  void exact_distances(Signed_distance_report& rep)
  {
    Tree tree(triangles_.begin(), triangles_.end());
    tree.accelerate_distance_queries();
    Point hint = triangles_.front().vertex(0);
    std::size_t v = 0;
    for(std::uint64_t k = 0; k < n2_; ++k)
      for(std::uint64_t j = 0; j < n1_; ++j)
        for(std::uint64_t i = 0; i < n0_; ++i, ++v)
          if(in_band_[v]) {
            const Point q = point(i, j, k);
            const auto cp = tree.closest_point_and_primitive(q, std::make_pair(hint, triangles_.begin()));
            hint = cp.first;
            vol_.values[v] = std::sqrt(CGAL::squared_distance(q, cp.first));
            ++rep.exact_distances;
          }
  }

  // Chamfer propagation outside the band (forward and backward passes over
  // the 13 neighbours before / after each point), clamped below by the band.
  void chamfer_beyond_band()
  {
    chamfer_pass(true);
    chamfer_pass(false);
    for(std::size_t v = 0; v < vol_.values.size(); ++v)
      if(!in_band_[v])
        vol_.values[v] = std::max(vol_.values[v], band_);
  }

  void chamfer_pass(bool forward)
  {
    const double w[3] = {h_, h_ * std::sqrt(2.0), h_ * std::sqrt(3.0)};
    const std::int64_t s0 = 1, s1 = std::int64_t(n0_), s2 = std::int64_t(n0_ * n1_);
    const int sg = forward ? -1 : 1;
    for(std::uint64_t kk = 0; kk < n2_; ++kk)
      for(std::uint64_t jj = 0; jj < n1_; ++jj)
        for(std::uint64_t ii = 0; ii < n0_; ++ii) {
          const std::uint64_t i = forward ? ii : n0_ - 1 - ii, j = forward ? jj : n1_ - 1 - jj,
                              k = forward ? kk : n2_ - 1 - kk;
          const std::size_t v = std::size_t(i + n0_ * (j + n1_ * k));
          if(in_band_[v])
            continue;
          double best = vol_.values[v];
          // Neighbours earlier in this pass's order: dz = sg, or dz = 0 and dy = sg,
          // or dz = dy = 0 and dx = sg.
          for(int dz = 0; dz <= 1; ++dz)
            for(int dy = -1; dy <= 1; ++dy)
              for(int dx = -1; dx <= 1; ++dx) {
                if(dz == 0 && (dy < 0 || (dy == 0 && dx <= 0)))
                  continue;
                const std::int64_t ni = std::int64_t(i) + sg * dx, nj = std::int64_t(j) + sg * dy,
                                   nk = std::int64_t(k) + sg * dz;
                if(ni < 0 || nj < 0 || nk < 0 || ni >= std::int64_t(n0_) || nj >= std::int64_t(n1_) ||
                   nk >= std::int64_t(n2_))
                  continue;
                const double c = vol_.values[std::size_t(ni * s0 + nj * s1 + nk * s2)] +
                                 w[std::abs(dx) + std::abs(dy) + std::abs(dz) - 1];
                best = std::min(best, c);
              }
          vol_.values[v] = best;
        }
  }

  const Triangle_soup& soup_;
  const Fast_winding_number& winding_;
  const Signed_distance_options& options_;
  std::vector<Triangle> triangles_;  // of non-zero area
  double lo_[3], hi_[3];             // the box of the soup's triangles
  double h_ = 0;                     // the grid's spacing
  Scalar_volume vol_;
  std::uint64_t n0_ = 0, n1_ = 0, n2_ = 0; // its points per axis
  std::vector<char> inside_;         // per grid point
  bool everywhere_ = false;          // exact distances at every point
  double band_ = 0;                  // the band's width
  std::vector<char> in_band_;        // per grid point
};

} // namespace internal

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
  Signed_distance_report rep;
  Scalar_volume vol = internal::Signed_distance_grid(soup, winding, options)(rep);
  if(report)
    *report = rep;
  return vol;
}

inline Scalar_volume signed_distance_volume(const Triangle_soup& soup, const Signed_distance_options& options,
                                            Signed_distance_report* report)
{
  const internal::Phase_clock clock;
  const Fast_winding_number W(soup, options.beta);
  const double build = clock.seconds();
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
