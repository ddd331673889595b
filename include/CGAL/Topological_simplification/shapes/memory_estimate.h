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
#include <CGAL/Topological_simplification/filtration/Filtration.h>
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
  /// The refusal of a call of `who` (e.g. "simplify_volume: "), estimated at `estimate` bytes
  /// against `limit`: `problem` says so.
  Insufficient_memory(const std::string& who, const std::string& problem, std::uint64_t estimate, std::uint64_t limit)
    : Invalid_input(who + problem), problem_(problem), estimate_(estimate), limit_(limit)
  {}
  /// The message without the package's and the function's prefixes.
  const std::string& problem() const { return problem_; }
  /// The estimated peak in bytes.
  std::uint64_t estimate() const { return estimate_; }
  /// The limit in bytes it was compared with.
  std::uint64_t limit() const { return limit_; }

private:
  std::string problem_;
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
  static constexpr double per_cell = 29.6;           // filtration, persistence, Algorithm 1, the mesh
  static constexpr double per_cell_double = 3.0;     // times that need double precision (float otherwise)
  static constexpr double per_feature = 28.1e3;      // per unit of |Euler characteristic|
  static constexpr double per_cell_voxels = 5.5;     // the volume output's settling and repair rounds
  static constexpr double wide_index_factor = 1.8;   // 64-bit cell ids (not measured: arrays of ids double)
};

// The Euler characteristics of two complexes of the padded sample grid: the
// cubes whose corners are all inside, and those whose corners are all
// outside. A z slice at a time: for every padded point p, the vertex, edges,
// squares and cube whose lowest corner is p.
// Also whether some time f = value - iso (or iso - value) is not exactly a
// float: the filtration then stores its times as doubles.
struct Grid_counts
{
  std::int64_t euler_inside = 0, euler_outside = 0;
  bool double_times = false;
};

inline Grid_counts count_grid(const Volume_view& volume, const Level_set& level_set)
{
  const std::uint64_t nx = volume.size[0] + 2, ny = volume.size[1] + 2, nz = volume.size[2] + 2;
  std::vector<std::uint8_t> below(nx * ny, 0), above(nx * ny, 0); // slices z and z + 1 of the padded grid
  Grid_counts g;
  auto fill = [&](std::vector<std::uint8_t>& s, std::uint64_t z) { // padded z: 0 and nz - 1 are padding
    std::fill(s.begin(), s.end(), std::uint8_t(0));
    if(z == 0 || z + 1 >= nz)
      return;
    for(std::uint64_t y = 1; y + 1 < ny; ++y)
      for(std::uint64_t x = 1; x + 1 < nx; ++x) {
        const double v = volume.value(x - 1, y - 1, z - 1, 0);
        s[y * nx + x] = level_set.contains(v) ? 1 : 0;
        const double t = level_set.signed_value(v);
        g.double_times = g.double_times || !is_float_exact(t);
      }
  };
  // cell_corners[c]: the corners k of the cell of corner set c (k inside c), as bits;
  // cell_sign[c]: (-1)^dimension
  unsigned cell_corners[8];
  int cell_sign[8];
  for(unsigned c = 0; c < 8; ++c) {
    cell_corners[c] = 0;
    for(unsigned k = 0; k < 8; ++k)
      if((k & ~c) == 0)
        cell_corners[c] |= 1u << k;
    cell_sign[c] = ((c & 1) + (c >> 1 & 1) + (c >> 2 & 1)) % 2 ? -1 : 1;
  }
  fill(above, 0);
  for(std::uint64_t z = 0; z < nz; ++z) {
    std::swap(below, above);
    if(z + 1 < nz)
      fill(above, z + 1);
    for(std::uint64_t y = 0; y < ny; ++y)
      for(std::uint64_t x = 0; x < nx; ++x) {
        // bit k of `in` and `exists`: the corner p + (k & 1, k >> 1 & 1, k >> 2 & 1), inside, in the padded grid
        unsigned in = 0, exists = 0;
        for(unsigned k = 0; k < 8; ++k) {
          const std::uint64_t cx = x + (k & 1), cy = y + (k >> 1 & 1), cz = z + (k >> 2 & 1);
          if(cx < nx && cy < ny && cz < nz) {
            exists |= 1u << k;
            in |= unsigned((k >> 2 & 1 ? above : below)[cy * nx + cx]) << k;
          }
        }
        // the 8 cells of lowest corner p, as the corner sets 0..7 (bit a: along axis a)
        for(unsigned cell = 0; cell < 8; ++cell) {
          const unsigned corners = cell_corners[cell];
          if((exists & corners) != corners)
            continue;
          const int sign = cell_sign[cell];
          g.euler_inside += (in & corners) == corners ? sign : 0;
          g.euler_outside += (in & corners) == 0 ? sign : 0;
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
/// the estimate is 29.6 bytes per cell (+3.0 when some time value - iso is not
/// exactly a float, so that the filtration stores doubles) + 28.1 kB per unit
/// of |Euler characteristic| (+5.5 bytes per cell with `options.voxels`; ×1.8 on the
/// cells' term with 64-bit cell ids). Fitted on measured peaks with 6-connectivity,
/// within ±12.5 % there; the manual lists the fit and its checks.
template <int D = 3>
Memory_estimate estimate_simplify_volume_memory(const Volume_view& volume, const Level_set& level_set,
                                                const Shape_simplification_options& options = {})
{
  static_assert(D == 3 || D == 4, "estimate_simplify_volume_memory<D>: D is 3 or 4");
  using Model = internal::Memory_model;
  Memory_estimate e;
  e.cells = internal::volume_grid_cells(volume, level_set.connectivity);
  std::int64_t euler = 0;
  e.double_times = true; // 4D: not counted, so the larger case
  if constexpr(D == 3) {
    const internal::Grid_counts g = internal::count_grid(volume, level_set);
    euler = level_set.connectivity == Connectivity::twenty_six ? g.euler_outside - 1 : g.euler_inside;
    e.double_times = g.double_times;
  }
  e.euler_characteristic = euler;
  double bytes = double(e.cells) * (Model::per_cell + (e.double_times ? Model::per_cell_double : 0) +
                                    (options.voxels ? Model::per_cell_voxels : 0));
  if(e.cells > std::numeric_limits<std::uint32_t>::max())
    bytes *= Model::wide_index_factor;
  bytes += Model::per_feature * double(std::llabs(euler));
  e.bytes = std::uint64_t(bytes);
  return e;
}

namespace internal {

// The estimate; throws Insufficient_memory when it exceeds the limit (the
// options' or the memory available; none when neither is known).
template <int D>
Memory_estimate check_memory(const Volume_view& volume, const Level_set& level_set,
                             const Shape_simplification_options& options, const std::string& who)
{
  const Memory_estimate e = estimate_simplify_volume_memory<D>(volume, level_set, options);
  const std::uint64_t limit = options.max_memory_bytes ? options.max_memory_bytes : available_memory_bytes();
  if(limit == 0 || e.bytes <= limit || options.max_memory_bytes == std::numeric_limits<std::uint64_t>::max())
    return e;
  // The largest scale of this volume per axis that fits: every term grows with the number of samples.
  const double scale = std::pow(double(limit) / double(e.bytes), 1.0 / double(volume.dimension));
  std::ostringstream fits;
  for(int a = 0; a < volume.dimension; ++a)
    fits << (a ? "x" : "") << std::max<std::uint64_t>(1, std::uint64_t(double(volume.size[a]) * scale));
  throw Insufficient_memory(who, "this volume needs about " + size_text(double(e.bytes)) + " at its peak (" +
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
