// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The signed Euclidean distance of a mask, the filtration that ranks the
// features of a binary mask or of one label of a label map by thickness.
//
// Exact and linear in the voxels: the separable transform of Felzenszwalb
// and Huttenlocher ("Distance Transforms of Sampled Functions", 2012). A
// pass along each axis replaces every line by the lower envelope of the
// parabolas g(q) + (h (x - q))^2 of its voxels q, so that after the pass
// along axis a the value is the squared distance to the nearest site over
// the axes 0..a. The two transforms (to the outside, for inside voxels; to
// the inside, for outside voxels) share one buffer: in the transform to the
// outside every outside voxel is a site of value 0 in every pass, and
// conversely, so each voxel stores only the value of its own transform.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SIGNED_DISTANCE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SIGNED_DISTANCE_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {

// The lower envelope of the parabolas of one line, with its scratch sized
// once for the longest line, so that no line allocates.
class Parabola_envelope
{
public:
  explicit Parabola_envelope(std::size_t longest) : site_(longest + 2), height_(longest + 2), start_(longest + 3) {}

  // out[x] = min over the sites q of g[q] + (h (x - q))^2, x in [0, n); the
  // sites are the q with finite g[q] and, when `border`, the two voxels
  // beyond the line's ends (-1 and n) with g = 0. +infinity without sites.
  void operator()(std::size_t n, double h, bool border, const double* g, double* out)
  {
    const double inv_w = 1 / (h * h);
    count_ = 0;
    if(border)
      add(-1, 0.0, inv_w);
    for(std::size_t q = 0; q < n; ++q)
      if(g[q] != std::numeric_limits<double>::infinity())
        add(std::ptrdiff_t(q), g[q], inv_w);
    if(border)
      add(std::ptrdiff_t(n), 0.0, inv_w);
    if(count_ == 0) {
      std::fill(out, out + n, std::numeric_limits<double>::infinity());
      return;
    }
    start_[count_] = std::numeric_limits<double>::infinity();
    std::size_t k = 0;
    for(std::size_t x = 0; x < n; ++x) {
      while(start_[k + 1] < double(x))
        ++k;
      const double d = double(std::ptrdiff_t(x) - site_[k]) * h;
      out[x] = height_[k] + d * d;
    }
  }

private:
  // Where the parabola of site r (right) gets below the one of the last
  // site p: ((g_r - g_p) / h^2 + r^2 - p^2) / (2 (r - p)).
  double meet(std::ptrdiff_t r, double gr, double inv_w) const
  {
    const std::ptrdiff_t p = site_[count_ - 1];
    const double gap = double(r - p);
    return ((gr - height_[count_ - 1]) * inv_w + gap * double(r + p)) / (2 * gap);
  }

  void add(std::ptrdiff_t q, double g, double inv_w)
  {
    double s = -std::numeric_limits<double>::infinity();
    while(count_ > 0) {
      s = meet(q, g, inv_w);
      if(s > start_[count_ - 1])
        break;
      --count_; // the last parabola is nowhere the lowest
      s = -std::numeric_limits<double>::infinity();
    }
    site_[count_] = q;
    height_[count_] = g;
    start_[count_] = s;
    ++count_;
  }

  std::vector<std::ptrdiff_t> site_;
  std::vector<double> height_;
  std::vector<double> start_; // start_[k]: where parabola k begins to be the lowest
  std::size_t count_ = 0;
};

template <std::size_t D, class Mask>
class Signed_distance_transform
{
public:
  Signed_distance_transform(const Mask& inside, const std::array<std::size_t, D>& size,
                            const std::array<double, D>& spacing, std::size_t threads)
    : inside_(inside), size_(size), spacing_(spacing)
  {
    voxels_ = 1;
    for(std::size_t a = 0; a < D; ++a)
      voxels_ *= size[a];
    two_ = use_second_thread(voxels_, threads);
  }

