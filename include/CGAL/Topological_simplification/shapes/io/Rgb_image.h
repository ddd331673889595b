// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An 8-bit RGB picture: what render_mesh_views() draws and write_png() writes.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_RGB_IMAGE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_RGB_IMAGE_H

#include <cstdint>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// An 8-bit RGB picture, rows from the top, three bytes per pixel.
struct Rgb_image
{
  int width = 0;                  ///< in pixels
  int height = 0;                 ///< in pixels
  std::vector<std::uint8_t> rgb;  ///< `3 * width * height` bytes
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_RGB_IMAGE_H
