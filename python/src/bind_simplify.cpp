// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// simplify() of an array of 1 to 4 dimensions: the array is read in place
// as a 3D volume (a 1D or 2D array is one row or one slice of it) or a 4D
// one, its shape gets the filtration topo_simplify would give it, and
// simplify_volume() runs with the GIL released. The simplified mask, the
// changes and the mesh go back as numpy arrays that own the C++ buffers.

#include "bindings.h"
#include "numpy_volume.h"
#include "pipeline_arguments.h"

#include <CGAL/Topological_simplification/shapes/io/simplification_report.h>
#include <CGAL/Topological_simplification/shapes/mask_filtration.h>
#include <CGAL/Topological_simplification/shapes/simplify_volume.h>

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace toposimp_python {

namespace {

TS::Shape_filtration filtration_of(const std::string& f)
{
  if(f == "auto")
    return TS::Shape_filtration::automatic;
  if(f == "values")
    return TS::Shape_filtration::values;
  if(f == "distance")
    return TS::Shape_filtration::distance;
  throw TS::Invalid_input("filtration: '" + f + "', not 'auto', 'values' or 'distance'");
}

// Nonzero samples of `protect` (the array's shape, any type), in the view's
// order.
std::vector<std::uint8_t> protected_voxels(const py::object& protect, const py::array& a)
{
  if(protect.is_none())
    return {};
  const py::array p = py::array::ensure(protect);
  if(!p || p.ndim() != a.ndim())
    throw TS::Invalid_input("protect: an array of the shape of a is needed");
  for(py::ssize_t k = 0; k < a.ndim(); ++k)
    if(p.shape(k) != a.shape(k))
      throw TS::Invalid_input("protect: an array of the shape of a is needed");
  const TS::Volume_view v = view_of(p, "protect", 4, p.ndim() < 4);
  std::vector<std::uint8_t> out;
  out.reserve(std::size_t(v.number_of_samples()));
  v.for_each_value([&](const std::array<std::uint64_t, 4>&, double x) { out.push_back(x != 0 ? 1 : 0); });
  return out;
}

// The array's view, 3D (a 1D or 2D array as one row or slice) or 4D, in its
// frame.
TS::Volume_view volume_view_of(const py::array& a, const py::object& spacing, const py::object& origin,
                               const py::object& direction)
{
  TS::Volume_view view = view_of(a, "a", 4, a.ndim() < 4, spacing, origin);
  if(!direction.is_none()) {
    if(a.ndim() != 3)
      throw TS::Invalid_input("direction: for a 3D array only");
    view.direction = reversed_direction(direction, "direction");
    if(!(std::fabs(view.direction_determinant()) > 1e-6))
      throw TS::Invalid_input("direction: the matrix is singular");
  }
  return view;
}

// A Python measure: cost(kind, cells, birth, death), with the candidate's
// cells as positions in the array, per array axis (numpy's order; a cell
// between samples has .5 where it spans two), and the times of its pair.
// The callable is held borrowed, as the progress callback is.
std::function<double(const TS::Candidate<std::uint64_t>&)> python_measure(const py::object& measure,
                                                                          const TS::Volume_view& view, int ndim,
                                                                          bool cubes)
{
  PyObject* callable = measure.ptr();
  // The padded grid of simplify_volume(): vertices size + 2 (samples) or + 3 (corners) per
  // axis, of the view's 3 or 4 axes.
  const std::size_t axes = view.dimension == 4 ? 4 : 3;
  std::array<std::uint64_t, 4> k{{1, 1, 1, 1}};
  for(std::size_t a = 0; a < axes; ++a)
    k[a] = 2 * (view.size[a] + (cubes ? 3 : 2)) - 1;
  const double first = cubes ? 3 : 2; // the Khalimsky coordinate of sample 0
  return [callable, k, first, ndim](const TS::Candidate<std::uint64_t>& c) {
    py::gil_scoped_acquire with_python;
    try {
      std::vector<double> at;
      at.reserve(c.size() * std::size_t(ndim));
      for(std::uint64_t cell : c) {
        std::uint64_t x[4];
        for(std::size_t a = 0; a < 4; ++a) {
          x[a] = cell % k[a];
          cell /= k[a];
        }
        for(int axis = ndim - 1; axis >= 0; --axis)
          at.push_back((double(x[axis]) - first) / 2);
      }
      const py::ssize_t n = py::ssize_t(c.size());
      const py::handle f(callable);
      const py::object cost = f(c.kind == TS::Candidate_kind::cut ? "cut" : "fill",
                                numpy_of(std::move(at), {n, py::ssize_t(ndim)}), c.birth_time, c.death_time);
      return cost.cast<double>();
    } catch(py::error_already_set& e) {
      e.restore();
      throw Python_error_pending{};
    } catch(const py::cast_error&) {
      PyErr_SetString(PyExc_TypeError, "measure: the callable must return a number");
      throw Python_error_pending{};
    }
  };
}

// simplify_volume() of a 3D or 4D view.
TS::Volume_simplification_result simplify_volume_of(const TS::Volume_view& view, const TS::Level_set& level_set,
                                                    const TS::Shape_simplification_options& o)
{
  return view.dimension == 4 ? TS::simplify_volume<4>(view, level_set, o) : TS::simplify_volume(view, level_set, o);
}

struct Volume_run
{
  TS::Shape_filtration_choice choice;
  TS::Volume_simplification_result result;
};

// The filtration topo_simplify would choose, then simplify_volume(), without
// the GIL; a pending Python exception (Ctrl-C) ends the run and is raised.
Volume_run run_simplify_volume(const TS::Volume_view& view, int ndim, const TS::Level_set& given,
                               bool level_set_given, TS::Shape_filtration asked,
                               const TS::Shape_simplification_options& o)
{
  Volume_run run;
  try {
    py::gil_scoped_release free_python;
    TS::Volume_view own = view; // the distance of a 1D or 2D mask is taken in its own dimension
    own.dimension = ndim;
    run.choice = TS::choose_shape_filtration(own, given, level_set_given, asked);
    if(run.choice.distance) {
      const std::vector<double> distance = TS::internal::mask_distance_values(own, run.choice.level_set);
      TS::Volume_view field = TS::Volume_view::of(distance.data(), view.size, view.dimension);
      static_cast<TS::Grid_frame&>(field) = view;
      run.result = simplify_volume_of(field, TS::Level_set{0, TS::Inside::below, given.connectivity}, o);
    } else {
      run.result = simplify_volume_of(view, run.choice.level_set, o);
    }
  } catch(const Python_error_pending&) {
    throw py::error_already_set();
  }
  return run;
}

// The tool's report of the run, with the array's shape, type and level set.
nlohmann::json report_of(const py::array& a, const Volume_run& run, const TS::Shape_simplification_options& o,
                         int connectivity, const std::string& filtration)
{
  const int ndim = int(a.ndim());
  const TS::Shape_filtration_choice& choice = run.choice;
  nlohmann::json report = TS::simplification_report(run.result);
  report["input"].update({{"shape", std::vector<py::ssize_t>(a.shape(), a.shape() + ndim)},
                          {"dtype", a.dtype().attr("name").cast<std::string>()},
                          {"connectivity", connectivity}});
  if(!choice.shape_is_high_value)
    report["input"].update({{"iso", choice.level_set.iso},
                            {"inside", choice.level_set.inside == TS::Inside::below ? "below" : "above"}});
  using Reason = TS::Shape_filtration_choice::Reason;
  report["filtration"] = {{"kind", choice.distance ? "signed distance" : "values"},
                          {"why", choice.reason == Reason::two_valued ? "two-valued input"
                                  : choice.reason == Reason::asked    ? "filtration='" + filtration + "'"
                                                                      : "default"}};
  report["target"]["rule"] = o.target.description(ndim);
  report["volume"] = TS::voxels_json(run.result.voxels);
  const std::vector<std::string> failures = TS::failures_of(run.result, o.contour, run.result.voxels);
  report["failures"] = failures;
  report["success"] = failures.empty();
  return report;
}

// The results as numpy arrays that take over the C++ buffers.
py::dict outputs_of(Volume_run& run, int ndim, bool with_mesh, const nlohmann::json& report)
{
  TS::Volume_simplification_result& r = run.result;
  TS::Simplified_voxels& w = r.voxels;
  py::dict out;
  const bool input_grid = w.grid == TS::Simplified_voxels::Grid::input;
  out["volume_grid"] = input_grid ? "input" : "doubled";
  const int out_ndim = input_grid || ndim == 4 ? ndim : 3; // a doubled 1D or 2D grid may hold the padding's slices
  out["volume"] = numpy_of(std::move(w.inside), w.size, out_ndim);
  out["changes"] = numpy_of(std::move(w.changes), w.size, out_ndim);
  std::vector<std::size_t> b_in = r.input_betti, b_out = r.betti;
  b_in.resize(std::size_t(ndim));
  b_out.resize(std::size_t(ndim));
  out["betti_in"] = py::tuple(py::cast(b_in));
  out["betti_out"] = py::tuple(py::cast(b_out));
  out["maximal"] = r.maximal;
  out["mesh"] = with_mesh ? py::object(mesh_arrays(r.mesh, true)) : py::object(py::none());
  out["report"] = report.dump();
  return out;
}

py::dict simplify(const py::array& a, const std::string& target_kind, const std::vector<double>& target_values,
                  const std::optional<double>& iso, const std::optional<std::string>& inside, int connectivity,
                  const std::string& measure, const py::object& measure_callable, const std::string& filtration,
                  const py::object& protect,
                  std::size_t max_iterations, const py::object& progress, const py::object& spacing,
                  const py::object& origin, const py::object& direction, bool mesh, bool smooth,
                  std::uint64_t max_memory)
{
  const int ndim = int(a.ndim());
  const TS::Volume_view view = volume_view_of(a, spacing, origin, direction);
  if(connectivity != 6 && connectivity != 26)
    throw TS::Invalid_input("connectivity: " + std::to_string(connectivity) + ", not 6 or 26");
  const TS::Level_set given =
    level_set_of(iso.value_or(0.0), inside.value_or("below"),
                 connectivity == 6 ? TS::Connectivity::six : TS::Connectivity::twenty_six);
  TS::Shape_simplification_options o;
  o.target = target_of(target_kind, target_values, ndim);
  o.measure = measure_of(measure);
  o.max_iterations = max_iterations;
  o.max_memory_bytes = max_memory;
  o.voxels = true;
  o.contour = mesh && ndim == 3;
  o.smoothing.enabled = smooth;
  o.smoothing.measure_roughness = true; // for the report
  o.protected_voxels = protected_voxels(protect, a);
  o.progress = phase_reporter(progress);
  if(!measure_callable.is_none())
    o.custom_measure = python_measure(measure_callable, view, ndim, connectivity == 26);
  Volume_run run =
    run_simplify_volume(view, ndim, given, iso.has_value() || inside.has_value(), filtration_of(filtration), o);
  const nlohmann::json report = report_of(a, run, o, connectivity, filtration);
  return outputs_of(run, ndim, o.contour, report);
}

} // namespace

void bind_simplify(py::module_& m)
{
  m.def("_simplify", &simplify, py::arg("a"), py::arg("target_kind"), py::arg("target_values"), py::arg("iso"),
        py::arg("inside"), py::arg("connectivity"), py::arg("measure"), py::arg("measure_callable"),
        py::arg("filtration"), py::arg("protect"),
        py::arg("max_iterations"), py::arg("progress"), py::arg("spacing"), py::arg("origin"), py::arg("direction"),
        py::arg("mesh"), py::arg("smooth"), py::arg("max_memory"));
}

} // namespace toposimp_python