  std::vector<double> operator()()
  {
    std::vector<double> f(voxels_, std::numeric_limits<double>::infinity());
    for(std::size_t a = 0; a < D; ++a)
      pass(a, f);
    signed_values(f);
    return f;
  }

private:
  // One pass along `axis`. Lines along an axis of stride > 1 go in blocks
  // of up to `block` neighbours, copied to contiguous scratch, so that each
  // step along the axis reads a run of memory instead of one double; the
  // blocks are disjoint, so the two halves of them go on two threads.
  void pass(std::size_t axis, std::vector<double>& f) const
  {
    const std::size_t n = size_[axis];
    std::size_t stride = 1;
    for(std::size_t a = 0; a < axis; ++a)
      stride *= size_[a];
    const std::size_t block = std::min<std::size_t>(stride, 16);
    const std::size_t per_slab = (stride + block - 1) / block, slabs = voxels_ / (n * stride);
    for_two_halves(two_, slabs * per_slab, [&](std::size_t begin, std::size_t end) {
      Parabola_envelope envelope(n);
      std::vector<double> to_outside(n * block), to_inside(n * block), out_outside(n), out_inside(n);
      std::vector<unsigned char> in(n * block);
      for(std::size_t b = begin; b < end; ++b) {
        const std::size_t low = (b % per_slab) * block, width = std::min(block, stride - low);
        const std::size_t base = (b / per_slab) * stride * n + low;
        for(std::size_t x = 0; x < n; ++x)
          for(std::size_t l = 0; l < width; ++l) {
            const std::size_t v = base + x * stride + l, s = l * n + x;
            in[s] = inside_[v] ? 1 : 0;
            to_outside[s] = in[s] ? f[v] : 0.0;
            to_inside[s] = in[s] ? 0.0 : f[v];
          }
        for(std::size_t l = 0; l < width; ++l) {
          envelope(n, spacing_[axis], true, &to_outside[l * n], out_outside.data()); // beyond the border: outside
          envelope(n, spacing_[axis], false, &to_inside[l * n], out_inside.data());
          for(std::size_t x = 0; x < n; ++x)
            to_outside[l * n + x] = in[l * n + x] ? out_outside[x] : out_inside[x];
        }
        for(std::size_t x = 0; x < n; ++x)
          for(std::size_t l = 0; l < width; ++l)
            f[base + x * stride + l] = to_outside[l * n + x];
      }
    });
  }

  // Squared distances to the signed values: -(d - h/2) inside, d - h/2
  // outside, h the smallest spacing; an empty mask (no inside voxel, so no
  // distance) gives the diagonal of the box.
  void signed_values(std::vector<double>& f) const
  {
    double half = spacing_[0], diagonal = 0;
    for(std::size_t a = 0; a < D; ++a) {
      half = std::min(half, spacing_[a]);
      const double extent = double(size_[a]) * spacing_[a];
      diagonal += extent * extent;
    }
    half /= 2;
    diagonal = std::sqrt(diagonal);
    for_two_halves(two_, voxels_, [&](std::size_t begin, std::size_t end) {
      for(std::size_t v = begin; v < end; ++v) {
        if(f[v] == std::numeric_limits<double>::infinity())
          f[v] = diagonal;
        else
          f[v] = inside_[v] ? half - std::sqrt(f[v]) : std::sqrt(f[v]) - half;
      }
    });
  }

  const Mask& inside_;
  std::array<std::size_t, D> size_;
  std::array<double, D> spacing_;
  std::size_t voxels_ = 0;
  bool two_ = false;
};

