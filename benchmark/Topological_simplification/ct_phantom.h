// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A synthetic CT of a trunk, generated in the benchmark (no data file): uint16
// samples in Hounsfield units + 1024, on an anisotropic grid (0.7 x 0.7 x 1 mm,
// as a clinical scan). Air around an elliptic body of soft tissue; a spine of
// vertebrae, each a hollow cylinder of cortical bone around trabecular bone
// with a ring (the arch, one handle) behind it; a ring of ribs at every
// vertebra (one handle each); smooth noise of a few voxels plus per-voxel
// noise. Thresholded at bone, the shell walls get holes, the trabecular
// bone specks and cavities: the many small features of a real bone mask.

#ifndef TOPOSIMP_BENCHMARK_CT_PHANTOM_H
#define TOPOSIMP_BENCHMARK_CT_PHANTOM_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace toposimp_bench {

namespace ct_phantom_detail {

// A reproducible value in [-1, 1] per lattice point (a 64-bit mix).
inline double lattice_value(std::int64_t i, std::int64_t j, std::int64_t k, std::uint64_t seed)
{
  std::uint64_t h = seed ^ (std::uint64_t(i) * 0x9E3779B97F4A7C15ull) ^ (std::uint64_t(j) * 0xC2B2AE3D27D4EB4Full) ^
                    (std::uint64_t(k) * 0x165667B19E3779F9ull);
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  h *= 0xC4CEB9FE1A85EC53ull;
  h ^= h >> 33;
  return double(h >> 11) / double(1ull << 52) - 1.0;
}

// Value noise of features about `scale` voxels wide, without a stored lattice.
inline double smooth_noise(double x, double y, double z, double scale, std::uint64_t seed)
{
  const double fx = x / scale, fy = y / scale, fz = z / scale;
  const std::int64_t i = std::int64_t(std::floor(fx)), j = std::int64_t(std::floor(fy)),
                     k = std::int64_t(std::floor(fz));
  const double a = fx - double(i), b = fy - double(j), c = fz - double(k);
  double v = 0;
  for(int d = 0; d < 8; ++d) {
    const int dx = d & 1, dy = (d >> 1) & 1, dz = d >> 2;
    v += (dx ? a : 1 - a) * (dy ? b : 1 - b) * (dz ? c : 1 - c) * lattice_value(i + dx, j + dy, k + dz, seed);
  }
  return v;
}

// Bone density at a depth `inside` (mm, positive within) under a bone's
// surface: cortical (1900) in the outer `wall` mm, `core` deeper (trabecular
// bone or marrow), with 1 mm ramps at both borders (the scanner's blur, so
// that thin walls come near the threshold and the noise makes holes).
inline double bone(double inside, double wall, double core)
{
  auto ramp = [](double t) { return std::clamp(t + 0.5, 0.0, 1.0); };
  const double cortical = 1900 * ramp(inside);
  return cortical + (core - 1900) * ramp(inside - wall);
}

} // namespace ct_phantom_detail

// The phantom on nx x ny x nz samples (512 x 512 x 400 is a clinical trunk
// CT: 358 x 358 x 400 mm). Threshold it at 1350 (326 HU), bone above.
inline CGAL::Topological_simplification::Scalar_volume ct_phantom(std::uint64_t nx, std::uint64_t ny,
                                                                    std::uint64_t nz)
{
  using namespace ct_phantom_detail;
  CGAL::Topological_simplification::Scalar_volume v;
  v.dimension = 3;
  v.size = {nx, ny, nz};
  v.spacing = {0.7 * 512.0 / double(nx), 0.7 * 512.0 / double(ny), 400.0 / double(nz)};
  v.source_type = "uint16";
  v.values.resize(nx * ny * nz);
  const double cx = 0.5 * double(nx - 1) * v.spacing[0], cy = 0.5 * double(ny - 1) * v.spacing[1];
  const double body_a = 0.45 * double(nx) * v.spacing[0], body_b = 0.33 * double(ny) * v.spacing[1];
  const double vertebra_pitch = 30, spine_y = cy + 0.55 * body_b;
  const double rib_a = body_a - 18, rib_b = body_b - 14, rib_radius = 5;
  for(std::uint64_t k = 0; k < nz; ++k) {
    const double z = double(k) * v.spacing[2];
    // The vertebra of this slice: body of height 22 mm, arch and ribs at its middle.
    const double vz = std::round(z / vertebra_pitch) * vertebra_pitch, dz = z - vz;
    for(std::uint64_t j = 0; j < ny; ++j) {
      const double y = double(j) * v.spacing[1];
      for(std::uint64_t i = 0; i < nx; ++i) {
        const double x = double(i) * v.spacing[0];
        const double ex = (x - cx) / body_a, ey = (y - cy) / body_b;
        double hu = ex * ex + ey * ey < 1 ? 1040 : 24; // soft tissue, air
        // Vertebral body: a cylinder of radius 18 mm, height 22 mm.
        const double r_body = std::hypot(x - cx, y - spine_y);
        hu = std::max(hu, bone(std::min(18 - r_body, 11 - std::abs(dz)), 2.0, 1280));
        // Arch: a ring of major radius 16 mm and minor 4 mm behind the body.
        const double r_arch = std::hypot(x - cx, y - (spine_y + 32));
        hu = std::max(hu, bone(4 - std::hypot(r_arch - 16, dz), 1.5, 1280));
        // Ribs: an elliptic tube through the arch, 4 mm above the body's middle,
        // with marrow inside (a hollow ring: a void and two handles, if no noise).
        const double rx = (x - cx) / rib_a, ry = (y - cy) / rib_b, rr = std::sqrt(rx * rx + ry * ry);
        const double off = (rr - 1) * std::min(rib_a, rib_b); // about the distance to the ring's curve
        hu = std::max(hu, bone(rib_radius - std::hypot(off, dz - 4), 1.5, 1100));
        hu += 70 * smooth_noise(double(i), double(j), double(k), 4.0, 11) +
              30 * lattice_value(std::int64_t(i), std::int64_t(j), std::int64_t(k), 12);
        v.values[i + nx * (j + ny * k)] = std::clamp(std::round(hu), 0.0, 65535.0);
      }
    }
  }
  return v;
}

} // namespace toposimp_bench

#endif // TOPOSIMP_BENCHMARK_CT_PHANTOM_H
