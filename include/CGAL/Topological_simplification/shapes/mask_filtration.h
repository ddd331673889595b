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
#include <type_traits>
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

// One byte per sample of the view: 1 where `level_set` selects it.
inline std::vector<std::uint8_t> selected_voxels(const Volume_view& volume, const Level_set& level_set)
{
  std::vector<std::uint8_t> inside;
  inside.reserve(std::size_t(volume.number_of_samples()));
  volume.for_each_value([&](const std::array<std::uint64_t, 4>&, double x) { inside.push_back(level_set.contains(x)); });
  return inside;
}

// The signed distance of the voxels `mask` picks on a grid of the first D
// axes of v, with v's spacing (a fourth axis has unit spacing).
template <std::size_t D, class Mask>
std::vector<double> distance_values(const Volume_view& v, const Mask& mask, const std::string& where,
                                    std::size_t threads)
{
  std::array<std::size_t, D> size;
  std::array<double, D> spacing;
  for(std::size_t a = 0; a < D; ++a) {
    size[a] = std::size_t(v.size[a]);
    spacing[a] = a < 3 ? v.spacing[a] : 1.0;
  }
  check_distance_grid<D>(where, std::uint64_t(mask.size()), size, spacing);
  return Signed_distance_transform<D, Mask>(mask, size, spacing, threads)();
}

// The volume of the signed distance of the voxels that `mask` (a range of
// bool, x fastest) holds, on the grid and frame of v (1D to 3D), float64.
template <class Mask>
Scalar_volume distance_field_of(const Volume_view& v, const Mask& mask, const std::string& where, std::size_t threads)
{
  Scalar_volume out;
  out.dimension = v.dimension;
  out.size = {{v.size[0], v.size[1], v.size[2]}};
  static_cast<Grid_frame&>(out) = v;
  out.source_type = "float64";
  out.values = v.dimension == 1   ? distance_values<1>(v, mask, where, threads)
               : v.dimension == 2 ? distance_values<2>(v, mask, where, threads)
                                  : distance_values<3>(v, mask, where, threads);
  return out;
}

// The same for the voxels of a Scalar_volume that `select` picks, without a
// copy; NIfTI's scaling and intent are the mask's, not the field's, and are
// dropped from the header the result keeps.
template <class Select>
Scalar_volume distance_field_of(const Scalar_volume& v, const Select& select, const std::string& where,
                                std::size_t threads)
{
  Volume_view frame = v.view();
  frame.dimension = v.dimension; // a 2D volume gets the 2D distance
  Scalar_volume out = distance_field_of(frame, Voxel_selection<Select>{&v.values, select}, where, threads);
  out.nifti = v.nifti;
  if(out.nifti) {
    out.nifti->scl_slope = 0;
    out.nifti->scl_inter = 0;
    out.nifti->intent_code = 0;
    out.nifti->intent_p = {{0, 0, 0}};
    out.nifti->intent_name.clear();
  }
  return out;
}

// The state of is_two_valued(): the values seen so far take one or two
// distinct finite values.
struct Two_values
{
  bool any = false;
  double low = 0, high = 0;
  // False once a third value or a non-finite one shows.
  bool add(double x)
  {
    if(!std::isfinite(x))
      return false;
    if(!any) {
      any = true;
      low = high = x;
      return true;
    }
    if(x == low || x == high)
      return true;
    if(low != high)
      return false;
    (x < low ? low : high) = x;
    return true;
  }
};

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Whether `volume` is a binary mask: its values take exactly two distinct
/// finite values, `low < high`, or one (a degenerate mask, `low == high`).
/// False for an empty volume, a non-finite value or three values or more;
/// `low` and `high` are then unspecified. This is the automatic choice of
/// the distance filtration (`mask_distance_field()`) for a mask.
inline bool is_two_valued(const Scalar_volume& volume, double& low, double& high)
{
  internal::Two_values t;
  for(double x : volume.values)
    if(!t.add(x))
      return false;
  low = t.low;
  high = t.high;
  return t.any;
}

/// \ingroup PkgTopologicalSimplificationShapes
/// `is_two_valued()` of the samples of a view (false for a view without samples).
inline bool is_two_valued(const Volume_view& volume, double& low, double& high)
{
  if(volume.data == nullptr || volume.number_of_samples() == 0)
    return false;
  internal::Two_values t;
  bool two = true;
  volume.for_each_value([&](const std::array<std::uint64_t, 4>&, double x) { two = two && t.add(x); });
  low = t.low;
  high = t.high;
  return two;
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
  return internal::distance_field_of(volume, [level_set](double x) { return level_set.contains(x); }, where, threads);
}

