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

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_EXCEPTIONS_H
