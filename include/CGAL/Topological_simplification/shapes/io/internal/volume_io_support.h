// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What every volume reader shares: bounded file access, the header line
// reader and tokenizer of the text headers (NRRD, MetaImage, VTK), strict
// number parsing, grid-size validation before allocation, bounded zlib/gzip
// inflation, and the one sample decoder (type + byte order -> double).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VOLUME_IO_SUPPORT_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VOLUME_IO_SUPPORT_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>

#include <zlib.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace volume_io {

// ---------------------------------------------------------------- messages

// A token of a file, shown in a one-line message: at most 40 characters,
// control and non-ASCII bytes as '?'.
inline std::string shown(std::string_view s)
{
  std::string r = "'";
  for(std::size_t i = 0; i < s.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    r += (c >= 32 && c < 127) ? char(c) : '?';
  }
  if(s.size() > 40)
    r += "...";
  return r + "'";
}

inline std::string lowercase(std::string_view s)
{
  std::string r(s);
  for(char& c : r)
    if(c >= 'A' && c <= 'Z')
      c = char(c - 'A' + 'a');
  return r;
}

inline std::string_view trim(std::string_view s)
{
  const char* ws = " \t\r\n\f\v";
  const std::size_t b = s.find_first_not_of(ws);
  if(b == std::string_view::npos)
    return {};
  return s.substr(b, s.find_last_not_of(ws) - b + 1);
}

// ---------------------------------------------------------------- files

// A file opened for reading, with its size known before anything is read.
// Errors name `owner` (the header naming this file as its data) or the file.
class Input_file
{
public:
  explicit Input_file(const std::string& path, const std::string& owner = std::string())
    : path_(path), owner_(owner)
  {
    std::error_code ec;
    const auto st = std::filesystem::status(path, ec);
    if(ec || !std::filesystem::exists(st))
      fail("file not found");
    if(std::filesystem::is_directory(st))
      fail("is a directory, not a file");
    if(!std::filesystem::is_regular_file(st))
      fail("is not a regular file");
    size_ = std::filesystem::file_size(path, ec);
    if(ec)
      fail("cannot determine the file size");
    in_.open(path, std::ios::binary);
    if(!in_)
      fail("cannot open the file for reading");
  }

  const std::string& path() const { return path_; }
  std::uint64_t size() const { return size_; }

  [[noreturn]] void fail(const std::string& problem) const
  {
    if(owner_.empty())
      throw Volume_read_error(path_, problem);
    throw Volume_read_error(owner_, "data file " + path_ + ": " + problem);
  }

  // At most `n` bytes from `offset` (fewer at the end of the file).
  std::string read_prefix(std::uint64_t n, std::uint64_t offset = 0)
  {
    if(offset >= size_)
      return std::string();
    n = std::min(n, size_ - offset);
    std::string s(std::size_t(n), '\0');
    read_raw(offset, &s[0], n);
    return s;
  }

  // Exactly `n` bytes from `offset` into `v`; "truncated" when the file is
  // shorter. Checked against the file size before any allocation.
  void read_exact(std::uint64_t offset, std::uint64_t n, std::vector<unsigned char>& v, const char* what = "data")
  {
    const std::uint64_t available = offset < size_ ? size_ - offset : 0;
    if(n > available)
      fail(std::string(what) + " is truncated: " + std::to_string(n) + " bytes expected, " +
           std::to_string(available) + " found");
    if(n > std::uint64_t(std::numeric_limits<std::size_t>::max()))
      fail(std::string(what) + " is too large for this machine");
    v.resize(static_cast<std::size_t>(n));
    if(n > 0)
      read_raw(offset, reinterpret_cast<char*>(v.data()), n);
  }

  std::vector<unsigned char> read_exact(std::uint64_t offset, std::uint64_t n, const char* what = "data")
  {
    std::vector<unsigned char> v;
    read_exact(offset, n, v, what);
    return v;
  }

private:
  void read_raw(std::uint64_t offset, char* out, std::uint64_t n)
  {
    in_.clear();
    in_.seekg(std::streamoff(offset));
    in_.read(out, std::streamsize(n));
    if(!in_ || std::uint64_t(in_.gcount()) != n)
      fail("read error at byte " + std::to_string(offset));
  }

  std::string path_, owner_;
  std::uint64_t size_ = 0;
  std::ifstream in_;
};

