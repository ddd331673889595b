// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A PNG file decoded by libpng's reader (not the package's writer) into RGB
// pixels, and the colour classes the tests count in figures.

#ifndef TOPOSIMP_TEST_PNG_ORACLE_H
#define TOPOSIMP_TEST_PNG_ORACLE_H

#include <png.h>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace toposimp_test {

struct Decoded_png
{
  bool ok = false;
  std::string message; // libpng's, when not ok
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

inline Decoded_png decode_png(const std::string& path)
{
  Decoded_png out;
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if(!png_image_begin_read_from_file(&png, path.c_str())) {
    out.message = png.message;
    return out;
  }
  png.format = PNG_FORMAT_RGB;
  out.width = int(png.width);
  out.height = int(png.height);
  out.rgb.resize(PNG_IMAGE_SIZE(png));
  if(!png_image_finish_read(&png, nullptr, out.rgb.data(), 0, nullptr)) {
    out.message = png.message;
    return out;
  }
  out.ok = true;
  return out;
}

// What a pixel of a figure shows: the background (white), the grey surface,
// a red cut, a blue fill, or an edge blend of these.
enum class Pixel_class { background, grey, red, blue, other };

inline Pixel_class classify_pixel(const std::uint8_t* p)
{
  const int r = p[0], g = p[1], b = p[2];
  if(r >= 250 && g >= 250 && b >= 250)
    return Pixel_class::background;
  if(std::abs(r - g) <= 3 && std::abs(g - b) <= 3)
    return Pixel_class::grey;
  if(r > 2 * g && r > 2 * b)
    return Pixel_class::red;
  if(b > 2 * r && b > g)
    return Pixel_class::blue;
  return Pixel_class::other;
}

} // namespace toposimp_test

#endif // TOPOSIMP_TEST_PNG_ORACLE_H
