// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A volume file opened for bounded reading: its size known before anything is
// read, every read checked against it, errors naming the file (or the header
// that names it as its data file).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_INPUT_FILE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_INPUT_FILE_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

// Headers are read as a prefix of at most this many bytes.
constexpr std::uint64_t max_header_bytes = std::uint64_t(1) << 20;

// Bytes decoded at a time: decompressed or read data never sits in memory
// whole, only the values do. A multiple of every sample size.
constexpr std::size_t io_chunk_bytes = std::size_t(1) << 22;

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

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_INPUT_FILE_H
