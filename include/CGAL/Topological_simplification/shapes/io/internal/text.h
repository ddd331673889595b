// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The text helpers of every reader and writer: ASCII lowercase, trimming,
// splitting into words, file extensions, strict number parsing, and tokens
// shown in one-line messages.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_TEXT_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_TEXT_H

#include <charconv>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

// Blanks inside a header line (a line holds no '\n').
constexpr const char* line_blanks = " \t\r";
// What std::isspace() accepts in the "C" locale.
constexpr const char* white_space = " \t\n\v\f\r";

// ASCII only, so that no locale changes a keyword or an extension.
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
  const std::size_t b = s.find_first_not_of(white_space);
  if(b == std::string_view::npos)
    return {};
  return s.substr(b, s.find_last_not_of(white_space) - b + 1);
}

// The word of `s` at or after `pos` (empty at the end), words being separated
// by runs of the characters of `separators`; `pos` moves past it.
inline std::string_view next_word(std::string_view s, std::size_t& pos, const char* separators)
{
  const std::string_view sep(separators);
  while(pos < s.size() && sep.find(s[pos]) != std::string_view::npos)
    ++pos;
  const std::size_t b = pos;
  while(pos < s.size() && sep.find(s[pos]) == std::string_view::npos)
    ++pos;
  return s.substr(b, pos - b);
}

inline std::vector<std::string_view> split_words(std::string_view s, const char* separators)
{
  std::vector<std::string_view> w;
  for(std::size_t pos = 0; pos < s.size();) {
    const std::string_view word = next_word(s, pos, separators);
    if(!word.empty())
      w.push_back(word);
  }
  return w;
}

inline std::size_t count_words(std::string_view s, const char* separators)
{
  std::size_t n = 0;
  for(std::size_t pos = 0; pos < s.size();)
    if(!next_word(s, pos, separators).empty())
      ++n;
  return n;
}

// Blank-separated words of a header line.
inline std::vector<std::string_view> words(std::string_view line) { return split_words(line, line_blanks); }

// The lowercase extension of the file name in `path` with its dot (".off"),
// empty when the name has no dot.
inline std::string lower_extension(const std::string& path)
{
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return std::string();
  return lowercase(std::string_view(path).substr(dot));
}

// The bytes of a UTF-8 byte order mark at the start of `s` (3 or 0): Windows
// tools write one before text files and text headers; it is no content.
inline std::size_t byte_order_mark_length(std::string_view s)
{
  return s.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
}

// A whole token as a number of type T (an optional '+' first); for doubles
// "nan" and "inf" are accepted, callers decide about them.
template <class T>
bool to_number(std::string_view s, T& v)
{
  if(!s.empty() && s[0] == '+')
    s.remove_prefix(1);
  if(s.empty())
    return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// A keyword of a format and what it stands for.
template <class T>
struct Spelling
{
  const char* name;
  T value;
};

// What `name` stands for in `table`, if anything.
template <class T, std::size_t N>
std::optional<T> spelled(std::string_view name, const Spelling<T> (&table)[N])
{
  for(const Spelling<T>& s : table)
    if(name == s.name)
      return s.value;
  return std::nullopt;
}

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

// `s` with its control characters shown as '?', for a one-line message.
inline std::string one_line(std::string s)
{
  for(char& c : s)
    if(static_cast<unsigned char>(c) < 32 || c == 127)
      c = '?';
  return s;
}

// A number as the shortest text that reads back as the same double.
inline std::string number_text(double x)
{
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, x);
  return std::string(b, r.ptr);
}

} // namespace io

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_TEXT_H
