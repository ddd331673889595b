// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A non-owning view of a caller's samples on a regular grid of 1 to 4
// dimensions: any integer type, float32 or float64, any strides (C or
// Fortran order, slices, negative steps). The pipeline reads volumes
// through it, so an array in memory (a numpy array, an ITK or VTK buffer)
// is simplified where it lies; Scalar_volume is one owner of such a view.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_VOLUME_VIEW_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_VOLUME_VIEW_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/io/Grid_frame.h>
#include <CGAL/Topological_simplification/shapes/io/Sample_type.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>

namespace CGAL {
namespace Topological_simplification {

namespace internal {

template <class T>
constexpr Sample_type sample_type_of()
{
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, "a sample is an integer or a float");
  if constexpr(std::is_floating_point_v<T>) {
    static_assert(sizeof(T) == 4 || sizeof(T) == 8, "float32 or float64 samples");
    return sizeof(T) == 4 ? Sample_type::float32 : Sample_type::float64;
  } else if constexpr(std::is_signed_v<T>) {
    return sizeof(T) == 1 ? Sample_type::int8
         : sizeof(T) == 2 ? Sample_type::int16
         : sizeof(T) == 4 ? Sample_type::int32
                          : Sample_type::int64;
  } else {
    return sizeof(T) == 1 ? Sample_type::uint8
         : sizeof(T) == 2 ? Sample_type::uint16
         : sizeof(T) == 4 ? Sample_type::uint32
                          : Sample_type::uint64;
  }
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// A non-owning view of samples on a regular grid of `dimension` (1 to 4) axes, axis 0 first
/// (x; the fastest in a `Scalar_volume`). Sample `(i,j,k,l)` is the element at
/// `data + i strides[0] + j strides[1] + k strides[2] + l strides[3]`, strides in elements
/// (negative for a reversed axis). Axes beyond `dimension` have size 1. The frame is that of
/// `Grid_frame`, for the first three axes.
///
/// The view does not own the samples: they must outlive every use of it. Values are read as
/// `double`: exact for every integer type up to 32 bits, float32 and float64; 64-bit integers
/// above 2^53 in magnitude are rounded.
///
/// A numpy array `a` of shape `(n_z, n_y, n_x)` in C order is the view of size
/// `{n_x, n_y, n_z}` with strides `{1, n_x, n_x n_y}`: axis orders are reversed.
struct Volume_view : Grid_frame
{
  static constexpr int max_dimension = 4; ///< the most axes a view has

  const void* data = nullptr;                        ///< the sample at (0,0,0,0)
  Sample_type type = Sample_type::float64;           ///< any but float16
  int dimension = 3;                                 ///< 1 to 4
  std::array<std::uint64_t, 4> size{{0, 1, 1, 1}};  ///< samples per axis, 1 beyond `dimension`
  std::array<std::int64_t, 4> strides{{1, 0, 0, 0}}; ///< in elements

  /// The view of `data` with `size[0] x ... x size[dimension - 1]` samples, axis 0 fastest
  /// (contiguous, as a `Scalar_volume` stores them), in the identity frame.
  template <class T, std::size_t N>
  static Volume_view of(const T* data, const std::array<std::uint64_t, N>& size, int dimension = int(N))
  {
    static_assert(N >= 1 && N <= std::size_t(max_dimension), "1 to 4 axes");
    Volume_view v;
    v.data = data;
    v.type = internal::sample_type_of<T>();
    v.dimension = dimension;
    std::int64_t stride = 1;
    for(std::size_t a = 0; a < std::size_t(max_dimension); ++a) {
      v.size[a] = a < N && int(a) < dimension ? size[a] : 1;
      v.strides[a] = stride;
      stride *= std::int64_t(v.size[a]);
    }
    return v;
  }

  /// The view of `data` with the given sizes and strides (in elements) of its `dimension`
  /// first axes.
  template <class T>
  static Volume_view strided(const T* data, int dimension, const std::array<std::uint64_t, 4>& size,
                             const std::array<std::int64_t, 4>& strides)
  {
    Volume_view v;
    v.data = data;
    v.type = internal::sample_type_of<T>();
    v.dimension = dimension;
    for(std::size_t a = 0; a < std::size_t(max_dimension); ++a) {
      v.size[a] = int(a) < dimension ? size[a] : 1;
      v.strides[a] = int(a) < dimension ? strides[a] : 0;
    }
    return v;
  }

  /// `size[0] * ... * size[3]`.
  std::uint64_t number_of_samples() const { return size[0] * size[1] * size[2] * size[3]; }

  /// Calls `f(p)` with `p` the data as `const T*` of the view's sample type.
  /// \throws Invalid_input for float16, which has no C++ type here.
  template <class F>
  decltype(auto) visit(F&& f) const
  {
    switch(type) {
    case Sample_type::int8: return f(static_cast<const std::int8_t*>(data));
    case Sample_type::uint8: return f(static_cast<const std::uint8_t*>(data));
    case Sample_type::int16: return f(static_cast<const std::int16_t*>(data));
    case Sample_type::uint16: return f(static_cast<const std::uint16_t*>(data));
    case Sample_type::int32: return f(static_cast<const std::int32_t*>(data));
    case Sample_type::uint32: return f(static_cast<const std::uint32_t*>(data));
    case Sample_type::int64: return f(static_cast<const std::int64_t*>(data));
    case Sample_type::uint64: return f(static_cast<const std::uint64_t*>(data));
    case Sample_type::float32: return f(static_cast<const float*>(data));
    case Sample_type::float64: return f(static_cast<const double*>(data));
    case Sample_type::float16: break;
    }
    throw Invalid_input("Volume_view: float16 samples are not supported in memory (convert them to float32)");
  }

