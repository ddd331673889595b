// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The cursor of the mesh readers over a whole file in memory: words, lines,
// numbers and comments of the text formats, byte runs of the binary ones,
// each failure a Mesh_read_error naming the file.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_MESH_CURSOR_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_MESH_CURSOR_H

#include <CGAL/Topological_simplification/shapes/io/Mesh_read_report.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

// A cursor over the file's bytes, for text and binary formats. `data` is
// null-terminated (a std::string), so strtod never reads past the end.
class Byte_cursor
{
public:
  // Starts after a UTF-8 byte order mark, if any (text formats; seek() is
  // absolute, for binary ones).
  Byte_cursor(const std::string& file, const std::string& data)
    : file_(file), d_(data), p_(byte_order_mark_length(data))
  {}

  std::size_t position() const { return p_; }
  void seek(std::size_t p) { p_ = std::min(p, d_.size()); }
  std::size_t left() const { return d_.size() - p_; }
  bool at_end() const { return p_ >= d_.size(); }
  [[noreturn]] void fail(const std::string& what) const { throw Mesh_read_error(file_, what); }

  // Text: skips spaces and tabs (not newlines).
  void skip_blanks()
  {
    while(p_ < d_.size() && (d_[p_] == ' ' || d_[p_] == '\t' || d_[p_] == '\r' || d_[p_] == '\f' || d_[p_] == '\v'))
      ++p_;
  }
  // Text: skips all white space and `comment`-started comments to end of line.
  void skip_space(char comment = 0)
  {
    while(p_ < d_.size()) {
      const char c = d_[p_];
      if(std::isspace(static_cast<unsigned char>(c)))
        ++p_;
      else if(comment && c == comment)
        skip_line();
      else
        break;
    }
  }
  void skip_line()
  {
    while(p_ < d_.size() && d_[p_] != '\n')
      ++p_;
    if(p_ < d_.size())
      ++p_;
  }
  bool at_line_end()
  {
    skip_blanks();
    return p_ >= d_.size() || d_[p_] == '\n';
  }
  // The rest of the current line (without the newline), and moves past it.
  std::string line()
  {
    const std::size_t b = p_;
    while(p_ < d_.size() && d_[p_] != '\n')
      ++p_;
    std::string s = d_.substr(b, p_ - b);
    if(p_ < d_.size())
      ++p_;
    while(!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t'))
      s.pop_back();
    return s;
  }
  // A white-space separated word (empty at the end).
  std::string word(char comment = 0)
  {
    skip_space(comment);
    const std::size_t b = p_;
    while(p_ < d_.size() && !std::isspace(static_cast<unsigned char>(d_[p_])))
      ++p_;
    return d_.substr(b, p_ - b);
  }
  // A number in text; `newlines` allows skipping line ends before it.
  double number(const char* what, bool newlines = true, char comment = 0)
  {
    if(newlines)
      skip_space(comment);
    else
      skip_blanks();
    if(p_ >= d_.size())
      fail("unexpected end of file reading " + std::string(what));
    const char* b = d_.c_str() + p_;
    char* e = nullptr;
    const double x = std::strtod(b, &e);
    if(e == b || (*e && !std::isspace(static_cast<unsigned char>(*e)) && *e != '/'))
      fail("not a number reading " + std::string(what) + ": \"" + d_.substr(p_, std::min<std::size_t>(12, left())) +
           "\"");
    p_ += std::size_t(e - b);
    return x;
  }
  // A non-negative integer count in text.
  std::uint64_t count(const char* what, bool newlines = true, char comment = 0)
  {
    const double x = number(what, newlines, comment);
    if(!(x >= 0) || x != std::floor(x) || x > 1e15)
      fail(std::string(what) + " is not a non-negative integer");
    return std::uint64_t(x);
  }

  // Binary: `n` bytes, or fails naming `what`.
  const unsigned char* bytes(std::size_t n, const char* what)
  {
    if(left() < n)
      fail("file is truncated reading " + std::string(what));
    const unsigned char* b = reinterpret_cast<const unsigned char*>(d_.data()) + p_;
    p_ += n;
    return b;
  }

private:
  const std::string& file_;
  const std::string& d_;
  std::size_t p_;
};

// Reserves at most what the remaining bytes can hold.
template <class V>
void reserve_bounded(V& v, std::uint64_t count, std::size_t bytes_left, std::size_t min_bytes_each)
{
  v.reserve(std::size_t(std::min<std::uint64_t>(count, bytes_left / std::max<std::size_t>(1, min_bytes_each) + 1)));
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_MESH_CURSOR_H