/// \ingroup PkgTopologicalSimplificationShapes
/// `mask_distance_field()` of the samples of a 1D, 2D or 3D view, in its frame (a 1D view
/// gives a `Scalar_volume` of dimension 1): the selection is read once into one byte per
/// voxel, the samples are not copied.
/// \throws Invalid_input as `mask_distance_field()`, and when the view fails `Volume_view::check()`.
inline Scalar_volume mask_distance_field(const Volume_view& volume, const Level_set& level_set,
                                         std::size_t threads = 0)
{
  const std::string where = "mask_distance_field: ";
  volume.check(where);
  if(volume.dimension > 3)
    throw Invalid_input(where + "volume: dimension " + std::to_string(volume.dimension) + ", not 1 to 3");
  if(!std::isfinite(level_set.iso))
    throw Invalid_input(where + "level_set: the iso value is not finite");
  return internal::distance_field_of(volume, internal::selected_voxels(volume, level_set), where, threads);
}

namespace internal {

// The signed distance of the shape `level_set` selects in a view of 1 to 4
// axes, axis 0 fastest: mask_distance_field() as values, for the 4D views
// that a Scalar_volume cannot hold.
inline std::vector<double> mask_distance_values(const Volume_view& volume, const Level_set& level_set,
                                                std::size_t threads = 0)
{
  const std::string where = "mask_distance_field: ";
  volume.check(where);
  if(!std::isfinite(level_set.iso))
    throw Invalid_input(where + "level_set: the iso value is not finite");
  const std::vector<std::uint8_t> inside = selected_voxels(volume, level_set);
  switch(volume.dimension) {
  case 1: return distance_values<1>(volume, inside, where, threads);
  case 2: return distance_values<2>(volume, inside, where, threads);
  case 3: return distance_values<3>(volume, inside, where, threads);
  default: return distance_values<4>(volume, inside, where, threads);
  }
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Which filtration the shape of a volume gets.
enum class Shape_filtration
{
  automatic, ///< the signed distance for a two-valued volume (a mask), else the values
  values,    ///< the volume's values
  distance   ///< the signed distance to the shape's voxels (`mask_distance_field()`)
};

/// \ingroup PkgTopologicalSimplificationShapes
/// What `choose_shape_filtration()` decided, and why.
struct Shape_filtration_choice
{
  /// Why the filtration is what it is.
  enum class Reason
  {
    values_by_default, ///< `automatic` on a volume of more than two values
    asked,             ///< `values` or `distance` was asked for
    two_valued         ///< `automatic` on a two-valued volume: a mask
  };
  bool distance = false;                     ///< the signed distance filtration, else the values
  Level_set level_set;                       ///< the shape in the volume's values
  Reason reason = Reason::values_by_default; ///< why
  /// A two-valued volume without a given level set: the shape is the voxels of the higher value
  /// `high` (`level_set` is then {value > (low + high) / 2}). A volume of one value is a mask
  /// that is all foreground when that value is not 0, all background when it is 0.
  bool shape_is_high_value = false;
  double low = 0;  ///< the lower value of a two-valued volume
  double high = 0; ///< the higher value of a two-valued volume
};

/// \ingroup PkgTopologicalSimplificationShapes
/// The filtration of the shape that `level_set` selects in `volume`, as `topo_simplify` and the
/// Python module choose it: `automatic` gives a two-valued volume (a binary mask, whose values
/// cannot rank features) the signed distance, and when the caller gave no level set
/// (`level_set_given` false) its shape is the voxels of the higher value (of one value: all of
/// them if it is not 0, none if it is 0).
inline Shape_filtration_choice choose_shape_filtration(const Volume_view& volume, const Level_set& level_set,
                                                       bool level_set_given, Shape_filtration asked)
{
  Shape_filtration_choice c;
  c.level_set = level_set;
  c.distance = asked == Shape_filtration::distance;
  c.reason = asked == Shape_filtration::automatic ? Shape_filtration_choice::Reason::values_by_default
                                                  : Shape_filtration_choice::Reason::asked;
  if(asked != Shape_filtration::values && is_two_valued(volume, c.low, c.high)) {
    c.distance = true;
    if(asked == Shape_filtration::automatic)
      c.reason = Shape_filtration_choice::Reason::two_valued;
    if(!level_set_given) {
      c.level_set.inside = Inside::above;
      c.shape_is_high_value = true;
      if(c.low < c.high)
        c.level_set.iso = 0.5 * (c.low + c.high);
      else // one value: foreground where nonzero, as in a mask (an empty one is all 0)
        c.level_set.iso = c.low != 0 ? c.low - std::max(1.0, std::fabs(c.low)) : 0.5;
    }
  }
  return c;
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
