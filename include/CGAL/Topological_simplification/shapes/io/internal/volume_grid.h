// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The grid of a volume: its sizes validated before anything is allocated, the
// volume made for it, and its geometry (spacing, origin, direction) set from
// the step vector of each index axis, flipped axes reversed.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VOLUME_GRID_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VOLUME_GRID_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/header_fields.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

inline std::uint64_t physical_memory_bytes()
{
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGE_SIZE)
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if(pages > 0 && page > 0)
    return std::uint64_t(pages) * std::uint64_t(page);
#endif
  return std::numeric_limits<std::uint64_t>::max();
}

struct Grid
{
  int dimension = 3;
  std::array<std::uint64_t, 3> size{{1, 1, 1}};
  std::uint64_t points = 0;
  std::uint64_t bytes = 0; // of the samples as stored
};

// Validates the sizes read from a header before anything is allocated: each
// at least 1, a product that neither overflows nor exceeds the limit, values
// (as double) plus stored samples that fit in physical memory.
inline Grid check_grid(const Input_file& f, const std::vector<std::uint64_t>& sizes, Sample_type type,
                       const Volume_read_options& options)
{
  Grid g;
  g.dimension = int(sizes.size());
  std::string shape;
  for(std::size_t a = 0; a < sizes.size(); ++a)
    shape += (a ? " x " : "") + std::to_string(sizes[a]);
  std::uint64_t n = 1;
  for(std::size_t a = 0; a < sizes.size(); ++a) {
    if(sizes[a] == 0)
      f.fail("size along axis " + std::to_string(a) + " is 0 (sizes " + shape + ")");
    if(__builtin_mul_overflow(n, sizes[a], &n))
      f.fail("sizes " + shape + " overflow 64 bits");
    g.size[a] = sizes[a];
  }
  if(n > options.max_voxels)
    f.fail("sizes " + shape + " give " + std::to_string(n) + " points, more than the limit of " +
           std::to_string(options.max_voxels));
  std::uint64_t stored = 0, memory = 0;
  if(__builtin_mul_overflow(n, std::uint64_t(sample_type_size(type)), &stored) ||
     __builtin_mul_overflow(n, std::uint64_t(sizeof(double)), &memory) ||
     __builtin_add_overflow(memory, stored, &memory))
    f.fail("sizes " + shape + " overflow 64 bits");
  const std::uint64_t physical = physical_memory_bytes();
  if(memory > physical || n > std::uint64_t(std::numeric_limits<std::size_t>::max() / sizeof(double)))
    f.fail("sizes " + shape + " need " + std::to_string(memory) + " bytes of memory, more than this machine has (" +
           std::to_string(physical) + ")");
  g.points = n;
  g.bytes = stored;
  return g;
}

// A volume of grid g, with `values` values allocated (all of them by default).
inline Scalar_volume make_volume(const Grid& g, Sample_type type, std::uint64_t values = std::uint64_t(-1))
{
  Scalar_volume v;
  v.dimension = g.dimension;
  v.size = g.size;
  v.source_type = sample_type_name(type);
  v.values.resize(std::size_t(std::min(values, g.points)));
  return v;
}

// Rejects NaN and infinite values, naming the point (x fastest).
inline void check_finite(const Input_file& f, const Scalar_volume& v, std::size_t bad)
{
  if(bad >= v.values.size())
    return;
  const std::uint64_t i = bad % v.size[0], j = (bad / v.size[0]) % v.size[1], k = bad / (v.size[0] * v.size[1]);
  f.fail("value at point (" + std::to_string(i) + "," + std::to_string(j) + "," + std::to_string(k) + ") is " +
         (std::isnan(v.values[bad]) ? "NaN" : "infinite"));
}

