// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Bounded inflation of zlib and gzip streams: the output never exceeds what
// the header declares, and a stream that is shorter, longer or corrupt is an
// error naming the file.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_INFLATE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_INFLATE_H

#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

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

// Inflates a zlib or gzip stream (auto-detected; concatenated gzip members are
// joined), drops its first `skip` bytes and hands the next `expected` bytes to
// `sink(data, n)` in pieces of io_chunk_bytes (the last one shorter). Output is
// bounded by `expected`: a stream that would give more is an error, not an
// allocation (unless `longer_allowed`: the rest is then not inflated), and so
// is a stream that gives less or fails its check sum.
template <class Sink>
void inflate_stream(const Input_file& f, const unsigned char* in, std::size_t in_len, std::uint64_t skip,
                    std::uint64_t expected, Sink&& sink, bool longer_allowed = false)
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
  for(int round = 0; !ended && !longer_allowed && round < 64; ++round) {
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

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_INFLATE_H
