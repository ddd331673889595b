// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The bytes of a VTK XML DataArray: base64 text decoded, or appended raw
// bytes read from the file, then the array's header (a byte count, or the
// block table of zlib-compressed data) and its samples.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VTI_ARRAYS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VTI_ARRAYS_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/bytes.h>
#include <CGAL/Topological_simplification/shapes/io/internal/inflate.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

// Base64 text from `begin` to `end` (whitespace skipped). VTK encodes the
// header of compressed data and the blocks as two streams, each with its own
// padding, so a quantum that ends in '=' may be followed by another stream
// (uncompressed data is one stream).
// Stops at the first character that is neither base64 nor whitespace (the
// end of an appended section).
inline std::vector<unsigned char> decode_base64(const Input_file& f, const char* begin, const char* end,
                                                const std::string& what)
{
  // 0-63 a digit, 64 '=', 65 blank, 66 anything else.
  struct Table
  {
    unsigned char v[256];
    Table()
    {
      for(int c = 0; c < 256; ++c)
        v[c] = 66;
      for(int i = 0; i < 26; ++i) {
        v['A' + i] = static_cast<unsigned char>(i);
        v['a' + i] = static_cast<unsigned char>(26 + i);
      }
      for(int i = 0; i < 10; ++i)
        v['0' + i] = static_cast<unsigned char>(52 + i);
      v[int('+')] = 62;
      v[int('/')] = 63;
      v[int('=')] = 64;
      for(char c : {' ', '\n', '\r', '\t'})
        v[static_cast<unsigned char>(c)] = 65;
    }
  };
  static const Table table;
  std::vector<unsigned char> out(std::size_t(end - begin) / 4 * 3 + 3);
  std::size_t o = 0;
  unsigned quantum[4];
  int have = 0;
  for(const char* p = begin; p < end; ++p) {
    const unsigned v = table.v[static_cast<unsigned char>(*p)];
    if(v >= 65) {
      if(v == 65)
        continue;
      break;
    }
    quantum[have++] = v;
    if(have < 4)
      continue;
    have = 0;
    if(quantum[3] < 64) { // the common case: no padding
      const unsigned w = (quantum[0] << 18) | (quantum[1] << 12) | (quantum[2] << 6) | quantum[3];
      if((quantum[0] | quantum[1] | quantum[2]) >= 64)
        f.fail(what + ": misplaced '=' in the base64 data");
      out[o++] = static_cast<unsigned char>(w >> 16);
      out[o++] = static_cast<unsigned char>(w >> 8);
      out[o++] = static_cast<unsigned char>(w);
      continue;
    }
    if(quantum[0] == 64 || quantum[1] == 64)
      f.fail(what + ": misplaced '=' in the base64 data");
    out[o++] = static_cast<unsigned char>((quantum[0] << 2) | (quantum[1] >> 4));
    if(quantum[2] != 64)
      out[o++] = static_cast<unsigned char>(((quantum[1] & 15) << 4) | (quantum[2] >> 2));
  }
  if(have != 0)
    f.fail(what + ": the base64 data ends in the middle of a group of 4 characters");
  out.resize(o);
  return out;
}

// The bytes of one DataArray: decoded base64 in memory, or a range of the
// file (appended raw data), read as needed.
class Vti_bytes
{
public:
  explicit Vti_bytes(std::vector<unsigned char> bytes) : memory_(std::move(bytes)) {}
  Vti_bytes(Input_file& file, std::uint64_t offset) : file_(&file), position_(offset) {}

  // The next `n` bytes into `out`.
  void take(std::uint64_t n, std::vector<unsigned char>& out, const Input_file& f, const std::string& what)
  {
    if(file_) {
      file_->read_exact(position_, n, out, what.c_str());
      position_ += n;
      return;
    }
    if(n > memory_.size() - position_)
      f.fail(what + " is truncated: " + std::to_string(n) + " bytes expected, " +
             std::to_string(memory_.size() - position_) + " found");
    out.assign(memory_.begin() + std::ptrdiff_t(position_), memory_.begin() + std::ptrdiff_t(position_ + n));
    position_ += n;
  }

private:
  std::vector<unsigned char> memory_;
  Input_file* file_ = nullptr;
  std::uint64_t position_ = 0;
};

struct Vti_layout
{
  Byte_order order = Byte_order::little;
  int header_bytes = 4; // UInt32 or UInt64
  bool compressed = false;
};

inline std::uint64_t vti_word(const unsigned char* p, const Vti_layout& l)
{
  const bool big = l.order == Byte_order::big;
  return l.header_bytes == 8 ? load_in_order<std::uint64_t>(p, big) : load_in_order<std::uint32_t>(p, big);
}

// The `expected` bytes of samples of one DataArray after its header: one
// byte count when uncompressed; block count, block size, size of the last
// block and each block's compressed size when compressed, then the blocks,
// each a zlib stream.
inline std::vector<unsigned char> vti_samples(const Input_file& f, Vti_bytes& in, const Vti_layout& l,
                                              std::uint64_t expected, const std::string& what)
{
  std::vector<unsigned char> head, out;
  const int w = l.header_bytes;
  if(!l.compressed) {
    in.take(std::uint64_t(w), head, f, what + " header");
    const std::uint64_t n = vti_word(head.data(), l);
    if(n != expected)
      f.fail(what + ": its header says " + std::to_string(n) + " bytes, " + std::to_string(expected) +
             " expected for its extent and type");
    in.take(n, out, f, what);
    return out;
  }
  in.take(3 * std::uint64_t(w), head, f, what + " compression header");
  const std::uint64_t blocks = vti_word(head.data(), l), block = vti_word(head.data() + w, l),
                      last = vti_word(head.data() + 2 * w, l);
  std::uint64_t total = 0;
  if(blocks > 0) {
    const std::uint64_t last_size = last == 0 ? block : last;
    if(block == 0 || last_size > block || __builtin_mul_overflow(blocks - 1, block, &total) ||
       __builtin_add_overflow(total, last_size, &total))
      f.fail(what + ": inconsistent compression header (" + std::to_string(blocks) + " blocks of " +
             std::to_string(block) + " bytes, the last of " + std::to_string(last) + ")");
  }
  if(total != expected)
    f.fail(what + ": its compression header says " + std::to_string(total) + " bytes, " +
           std::to_string(expected) + " expected for its extent and type");
  std::vector<unsigned char> sizes;
  if(blocks > (std::uint64_t(1) << 40) / std::uint64_t(w))
    f.fail(what + ": " + std::to_string(blocks) + " compressed blocks is not plausible");
  in.take(blocks * std::uint64_t(w), sizes, f, what + " compression header");
  out.reserve(std::size_t(expected));
  std::vector<unsigned char> z;
  for(std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t zn = vti_word(sizes.data() + b * std::uint64_t(w), l);
    const std::uint64_t n = b + 1 < blocks ? block : expected - (blocks - 1) * block;
    in.take(zn, z, f, what + " block " + std::to_string(b));
    inflate_stream(f, z.data(), z.size(), 0, n,
                   [&](const unsigned char* data, std::size_t k) { out.insert(out.end(), data, data + k); });
  }
  return out;
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VTI_ARRAYS_H
