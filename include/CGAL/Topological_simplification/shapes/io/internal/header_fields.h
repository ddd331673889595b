// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading the fields of a volume header: the lines of a text header (NRRD,
// MetaImage, legacy VTK), "key: value" lines, numbers and lists of numbers
// with messages naming the field, and the sample type a format spells.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_HEADER_FIELDS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_HEADER_FIELDS_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

// Lines of a text header held in `text`. A line excludes its '\n' and a
// trailing '\r'. `offset()` is the byte after the last line returned, where
// attached data starts. Control bytes (other than tab) in a line are refused:
// they mean binary garbage, or a header whose end was missed.
class Header_lines
{
public:
  // A UTF-8 byte order mark before the first line is skipped.
  Header_lines(const Input_file& file, const std::string& text)
    : file_(file), text_(text), pos_(byte_order_mark_length(text))
  {}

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
  std::size_t pos_, number_ = 0;
};

// A volume file whose header is text lines at its start: the file, its first
// max_header_bytes bytes, and the lines read from them.
struct Text_header
{
  explicit Text_header(const std::string& path)
    : file(path), text(file.read_prefix(max_header_bytes)), lines(file, text)
  {}
  Text_header(const Text_header&) = delete;
  Text_header& operator=(const Text_header&) = delete;

  Input_file file;
  const std::string text;
  Header_lines lines;
};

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

// `line`, the current line of `lines`, as a field "key<sep>value", or fails
// saying that it is not a line of the form `form` (and `hint`).
inline void split_field(const Input_file& f, const Header_lines& lines, std::string_view line, std::string_view sep,
                        const char* form, std::string& key, std::string_view& value, const char* hint = "")
{
  if(!split_key_value(line, sep, key, value))
    f.fail("header line " + std::to_string(lines.line_number()) + ", " + shown(line) + ", is not a '" + form +
           "' line" + hint);
}

inline void require_field(const Input_file& f, bool present, const char* name)
{
  if(!present)
    f.fail(std::string("missing '") + name + "' field");
}

// The number of dimensions a header gives in its field `name`: 3.
inline void require_3d(const Input_file& f, const std::optional<std::uint64_t>& dimension, const char* name)
{
  require_field(f, dimension.has_value(), name);
  if(*dimension != 3)
    f.fail(std::string(name) + " " + std::to_string(*dimension) + " is not supported (3 expected)");
}

// A whole token as a number of type T, or fails naming the field `what`:
// integers in T's range, finite numbers.
template <class T>
T parse_number(const Input_file& f, std::string_view s, const std::string& what)
{
  T v = 0;
  if(!to_number(s, v))
    f.fail(what + ": " + shown(s) +
           (std::is_floating_point<T>::value ? " is not a number"
                                             : std::is_signed<T>::value ? " is not an integer"
                                                                        : " is not a non-negative integer"));
  if constexpr(std::is_floating_point<T>::value)
    if(!std::isfinite(v))
      f.fail(what + ": " + shown(s) + " is not finite");
  return v;
}

inline std::uint64_t parse_u64(const Input_file& f, std::string_view s, const std::string& what)
{
  return parse_number<std::uint64_t>(f, s, what);
}
inline std::int64_t parse_i64(const Input_file& f, std::string_view s, const std::string& what)
{
  return parse_number<std::int64_t>(f, s, what);
}
inline double parse_finite(const Input_file& f, std::string_view s, const std::string& what)
{
  return parse_number<double>(f, s, what);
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

// How a format spells a sample type.
using Type_spelling = Spelling<Sample_type>;

// The sample type `spelling` names, or fails saying that the `field` is
// unsupported.
inline Sample_type known_type(const Input_file& f, const std::optional<Sample_type>& type, std::string_view spelling,
                              const char* field)
{
  if(!type)
    f.fail(std::string("unsupported ") + field + " " + shown(spelling));
  return *type;
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_HEADER_FIELDS_H
