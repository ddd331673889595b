// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The extension module `topological_simplification._core`: the C++ library
// behind the Python package, whose public functions (topological_simplification
// /__init__.py) check and shape the arguments and results. Errors cross as
// Python exceptions carrying the library's message: OSError for what a file
// or the file system refused, MemoryError for a run whose estimated peak
// exceeds the memory available, ValueError for bad input.

#include "bindings.h"
#include "numpy_volume.h"

#include <CGAL/Topological_simplification/shapes/io/Mesh_read_report.h>
#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/memory_estimate.h>

#include <pybind11/stl.h>

#include <cstdint>
#include <exception>
#include <vector>

PYBIND11_MODULE(_core, m)
{
  namespace py = pybind11;
  namespace TS = CGAL::Topological_simplification;
  m.doc() = "Topological_simplification's C++ core; use the package topological_simplification.";
  // Tried before pybind11's own table, in which Invalid_input, a
  // std::invalid_argument, is already a ValueError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if(p)
        std::rethrow_exception(p);
    } catch(const TS::Insufficient_memory& e) { // refused before allocating
      PyErr_SetString(PyExc_MemoryError, e.what());
    } catch(const TS::File_read_error& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch(const toposimp_python::File_error& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  // What the C++ side sees of an array: the tests check that it is the
  // array's own memory (no copy) with its strides.
  m.def("_view_info", [](const py::array& a) {
    const TS::Volume_view v = toposimp_python::view_of(a, "a", 4, false);
    py::dict d;
    d["data"] = reinterpret_cast<std::uintptr_t>(v.data);
    d["size"] = std::vector<std::uint64_t>(v.size.begin(), v.size.begin() + v.dimension);
    d["strides"] = std::vector<std::int64_t>(v.strides.begin(), v.strides.begin() + v.dimension);
    d["type"] = TS::sample_type_name(v.type);
    return d;
  });
  toposimp_python::bind_persistence(m);
  toposimp_python::bind_simplify(m);
  toposimp_python::bind_mesh(m);
  toposimp_python::bind_io(m);
}
