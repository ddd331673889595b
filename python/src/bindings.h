// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the parts of the module `_core` share: the argument words they all
// take, and the function of each part that adds its functions.

#ifndef TOPOSIMP_PYTHON_BINDINGS_H
#define TOPOSIMP_PYTHON_BINDINGS_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>

#include <pybind11/pybind11.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace toposimp_python {

namespace py = pybind11;
namespace TS = CGAL::Topological_simplification;

// The shape {value < iso} ('below') or {value > iso} ('above').
inline TS::Level_set level_set_of(double iso, const std::string& inside,
                                  TS::Connectivity connectivity = TS::Connectivity::six)
{
  if(!std::isfinite(iso))
    throw TS::Invalid_input("iso: not finite");
  if(inside != "below" && inside != "above")
    throw TS::Invalid_input("inside: '" + inside + "', not 'below' or 'above'");
  return TS::Level_set{iso, inside == "below" ? TS::Inside::below : TS::Inside::above, connectivity};
}

// Thrown from a progress callback when Python has an exception to raise
// (Ctrl-C, or the callback's own): it unwinds the computation at a phase
// boundary, and the binding raises the Python exception, which is still set.
struct Python_error_pending
{};

// What a file's writing or the file system refused: OSError in Python.
struct File_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

void bind_persistence(py::module_& m);
void bind_simplify(py::module_& m);
void bind_mesh(py::module_& m);
void bind_io(py::module_& m);

} // namespace toposimp_python

#endif // TOPOSIMP_PYTHON_BINDINGS_H
