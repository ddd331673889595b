// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A file being written by a volume writer: every write checked, errors naming
// the file, and the file removed unless it was completed and closed.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_OUTPUT_FILE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_OUTPUT_FILE_H

#include <CGAL/Topological_simplification/shapes/io/Volume_write_options.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <string_view>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

class Output_file
{
public:
  explicit Output_file(const std::string& path) : path_(path)
  {
    out_.open(path, std::ios::binary | std::ios::out | std::ios::trunc);
    if(!out_)
      fail(std::string("cannot open the file for writing: ") + std::strerror(errno));
  }
  Output_file(const Output_file&) = delete;
  Output_file& operator=(const Output_file&) = delete;
  ~Output_file()
  {
    if(!closed_) { // an exception is on its way: no partial file stays
      out_.close();
      std::remove(path_.c_str());
    }
  }

  const std::string& path() const { return path_; }

  [[noreturn]] void fail(const std::string& problem) const { throw Volume_write_error(path_, problem); }

  void write(const void* data, std::size_t n)
  {
    out_.write(static_cast<const char*>(data), std::streamsize(n));
    if(!out_)
      fail(std::string("writing failed: ") + std::strerror(errno));
  }
  void write(std::string_view s) { write(s.data(), s.size()); }

  void close()
  {
    out_.close();
    if(!out_)
      fail(std::string("writing failed: ") + std::strerror(errno));
    closed_ = true;
  }

private:
  std::string path_;
  std::ofstream out_;
  bool closed_ = false;
};

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_OUTPUT_FILE_H
