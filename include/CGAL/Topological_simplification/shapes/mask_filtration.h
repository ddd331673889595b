// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Binary masks and label maps as volumes of a real filtration: their values
// (two levels, or integer labels) cannot rank features, so the shape they
// select is given the signed distance to its boundary instead
// (signed_distance_to_mask()), on the same grid and frame, and keeps exactly
// the same voxels under Level_set{0, Inside::below}.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_MASK_FILTRATION_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_MASK_FILTRATION_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/filtration/signed_distance.h>
#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {

// The voxels of a volume that `select` picks, as the mask of
// signed_distance_to_mask(), without a copy.
template <class Select>
struct Voxel_selection
{
  const std::vector<double>* values;
  Select select;
  std::size_t size() const { return values->size(); }
  bool operator[](std::size_t i) const { return select((*values)[i]); }
};

inline void check_mask_volume(const Scalar_volume& v, const std::string& where)
{
  if(v.dimension != 2 && v.dimension != 3)
    throw Invalid_input(where + "volume: dimension " + std::to_string(v.dimension) + ", not 2 or 3");
  if(v.dimension == 2 && v.size[2] != 1)
    throw Invalid_input(where + "volume: a 2D volume with " + std::to_string(v.size[2]) + " slices");
  std::uint64_t voxels = 1;
  for(std::uint64_t n : v.size) {
    if(n != 0 && voxels > std::numeric_limits<std::uint64_t>::max() / n)
      throw Invalid_input(where + "volume: the number of voxels overflows");
    voxels *= n;
  }
  if(std::uint64_t(v.values.size()) != voxels)
    throw Invalid_input(where + "volume: " + std::to_string(v.values.size()) + " values for " +
                        std::to_string(voxels) + " voxels");
}

