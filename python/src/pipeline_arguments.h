// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The arguments and results that simplify() and simplify_mesh() share:
// targets and measures from their Python words, the progress callback, and
// the output mesh as numpy arrays.

#ifndef TOPOSIMP_PYTHON_PIPELINE_ARGUMENTS_H
#define TOPOSIMP_PYTHON_PIPELINE_ARGUMENTS_H

#include "bindings.h"
#include "numpy_volume.h"

#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace toposimp_python {

// The target of a run on `ndim` axes: kind 'betti' (one number per axis),
// 'persistence' or 'percent' (one value).
inline TS::Target target_of(const std::string& kind, const std::vector<double>& values, int ndim)
{
  if(kind == "betti") {
    if(int(values.size()) != ndim)
      throw TS::Invalid_input("target: " + std::to_string(values.size()) + " Betti numbers for an array of " +
                              std::to_string(ndim) + " dimensions (b0 to b" + std::to_string(ndim - 1) + " are needed)");
    std::vector<std::size_t> b(std::max<std::size_t>(3, values.size()), 0); // 1D and 2D run in 3D
    for(std::size_t k = 0; k < values.size(); ++k) {
      if(!(values[k] >= 0) || values[k] != std::floor(values[k]) || values[k] > 1e15)
        throw TS::Invalid_input("target: b" + std::to_string(k) + " is not a whole number >= 0");
      b[k] = std::size_t(values[k]);
    }
    return TS::Target::betti_numbers(b);
  }
  if(values.size() != 1 || !std::isfinite(values[0]))
    throw TS::Invalid_input("target: one finite value is needed for " + kind);
  if(kind == "persistence") {
    if(values[0] < 0)
      throw TS::Invalid_input("keep_persistence: negative");
    return TS::Target::persistence_threshold(values[0]);
  }
  if(kind == "percent") {
    if(values[0] < 0 || values[0] > 100)
      throw TS::Invalid_input("keep_percent: not between 0 and 100");
    return TS::Target::top_percent(values[0]);
  }
  throw TS::Invalid_input("target: unknown kind '" + kind + "'");
}

inline TS::Measure_kind measure_of(const std::string& m)
{
  if(const std::optional<TS::Measure_kind> k = TS::measure_kind_from_name(m))
    return *k;
  throw TS::Invalid_input("measure: '" + m + "', not 'time', 'size', 'prefer-cut' or 'prefer-fill'");
}

// Reports each phase to `progress` (with the GIL), and stops the run there
// when Python has an exception to raise: Ctrl-C, or the callback's own.
// The callback holds the callable borrowed (the caller's argument keeps it
// alive), so that copies of the options made without the GIL touch no
// reference count.
inline std::function<void(const std::string&)> phase_reporter(const py::object& progress)
{
  PyObject* callable = progress.is_none() ? nullptr : progress.ptr();
  return [callable](const std::string& line) {
    py::gil_scoped_acquire with_python;
    try {
      if(callable != nullptr) {
        const py::handle f(callable);
        f(line);
      }
    } catch(py::error_already_set& e) {
      e.restore();
      throw Python_error_pending{};
    }
    if(PyErr_CheckSignals() != 0)
      throw Python_error_pending{};
  };
}

// The mesh as numpy arrays; in numpy's axis order (a volume's mesh) the
// coordinates are reversed, a reflection, so each face's orientation is
// reversed too, to stay outward.
inline py::tuple mesh_arrays(const TS::Shape_simplification_result::Mesh& mesh, bool numpy_axes)
{
  using Mesh = TS::Shape_simplification_result::Mesh;
  std::vector<double> xyz;
  std::vector<std::int64_t> faces;
  std::vector<std::uint8_t> labels;
  xyz.reserve(3 * mesh.number_of_vertices());
  std::vector<std::int64_t> index(mesh.num_vertices(), -1);
  std::int64_t n = 0;
  for(auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    if(numpy_axes)
      xyz.insert(xyz.end(), {p.z(), p.y(), p.x()});
    else
      xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
    index[std::size_t(v)] = n++;
  }
  const auto [label, has_labels] = mesh.property_map<Mesh::Face_index, std::uint8_t>("f:label");
  for(auto f : mesh.faces()) {
    std::vector<std::int64_t> corner;
    for(auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      corner.push_back(index[std::size_t(v)]);
    if(numpy_axes)
      faces.insert(faces.end(), {corner[0], corner[2], corner[1]});
    else
      faces.insert(faces.end(), {corner[0], corner[1], corner[2]});
    labels.push_back(has_labels ? label[f] : 0);
  }
  const py::ssize_t nf = py::ssize_t(labels.size());
  return py::make_tuple(numpy_of(std::move(xyz), {py::ssize_t(n), 3}), numpy_of(std::move(faces), {nf, 3}),
                        numpy_of(std::move(labels), {nf}));
}

} // namespace toposimp_python

#endif // TOPOSIMP_PYTHON_PIPELINE_ARGUMENTS_H