// The file named in a header (`data file:`, `ElementDataFile`), relative to
// the header's folder unless absolute.
inline std::string resolve_data_file(const std::string& header_path, std::string_view name)
{
  const std::filesystem::path p{std::string(name)};
  if(p.is_absolute())
    return p.string();
  return (std::filesystem::path(header_path).parent_path() / p).string();
}

inline std::string extension_of(const std::string& path)
{
  return lowercase(std::filesystem::path(path).extension().string());
}

// Headers are read as a prefix of at most this many bytes.
constexpr std::uint64_t max_header_bytes = std::uint64_t(1) << 20;

// ---------------------------------------------------------------- header lines

// Lines of a text header held in `text`. A line excludes its '\n' and a
// trailing '\r'. `offset()` is the byte after the last line returned, where
// attached data starts. Control bytes (other than tab) in a line are refused:
// they mean binary garbage, or a header whose end was missed.
class Header_lines
{
public:
  Header_lines(const Input_file& file, const std::string& text) : file_(file), text_(text) {}

  // False at the end of `text`. `terminated` says whether '\n' ended the line.
  bool next(std::string_view& line, bool* terminated = nullptr)
  {
    if(pos_ >= text_.size())
      return false;
    const std::size_t e = text_.find('\n', pos_);
    const std::size_t end = e == std::string::npos ? text_.size() : e;
    line = std::string_view(text_).substr(pos_, end - pos_);
    pos_ = e == std::string::npos ? text_.size() : e + 1;
    ++number_;
    if(terminated)
      *terminated = e != std::string::npos;
    if(!line.empty() && line.back() == '\r')
      line.remove_suffix(1);
    for(char c : line)
      if((static_cast<unsigned char>(c) < 32 && c != '\t') || c == 127)
        file_.fail("header line " + std::to_string(number_) + " contains binary data");
    return true;
  }

  std::size_t offset() const { return pos_; }
  std::size_t line_number() const { return number_; }

private:
  const Input_file& file_;
  const std::string& text_;
  std::size_t pos_ = 0, number_ = 0;
};

