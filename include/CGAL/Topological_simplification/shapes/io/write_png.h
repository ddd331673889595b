// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An RGB picture to a PNG file, through libpng (Debian's libpng-dev), staged
// like every output of the package.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_WRITE_PNG_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_WRITE_PNG_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/io/Staged_file.h>
#include <CGAL/Topological_simplification/shapes/io/Rgb_image.h>

#include <png.h>

#include <cstdlib>
#include <memory>
#include <string>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Writes `image` to `path` as an 8-bit RGB PNG (libpng's default
/// compression). Written under a temporary name and renamed when complete
/// (`Staged_file`), so a failed or interrupted write leaves the old file.
///
/// \throws Invalid_input naming `path` if the image's size does not match its
/// pixels, or the file cannot be written.
inline void write_png(const std::string& path, const Rgb_image& image)
{
  if(image.width <= 0 || image.height <= 0 || image.rgb.size() != std::size_t(image.width) * image.height * 3)
    throw Invalid_input(path + ": not a picture to write (" + std::to_string(image.width) + " x " +
                        std::to_string(image.height) + " pixels, " + std::to_string(image.rgb.size()) + " bytes)");
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = png_uint_32(image.width);
  png.height = png_uint_32(image.height);
  png.format = PNG_FORMAT_RGB;
  // Encoded in memory first (libpng's simplified API reports its errors in
  // `message` instead of jumping out), then written through the staged file.
  png_alloc_size_t bytes = 0;
  if(!png_image_write_to_memory(&png, nullptr, &bytes, 0, image.rgb.data(), 0, nullptr))
    throw Invalid_input(path + ": PNG encoding failed: " + png.message);
  std::unique_ptr<void, decltype(&std::free)> buffer(std::malloc(bytes), &std::free);
  if(!buffer)
    throw Invalid_input(path + ": no memory for the PNG's " + std::to_string(bytes) + " bytes");
  if(!png_image_write_to_memory(&png, buffer.get(), &bytes, 0, image.rgb.data(), 0, nullptr))
    throw Invalid_input(path + ": PNG encoding failed: " + png.message);
  write_staged_stream(path, [&](std::ostream& out) { out.write(static_cast<const char*>(buffer.get()), std::streamsize(bytes)); });
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_WRITE_PNG_H
