// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// simplify_mesh() of a triangle soup given as numpy arrays: the library's
// mesh pipeline (repair, winding number, a tetrahedral or cubical complex
// around the soup, Steps 2 and 3) with the GIL released. Coordinates are
// points, not array indices, so they keep their order.

#include "bindings.h"
#include "numpy_volume.h"
#include "pipeline_arguments.h"

#include <CGAL/Topological_simplification/shapes/io/simplification_report.h>
#include <CGAL/Topological_simplification/shapes/simplify_mesh.h>

#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace toposimp_python {

namespace {

TS::Triangle_soup soup_of(const py::array_t<double, py::array::c_style | py::array::forcecast>& vertices,
                          const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& faces)
{
  if(vertices.ndim() != 2 || vertices.shape(1) != 3)
    throw TS::Invalid_input("vertices: an (n, 3) array is needed");
  if(faces.ndim() != 2 || faces.shape(1) != 3)
    throw TS::Invalid_input("faces: an (m, 3) array of vertex indices is needed");
  TS::Triangle_soup soup;
  const py::ssize_t n = vertices.shape(0), m = faces.shape(0);
  if(n > py::ssize_t(std::numeric_limits<std::uint32_t>::max()))
    throw TS::Invalid_input("vertices: more than 2^32 - 1");
  soup.points.reserve(std::size_t(n));
  for(py::ssize_t i = 0; i < n; ++i) {
    const double x = vertices.at(i, 0), y = vertices.at(i, 1), z = vertices.at(i, 2);
    if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw TS::Invalid_input("vertices: vertex " + std::to_string(i) + " is not finite");
    soup.points.emplace_back(x, y, z);
  }
  soup.triangles.reserve(std::size_t(m));
  for(py::ssize_t i = 0; i < m; ++i) {
    TS::Triangle_soup::Triangle t;
    for(int k = 0; k < 3; ++k) {
      const std::int64_t v = faces.at(i, k);
      if(v < 0 || v >= n)
        throw TS::Invalid_input("faces: face " + std::to_string(i) + " has the vertex index " + std::to_string(v) +
                                ", not in 0.." + std::to_string(n - 1));
      t[std::size_t(k)] = std::uint32_t(v);
    }
    soup.triangles.push_back(t);
  }
  return soup;
}

py::dict simplify_mesh(const py::array_t<double, py::array::c_style | py::array::forcecast>& vertices,
                       const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& faces,
                       const std::string& target_kind, const std::vector<double>& target_values,
                       const std::string& complex, double resolution, const std::string& measure,
                       std::size_t max_iterations, const py::object& progress)
{
  TS::Triangle_soup soup = soup_of(vertices, faces);
  TS::Mesh_simplification_options o;
  if(complex == "tetrahedral")
    o.complex = TS::Mesh_complex::tetrahedral;
  else if(complex == "cubical")
    o.complex = TS::Mesh_complex::cubical;
  else if(complex != "default")
    throw TS::Invalid_input("complex: '" + complex + "', not 'tetrahedral' or 'cubical'");
  if(!(resolution >= 0) || !std::isfinite(resolution))
    throw TS::Invalid_input("resolution: not a finite number >= 0");
  o.resolution = resolution;
  o.simplification.target = target_of(target_kind, target_values, 3);
  o.simplification.measure = measure_of(measure);
  o.simplification.max_iterations = max_iterations;
  o.simplification.progress = phase_reporter(progress);
  TS::Mesh_simplification_result r;
  try {
    py::gil_scoped_release free_python;
    r = TS::simplify_mesh(soup, o);
  } catch(const Python_error_pending&) {
    throw py::error_already_set();
  }
  const TS::Shape_simplification_result& s = r.simplification;
  nlohmann::json report = TS::simplification_report(s);
  report["mesh_input"] = {{"vertices", soup.points.size()},
                          {"faces", soup.triangles.size()},
                          {"complex", r.complex == TS::Mesh_complex::tetrahedral ? "tetrahedral" : "cubical"},
                          {"resolution", r.resolution}};
  report["target"]["rule"] = o.simplification.target.description(3);
  const std::vector<std::string> failures = TS::failures_of(s, true, TS::Simplified_voxels{});
  report["failures"] = failures;
  report["success"] = failures.empty();
  py::dict out;
  out["betti_in"] = py::tuple(py::cast(s.input_betti));
  out["betti_out"] = py::tuple(py::cast(s.betti));
  out["maximal"] = s.maximal;
  out["mesh"] = mesh_arrays(s.mesh, false);
  out["report"] = report.dump();
  return out;
}

} // namespace

void bind_mesh(py::module_& m)
{
  m.def("_simplify_mesh", &simplify_mesh, py::arg("vertices"), py::arg("faces"), py::arg("target_kind"),
        py::arg("target_values"), py::arg("complex"), py::arg("resolution"), py::arg("measure"),
        py::arg("max_iterations"), py::arg("progress"));
}

} // namespace toposimp_python