// Whitespace-separated words of `s`.
inline std::vector<std::string_view> words(std::string_view s)
{
  std::vector<std::string_view> w;
  std::size_t i = 0;
  while(i < s.size()) {
    while(i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r'))
      ++i;
    const std::size_t b = i;
    while(i < s.size() && !(s[i] == ' ' || s[i] == '\t' || s[i] == '\r'))
      ++i;
    if(i > b)
      w.push_back(s.substr(b, i - b));
  }
  return w;
}

// A "key<sep>value" line split at the first `sep`; false without `sep`.
inline bool split_key_value(std::string_view line, std::string_view sep, std::string& key, std::string_view& value)
{
  const std::size_t p = line.find(sep);
  if(p == std::string_view::npos)
    return false;
  key = lowercase(trim(line.substr(0, p)));
  value = trim(line.substr(p + sep.size()));
  return true;
}

// ---------------------------------------------------------------- numbers

inline bool to_u64(std::string_view s, std::uint64_t& v)
{
  if(!s.empty() && s[0] == '+')
    s.remove_prefix(1);
  if(s.empty())
    return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

inline bool to_i64(std::string_view s, std::int64_t& v)
{
  if(!s.empty() && s[0] == '+')
    s.remove_prefix(1);
  if(s.empty())
    return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// Accepts "nan", "inf"; callers decide about them.
inline bool to_double(std::string_view s, double& v)
{
  if(!s.empty() && s[0] == '+')
    s.remove_prefix(1);
  if(s.empty())
    return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

inline std::uint64_t parse_u64(const Input_file& f, std::string_view s, const std::string& what)
{
  std::uint64_t v = 0;
  if(!to_u64(s, v))
    f.fail(what + ": " + shown(s) + " is not a non-negative integer");
  return v;
}

inline std::int64_t parse_i64(const Input_file& f, std::string_view s, const std::string& what)
{
  std::int64_t v = 0;
  if(!to_i64(s, v))
    f.fail(what + ": " + shown(s) + " is not an integer");
  return v;
}

inline double parse_finite(const Input_file& f, std::string_view s, const std::string& what)
{
  double v = 0;
  if(!to_double(s, v))
    f.fail(what + ": " + shown(s) + " is not a number");
  if(!std::isfinite(v))
    f.fail(what + ": " + shown(s) + " is not finite");
  return v;
}

// Exactly `n` numbers from `w` (a list of words) with `parse`.
template <class Parse>
auto parse_list(const Input_file& f, const std::vector<std::string_view>& w, std::size_t n, const std::string& what,
                Parse parse)
{
  if(w.size() != n)
    f.fail(what + ": " + std::to_string(n) + " values expected, " + std::to_string(w.size()) + " found");
  std::vector<decltype(parse(f, w[0], what))> r;
  for(std::string_view s : w)
    r.push_back(parse(f, s, what));
  return r;
}

// A spacing as stored in a file: finite and non-zero; its absolute value
// (set_geometry() reverses a flipped axis).
inline double checked_spacing(const Input_file& f, double s, const std::string& what)
{
  if(!std::isfinite(s) || s == 0)
    f.fail(what + " " + std::to_string(s) + " is not a finite non-zero spacing");
  return std::fabs(s);
}

// ---------------------------------------------------------------- grid checks

inline std::uint64_t physical_memory_bytes()
{
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGE_SIZE)
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if(pages > 0 && page > 0)
    return std::uint64_t(pages) * std::uint64_t(page);
#endif
  return std::numeric_limits<std::uint64_t>::max();
}

struct Grid
{
  int dimension = 3;
  std::array<std::uint64_t, 3> size{{1, 1, 1}};
  std::uint64_t points = 0;
  std::uint64_t bytes = 0; // of the samples as stored
};

// Validates the sizes read from a header before anything is allocated: each
// at least 1, a product that neither overflows nor exceeds the limit, values
// (as double) plus stored samples that fit in physical memory.
inline Grid check_grid(const Input_file& f, const std::vector<std::uint64_t>& sizes, Sample_type type,
                       const Volume_read_options& options)
{
  Grid g;
  g.dimension = int(sizes.size());
  std::string shape;
  for(std::size_t a = 0; a < sizes.size(); ++a)
    shape += (a ? " x " : "") + std::to_string(sizes[a]);
  std::uint64_t n = 1;
  for(std::size_t a = 0; a < sizes.size(); ++a) {
    if(sizes[a] == 0)
      f.fail("size along axis " + std::to_string(a) + " is 0 (sizes " + shape + ")");
    if(__builtin_mul_overflow(n, sizes[a], &n))
      f.fail("sizes " + shape + " overflow 64 bits");
    g.size[a] = sizes[a];
  }
  if(n > options.max_voxels)
    f.fail("sizes " + shape + " give " + std::to_string(n) + " points, more than the limit of " +
           std::to_string(options.max_voxels));
  std::uint64_t stored = 0, memory = 0;
  if(__builtin_mul_overflow(n, std::uint64_t(sample_type_size(type)), &stored) ||
     __builtin_mul_overflow(n, std::uint64_t(sizeof(double)), &memory) ||
     __builtin_add_overflow(memory, stored, &memory))
    f.fail("sizes " + shape + " overflow 64 bits");
  const std::uint64_t physical = physical_memory_bytes();
  if(memory > physical || n > std::uint64_t(std::numeric_limits<std::size_t>::max() / sizeof(double)))
    f.fail("sizes " + shape + " need " + std::to_string(memory) + " bytes of memory, more than this machine has (" +
           std::to_string(physical) + ")");
  g.points = n;
  g.bytes = stored;
  return g;
}

// ---------------------------------------------------------------- zlib

// Bytes decoded at a time: decompressed or read data never sits in memory
// whole, only the values do. A multiple of every sample size.
constexpr std::size_t io_chunk_bytes = std::size_t(1) << 22;

// Inflates a zlib or gzip stream (auto-detected; concatenated gzip members are
// joined), drops its first `skip` bytes and hands the next `expected` bytes to
// `sink(data, n)` in pieces of io_chunk_bytes (the last one shorter). Output is
// bounded by `expected`: a stream that would give more is an error, not an
// allocation, and so is a stream that gives less or fails its check sum.
// The number of bytes to inflate, refused when `in_len` compressed bytes
// cannot hold them: deflate cannot compress better than about 1032:1. Called
// before the output is allocated.
inline std::uint64_t checked_inflated_size(const Input_file& f, std::size_t in_len, std::uint64_t skip,
                                           std::uint64_t expected)
{
  std::uint64_t total = 0;
  if(__builtin_add_overflow(skip, expected, &total))
    f.fail("byte skip is too large");
  if(total / 1032 > std::uint64_t(in_len) + 64)
    f.fail("compressed data is truncated: " + std::to_string(in_len) + " compressed bytes cannot hold the " +
           std::to_string(total) + " bytes the header declares");
  return total;
}

template <class Sink>
void inflate_stream(const Input_file& f, const unsigned char* in, std::size_t in_len, std::uint64_t skip,
                    std::uint64_t expected, Sink&& sink)
{
  const std::uint64_t total = checked_inflated_size(f, in_len, skip, expected);
  z_stream s;
  std::memset(&s, 0, sizeof(s));
  if(inflateInit2(&s, 15 + 32) != Z_OK)
    f.fail("cannot initialize zlib");
  struct Guard { z_stream* s; ~Guard() { inflateEnd(s); } } guard{&s};
  std::vector<unsigned char> buffer(static_cast<std::size_t>(std::min<std::uint64_t>(io_chunk_bytes, total)) + 1);
  const std::size_t in_chunk = std::size_t(1) << 30;
  std::size_t in_pos = 0;
  std::uint64_t produced = 0; // including the skipped bytes
  bool ended = false;
  auto feed = [&] {
    if(s.avail_in == 0 && in_pos < in_len) {
      const std::size_t k = std::min(in_chunk, in_len - in_pos);
      s.next_in = const_cast<unsigned char*>(in + in_pos);
      s.avail_in = uInt(k);
      in_pos += k;
    }
  };
  auto corrupt = [&](int rc) {
    f.fail(std::string("compressed data is corrupt (zlib: ") + (s.msg ? s.msg : zError(rc)) + ")");
  };
  std::size_t fill = 0;
  while(produced < total) {
    feed();
    // Skipped bytes are inflated into the buffer and forgotten.
    const bool skipping = produced < skip;
    const std::uint64_t want = skipping ? skip - produced : total - produced;
    const std::size_t room = std::size_t(std::min<std::uint64_t>(want, (buffer.size() - 1) - fill));
    s.next_out = buffer.data() + fill;
    s.avail_out = uInt(room);
    const int rc = inflate(&s, Z_NO_FLUSH);
    const std::size_t got = room - s.avail_out;
    produced += got;
    if(!skipping) {
      fill += got;
      if(fill == buffer.size() - 1 || produced == total) {
        sink(buffer.data(), fill);
        fill = 0;
      }
    }
    if(rc == Z_STREAM_END) {
      if(produced < total && (s.avail_in > 0 || in_pos < in_len)) {
        if(inflateReset(&s) != Z_OK) // the next gzip member
          corrupt(rc);
        continue;
      }
      ended = true;
      break;
    }
    if(rc == Z_NEED_DICT || rc == Z_DATA_ERROR || rc == Z_MEM_ERROR || rc == Z_STREAM_ERROR)
      corrupt(rc);
    if(rc == Z_BUF_ERROR && s.avail_in == 0 && in_pos >= in_len)
      break;
  }
  if(produced < total)
    f.fail("compressed data is truncated: it decompresses to " + std::to_string(produced) + " bytes, " +
           std::to_string(total) + " expected");
  // Anything beyond the declared size means the header and the data disagree;
  // the check sum at the end of the stream is verified on the way.
  unsigned char probe[1];
  for(int round = 0; !ended && round < 64; ++round) {
    feed();
    s.next_out = probe;
    s.avail_out = 1;
    const int rc = inflate(&s, Z_NO_FLUSH);
    if(s.avail_out == 0)
      f.fail("compressed data is longer than the " + std::to_string(total) + " bytes the header declares");
    if(rc == Z_DATA_ERROR || rc == Z_NEED_DICT || rc == Z_MEM_ERROR || rc == Z_STREAM_ERROR)
      corrupt(rc);
    if(rc != Z_OK)
      break;
  }
}

// ---------------------------------------------------------------- samples

inline bool host_is_little_endian()
{
  const std::uint16_t one = 1;
  unsigned char b = 0;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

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
inline T load_sample(const unsigned char* p, bool swap)
{
  unsigned char b[sizeof(T)];
  if(swap)
    for(std::size_t i = 0; i < sizeof(T); ++i)
      b[i] = p[sizeof(T) - 1 - i];
  else
    std::memcpy(b, p, sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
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

// Text samples: `n` numbers separated by blanks or commas from `text` starting
// at `pos`, rounded to `type` when it is float32 (as a reader storing floats
// would). Returns the index of the first non-finite value, or `n`.
inline std::size_t decode_text_samples(const Input_file& f, const std::string& text, std::size_t pos,
                                       std::size_t n, Sample_type type, double* out)
{
  std::size_t bad = n;
  const char* p = text.data() + std::min(pos, text.size());
  const char* end = text.data() + text.size();
  for(std::size_t i = 0; i < n; ++i) {
    while(p < end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r' || *p == '\f' || *p == '\v' || *p == ','))
      ++p;
    if(p == end)
      f.fail("data is truncated: " + std::to_string(n) + " values expected, " + std::to_string(i) + " found");
    if(*p == '+')
      ++p;
    double v = 0;
    const auto r = std::from_chars(p, end, v);
    if(r.ec != std::errc() || (r.ptr < end && !std::isspace(static_cast<unsigned char>(*r.ptr)) && *r.ptr != ','))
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
    out[i] = v;
    if(bad == n && !std::isfinite(v))
      bad = i;
  }
  return bad;
}

// ---------------------------------------------------------------- volume assembly

// Rejects NaN and infinite values, naming the point (x fastest).
inline void check_finite(const Input_file& f, const Scalar_volume& v, std::size_t bad)
{
  if(bad >= v.values.size())
    return;
  const std::uint64_t i = bad % v.size[0], j = (bad / v.size[0]) % v.size[1], k = bad / (v.size[0] * v.size[1]);
  f.fail("value at point (" + std::to_string(i) + "," + std::to_string(j) + "," + std::to_string(k) + ") is " +
         (std::isnan(v.values[bad]) ? "NaN" : "infinite"));
}

inline Scalar_volume make_volume(const Grid& g, Sample_type type)
{
  Scalar_volume v;
  v.dimension = g.dimension;
  v.size = g.size;
  v.source_type = sample_type_name(type);
  v.values.resize(std::size_t(g.points));
  return v;
}

// Decodes consecutive pieces of samples into a volume, remembering the first
// non-finite value.
struct Sample_sink
{
  Scalar_volume& volume;
  Sample_type type;
  Byte_order order;
  std::size_t position = 0, bad = std::size_t(-1);

  void operator()(const unsigned char* data, std::size_t bytes)
  {
    const std::size_t n = std::min(bytes / sample_type_size(type), volume.values.size() - position);
    const std::size_t r = decode_samples(data, n, type, order, volume.values.data() + position);
    if(r < n && bad == std::size_t(-1))
      bad = position + r;
    position += n;
  }
};

// The volume of `grid` from binary samples in `file` at `offset`, read and
// decoded a chunk at a time. The file size is checked before any allocation.
inline Scalar_volume read_samples(Input_file& file, std::uint64_t offset, const Grid& grid, Sample_type type,
                                  Byte_order order)
{
  const std::uint64_t available = offset < file.size() ? file.size() - offset : 0;
  if(grid.bytes > available)
    file.fail("data is truncated: " + std::to_string(grid.bytes) + " bytes expected, " + std::to_string(available) +
              " found");
  Scalar_volume v = make_volume(grid, type);
  Sample_sink sink{v, type, order};
  std::vector<unsigned char> chunk;
  for(std::uint64_t done = 0; done < grid.bytes;) {
    const std::uint64_t n = std::min<std::uint64_t>(io_chunk_bytes, grid.bytes - done);
    file.read_exact(offset + done, n, chunk);
    sink(chunk.data(), chunk.size());
    done += n;
  }
  check_finite(file, v, sink.bad);
  return v;
}

// The volume of `grid` from the zlib/gzip stream `z` (after `skip` bytes of
// decompressed data).
inline Scalar_volume inflate_samples(const Input_file& file, const std::vector<unsigned char>& z, std::uint64_t skip,
                                     const Grid& grid, Sample_type type, Byte_order order)
{
  checked_inflated_size(file, z.size(), skip, grid.bytes);
  Scalar_volume v = make_volume(grid, type);
  Sample_sink sink{v, type, order};
  inflate_stream(file, z.data(), z.size(), skip, grid.bytes, sink);
  check_finite(file, v, sink.bad);
  return v;
}

// Reverses the order of the points along axis `a` (x fastest).
inline void flip_axis(Scalar_volume& v, int a)
{
  const std::array<std::uint64_t, 3> n = v.size;
  for(std::uint64_t k = 0; k < (a == 2 ? n[2] / 2 : n[2]); ++k)
    for(std::uint64_t j = 0; j < (a == 1 ? n[1] / 2 : n[1]); ++j)
      for(std::uint64_t i = 0; i < (a == 0 ? n[0] / 2 : n[0]); ++i) {
        const std::uint64_t mi = a == 0 ? n[0] - 1 - i : i, mj = a == 1 ? n[1] - 1 - j : j,
                            mk = a == 2 ? n[2] - 1 - k : k;
        std::swap(v.values[v.index(i, j, k)], v.values[v.index(mi, mj, mk)]);
      }
}

// The geometry of the grid from the world step vector of each index axis
// (point (i,j,k) at origin + i axes[0] + j axes[1] + k axes[2]): spacing =
// its length, direction column = its unit vector. An axis whose vector
// points mostly backwards along its own axis (a negative spacing, or an LPS
// frame) is flipped: its points are reordered and its vector reversed, so
// that every point keeps its position and a frame that is only flipped
// comes out as the identity.
inline void set_geometry(const Input_file& f, Scalar_volume& v, const std::array<std::array<double, 3>, 3>& axes,
                         const std::array<double, 3>& origin)
{
  std::array<double, 3> o = origin;
  for(int a = 0; a < 3; ++a)
    if(!std::isfinite(o[std::size_t(a)]))
      f.fail("origin along axis " + std::to_string(a) + " is not finite");
  std::array<std::array<double, 3>, 3> u = axes;
  for(std::size_t a = 0; a < 3; ++a) {
    std::array<double, 3>& w = u[a];
    const double along = w[a];
    // hypot: exact for one non-zero component, no overflow or underflow.
    const double length = std::hypot(w[0], w[1], w[2]);
    const bool aligned = w[(a + 1) % 3] == 0 && w[(a + 2) % 3] == 0;
    if(aligned) // the message of a spacing, as the file gives one
      v.spacing[a] = checked_spacing(f, along, "spacing along axis " + std::to_string(a));
    else if(!std::isfinite(length) || length == 0)
      f.fail("the step vector of axis " + std::to_string(a) + " is not finite and non-zero");
    else
      v.spacing[a] = length;
    const bool flipped = along < 0 && std::fabs(along) * std::sqrt(2.0) > length;
    if(flipped) {
      for(std::size_t c = 0; c < 3; ++c)
        if(w[c] != 0) { // (a zero component keeps the sign of the origin's zero)
          o[c] += w[c] * double(v.size[a] - 1);
          w[c] = -w[c];
        }
      for(int c = 0; c < 3; ++c)
        if(!std::isfinite(o[std::size_t(c)]))
          f.fail("origin along axis " + std::to_string(c) + " is not finite once the flipped axis is reversed");
      flip_axis(v, int(a));
    }
    for(std::size_t c = 0; c < 3; ++c) // column a, row c; +0 rather than -0
      v.direction[3 * c + a] = w[c] == 0 ? 0.0 : w[c] / length;
  }
  v.origin = o;
  const double det = v.direction_determinant();
  if(!(std::fabs(det) > 1e-6)) {
    char b[64];
    std::snprintf(b, sizeof b, "%g", det);
    f.fail("the axis directions are linearly dependent (determinant " + std::string(b) + ")");
  }
}

// The same for an axis-aligned grid: axis a steps by spacing[a] along world
// axis a (a negative spacing is a flipped axis).
inline void set_geometry(const Input_file& f, Scalar_volume& v, const std::array<double, 3>& spacing,
                         const std::array<double, 3>& origin)
{
  std::array<std::array<double, 3>, 3> axes{};
  for(int a = 0; a < 3; ++a)
    axes[std::size_t(a)][std::size_t(a)] = spacing[std::size_t(a)];
  set_geometry(f, v, axes, origin);
}

} // namespace volume_io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VOLUME_IO_SUPPORT_H
