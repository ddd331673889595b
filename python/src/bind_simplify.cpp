// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// simplify() of an array of 1 to 3 dimensions: the array is read in place
// as a 3D volume (a 1D or 2D array is one row or one slice of it), its
// shape gets the filtration topo_simplify would give it, and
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
  const TS::Volume_view v = view_of(p, "protect", 3, true);
  std::vector<std::uint8_t> out;
  out.reserve(std::size_t(v.number_of_samples()));
  v.for_each_value([&](const std::array<std::uint64_t, 4>&, double x) { out.push_back(x != 0 ? 1 : 0); });
  return out;
}

py::dict simplify(const py::array& a, const std::string& target_kind, const std::vector<double>& target_values,
                  const std::optional<double>& iso, const std::optional<std::string>& inside, int connectivity,
                  const std::string& measure, const std::string& filtration, const py::object& protect,
                  std::size_t max_iterations, const py::object& progress, const py::object& spacing,
                  const py::object& origin, const py::object& direction, bool mesh)
{
  const int ndim = int(a.ndim());
  TS::Volume_view view = view_of(a, "a", 3, true, spacing, origin);
  if(!direction.is_none()) {
    if(ndim != 3)
      throw TS::Invalid_input("direction: for a 3D array only");
    view.direction = reversed_direction(direction, "direction");
    if(!(std::fabs(view.direction_determinant()) > 1e-6))
      throw TS::Invalid_input("direction: the matrix is singular");
  }
  if(connectivity != 6 && connectivity != 26)
    throw TS::Invalid_input("connectivity: " + std::to_string(connectivity) + ", not 6 or 26");
  const TS::Level_set given =
    level_set_of(iso.value_or(0.0), inside.value_or("below"),
                 connectivity == 6 ? TS::Connectivity::six : TS::Connectivity::twenty_six);
  TS::Shape_simplification_options o;
  o.target = target_of(target_kind, target_values, ndim);
  o.measure = measure_of(measure);
  o.max_iterations = max_iterations;
  o.voxels = true;
  o.contour = mesh && ndim == 3;
  o.protected_voxels = protected_voxels(protect, a);
  o.progress = phase_reporter(progress);
  const TS::Shape_filtration asked = filtration_of(filtration);

  TS::Volume_simplification_result r;
  TS::Shape_filtration_choice choice;
  try {
    py::gil_scoped_release free_python;
    // The distance of a 1D or 2D mask is taken in its own dimension.
    TS::Volume_view own = view;
    own.dimension = ndim;
    choice = TS::choose_shape_filtration(own, given, iso.has_value() || inside.has_value(), asked);
    if(choice.distance) {
      TS::Scalar_volume distance = TS::mask_distance_field(own, choice.level_set);
      TS::Volume_view field = distance.view();
      field.dimension = 3;
      r = TS::simplify_volume(field, TS::Level_set{0, TS::Inside::below, given.connectivity}, o);
    } else {
      r = TS::simplify_volume(view, choice.level_set, o);
    }
  } catch(const Python_error_pending&) {
    throw py::error_already_set();
  }

  TS::Simplified_voxels& w = r.voxels;
  nlohmann::json report = TS::simplification_report(r);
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
  report["volume"] = TS::voxels_json(w);
  const std::vector<std::string> failures = TS::failures_of(r, o.contour, w);
  report["failures"] = failures;
  report["success"] = failures.empty();

  py::dict out;
  const bool input_grid = w.grid == TS::Simplified_voxels::Grid::input;
  out["volume_grid"] = input_grid ? "input" : "doubled";
  const int out_ndim = input_grid ? ndim : 3; // the doubled grid may hold the padding's slices
  out["volume"] = numpy_of(std::move(w.inside), w.size, out_ndim);
  out["changes"] = numpy_of(std::move(w.changes), w.size, out_ndim);
  std::vector<std::size_t> b_in = r.input_betti, b_out = r.betti;
  b_in.resize(std::size_t(ndim));
  b_out.resize(std::size_t(ndim));
  out["betti_in"] = py::tuple(py::cast(b_in));
  out["betti_out"] = py::tuple(py::cast(b_out));
  out["maximal"] = r.maximal;
  out["mesh"] = o.contour ? py::object(mesh_arrays(r.mesh, true)) : py::object(py::none());
  out["report"] = report.dump();
  return out;
}

} // namespace

void bind_simplify(py::module_& m)
{
  m.def("_simplify", &simplify, py::arg("a"), py::arg("target_kind"), py::arg("target_values"), py::arg("iso"),
        py::arg("inside"), py::arg("connectivity"), py::arg("measure"), py::arg("filtration"), py::arg("protect"),
        py::arg("max_iterations"), py::arg("progress"), py::arg("spacing"), py::arg("origin"), py::arg("direction"),
        py::arg("mesh"));
}

} // namespace toposimp_python
