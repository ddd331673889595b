// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// numpy arrays as Volume_views, without a copy, and C++ buffers back as
// numpy arrays, without a copy. numpy's axes run from the slowest (axis 0
// of a C-ordered array) to the fastest; a Volume_view's axis 0 is the
// fastest of a Scalar_volume. So numpy axis k is view axis ndim - 1 - k, and
// every shape, index, spacing, origin and direction crosses reversed.

#ifndef TOPOSIMP_PYTHON_NUMPY_VOLUME_H
#define TOPOSIMP_PYTHON_NUMPY_VOLUME_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/io/Volume_view.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace toposimp_python {

namespace py = pybind11;
namespace TS = CGAL::Topological_simplification;

// The sample type of a numpy dtype; bool reads as uint8.
inline TS::Sample_type sample_type_of(const py::dtype& dt, const std::string& arg)
{
  const char kind = dt.kind();
  const py::ssize_t size = dt.itemsize();
  if(dt.attr("byteorder").cast<std::string>() == ">")
    throw TS::Invalid_input(arg + ": big-endian samples; convert them with a.astype(a.dtype.newbyteorder('='))");
  if(kind == 'b' && size == 1)
    return TS::Sample_type::uint8;
  if(kind == 'i' || kind == 'u') {
    const bool s = kind == 'i';
    switch(size) {
    case 1: return s ? TS::Sample_type::int8 : TS::Sample_type::uint8;
    case 2: return s ? TS::Sample_type::int16 : TS::Sample_type::uint16;
    case 4: return s ? TS::Sample_type::int32 : TS::Sample_type::uint32;
    case 8: return s ? TS::Sample_type::int64 : TS::Sample_type::uint64;
    default: break;
    }
  }
  if(kind == 'f' && size == 4)
    return TS::Sample_type::float32;
  if(kind == 'f' && size == 8)
    return TS::Sample_type::float64;
  if(kind == 'f' && size == 2)
    throw TS::Invalid_input(arg + ": float16 samples; convert them with a.astype(numpy.float32)");
  throw TS::Invalid_input(arg + ": dtype " + dt.attr("name").cast<std::string>() +
                          " is not a number type (integers, float32 and float64 are)");
}

// numpy's per-axis values (spacing, origin) in the view's order: `given`
// has one value per array axis, or is None for `fill`.
inline std::array<double, 3> reversed_axes(const py::object& given, int ndim, double fill, const std::string& arg)
{
  std::array<double, 3> out{{fill, fill, fill}};
  if(given.is_none())
    return out;
  if(ndim > 3) // a Volume_view's frame has 3 axes
    throw TS::Invalid_input(arg + ": for arrays of 1 to 3 axes (a 4D array's samples are a unit apart)");
  const std::vector<double> v = given.cast<std::vector<double>>();
  if(int(v.size()) != ndim)
    throw TS::Invalid_input(arg + ": " + std::to_string(v.size()) + " values for an array of " + std::to_string(ndim) +
                            " axes");
  for(int k = 0; k < ndim && k < 3; ++k)
    out[std::size_t(ndim - 1 - k)] = v[std::size_t(k)];
  return out;
}

// The view of array `a` (1 to `max_dimension` axes), in place. The view has
// `a.ndim` axes, or 3 when `as_3d` (a 1D or 2D array then is a volume of one
// row or one slice). Spacing and origin are per numpy axis, or None.
inline TS::Volume_view view_of(const py::array& a, const std::string& arg, int max_dimension, bool as_3d,
                               const py::object& spacing = py::none(), const py::object& origin = py::none())
{
  const int ndim = int(a.ndim());
  if(ndim < 1 || ndim > max_dimension)
    throw TS::Invalid_input(arg + ": an array of 1 to " + std::to_string(max_dimension) + " dimensions is needed (" +
                            std::to_string(ndim) + " given)");
  TS::Volume_view v;
  v.data = a.data();
  v.type = sample_type_of(a.dtype(), arg);
  v.dimension = as_3d ? 3 : ndim;
  const py::ssize_t item = a.itemsize();
  for(int k = 0; k < TS::Volume_view::max_dimension; ++k) {
    v.size[std::size_t(k)] = 1;
    v.strides[std::size_t(k)] = 0;
  }
  for(int k = 0; k < ndim; ++k) {
    const int axis = ndim - 1 - k;
    const py::ssize_t bytes = a.strides(axis);
    if(bytes % item != 0)
      throw TS::Invalid_input(arg + ": a stride of " + std::to_string(bytes) + " bytes is not a whole number of " +
                              std::to_string(item) + "-byte samples; pass a copy (numpy.ascontiguousarray)");
    v.size[std::size_t(k)] = std::uint64_t(a.shape(axis));
    v.strides[std::size_t(k)] = std::int64_t(bytes / item);
  }
  v.spacing = reversed_axes(spacing, ndim, 1.0, "spacing");
  v.origin = reversed_axes(origin, ndim, 0.0, "origin");
  v.check(arg + ": ");
  return v;
}

// The direction matrix given in numpy's order (row r, column c: component r
// of the unit vector of array axis c, both in array axis order) as the
// view's (rows and columns reversed). None: the identity.
inline std::array<double, 9> reversed_direction(const py::object& given, const std::string& arg)
{
  std::array<double, 9> d{{1, 0, 0, 0, 1, 0, 0, 0, 1}};
  if(given.is_none())
    return d;
  const py::array_t<double, py::array::c_style | py::array::forcecast> m(given);
  if(m.ndim() != 2 || m.shape(0) != 3 || m.shape(1) != 3)
    throw TS::Invalid_input(arg + ": a 3x3 matrix is needed");
  for(int r = 0; r < 3; ++r)
    for(int c = 0; c < 3; ++c)
      d[std::size_t(3 * r + c)] = m.at(2 - r, 2 - c);
  return d;
}

inline py::array_t<double> direction_as_numpy(const std::array<double, 9>& d)
{
  py::array_t<double> m({3, 3});
  for(int r = 0; r < 3; ++r)
    for(int c = 0; c < 3; ++c)
      m.mutable_at(r, c) = d[std::size_t(3 * (2 - r) + (2 - c))];
  return m;
}

// A C++ vector handed to numpy without a copy: numpy's shape is the view's
// sizes reversed (its first `ndim` axes), so the vector's x-fastest order is
// numpy's C order.
template <class T, std::size_t N>
py::array_t<T> numpy_of(std::vector<T>&& values, const std::array<std::uint64_t, N>& size, int ndim)
{
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  std::vector<py::ssize_t> shape;
  for(int k = ndim - 1; k >= 0; --k)
    shape.push_back(py::ssize_t(size[std::size_t(k)]));
  return py::array_t<T>(shape, owned->data(), owner);
}

// A flat vector as a numpy array of the given shape (C order), no copy.
template <class T>
py::array_t<T> numpy_of(std::vector<T>&& values, const std::vector<py::ssize_t>& shape)
{
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, owned->data(), owner);
}

} // namespace toposimp_python

#endif // TOPOSIMP_PYTHON_NUMPY_VOLUME_H
