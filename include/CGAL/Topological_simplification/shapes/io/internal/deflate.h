// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Compression with zlib's deflate for the writers: a zlib or gzip stream made
// a piece at a time and handed on in pieces, never whole in memory unless the
// receiver keeps it.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_DEFLATE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_DEFLATE_H

#include <CGAL/Topological_simplification/shapes/io/Volume_write_options.h>

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

// Bytes given to write() come out compressed through `sink(data, n)`;
// finish() ends the stream. Errors name `path`.
class Deflate_stream
{
public:
  using Sink = std::function<void(const unsigned char*, std::size_t)>;

  Deflate_stream(const std::string& path, bool gzip, Sink sink) : path_(path), sink_(std::move(sink))
  {
    std::memset(&z_, 0, sizeof(z_));
    if(deflateInit2(&z_, Z_DEFAULT_COMPRESSION, Z_DEFLATED, gzip ? 15 + 16 : 15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
      throw Volume_write_error(path_, "cannot initialize zlib");
    buffer_.resize(std::size_t(1) << 18);
  }
  Deflate_stream(const Deflate_stream&) = delete;
  Deflate_stream& operator=(const Deflate_stream&) = delete;
  ~Deflate_stream() { deflateEnd(&z_); }

  void write(const unsigned char* data, std::size_t n)
  {
    while(n > 0) { // avail_in is 32 bits
      const std::size_t k = std::min<std::size_t>(n, std::size_t(1) << 30);
      z_.next_in = const_cast<unsigned char*>(data);
      z_.avail_in = uInt(k);
      run(Z_NO_FLUSH);
      data += k;
      n -= k;
    }
  }

  void finish()
  {
    z_.next_in = nullptr;
    z_.avail_in = 0;
    run(Z_FINISH);
  }

private:
  void run(int flush)
  {
    int rc = Z_OK;
    do {
      z_.next_out = buffer_.data();
      z_.avail_out = uInt(buffer_.size());
      rc = deflate(&z_, flush);
      if(rc == Z_STREAM_ERROR)
        throw Volume_write_error(path_, "zlib failed to compress the data");
      const std::size_t produced = buffer_.size() - z_.avail_out;
      if(produced > 0)
        sink_(buffer_.data(), produced);
    } while(z_.avail_out == 0 || (flush == Z_FINISH && rc != Z_STREAM_END));
  }

  std::string path_;
  Sink sink_;
  z_stream z_;
  std::vector<unsigned char> buffer_;
};

// `data` as one zlib (or gzip) stream.
inline std::vector<unsigned char> deflated(const std::string& path, const unsigned char* data, std::size_t n,
                                           bool gzip = false)
{
  std::vector<unsigned char> out;
  Deflate_stream z(path, gzip, [&](const unsigned char* p, std::size_t k) { out.insert(out.end(), p, p + k); });
  z.write(data, n);
  z.finish();
  return out;
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_DEFLATE_H
