// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The peak memory of simplify_volume(), estimated before anything large is
// allocated, and the refusal when it exceeds the memory available. The
// estimate reads the samples once (two slices of flags) and counts what the
// peak grows with: the cells of the padded doubled grid and |Euler
// characteristic| of the shape (the features: pairs, generators, cuts and
// fills, and the mesh's folds). The coefficients were fitted on measured
// peaks; the manual lists the fit and its errors.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_MEMORY_ESTIMATE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_MEMORY_ESTIMATE_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/internal/volume_grid.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Thrown by `simplify_volume()` when the estimated peak exceeds the memory
/// available or `Shape_simplification_options::max_memory_bytes`. The message
/// gives the estimate, the limit and the largest grid that would fit.
class Insufficient_memory : public Invalid_input
{
public:
  /// The refusal of a call estimated at `estimate` bytes against `limit`.
  Insufficient_memory(const std::string& what, std::uint64_t estimate, std::uint64_t limit)
    : Invalid_input(what), estimate_(estimate), limit_(limit)
  {}
  /// The estimated peak in bytes.
  std::uint64_t estimate() const { return estimate_; }
  /// The limit in bytes it was compared with.
  std::uint64_t limit() const { return limit_; }

private:
  std::uint64_t estimate_, limit_;
};

/// \ingroup PkgTopologicalSimplificationShapes
/// The memory the system can give this process without swapping, in bytes:
/// `MemAvailable` of `/proc/meminfo` on Linux; 0 where it is not known (no
/// check is made then).
inline std::uint64_t available_memory_bytes()
{
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while(in >> key >> kib >> unit)
    if(key == "MemAvailable:")
      return kib * 1024;
  return 0;
}

namespace internal {

// Bytes of the peak per counted item, fitted on simplify_volume()'s measured
// peaks (6-connectivity, 32-bit cell ids, mesh on; the manual has the fit).
struct Memory_model
{
  static constexpr double per_cell = 31.4;           // filtration, persistence, Algorithm 1, the mesh
  static constexpr double per_feature = 132.3e3;     // per unit of |Euler characteristic|
  static constexpr double per_cell_voxels = 5.5;     // the volume output's settling and repair rounds
  static constexpr double wide_index_factor = 1.8;   // 64-bit cell ids (not measured: arrays of ids double)

  double volume_bytes = 0; // the terms, which grow with the volume

  // The estimate for the volume scaled by t per axis.
  double at_scale(double t) const { return volume_bytes * t * t * t; }
};

// The Euler characteristics of two complexes of the padded sample grid: the
// cubes whose corners are all inside, and those whose corners are all
// outside. A z slice at a time: for every padded point p, the vertex, edges,
// squares and cube whose lowest corner is p.
struct Grid_counts
{
  std::int64_t euler_inside = 0, euler_outside = 0;
};

inline Grid_counts count_grid(const Volume_view& volume, const Level_set& level_set)
{
  const std::uint64_t nx = volume.size[0] + 2, ny = volume.size[1] + 2, nz = volume.size[2] + 2;
  std::vector<std::uint8_t> below(nx * ny, 0), above(nx * ny, 0); // slices z and z + 1 of the padded grid
  auto fill = [&](std::vector<std::uint8_t>& s, std::uint64_t z) { // padded z: 0 and nz - 1 are padding
    std::fill(s.begin(), s.end(), std::uint8_t(0));
    if(z == 0 || z + 1 >= nz)
      return;
    for(std::uint64_t y = 1; y + 1 < ny; ++y)
      for(std::uint64_t x = 1; x + 1 < nx; ++x)
        s[y * nx + x] = level_set.contains(volume.value(x - 1, y - 1, z - 1, 0)) ? 1 : 0;
  };
  Grid_counts g;
  fill(above, 0);
  for(std::uint64_t z = 0; z < nz; ++z) {
    std::swap(below, above);
    if(z + 1 < nz)
      fill(above, z + 1);
    for(std::uint64_t y = 0; y < ny; ++y)
      for(std::uint64_t x = 0; x < nx; ++x) {
        // corner[k]: the point p + (k & 1, k >> 1 & 1, k >> 2 & 1), when in the padded grid
        int corner[8];
        bool exists[8];
        for(int k = 0; k < 8; ++k) {
          const std::uint64_t cx = x + (k & 1), cy = y + (k >> 1 & 1), cz = z + (k >> 2 & 1);
          exists[k] = cx < nx && cy < ny && cz < nz;
          corner[k] = exists[k] ? ((k >> 2 & 1) ? above : below)[cy * nx + cx] : 0;
        }
        // the 8 cells of lowest corner p, as the corner sets 0..7 (bit a: along axis a)
        for(int cell = 0; cell < 8; ++cell) {
          bool in_grid = true, all_in = true, all_out = true;
          int dim = 0;
          for(int k = 0; k < 8; ++k) {
            if((k & ~cell) != 0) // corner k is not a corner of this cell
              continue;
            in_grid = in_grid && exists[k];
            all_in = all_in && corner[k] == 1;
            all_out = all_out && corner[k] == 0;
          }
          if(!in_grid)
            continue;
          for(int c = cell; c; c >>= 1)
            dim += c & 1;
          const int sign = dim % 2 ? -1 : 1;
          g.euler_inside += all_in ? sign : 0;
          g.euler_outside += all_out ? sign : 0;
        }
      }
  }
  return g;
}

inline std::string size_text(double bytes)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, bytes >= 1e9 ? "%.2f GB" : "%.1f MB", bytes >= 1e9 ? bytes / 1e9 : bytes / 1e6);
  return buf;
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// The peak memory that `simplify_volume<D>(volume, level_set, options)` adds
/// to what is in use, estimated from the grid size and one pass over the
/// samples (no large allocation: two slices of flags). It counts the cells of
/// the padded doubled grid and, in 3D, the
/// Euler characteristic of the shape (with 26-connectivity through the
/// complement's: \f$ \chi(S) = \chi(\text{outside}) - 1 \f$ on the padded grid);
/// the estimate is 31.4 bytes per cell + 132.3 kB per unit
/// of |Euler characteristic| (+5.5 bytes per cell with `options.voxels`; ×1.8 on the
/// cells' term with 64-bit cell ids). Fitted on measured peaks with 6-connectivity,
/// within ±7 % there; the manual lists the fit and its checks.
template <int D = 3>
Memory_estimate estimate_simplify_volume_memory(const Volume_view& volume, const Level_set& level_set,
                                                const Shape_simplification_options& options = {});

