// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The grid that Step 1 builds for a volume, in the volume's index frame
// (origin + index * spacing), padded so that the shape never touches its
// border: one layer of outside voxels around the volume. With
// 6-connectivity the voxels are the grid's vertices; with 26-connectivity
// they are its cubes, each spanning its sample point +- spacing / 2, so the
// grid's vertices are the voxel corners.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_VOLUME_GRID_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_VOLUME_GRID_H

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/io/Volume_view.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// The volume (of D = 3 or 4 axes) padded by one layer of voxels strictly
// outside the shape, as double: one pass over the view's samples, in their
// type.
template <std::size_t D>
std::vector<double> padded_values(const Volume_view& v, double iso, Inside inside, std::array<std::uint64_t, D>& n)
{
  std::uint64_t count = 1;
  for(std::size_t a = 0; a < D; ++a)
    count *= n[a] = v.size[a] + 2;
  double lo = iso, hi = iso;
  v.for_each_value([&](const std::array<std::uint64_t, 4>&, double x) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  });
  const double outside = inside == Inside::below ? hi + 1 : lo - 1;
  std::vector<double> out(std::size_t(count), outside);
  v.for_each_value([&](const std::array<std::uint64_t, 4>& at, double x) {
    std::uint64_t i = 0;
    for(std::size_t a = D; a-- > 0;)
      i = i * n[a] + (at[a] + 1);
    out[std::size_t(i)] = x;
  });
  return out;
}

// Vertices per axis of the padded grid of D axes.
template <std::size_t D = 3>
std::array<std::uint64_t, D> volume_grid_size(const Volume_view& v, Connectivity connectivity)
{
  const std::uint64_t extra = connectivity == Connectivity::six ? 2 : 3;
  std::array<std::uint64_t, D> n;
  for(std::size_t a = 0; a < D; ++a)
    n[a] = v.size[a] + extra;
  return n;
}

// Cells of the padded grid of the view's dimension (3, or 4 for a 4D view).
inline std::uint64_t volume_grid_cells(const Volume_view& v, Connectivity connectivity)
{
  const std::array<std::uint64_t, 4> n = volume_grid_size<4>(v, connectivity);
  std::uint64_t cells = 1;
  for(std::size_t a = 0; a < (v.dimension == 4 ? 4u : 3u); ++a)
    cells *= 2 * n[a] - 1;
  return cells;
}

// Calls fn(x) for every x of the box [0, size) of D axes, axis 0 fastest.
template <std::size_t D, class F>
void for_each_grid_point(const std::array<std::uint64_t, D>& size, F&& fn)
{
  for(std::size_t a = 0; a < D; ++a)
    if(size[a] == 0)
      return;
  std::array<std::uint64_t, D> x{};
  for(;;) {
    fn(static_cast<const std::array<std::uint64_t, D>&>(x));
    std::size_t a = 0;
    while(a < D && ++x[a] == size[a])
      x[a++] = 0;
    if(a == D)
      return;
  }
}

constexpr std::size_t power_of_3(int d) { return d == 0 ? 1 : 3 * power_of_3(d - 1); }

// Calls fn(k, d) for every offset d in {-step, 0, step}^D, axis 0 fastest,
// k its rank in that order (in 3D with step 1, neighbour_bit(d)).
template <std::size_t D, class F>
void for_each_offset(int step, F&& fn)
{
  std::array<int, D> d;
  for(std::size_t k = 0; k < power_of_3(int(D)); ++k) {
    std::size_t q = k;
    for(std::size_t a = 0; a < D; ++a, q /= 3)
      d[a] = (int(q % 3) - 1) * step;
    fn(k, static_cast<const std::array<int, D>&>(d));
  }
}