inline std::string number_text(double x)
{
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

// The label that voxel i holds, or Invalid_input when it is not an integer
// that long long holds.
inline long long label_of(double x, std::size_t i, const std::string& where)
{
  const double limit = 9223372036854775808.0; // 2^63
  if(!std::isfinite(x) || std::trunc(x) != x || x < -limit || x >= limit)
    throw Invalid_input(where + "volume: voxel " + std::to_string(i) + " has the value " + number_text(x) +
                        ", not an integer label");
  return static_cast<long long>(x);
}

// The volume of the signed distance of the voxels `select` picks: v's
// grid and frame, float64 values; NIfTI's scaling and intent are the mask's,
// not the field's, and are dropped.
template <class Select>
Scalar_volume distance_field_of(const Scalar_volume& v, const Select& select, const std::string& where,
                                std::size_t threads)
{
  Scalar_volume out;
  out.dimension = v.dimension;
  out.size = v.size;
  out.spacing = v.spacing;
  out.origin = v.origin;
  out.direction = v.direction;
  out.source_type = "float64";
  out.nifti = v.nifti;
  if(out.nifti) {
    out.nifti->scl_slope = 0;
    out.nifti->scl_inter = 0;
    out.nifti->intent_code = 0;
    out.nifti->intent_p = {{0, 0, 0}};
    out.nifti->intent_name.clear();
  }
  const Voxel_selection<Select> mask{&v.values, select};
  if(v.dimension == 2) {
    const std::array<std::size_t, 2> size{{std::size_t(v.size[0]), std::size_t(v.size[1])}};
    const std::array<double, 2> spacing{{v.spacing[0], v.spacing[1]}};
    check_distance_grid<2>(where, std::uint64_t(v.values.size()), size, spacing);
    out.values = Signed_distance_transform<2, Voxel_selection<Select>>(mask, size, spacing, threads)();
  } else {
    const std::array<std::size_t, 3> size{{std::size_t(v.size[0]), std::size_t(v.size[1]), std::size_t(v.size[2])}};
    check_distance_grid<3>(where, std::uint64_t(v.values.size()), size, v.spacing);
    out.values = Signed_distance_transform<3, Voxel_selection<Select>>(mask, size, v.spacing, threads)();
  }
  return out;
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Whether `volume` is a binary mask: its values take exactly two distinct
/// finite values, `low < high`, or one (a degenerate mask, `low == high`).
/// False for an empty volume, a non-finite value or three values or more;
/// `low` and `high` are then unspecified. This is the automatic choice of
/// the distance filtration (`mask_distance_field()`) for a mask.
inline bool is_two_valued(const Scalar_volume& volume, double& low, double& high)
{
  if(volume.values.empty())
    return false;
  low = high = volume.values.front();
  for(double x : volume.values) {
    if(!std::isfinite(x))
      return false;
    if(x == low || x == high)
      continue;
    if(low != high)
      return false;
    (x < low ? low : high) = x;
  }
  return true;
}

/// \ingroup PkgTopologicalSimplificationShapes
/// The signed Euclidean distance (`signed_distance_to_mask()`) of the voxels
/// that `level_set` selects in `volume` (value < iso for `Inside::below`,
/// value > iso for `Inside::above`; a value at iso is outside, as in the
/// lower-star filtration), in world units of the volume's spacing: negative
/// inside, positive outside, at least half the smallest spacing away from 0.
///
/// The result has the size, spacing, origin and direction of `volume` (and
/// its NIfTI header, without scaling and intent), so that
/// `simplify_volume(result, Level_set{0, Inside::below}, options)` works on
/// exactly the same voxels as `simplify_volume(volume, level_set, options)`,
/// with a filtration that ranks features by thickness. Meant for binary
/// masks (`is_two_valued()`), where the values themselves cannot rank
/// features; on any other volume it is the distance of the selection.
/// Beyond the grid counts as outside. A 2D volume gets the 2D distance.
///
/// \param volume a 2D or 3D volume
/// \param level_set which voxels are the shape
/// \param threads 0 (automatic), 1 or 2 (the result does not depend on it)
/// \throws Invalid_input when the volume's dimension is not 2 or 3, its
///         values are not one per voxel, a spacing is not finite and
///         positive (or too small or large to square), or the iso value is
///         not finite.
inline Scalar_volume mask_distance_field(const Scalar_volume& volume, const Level_set& level_set,
                                         std::size_t threads = 0)
{
  const std::string where = "mask_distance_field: ";
  internal::check_mask_volume(volume, where);
  if(!std::isfinite(level_set.iso))
    throw Invalid_input(where + "level_set: the iso value is not finite");
  const double iso = level_set.iso;
  if(level_set.inside == Inside::below)
    return internal::distance_field_of(volume, [iso](double x) { return x < iso; }, where, threads);
  return internal::distance_field_of(volume, [iso](double x) { return x > iso; }, where, threads);
}

/// \ingroup PkgTopologicalSimplificationShapes
/// The distinct labels of the label map `volume`, in increasing order.
/// Linear in the voxels when the labels span a range of at most a few times
/// the number of voxels, O(voxels log voxels) otherwise.
///
/// \throws Invalid_input when the volume's dimension is not 2 or 3, its
///         values are not one per voxel, or a value is not an integer (in
///         the range of `long long`); the message names the first such voxel.
inline std::vector<long long> labels_present(const Scalar_volume& volume)
{
  const std::string where = "labels_present: ";
  internal::check_mask_volume(volume, where);
  std::vector<long long> labels;
  if(volume.values.empty())
    return labels;
  long long lo = std::numeric_limits<long long>::max(), hi = std::numeric_limits<long long>::min();
  for(std::size_t i = 0; i < volume.values.size(); ++i) {
    const long long l = internal::label_of(volume.values[i], i, where);
    lo = std::min(lo, l);
    hi = std::max(hi, l);
  }
  const std::uint64_t range = std::uint64_t(hi) - std::uint64_t(lo); // no overflow in unsigned arithmetic
  if(range < 4 * std::uint64_t(volume.values.size()) + 65536) {
    std::vector<unsigned char> seen(std::size_t(range) + 1, 0);
    for(double x : volume.values)
      seen[std::size_t(std::uint64_t(static_cast<long long>(x)) - std::uint64_t(lo))] = 1;
    for(std::size_t k = 0; k < seen.size(); ++k)
      if(seen[k])
        labels.push_back(static_cast<long long>(std::uint64_t(lo) + std::uint64_t(k)));
    return labels;
  }
  labels.reserve(volume.values.size());
  for(double x : volume.values)
    labels.push_back(static_cast<long long>(x));
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  labels.shrink_to_fit();
  return labels;
}

/// \ingroup PkgTopologicalSimplificationShapes
/// The signed Euclidean distance (`signed_distance_to_mask()`) of the voxels
/// of the label map `volume` whose label is `label`: as
/// `mask_distance_field()`, with the selection `value == label`, so that
/// `simplify_volume(result, Level_set{0, Inside::below}, options)` works on
/// exactly the voxels of that label.
///
/// \param volume a 2D or 3D label map: integer values
/// \param label the label that is the shape
/// \param threads 0 (automatic), 1 or 2 (the result does not depend on it)
/// \throws Invalid_input when the volume's dimension is not 2 or 3, its
///         values are not one per voxel, a value is not an integer, `label`
///         is not a value of the volume, or a spacing is not finite and
///         positive (or too small or large to square).
inline Scalar_volume label_distance_field(const Scalar_volume& volume, long long label, std::size_t threads = 0)
{
  const std::string where = "label_distance_field: ";
  internal::check_mask_volume(volume, where);
  bool present = false;
  for(std::size_t i = 0; i < volume.values.size(); ++i)
    present = internal::label_of(volume.values[i], i, where) == label || present;
  if(!present)
    throw Invalid_input(where + "label: " + std::to_string(label) + " is not a label of the volume");
  return internal::distance_field_of(volume, [label](double x) { return static_cast<long long>(x) == label; },
                                     where, threads);
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_MASK_FILTRATION_H
