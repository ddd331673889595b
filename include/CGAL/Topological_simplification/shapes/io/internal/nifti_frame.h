// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The frame of a NIfTI file, both ways: the world step of each index axis and
// the world position of voxel (0,0,0) from the sform, the qform or pixdim (the
// standard's three methods, sform first), and a qform and sform of a frame.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_NIFTI_FRAME_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_NIFTI_FRAME_H

#include <CGAL/Topological_simplification/shapes/io/Nifti_metadata.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_grid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

// pixdim[a + 1], or 1 when it is not a positive number (as the NIfTI
// reference library takes it).
inline double nifti_voxel_size(const Nifti_metadata& m, int a)
{
  const double d = m.pixdim[std::size_t(a + 1)];
  return std::isfinite(d) && d > 0 ? d : 1.0;
}

// The rotation of the qform: a = sqrt(1 - b^2 - c^2 - d^2), where rounding
// makes that negative b, c, d are normalized and a is 0.
inline std::array<std::array<double, 3>, 3> nifti_rotation(const Nifti_metadata& m)
{
  double b = m.quatern[0], c = m.quatern[1], d = m.quatern[2];
  double a = 1.0 - (b * b + c * c + d * d);
  if(a < 1e-7) {
    const double s = 1.0 / std::sqrt(b * b + c * c + d * d);
    b *= s;
    c *= s;
    d *= s;
    a = 0;
  } else
    a = std::sqrt(a);
  return {{{{a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)}},
           {{2 * (b * c + a * d), a * a + c * c - b * b - d * d, 2 * (c * d - a * b)}},
           {{2 * (b * d - a * c), 2 * (c * d + a * b), a * a + d * d - b * b - c * c}}}};
}

// The world step of each index axis and the position of voxel (0,0,0):
// the sform when sform_code > 0, else the qform when qform_code > 0, else
// pixdim along the world axes from the world origin.
inline Axis_frame nifti_frame(const Nifti_metadata& m)
{
  Axis_frame f;
  if(m.sform_code > 0) {
    for(std::size_t a = 0; a < 3; ++a)
      for(std::size_t r = 0; r < 3; ++r)
        f.axes[a][r] = m.srow[4 * r + a];
    for(std::size_t r = 0; r < 3; ++r)
      f.origin[r] = m.srow[4 * r + 3];
  } else if(m.qform_code > 0) {
    const auto rot = nifti_rotation(m);
    const double qfac = m.pixdim[0] < 0 ? -1.0 : 1.0;
    for(int a = 0; a < 3; ++a) {
      const double step = nifti_voxel_size(m, a) * (a == 2 ? qfac : 1.0);
      for(std::size_t r = 0; r < 3; ++r)
        f.axes[std::size_t(a)][r] = rot[r][std::size_t(a)] * step;
    }
    f.origin = m.qoffset;
  } else {
    for(int a = 0; a < 3; ++a)
      f.axes[std::size_t(a)] = {{0, 0, 0}};
    for(int a = 0; a < 3; ++a)
      f.axes[std::size_t(a)][std::size_t(a)] = nifti_voxel_size(m, a);
  }
  return f;
}

// Whether two frames of a grid of `size` points agree up to rounding: every
// point within 1e-9 of the grid's extent.
inline bool nifti_frames_agree(const Axis_frame& x, const Axis_frame& y, const std::array<std::uint64_t, 3>& size)
{
  double scale = 0;
  for(std::size_t c = 0; c < 3; ++c) {
    scale = std::max(scale, std::fabs(x.origin[c]));
    for(std::size_t a = 0; a < 3; ++a)
      scale = std::max(scale, std::fabs(x.axes[a][c]) * double(std::max<std::uint64_t>(size[a], 1)));
  }
  const double tol = 1e-9 * scale;
  for(std::size_t c = 0; c < 3; ++c) {
    if(!(std::fabs(x.origin[c] - y.origin[c]) <= tol))
      return false;
    for(std::size_t a = 0; a < 3; ++a)
      if(!(std::fabs(x.axes[a][c] - y.axes[a][c]) * double(std::max<std::uint64_t>(size[a], 1)) <= tol))
        return false;
  }
  return true;
}

// The quaternion (b, c, d, with a >= 0) of a proper rotation matrix `r`.
inline std::array<double, 3> nifti_quaternion(const std::array<std::array<double, 3>, 3>& r)
{
  const double trace = r[0][0] + r[1][1] + r[2][2];
  double a, b, c, d;
  if(trace > 0) {
    const double s = 0.5 / std::sqrt(trace + 1);
    a = 0.25 / s;
    b = (r[2][1] - r[1][2]) * s;
    c = (r[0][2] - r[2][0]) * s;
    d = (r[1][0] - r[0][1]) * s;
  } else if(r[0][0] > r[1][1] && r[0][0] > r[2][2]) {
    const double s = 2 * std::sqrt(1 + r[0][0] - r[1][1] - r[2][2]);
    a = (r[2][1] - r[1][2]) / s;
    b = 0.25 * s;
    c = (r[0][1] + r[1][0]) / s;
    d = (r[0][2] + r[2][0]) / s;
  } else if(r[1][1] > r[2][2]) {
    const double s = 2 * std::sqrt(1 + r[1][1] - r[0][0] - r[2][2]);
    a = (r[0][2] - r[2][0]) / s;
    b = (r[0][1] + r[1][0]) / s;
    c = 0.25 * s;
    d = (r[1][2] + r[2][1]) / s;
  } else {
    const double s = 2 * std::sqrt(1 + r[2][2] - r[0][0] - r[1][1]);
    a = (r[1][0] - r[0][1]) / s;
    b = (r[0][2] + r[2][0]) / s;
    c = (r[1][2] + r[2][1]) / s;
    d = 0.25 * s;
  }
  if(a < 0)
    return {{-b, -c, -d}};
  return {{b, c, d}};
}

// Stores frame `f` as the sform, pixdim[0..3] and, when the axes are
// orthogonal, the qform; returns whether the qform could hold it.
inline bool store_nifti_frame(Nifti_metadata& m, const Axis_frame& f)
{
  std::array<std::array<double, 3>, 3> r{}; // unit axes as columns
  for(std::size_t a = 0; a < 3; ++a) {
    const double length = std::hypot(f.axes[a][0], f.axes[a][1], f.axes[a][2]);
    m.pixdim[a + 1] = length;
    for(std::size_t c = 0; c < 3; ++c) {
      m.srow[4 * c + a] = f.axes[a][c];
      r[c][a] = f.axes[a][c] / length;
    }
  }
  for(std::size_t c = 0; c < 3; ++c)
    m.srow[4 * c + 3] = f.origin[c];
  const double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                     r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                     r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
  m.pixdim[0] = det < 0 ? -1.0 : 1.0;
  if(det < 0)
    for(std::size_t c = 0; c < 3; ++c)
      r[c][2] = -r[c][2];
  for(std::size_t a = 0; a < 3; ++a)
    for(std::size_t b = a + 1; b < 3; ++b)
      if(std::fabs(r[0][a] * r[0][b] + r[1][a] * r[1][b] + r[2][a] * r[2][b]) > 1e-6)
        return false;
  m.quatern = nifti_quaternion(r);
  m.qoffset = f.origin;
  return true;
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_NIFTI_FRAME_H