// Calls fn with the Khalimsky coordinates of the voxel cells of cell x in a
// grid of Khalimsky sizes m (any dimension D): its vertices (odd = 0, the
// samples at the vertices: 6-connectivity in 3D) or the top cells on it
// (odd = 1, the samples as top cells: 26), the cells at -1/+1 on each axis
// where x has not the voxels' parity (one side only at the grid's border).
template <std::size_t D, class F>
void for_each_voxel_cell_of(const std::array<std::uint64_t, D>& x, const std::array<std::uint64_t, D>& m,
                            std::uint64_t odd, F&& fn)
{
  std::array<std::uint64_t, D> lo, hi;
  for(std::size_t a = 0; a < D; ++a) {
    const bool same = (x[a] & 1) == odd;
    lo[a] = same || x[a] == 0 ? x[a] + (same ? 0 : 1) : x[a] - 1;
    hi[a] = same || x[a] + 1 == m[a] ? x[a] - (same ? 0 : 1) : x[a] + 1;
  }
  // Every combination, axis 0 fastest, by steps of 2.
  std::array<std::uint64_t, D> w = lo;
  for(;;) {
    fn(static_cast<const std::array<std::uint64_t, D>&>(w));
    std::size_t a = 0;
    while(a < D && w[a] + 2 > hi[a]) {
      w[a] = lo[a];
      ++a;
    }
    if(a == D)
      return;
    w[a] += 2;
  }
}

// The padded grid and its values: per vertex (six) or per cube (twenty_six).
template <int D>
struct Volume_grid
{
  Cubical_complex<D> K;
  std::vector<double> values;
};

// The padded grid of a 3D view (in its index frame, for the contouring), or
// of a 4D one.
template <int D>
Volume_grid<D> volume_grid(const Volume_view& v, const Level_set& level_set)
{
  std::array<std::uint64_t, std::size_t(D)> voxels;
  std::vector<double> values = padded_values(v, level_set.iso, level_set.inside, voxels);
  const auto counts = volume_grid_size<std::size_t(D)>(v, level_set.connectivity);
  if constexpr(D == 3) {
    // The first vertex is one spacing before the first sample point (a
    // padding voxel), or half a spacing before the padding voxel's centre.
    const double back = level_set.connectivity == Connectivity::six ? 1.0 : 1.5;
    const Cubical_complex<3> K(counts, v.spacing,
                               {v.origin[0] - back * v.spacing[0], v.origin[1] - back * v.spacing[1],
                                v.origin[2] - back * v.spacing[2]});
    return Volume_grid<3>{K, std::move(values)};
  } else {
    return Volume_grid<D>{Cubical_complex<D>(counts), std::move(values)};
  }
}

// For 26-connectivity, the values that the contouring interpolates at the
// voxel corners: the corner's time in the top-cell filtration, the smallest
// f of the voxels around it (`f` per padded voxel). Its sign is the corner's
// side, so crossings need no special case, and it is the filtration's own
// function: for a field linear along an edge the crossing is the iso-surface
// moved out by half a spacing (min over the two voxels beside a corner), the
// solid holds the closed cube of every inside voxel, and an unchanged
// region's mesh is the usual smooth interpolated surface. Cut or filled
// corners (side and sign differ) get halfway crossings, as with 6.
inline std::vector<double> corner_times(const Cubical_complex<3>& K, const std::vector<double>& f)
{
  const auto& n = K.vertex_counts(); // corners; voxels are n - 1 per axis
  const std::uint64_t vx = n[0] - 1, vy = n[1] - 1;
  std::vector<double> t(std::size_t(K.number_of_vertices()));
  for(std::uint64_t k = 0; k < n[2]; ++k)
    for(std::uint64_t j = 0; j < n[1]; ++j)
      for(std::uint64_t i = 0; i < n[0]; ++i) {
        double m = std::numeric_limits<double>::infinity();
        for(std::uint64_t z = (k ? k - 1 : 0); z <= k && z + 1 < n[2]; ++z)
          for(std::uint64_t y = (j ? j - 1 : 0); y <= j && y + 1 < n[1]; ++y)
            for(std::uint64_t x = (i ? i - 1 : 0); x <= i && x + 1 < n[0]; ++x)
              m = std::min(m, f[std::size_t(x + vx * (y + vy * z))]);
        t[std::size_t(i + n[0] * (j + n[1] * k))] = m;
      }
  return t;
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_VOLUME_GRID_H
