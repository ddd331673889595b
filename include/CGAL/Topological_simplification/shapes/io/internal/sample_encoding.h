// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Values to samples for the writers: the volume checked, the sample type
// chosen (one that holds every value exactly unless a float32 is forced), and
// the values encoded in any byte order, in file order, a piece at a time.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_SAMPLE_ENCODING_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_SAMPLE_ENCODING_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/Volume_write_options.h>
#include <CGAL/Topological_simplification/shapes/io/internal/bytes.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

// Stored samples are (value - inter) / slope; a reader gives value = stored * slope + inter.
struct Value_scaling
{
  double slope = 1, inter = 0;
  double stored(double value) const { return slope == 1 && inter == 0 ? value : (value - inter) / slope; }
  double value(double stored) const { return stored * slope + inter; }
};

inline bool is_float_type(Sample_type t)
{
  return t == Sample_type::float16 || t == Sample_type::float32 || t == Sample_type::float64;
}

// The binary16 bits of `x` when it is a half exactly.
inline std::optional<std::uint16_t> exact_half(double x)
{
  const std::uint16_t sign = std::signbit(x) ? 0x8000 : 0;
  const double a = std::fabs(x);
  if(a == 0)
    return sign;
  if(!(a <= 65504.0))
    return std::nullopt;
  int e = 0;
  const double m = std::frexp(a, &e); // a = m 2^e, m in [0.5, 1)
  if(e < -13) {                         // subnormal: a multiple of 2^-24
    const double k = std::ldexp(a, 24);
    if(k != std::floor(k))
      return std::nullopt;
    return std::uint16_t(sign | std::uint16_t(k));
  }
  const double mantissa = std::ldexp(m, 11); // 11 significant bits
  if(mantissa != std::floor(mantissa))
    return std::nullopt;
  return std::uint16_t(sign | std::uint16_t((e + 14) << 10) | (std::uint16_t(mantissa) & 0x3FF));
}

// Whether the sample type holds `x` exactly.
inline bool holds_exactly(Sample_type t, double x)
{
  if(!std::isfinite(x))
    return false;
  switch(t) {
  case Sample_type::float64: return true;
  case Sample_type::float32: return double(float(x)) == x;
  case Sample_type::float16: return exact_half(x).has_value();
  default: break;
  }
  if(x != std::floor(x))
    return false;
  switch(t) {
  case Sample_type::int8: return x >= -128 && x <= 127;
  case Sample_type::uint8: return x >= 0 && x <= 255;
  case Sample_type::int16: return x >= -32768 && x <= 32767;
  case Sample_type::uint16: return x >= 0 && x <= 65535;
  case Sample_type::int32: return x >= -2147483648.0 && x <= 2147483647.0;
  case Sample_type::uint32: return x >= 0 && x <= 4294967295.0;
  case Sample_type::int64: return x >= -9223372036854775808.0 && x < 9223372036854775808.0;
  default: return x >= 0 && x < 18446744073709551616.0;
  }
}

// The index of the first value that `t` does not hold under `s` (the stored
// sample exact and reading back as the value), or values.size().
inline std::size_t first_value_not_held(const std::vector<double>& values, Sample_type t, const Value_scaling& s)
{
  for(std::size_t i = 0; i < values.size(); ++i) {
    const double stored = s.stored(values[i]);
    if(!holds_exactly(t, stored) || s.value(stored) != values[i])
      return i;
  }
  return values.size();
}

inline std::string point_text(const Scalar_volume& v, std::size_t n)
{
  const std::uint64_t i = n % v.size[0], j = (n / v.size[0]) % v.size[1], k = n / (v.size[0] * v.size[1]);
  return "(" + std::to_string(i) + "," + std::to_string(j) + "," + std::to_string(k) + ")";
}

// The volume as a writer needs it: sizes that match its values, finite
// values, spacing, origin and direction.
inline void check_volume_to_write(const std::string& path, const Scalar_volume& v)
{
  auto fail = [&](const std::string& problem) { throw Volume_write_error(path, problem); };
  if(v.dimension != 2 && v.dimension != 3)
    fail("dimension " + std::to_string(v.dimension) + " is not 2 or 3");
  std::uint64_t n = 1;
  for(std::uint64_t s : v.size)
    if(s == 0 || __builtin_mul_overflow(n, s, &n))
      fail("the sizes of the volume are 0 or overflow");
  if(v.dimension == 2 && v.size[2] != 1)
    fail("a 2D volume has size[2] = " + std::to_string(v.size[2]) + " (1 expected)");
  if(n != v.values.size())
    fail("the volume has " + std::to_string(v.values.size()) + " values for " + std::to_string(n) + " points");
  for(std::size_t a = 0; a < 3; ++a)
    if(!std::isfinite(v.spacing[a]) || !(v.spacing[a] > 0) || !std::isfinite(v.origin[a]))
      fail("the spacing or origin along axis " + std::to_string(a) + " is not finite and positive");
  for(double d : v.direction)
    if(!std::isfinite(d))
      fail("the direction is not finite");
  if(!(std::fabs(v.direction_determinant()) > 1e-6))
    fail("the direction is singular");
  for(std::size_t i = 0; i < v.values.size(); ++i)
    if(!std::isfinite(v.values[i]))
      fail("the value at point " + point_text(v, i) + " is not finite");
}

