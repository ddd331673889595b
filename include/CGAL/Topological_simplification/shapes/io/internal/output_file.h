// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A file being written by a volume writer: every write checked, errors naming
// the file, written under a temporary name and renamed over the target when
// closed complete (staged_file.h), so that a failed or interrupted write
// leaves the old file or none.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_OUTPUT_FILE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_OUTPUT_FILE_H

#include <CGAL/Topological_simplification/shapes/io/Volume_write_options.h>
#include <CGAL/Topological_simplification/shapes/io/Staged_file.h>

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
  explicit Output_file(const std::string& path) : path_(path), staged_(path)
  {
    out_.open(staged_.temporary(), std::ios::binary | std::ios::out | std::ios::trunc);
    if(!out_)
      fail(std::string("cannot open the file for writing: ") + std::strerror(errno));
  }
  Output_file(const Output_file&) = delete;
  Output_file& operator=(const Output_file&) = delete;
  ~Output_file()
  {
    if(out_.is_open()) // an exception is on its way: staged_ removes the partial file
      out_.close();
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
    if(!staged_.commit())
      fail(std::string("cannot replace the file: ") + std::strerror(errno));
  }

private:
  std::string path_;
  Staged_file staged_;
  std::ofstream out_;
};

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_OUTPUT_FILE_H
