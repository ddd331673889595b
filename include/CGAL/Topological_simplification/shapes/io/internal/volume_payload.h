// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one payload reader of the volume formats. A reader parses its header
// into a Volume_payload (which file, from which byte, in which encoding, byte
// order and sample type) and a Grid; Payload_reader turns them into values.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VOLUME_PAYLOAD_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VOLUME_PAYLOAD_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/inflate.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/sample_decoding.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_grid.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

enum class Payload_encoding
{
  raw,  // samples as stored bytes
  zlib, // a zlib or gzip stream of them
  text  // numbers separated by blanks or commas
};

// Where and how a header says its samples are stored.
struct Volume_payload
{
  Sample_type type = Sample_type::uint8;
  Byte_order order = Byte_order::little;
  Payload_encoding encoding = Payload_encoding::raw;
  // The data file the header names, relative to the header's folder unless
  // absolute; empty when the samples follow the header in its own file.
  std::string data_file;
  std::uint64_t offset = 0;    // where the data starts in its file
  std::uint64_t line_skip = 0; // lines skipped from `offset` first
  // Bytes skipped after those: of the file (raw) or of the decompressed
  // stream (zlib); text data has none.
  std::uint64_t skip = 0;
  bool at_end = false; // raw: the samples are the last bytes of the file
  // zlib: the compressed size the header declares, checked against the file only.
  std::optional<std::uint64_t> compressed_bytes;
  // zlib: the stream may go on after the samples (NIfTI allows it, as raw files do).
  bool longer_allowed = false;
};

// Samples stored as they are at `offset` of the header's own file.
inline Volume_payload raw_payload(Sample_type type, Byte_order order, std::uint64_t offset)
{
  Volume_payload p;
  p.type = type;
  p.order = order;
  p.offset = offset;
  return p;
}

// Opens the data of a payload (the header's own file or its data file) and
// skips its lines; read() then decodes the samples of a grid into a volume,
// a chunk at a time, checked against the file size before any allocation.
// Errors name the data file and the header.
class Payload_reader
{
public:
  Payload_reader(Input_file& header, const Volume_payload& payload)
    : header_(header), p_(payload), offset_(payload.offset)
  {
    if(!p_.data_file.empty())
      detached_.emplace(resolve_data_file(header.path(), p_.data_file), header.path());
    skip_lines();
  }

  Scalar_volume read(const Grid& grid)
  {
    switch(p_.encoding) {
    case Payload_encoding::text: return read_text(grid);
    case Payload_encoding::zlib: return read_compressed(grid);
    default: return read_raw(grid);
    }
  }

private:
  Input_file& data() { return detached_ ? *detached_ : header_; }

  std::uint64_t available() { return data().size() > offset_ ? data().size() - offset_ : 0; }

  // Read on a chunk at a time until `line_skip` line ends are passed.
  void skip_lines()
  {
    std::string chunk;
    std::size_t at = 0;
    for(std::uint64_t l = 0; l < p_.line_skip; ++l) {
      std::size_t nl = chunk.find('\n', at);
      while(nl == std::string::npos) {
        offset_ += chunk.size() - at;
        chunk = data().read_prefix(max_header_bytes, offset_);
        at = 0;
        if(chunk.empty())
          data().fail("line skip " + std::to_string(p_.line_skip) + " goes past the end of the data");
        nl = chunk.find('\n');
      }
      offset_ += nl + 1 - at;
      at = nl + 1;
    }
  }

  Scalar_volume read_raw(const Grid& grid)
  {
    Input_file& file = data();
    const std::uint64_t offset =
      p_.at_end ? (file.size() >= grid.bytes ? file.size() - grid.bytes : 0) : offset_ + p_.skip;
    const std::uint64_t available = offset < file.size() ? file.size() - offset : 0;
    if(grid.bytes > available)
      file.fail("data is truncated: " + std::to_string(grid.bytes) + " bytes expected, " + std::to_string(available) +
                " found");
    Scalar_volume v = make_volume(grid, p_.type);
    Sample_sink sink{v, p_.type, p_.order};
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

  Scalar_volume read_compressed(const Grid& grid)
  {
    Input_file& file = data();
    const std::uint64_t n = available();
    // Some writers store a wrong compressed size; the stream's own end is reliable.
    if(p_.compressed_bytes && *p_.compressed_bytes > n)
      file.fail("compressed data is truncated: " + std::to_string(*p_.compressed_bytes) + " bytes expected, " +
                std::to_string(n) + " found");
    const std::vector<unsigned char> z = file.read_exact(offset_, n, "compressed data");
    checked_inflated_size(file, z.size(), p_.skip, grid.bytes);
    // The values grow as the stream gives samples: a short stream that
    // claims a large grid allocates what it holds, not what it claims.
    // Most volumes compress less than 16 times, so the first guess usually
    // holds them all; a mask of a higher ratio grows by doubling.
    Scalar_volume v = make_volume(grid, p_.type, 0);
    const std::uint64_t guess = std::uint64_t(z.size()) * 16 / sample_type_size(p_.type) + io_chunk_bytes;
    v.values.reserve(std::size_t(std::min(grid.points, guess)));
    Sample_sink sink{v, p_.type, p_.order, 0, std::size_t(-1), std::size_t(grid.points)};
    inflate_stream(file, z.data(), z.size(), p_.skip, grid.bytes, sink, p_.longer_allowed);
    check_finite(file, v, sink.bad);
    return v;
  }

  // A chunk at a time, and only as far as the values go: a data file may be
  // much longer than the grid it is named for.
  Scalar_volume read_text(const Grid& grid)
  {
    Input_file& file = data();
    const std::uint64_t n = available();
    if(n < 2 * grid.points - 1)
      file.fail("data is truncated: " + std::to_string(grid.points) + " text values expected in " +
                std::to_string(n) + " bytes");
    Scalar_volume v = make_volume(grid, p_.type);
    std::size_t done = 0, bad = std::size_t(-1);
    std::string text; // read, not yet decoded
    for(std::uint64_t at = offset_; done < v.values.size();) {
      const std::string chunk = file.read_prefix(io_chunk_bytes, at);
      at += chunk.size();
      text += chunk;
      const bool last = chunk.empty() || at >= file.size();
      // Numbers that end inside the chunk; the one cut at its end waits for the next.
      std::size_t whole = text.size();
      if(!last) {
        whole = text.find_last_of(text_sample_separators);
        if(whole == std::string::npos) {
          if(text.size() > 4 * io_chunk_bytes)
            file.fail("value " + std::to_string(done) + " of the text data is longer than " +
                      std::to_string(4 * io_chunk_bytes) + " bytes");
          continue;
        }
      }
      const char* p = text.data();
      done += decode_text_run(file, p, text.data() + whole, done, v.values.size() - done, p_.type,
                              v.values.data() + done, bad);
      text.erase(0, std::size_t(p - text.data()));
      if(last && done < v.values.size())
        file.fail("data is truncated: " + std::to_string(v.values.size()) + " values expected, " +
                  std::to_string(done) + " found");
    }
    check_finite(file, v, bad == std::size_t(-1) ? v.values.size() : bad);
    return v;
  }

  Input_file& header_;
  const Volume_payload p_;
  std::optional<Input_file> detached_;
  std::uint64_t offset_;
};

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VOLUME_PAYLOAD_H