// The sample type named by `source_type` ("uint8", "float64 (demo)", "bool").
inline std::optional<Sample_type> source_sample_type(const Scalar_volume& v)
{
  const std::string first = v.source_type.substr(0, v.source_type.find(' '));
  return first == "bool" ? std::optional<Sample_type>(Sample_type::uint8) : sample_type_from_name(first);
}

// The sample type to write (see Volume_write_options::type) among the
// format's `supported` types.
inline Sample_type choose_sample_type(const std::string& path, const Scalar_volume& v,
                                      const Volume_write_options& options, const std::vector<Sample_type>& supported,
                                      const char* format, const Value_scaling& scaling = {})
{
  auto has = [&](Sample_type t) { return std::find(supported.begin(), supported.end(), t) != supported.end(); };
  std::string names;
  for(Sample_type t : supported)
    names += std::string(names.empty() ? "" : ", ") + sample_type_name(t);
  if(options.type) {
    const Sample_type t = *options.type;
    if(!has(t))
      throw Volume_write_error(path, std::string(format) + " has no " + sample_type_name(t) + " samples (" + names + ")");
    if(t == Sample_type::float32) { // rounded, within range
      for(std::size_t i = 0; i < v.values.size(); ++i)
        if(!(std::fabs(scaling.stored(v.values[i])) <= double(std::numeric_limits<float>::max())))
          throw Volume_write_error(path, "the value at point " + point_text(v, i) + " is beyond the float32 range");
    } else if(t != Sample_type::float64) {
      const std::size_t bad = first_value_not_held(v.values, t, scaling);
      if(bad < v.values.size())
        throw Volume_write_error(path, "the value " + number_text(v.values[bad]) + " at point " + point_text(v, bad) +
                                         " is not a " + sample_type_name(t));
    }
    return t;
  }
  std::vector<Sample_type> candidates;
  if(const auto source = source_sample_type(v))
    candidates.push_back(*source);
  for(Sample_type t : {Sample_type::uint8, Sample_type::int8, Sample_type::uint16, Sample_type::int16,
                       Sample_type::uint32, Sample_type::int32, Sample_type::int64, Sample_type::uint64,
                       Sample_type::float32, Sample_type::float64})
    candidates.push_back(t);
  for(Sample_type t : candidates)
    if(has(t) && first_value_not_held(v.values, t, scaling) == v.values.size())
      return t;
  throw Volume_write_error(path, std::string("no sample type of ") + format + " (" + names +
                                   ") holds every value exactly; force one with the sample type option");
}

// Encodes `n` values as samples of type `t` in byte order `order`.
inline void encode_samples(const double* in, std::size_t n, Sample_type t, Byte_order order, const Value_scaling& s,
                           unsigned char* out)
{
  const bool big = order == Byte_order::big;
  const std::size_t w = sample_type_size(t);
  for(std::size_t i = 0; i < n; ++i, out += w) {
    const double x = s.stored(in[i]);
    switch(t) {
    case Sample_type::int8: *out = static_cast<unsigned char>(std::int8_t(x)); break;
    case Sample_type::uint8: *out = static_cast<unsigned char>(x); break;
    case Sample_type::int16: store_in_order(out, std::int16_t(x), big); break;
    case Sample_type::uint16: store_in_order(out, std::uint16_t(x), big); break;
    case Sample_type::int32: store_in_order(out, std::int32_t(x), big); break;
    case Sample_type::uint32: store_in_order(out, std::uint32_t(x), big); break;
    case Sample_type::int64: store_in_order(out, std::int64_t(x), big); break;
    case Sample_type::uint64: store_in_order(out, std::uint64_t(x), big); break;
    case Sample_type::float16: store_in_order(out, exact_half(x).value_or(0), big); break;
    case Sample_type::float32: store_in_order(out, float(x), big); break;
    case Sample_type::float64: store_in_order(out, x, big); break;
    }
  }
}

// The samples of `v` in file order, x fastest, each axis of `flips` reversed,
// handed to `sink(data, n)` a row at a time gathered into pieces of about
// io_chunk_bytes.
template <class Sink>
void write_samples(const Scalar_volume& v, Sample_type t, Byte_order order, Sink&& sink,
                   const std::array<bool, 3>& flips = {{false, false, false}}, const Value_scaling& s = {})
{
  const std::size_t w = sample_type_size(t), nx = std::size_t(v.size[0]);
  std::vector<unsigned char> piece; // a small volume gets a small buffer
  piece.reserve(std::size_t(std::min<std::uint64_t>(io_chunk_bytes + nx * w, v.number_of_voxels() * w)));
  std::vector<double> row(nx);
  for(std::uint64_t k = 0; k < v.size[2]; ++k)
    for(std::uint64_t j = 0; j < v.size[1]; ++j) {
      const std::uint64_t sj = flips[1] ? v.size[1] - 1 - j : j, sk = flips[2] ? v.size[2] - 1 - k : k;
      const double* src = v.values.data() + v.index(0, sj, sk);
      if(flips[0])
        std::reverse_copy(src, src + nx, row.begin());
      else
        std::copy(src, src + nx, row.begin());
      const std::size_t at = piece.size();
      piece.resize(at + nx * w);
      encode_samples(row.data(), nx, t, order, s, piece.data() + at);
      if(piece.size() >= io_chunk_bytes) {
        sink(piece.data(), piece.size());
        piece.clear();
      }
    }
  if(!piece.empty())
    sink(piece.data(), piece.size());
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_SAMPLE_ENCODING_H