template <std::size_t D>
void check_distance_grid(const std::string& where, std::uint64_t mask_size, const std::array<std::size_t, D>& size,
                         const std::array<double, D>& spacing)
{
  std::size_t voxels = 1;
  double diagonal = 0;
  for(std::size_t a = 0; a < D; ++a) {
    const std::string axis = "axis " + std::to_string(a);
    if(size[a] == 0)
      throw Invalid_input(where + "size: " + axis + " has no voxels");
    if(voxels > std::numeric_limits<std::size_t>::max() / sizeof(double) / size[a])
      throw Invalid_input(where + "size: the number of voxels overflows");
    voxels *= size[a];
    const double h = spacing[a];
    if(!std::isfinite(h) || !(h > 0))
      throw Invalid_input(where + "spacing: " + axis + " is " + std::to_string(h) + ", not finite and > 0");
    if(!(h * h >= std::numeric_limits<double>::min()))
      throw Invalid_input(where + "spacing: " + axis + " is too small for squared distances");
    const double extent = double(size[a]) * h;
    diagonal += extent * extent;
  }
  if(!std::isfinite(diagonal))
    throw Invalid_input(where + "spacing: squared distances across the grid overflow");
  if(mask_size != std::uint64_t(voxels))
    throw Invalid_input(where + "inside: " + std::to_string(mask_size) + " values for a grid of " +
                        std::to_string(voxels) + " voxels");
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationFiltration
/// The signed Euclidean distance of a mask on a grid of `D` dimensions (1 to
/// 4 in practice, any `D >= 1`), in world units: the filtration that ranks
/// the features of a binary mask by their thickness, where the mask's own
/// values (two levels) cannot rank them. Voxel `(x_0, ..., x_{D-1})` is at
/// `x_0 + size[0] (x_1 + size[1] (...))` (x fastest, as in `Scalar_volume`),
/// and voxel centres are `spacing[a]` apart along axis `a`.
///
/// With `h` the smallest spacing, the value of a voxel is
/// - inside: `-(d - h/2)`, `d` the distance from its centre to the nearest
///   centre of an outside voxel;
/// - outside: `d - h/2`, `d` the distance to the nearest inside centre.
///
/// Every other voxel is at least `h` away, so inside values are `<= -h/2`
/// and outside ones `>= h/2`: {value < 0} is the mask exactly, and its
/// lower-star filtration (`Level_set{0, Inside::below}`) is the order of the
/// distances. The half spacing puts the level 0 halfway between neighbouring
/// inside and outside centres, so that `|value|` is, on the medial axis of
/// a slab of an odd number `k` of voxels across the axis of spacing `h`,
/// half its thickness, `k h / 2`; a speck of one voxel has `|value| = h/2`.
///
/// Voxels beyond the grid count as outside: a shape that touches the border
/// is as thin there as its distance to it, as it would be in a padded
/// volume (and as in `simplify_volume()`, which pads with outside). So even
/// a mask without outside voxels has finite values. A mask without inside
/// voxels has no distance to the inside: every voxel gets the length of the
/// grid's diagonal, `sqrt(sum_a (size[a] spacing[a])^2)`, more than any
/// distance in it.
///
/// Exact up to rounding (the sum of squares of the nearest centre, then its
/// square root) and linear in the voxels: Felzenszwalb and Huttenlocher's
/// separable transform, one pass along each axis. Memory: the result and,
/// per thread, a few arrays of the longest axis. Two threads split the lines
/// of each pass on large grids (`threads`: 0 chooses, 1 or 2 decides); the
/// result does not depend on it.
///
/// \tparam Mask a random-access range with `std::size()` whose elements
///         convert to `bool` (true = inside), e.g. `std::vector<std::uint8_t>`.
/// \param inside one value per voxel
/// \param size voxels per axis, x first
/// \param spacing distance between voxel centres per axis, world units
/// \param threads 0 (automatic), 1 or 2
/// \throws Invalid_input when an axis has no voxels, the number of voxels
///         (as doubles) overflows `std::size_t`, a spacing is not finite and
///         positive or so small that its square underflows, the squared
///         diagonal overflows, or `inside` does not have one value per voxel.
template <std::size_t D, class Mask>
std::vector<double> signed_distance_to_mask(const Mask& inside, const std::array<std::size_t, D>& size,
                                            const std::array<double, D>& spacing, std::size_t threads = 0)
{
  static_assert(D >= 1, "signed_distance_to_mask: the grid has at least one axis");
  internal::check_distance_grid<D>("signed_distance_to_mask: ", std::uint64_t(std::size(inside)), size, spacing);
  return internal::Signed_distance_transform<D, Mask>(inside, size, spacing, threads)();
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SIGNED_DISTANCE_H
