// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Samples to values: binary samples of any type and byte order, and text
// samples, decoded into doubles; the first NaN or infinite value remembered.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_SAMPLE_DECODING_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_SAMPLE_DECODING_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/bytes.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

inline float half_to_float(std::uint16_t h)
{
  const int sign = (h >> 15) & 1, exponent = (h >> 10) & 31, mantissa = h & 1023;
  float v;
  if(exponent == 0)
    v = std::ldexp(float(mantissa), -24);
  else if(exponent == 31)
    v = mantissa ? std::numeric_limits<float>::quiet_NaN() : std::numeric_limits<float>::infinity();
  else
    v = std::ldexp(float(mantissa + 1024), exponent - 25);
  return sign ? -v : v;
}

template <class T>
inline void decode_as(const unsigned char* src, std::size_t n, bool swap, double* out)
{
  for(std::size_t i = 0; i < n; ++i)
    out[i] = double(load_sample<T>(src + i * sizeof(T), swap));
}

// Decodes `n` samples of `type` stored in `order` into doubles. Returns the
// index of the first NaN or infinite value, or `n` when all are finite.
inline std::size_t decode_samples(const unsigned char* src, std::size_t n, Sample_type type, Byte_order order,
                                  double* out)
{
  const bool swap = (order == Byte_order::little) != host_is_little_endian();
  switch(type) {
  case Sample_type::int8: decode_as<std::int8_t>(src, n, false, out); return n;
  case Sample_type::uint8: decode_as<std::uint8_t>(src, n, false, out); return n;
  case Sample_type::int16: decode_as<std::int16_t>(src, n, swap, out); return n;
  case Sample_type::uint16: decode_as<std::uint16_t>(src, n, swap, out); return n;
  case Sample_type::int32: decode_as<std::int32_t>(src, n, swap, out); return n;
  case Sample_type::uint32: decode_as<std::uint32_t>(src, n, swap, out); return n;
  case Sample_type::int64: decode_as<std::int64_t>(src, n, swap, out); return n;
  case Sample_type::uint64: decode_as<std::uint64_t>(src, n, swap, out); return n;
  case Sample_type::float16:
    for(std::size_t i = 0; i < n; ++i)
      out[i] = double(half_to_float(load_sample<std::uint16_t>(src + 2 * i, swap)));
    break;
  case Sample_type::float32: decode_as<float>(src, n, swap, out); break;
  case Sample_type::float64: decode_as<double>(src, n, swap, out); break;
  }
  for(std::size_t i = 0; i < n; ++i)
    if(!std::isfinite(out[i]))
      return i;
  return n;
}

// Text samples from `p` up to `end`: numbers separated by blanks or commas,
// at most `n`, stored from out[0] and numbered from `first` in messages,
// rounded to `type` when it is float32 (as a reader storing floats would).
// Every number in [p, end) must be whole (end at a separator or at the end
// of the data). Returns how many were read; `p` moves past them, `bad`
// becomes the index (from `first`) of the first non-finite one, if any.
// What separates text samples: blanks and commas (text_sample_separators as
// a predicate, for the decoding loop).
constexpr const char* text_sample_separators = " \t\n\r\f\v,";
inline bool is_text_sample_separator(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v' || c == ',';
}

inline std::size_t decode_text_run(const Input_file& f, const char*& p, const char* end, std::size_t first,
                                   std::size_t n, Sample_type type, double* out, std::size_t& bad)
{
  const auto separator = is_text_sample_separator;
  for(std::size_t k = 0; k < n; ++k) {
    const std::size_t i = first + k;
    while(p < end && separator(*p))
      ++p;
    if(p == end)
      return k;
    if(*p == '+')
      ++p;
    double v = 0;
    const auto r = std::from_chars(p, end, v);
    if(r.ec != std::errc() || (r.ptr < end && !separator(*r.ptr)))
      f.fail("value " + std::to_string(i) + " of the text data, " +
             shown(std::string_view(p, std::size_t(std::min<std::ptrdiff_t>(end - p, 20)))) + ", is not a number");
    if(type != Sample_type::float16 && type != Sample_type::float32 && type != Sample_type::float64 &&
       std::isfinite(v)) { // an integer of the type's range, as a binary sample would be
      double lo = 0, hi = 0;
      switch(type) {
      case Sample_type::int8: lo = -128; hi = 127; break;
      case Sample_type::uint8: hi = 255; break;
      case Sample_type::int16: lo = -32768; hi = 32767; break;
      case Sample_type::uint16: hi = 65535; break;
      case Sample_type::int32: lo = -2147483648.0; hi = 2147483647.0; break;
      case Sample_type::uint32: hi = 4294967295.0; break;
      case Sample_type::int64: lo = -9223372036854775808.0; hi = 9223372036854775807.0; break;
      default: hi = 18446744073709551615.0; break;
      }
      if(v != std::floor(v) || v < lo || v > hi)
        f.fail("value " + std::to_string(i) + " of the text data, " +
               shown(std::string_view(p, std::size_t(r.ptr - p))) + ", is not a " + sample_type_name(type));
    }
    p = r.ptr;
    if(type == Sample_type::float32 || type == Sample_type::float16)
      v = std::fabs(v) > double(std::numeric_limits<float>::max()) ? v * HUGE_VAL : double(float(v));
    out[k] = v;
    if(bad == std::size_t(-1) && !std::isfinite(v))
      bad = i;
  }
  return n;
}

// Exactly `n` text samples of `text` from `pos` (see decode_text_run()).
// Returns the index of the first non-finite value, or `n`.
inline std::size_t decode_text_samples(const Input_file& f, const std::string& text, std::size_t pos,
                                       std::size_t n, Sample_type type, double* out)
{
  const char* p = text.data() + std::min(pos, text.size());
  std::size_t bad = std::size_t(-1);
  const std::size_t found = decode_text_run(f, p, text.data() + text.size(), 0, n, type, out, bad);
  if(found < n)
    f.fail("data is truncated: " + std::to_string(n) + " values expected, " + std::to_string(found) + " found");
  return bad == std::size_t(-1) ? n : bad;
}

// Decodes consecutive pieces of samples into a volume, remembering the first
// non-finite value.
struct Sample_sink
{
  Scalar_volume& volume;
  Sample_type type;
  Byte_order order;
  std::size_t position = 0, bad = std::size_t(-1);
  // When not 0: the values grow up to this many as samples come (capacity
  // doubled, never beyond it); else they are allocated already.
  std::size_t grow_to = 0;

  void operator()(const unsigned char* data, std::size_t bytes)
  {
    if(grow_to != 0) {
      const std::size_t want = std::min(grow_to, position + bytes / sample_type_size(type));
      if(want > volume.values.capacity())
        volume.values.reserve(std::min(grow_to, std::max(want, 2 * volume.values.capacity())));
      if(want > volume.values.size())
        volume.values.resize(want);
    }
    const std::size_t n = std::min(bytes / sample_type_size(type), volume.values.size() - position);
    const std::size_t r = decode_samples(data, n, type, order, volume.values.data() + position);
    if(r < n && bad == std::size_t(-1))
      bad = position + r;
    position += n;
  }
};

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_SAMPLE_DECODING_H