// Reverses the order of the points along axis `a` (x fastest).
inline void flip_axis(Scalar_volume& v, int a)
{
  const std::array<std::uint64_t, 3> n = v.size;
  for(std::uint64_t k = 0; k < (a == 2 ? n[2] / 2 : n[2]); ++k)
    for(std::uint64_t j = 0; j < (a == 1 ? n[1] / 2 : n[1]); ++j)
      for(std::uint64_t i = 0; i < (a == 0 ? n[0] / 2 : n[0]); ++i) {
        const std::uint64_t mi = a == 0 ? n[0] - 1 - i : i, mj = a == 1 ? n[1] - 1 - j : j,
                            mk = a == 2 ? n[2] - 1 - k : k;
        std::swap(v.values[v.index(i, j, k)], v.values[v.index(mi, mj, mk)]);
      }
}

// The geometry of the grid from the world step vector of each index axis
// (point (i,j,k) at origin + i axes[0] + j axes[1] + k axes[2]): spacing =
// its length, direction column = its unit vector. An axis whose vector
// points mostly backwards along its own axis (a negative spacing, or an LPS
// frame) is flipped: its points are reordered and its vector reversed, so
// that every point keeps its position and a frame that is only flipped
// comes out as the identity.
inline void set_geometry(const Input_file& f, Scalar_volume& v, const std::array<std::array<double, 3>, 3>& axes,
                         const std::array<double, 3>& origin)
{
  std::array<double, 3> o = origin;
  for(int a = 0; a < 3; ++a)
    if(!std::isfinite(o[std::size_t(a)]))
      f.fail("origin along axis " + std::to_string(a) + " is not finite");
  std::array<std::array<double, 3>, 3> u = axes;
  for(std::size_t a = 0; a < 3; ++a) {
    std::array<double, 3>& w = u[a];
    const double along = w[a];
    // hypot: exact for one non-zero component, no overflow or underflow.
    const double length = std::hypot(w[0], w[1], w[2]);
    const bool aligned = w[(a + 1) % 3] == 0 && w[(a + 2) % 3] == 0;
    if(aligned) // the message of a spacing, as the file gives one
      v.spacing[a] = checked_spacing(f, along, "spacing along axis " + std::to_string(a));
    else if(!std::isfinite(length) || length == 0)
      f.fail("the step vector of axis " + std::to_string(a) + " is not finite and non-zero");
    else
      v.spacing[a] = length;
    const bool flipped = along < 0 && std::fabs(along) * std::sqrt(2.0) > length;
    if(flipped) {
      for(std::size_t c = 0; c < 3; ++c)
        if(w[c] != 0) { // (a zero component keeps the sign of the origin's zero)
          o[c] += w[c] * double(v.size[a] - 1);
          w[c] = -w[c];
        }
      for(int c = 0; c < 3; ++c)
        if(!std::isfinite(o[std::size_t(c)]))
          f.fail("origin along axis " + std::to_string(c) + " is not finite once the flipped axis is reversed");
      flip_axis(v, int(a));
    }
    for(std::size_t c = 0; c < 3; ++c) // column a, row c; +0 rather than -0
      v.direction[3 * c + a] = w[c] == 0 ? 0.0 : w[c] / length;
  }
  v.origin = o;
  const double det = v.direction_determinant();
  if(!(std::fabs(det) > 1e-6)) {
    char b[64];
    std::snprintf(b, sizeof b, "%g", det);
    f.fail("the axis directions are linearly dependent (determinant " + std::string(b) + ")");
  }
}

// The same for an axis-aligned grid: axis a steps by spacing[a] along world
// axis a (a negative spacing is a flipped axis).
inline void set_geometry(const Input_file& f, Scalar_volume& v, const std::array<double, 3>& spacing,
                         const std::array<double, 3>& origin)
{
  std::array<std::array<double, 3>, 3> axes{};
  for(int a = 0; a < 3; ++a)
    axes[std::size_t(a)][std::size_t(a)] = spacing[std::size_t(a)];
  set_geometry(f, v, axes, origin);
}

// The world step vector of each index axis and the position of point (0,0,0).
struct Axis_frame
{
  std::array<std::array<double, 3>, 3> axes{{{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}}};
  std::array<double, 3> origin{{0, 0, 0}};
};

inline void set_geometry(const Input_file& f, Scalar_volume& v, const Axis_frame& frame)
{
  set_geometry(f, v, frame.axes, frame.origin);
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VOLUME_GRID_H
