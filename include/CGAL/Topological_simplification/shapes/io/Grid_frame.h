// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Where a regular grid of samples lies in the world: spacing, origin and the
// directions of its index axes.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_GRID_FRAME_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_GRID_FRAME_H

#include <array>
#include <cstddef>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// The frame of a regular grid of samples (of its first three axes): sample `(i,j,k)` is at
/// `origin + D (i spacing[0], j spacing[1], k spacing[2])`, where the columns of
/// `D = direction` are the unit vectors of the index axes in world coordinates (the identity
/// unless a file gives a rotated, permuted or sheared frame).
struct Grid_frame
{
  std::array<double, 3> spacing{{1.0, 1.0, 1.0}}; ///< distance between samples per axis, > 0
  std::array<double, 3> origin{{0.0, 0.0, 0.0}};  ///< position of sample (0,0,0)
  /// Row-major 3x3 matrix whose column `a` is the unit vector of index axis `a` in world
  /// coordinates; its determinant is not 0 (the readers check it), and it is negative for a
  /// left-handed frame.
  std::array<double, 9> direction{{1, 0, 0, 0, 1, 0, 0, 0, 1}};

  /// The determinant of `direction`: negative for a left-handed frame.
  double direction_determinant() const
  {
    const auto& d = direction;
    return d[0] * (d[4] * d[8] - d[5] * d[7]) - d[1] * (d[3] * d[8] - d[5] * d[6]) +
           d[2] * (d[3] * d[7] - d[4] * d[6]);
  }
  /// Whether `direction` is the identity: the index frame is the world frame.
  bool has_identity_direction() const
  {
    return direction == std::array<double, 9>{{1, 0, 0, 0, 1, 0, 0, 0, 1}};
  }
  /// The world position of a point `p` given in the index frame (`origin + (i spacing[0],
  /// j spacing[1], k spacing[2])` for sample `(i,j,k)`, at any real `i, j, k`): `origin +
  /// D (p - origin)`.
  std::array<double, 3> world_point(const std::array<double, 3>& p) const
  {
    const double d[3] = {p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]};
    std::array<double, 3> w;
    for(int r = 0; r < 3; ++r)
      w[std::size_t(r)] = origin[std::size_t(r)] + direction[std::size_t(3 * r)] * d[0] +
                          direction[std::size_t(3 * r + 1)] * d[1] + direction[std::size_t(3 * r + 2)] * d[2];
    return w;
  }
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_GRID_FRAME_H
