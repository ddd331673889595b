// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exceptions shared by every layer of the package.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_EXCEPTIONS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_EXCEPTIONS_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationRef
/// Thrown when an argument given to the package is invalid: wrong sizes,
/// non-finite values, a grid that is empty or too large to index, a
/// filtration that is not valid. The message names what is wrong.
class Invalid_input : public std::invalid_argument
{
public:
  /// An exception whose message is "Topological_simplification: " followed by `what`.
  explicit Invalid_input(const std::string& what)
    : std::invalid_argument("Topological_simplification: " + what)
  {}
};

/// \ingroup PkgTopologicalSimplificationRef
/// Thrown by the readers of volumes and meshes (through their subclasses
/// `Volume_read_error` and `Mesh_read_error`): an `Invalid_input` whose
/// `what()` is one line, "Topological_simplification: FILE: PROBLEM", with
/// control characters shown as '?' so that a garbled header cannot break
/// the line.
class File_read_error : public Invalid_input
{
public:
  /// An error reading `file`: `problem` says what is wrong.
  File_read_error(const std::string& file, const std::string& problem)
    : Invalid_input(one_line(file + ": " + problem)), file_(file), problem_(problem)
  {}
  /// The file as given to the reader.
  const std::string& file() const { return file_; }
  /// The problem, without the file name.
  const std::string& problem() const { return problem_; }

private:
  static std::string one_line(std::string s)
  {
    for(char& c : s)
      if(static_cast<unsigned char>(c) < 32 || c == 127)
        c = '?';
    return s;
  }
  std::string file_, problem_;
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_EXCEPTIONS_H