namespace internal {

// The estimate's terms; `e` gets the counts.
template <int D>
Memory_model memory_terms(const Volume_view& volume, const Level_set& level_set,
                          const Shape_simplification_options& options, Memory_estimate& e)
{
  using Model = Memory_model;
  Memory_model m;
  e.cells = volume_grid_cells(volume, level_set.connectivity);
  m.volume_bytes = double(e.cells) * (Model::per_cell + (options.voxels ? Model::per_cell_voxels : 0));
  if(e.cells > std::numeric_limits<std::uint32_t>::max())
    m.volume_bytes *= Model::wide_index_factor;
  if constexpr(D == 3) {
    const Grid_counts g = count_grid(volume, level_set);
    e.euler_characteristic =
      level_set.connectivity == Connectivity::twenty_six ? g.euler_outside - 1 : g.euler_inside;
    m.volume_bytes += Model::per_feature * double(std::llabs(e.euler_characteristic));
  }
  e.bytes = std::uint64_t(m.at_scale(1));
  return m;
}

} // namespace internal

template <int D>
Memory_estimate estimate_simplify_volume_memory(const Volume_view& volume, const Level_set& level_set,
                                                const Shape_simplification_options& options)
{
  static_assert(D == 3 || D == 4, "estimate_simplify_volume_memory<D>: D is 3 or 4");
  Memory_estimate e;
  internal::memory_terms<D>(volume, level_set, options, e);
  return e;
}

namespace internal {

// The estimate; throws Insufficient_memory when it exceeds the limit (the
// options' or the memory available; none when neither is known).
template <int D>
Memory_estimate check_memory(const Volume_view& volume, const Level_set& level_set,
                             const Shape_simplification_options& options, const std::string& who)
{
  Memory_estimate e;
  const Memory_model m = memory_terms<D>(volume, level_set, options, e);
  const std::uint64_t limit = options.max_memory_bytes ? options.max_memory_bytes : available_memory_bytes();
  if(limit == 0 || e.bytes <= limit || options.max_memory_bytes == std::numeric_limits<std::uint64_t>::max())
    return e;
  double lo = 0, hi = 1; // the largest scale of this volume (per axis) whose estimate fits
  for(int i = 0; i < 60; ++i)
    (m.at_scale((lo + hi) / 2) <= double(limit) ? lo : hi) = (lo + hi) / 2;
  std::ostringstream fits;
  for(int a = 0; a < volume.dimension; ++a)
    fits << (a ? "x" : "") << std::max<std::uint64_t>(1, std::uint64_t(double(volume.size[a]) * lo));
  throw Insufficient_memory(who + "this volume needs about " + size_text(double(e.bytes)) + " at its peak (" +
                              std::to_string(e.cells) + " cells, Euler characteristic " +
                              std::to_string(e.euler_characteristic) + "), more than the " + size_text(double(limit)) +
                              (options.max_memory_bytes ? " allowed" : " available") +
                              "; the largest grid of this kind that would fit is about " + fits.str() +
                              " samples (crop or downsample the volume)",
                            e.bytes, limit);
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_MEMORY_ESTIMATE_H