  /// The element offset of sample `(i,j,k,l)` from `data`.
  std::int64_t offset(std::uint64_t i, std::uint64_t j = 0, std::uint64_t k = 0, std::uint64_t l = 0) const
  {
    return std::int64_t(i) * strides[0] + std::int64_t(j) * strides[1] + std::int64_t(k) * strides[2] +
           std::int64_t(l) * strides[3];
  }

  /// The value of sample `(i,j,k,l)` (unchecked): one dispatch on the type per call, so loops
  /// over many samples use `for_each_value()`.
  double value(std::uint64_t i, std::uint64_t j = 0, std::uint64_t k = 0, std::uint64_t l = 0) const
  {
    const std::int64_t o = offset(i, j, k, l);
    return visit([o](const auto* p) { return double(p[o]); });
  }

  /// Calls `fn(at, x)` for every sample, `at` its index (axis 0 fastest, the order of a
  /// `Scalar_volume`'s values) and `x` its value: one dispatch on the type for all.
  template <class F>
  void for_each_value(F&& fn) const
  {
    visit([&](const auto* base) {
      std::array<std::uint64_t, 4> at{{0, 0, 0, 0}};
      for(at[3] = 0; at[3] < size[3]; ++at[3])
        for(at[2] = 0; at[2] < size[2]; ++at[2])
          for(at[1] = 0; at[1] < size[1]; ++at[1]) {
            const auto* p = base + offset(0, at[1], at[2], at[3]);
            for(at[0] = 0; at[0] < size[0]; ++at[0], p += strides[0])
              fn(static_cast<const std::array<std::uint64_t, 4>&>(at), double(*p));
          }
      return 0;
    });
  }

  /// Whether the samples are contiguous with axis 0 fastest (as a `Scalar_volume` stores them).
  bool is_contiguous() const
  {
    std::int64_t stride = 1;
    for(std::size_t a = 0; a < std::size_t(max_dimension); ++a) {
      if(size[a] > 1 && strides[a] != stride)
        return false;
      stride *= std::int64_t(size[a]);
    }
    return true;
  }

  /// Checks what every use assumes; `who` starts the messages.
  /// \throws Invalid_input for no data, a dimension outside 1..4, an axis without samples, more
  ///         samples than 2^62, float16, or a spacing that is not finite and positive, an origin
  ///         or direction that is not finite.
  void check(const std::string& who) const
  {
    if(dimension < 1 || dimension > max_dimension)
      throw Invalid_input(who + "an array of 1 to 4 dimensions is needed (this one has " + std::to_string(dimension) +
                          ")");
    if(data == nullptr)
      throw Invalid_input(who + "the volume view has no data");
    if(type == Sample_type::float16)
      throw Invalid_input(who + "float16 samples are not supported in memory (convert them to float32)");
    std::uint64_t n = 1;
    for(std::size_t a = 0; a < std::size_t(max_dimension); ++a) {
      if(size[a] == 0)
        throw Invalid_input(who + "the array is empty (axis " + std::to_string(a) + " has no samples)");
      if(int(a) >= dimension && size[a] != 1)
        throw Invalid_input(who + "axis " + std::to_string(a) + " is beyond the dimension but has " +
                            std::to_string(size[a]) + " samples");
      if(n > (std::uint64_t(1) << 62) / size[a])
        throw Invalid_input(who + "the array has more than 2^62 samples");
      n *= size[a];
    }
    for(std::size_t a = 0; a < 3; ++a) {
      if(!std::isfinite(spacing[a]) || !(spacing[a] > 0))
        throw Invalid_input(who + "spacing " + std::to_string(a) + " is not finite and positive");
      if(!std::isfinite(origin[a]))
        throw Invalid_input(who + "origin " + std::to_string(a) + " is not finite");
    }
    for(double x : direction)
      if(!std::isfinite(x))
        throw Invalid_input(who + "the direction matrix is not finite");
  }
};

namespace internal {

// The samples of a view as a random-access range in the order of a
// Scalar_volume's values (axis 0 fastest), as the filtrations read their
// values: each access splits the index by the sizes and dispatches on the
// type, which costs little beside a filtration's work per sample.
class View_samples
{
public:
  explicit View_samples(const Volume_view& v) : v_(v) {}
  std::size_t size() const { return std::size_t(v_.number_of_samples()); }
  double operator[](std::uint64_t i) const
  {
    const std::uint64_t x = i % v_.size[0];
    i /= v_.size[0];
    const std::uint64_t y = i % v_.size[1];
    i /= v_.size[1];
    const std::uint64_t z = i % v_.size[2];
    return v_.value(x, y, z, i / v_.size[2]);
  }

private:
  const Volume_view& v_;
};

} // namespace internal

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_VOLUME_VIEW_H
