// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tool's readers and writers of volumes and meshes, for numpy arrays:
// a volume reads as an array of its sample type in numpy's axis order, with
// its frame; a mesh as vertices and triangles. Arguments that are wrong
// raise ValueError before anything is written; what the file system or a
// file's content refuses raises OSError (File_error).

#include "bindings.h"
#include "numpy_volume.h"

#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/io/file_formats.h>
#include <CGAL/Topological_simplification/shapes/io/read_mesh.h>
#include <CGAL/Topological_simplification/shapes/io/read_volume.h>
#include <CGAL/Topological_simplification/shapes/io/write_mesh.h>
#include <CGAL/Topological_simplification/shapes/io/write_volume.h>

#include <pybind11/stl.h>

#include <cstdint>
#include <string>
#include <vector>

namespace toposimp_python {

namespace {

// The values of a volume as numpy samples of type T, no copy of the result.
template <class T>
py::array numpy_samples(const TS::Scalar_volume& v)
{
  std::vector<T> out(v.values.size());
  for(std::size_t i = 0; i < out.size(); ++i)
    out[i] = T(v.values[i]);
  return numpy_of(std::move(out), v.size, v.dimension);
}

py::array numpy_values(const TS::Scalar_volume& v)
{
  const std::string& t = v.source_type;
  if(t == "int8")
    return numpy_samples<std::int8_t>(v);
  if(t == "uint8")
    return numpy_samples<std::uint8_t>(v);
  if(t == "int16")
    return numpy_samples<std::int16_t>(v);
  if(t == "uint16")
    return numpy_samples<std::uint16_t>(v);
  if(t == "int32")
    return numpy_samples<std::int32_t>(v);
  if(t == "uint32")
    return numpy_samples<std::uint32_t>(v);
  if(t == "int64")
    return numpy_samples<std::int64_t>(v);
  if(t == "uint64")
    return numpy_samples<std::uint64_t>(v);
  if(t == "float32" || t == "float16") // float16 values are exact in float32
    return numpy_samples<float>(v);
  return numpy_samples<double>(v);
}

// read_volume(path) -> (array, {spacing, origin, direction, type}).
py::tuple read_volume(const std::string& path)
{
  TS::Scalar_volume v;
  {
    py::gil_scoped_release free_python;
    v = TS::read_volume(path);
  }
  const int n = v.dimension;
  py::list spacing, origin;
  for(int k = n - 1; k >= 0; --k) {
    spacing.append(v.spacing[std::size_t(k)]);
    origin.append(v.origin[std::size_t(k)]);
  }
  py::dict meta;
  meta["spacing"] = py::tuple(spacing);
  meta["origin"] = py::tuple(origin);
  meta["direction"] = direction_as_numpy(v.direction);
  meta["type"] = v.source_type;
  return py::make_tuple(numpy_values(v), meta);
}

// write_volume(path, a, spacing, origin, direction): the array's samples in
// its type (when the format has it), 2D or 3D.
py::list write_volume(const std::string& path, const py::array& a, const py::object& spacing,
                      const py::object& origin, const py::object& direction)
{
  if(TS::volume_format_of(path).empty())
    throw TS::Invalid_input("path: unknown volume format of '" + path +
                            "' (.nrrd .nhdr .mha .mhd .npy .mrc .map .vti .vtk .nii .nii.gz .hdr .tif .tiff)");
  const int ndim = int(a.ndim());
  if(ndim != 2 && ndim != 3)
    throw TS::Invalid_input("a: a 2D or 3D array is needed (" + std::to_string(ndim) + " dimensions given)");
  const TS::Volume_view view = view_of(a, "a", 3, false, spacing, origin);
  TS::Scalar_volume v;
  v.dimension = ndim;
  v.size = {{view.size[0], view.size[1], view.size[2]}};
  static_cast<TS::Grid_frame&>(v) = view;
  v.direction = reversed_direction(direction, "direction");
  if(!(std::fabs(v.direction_determinant()) > 1e-6))
    throw TS::Invalid_input("direction: the matrix is singular");
  v.source_type = TS::sample_type_name(view.type);
  v.values.reserve(std::size_t(view.number_of_samples()));
  view.for_each_value([&](const std::array<std::uint64_t, 4>&, double x) { v.values.push_back(x); });
  TS::Volume_write_report r;
  {
    py::gil_scoped_release free_python;
    try {
      r = TS::write_volume(path, v);
    } catch(const TS::Invalid_input& e) {
      throw File_error(e.what());
    }
  }
  return py::cast(r.files);
}

// read_mesh(path) -> (vertices (n, 3) float64, triangles (m, 3) int64), in
// the file's coordinates.
py::tuple read_mesh(const std::string& path)
{
  TS::Triangle_soup soup;
  {
    py::gil_scoped_release free_python;
    soup = TS::read_mesh(path);
  }
  std::vector<double> xyz;
  xyz.reserve(3 * soup.points.size());
  for(const auto& p : soup.points)
    xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  std::vector<std::int64_t> tri;
  tri.reserve(3 * soup.triangles.size());
  for(const auto& t : soup.triangles)
    tri.insert(tri.end(), {std::int64_t(t[0]), std::int64_t(t[1]), std::int64_t(t[2])});
  return py::make_tuple(numpy_of(std::move(xyz), {py::ssize_t(soup.points.size()), 3}),
                        numpy_of(std::move(tri), {py::ssize_t(soup.triangles.size()), 3}));
}

// write_mesh(path, vertices, triangles, labels): labels (0 unchanged, 1 cut,
// 2 filled) go where the format has them (PLY colours and a label, STL
// attributes).
void write_mesh(const std::string& path, const py::array_t<double, py::array::c_style | py::array::forcecast>& vertices,
                const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& triangles,
                const py::object& labels)
{
  if(TS::mesh_format_of(path).empty())
    throw TS::Invalid_input("path: unknown mesh format of '" + path + "' (.off .obj .ply .stl)");
  if(vertices.ndim() != 2 || vertices.shape(1) != 3)
    throw TS::Invalid_input("vertices: an (n, 3) array is needed");
  if(triangles.ndim() != 2 || triangles.shape(1) != 3)
    throw TS::Invalid_input("triangles: an (m, 3) array is needed");
  using Mesh = TS::Shape_simplification_result::Mesh;
  Mesh mesh;
  const py::ssize_t n = vertices.shape(0), m = triangles.shape(0);
  for(py::ssize_t i = 0; i < n; ++i) {
    const double x = vertices.at(i, 0), y = vertices.at(i, 1), z = vertices.at(i, 2);
    if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw TS::Invalid_input("vertices: vertex " + std::to_string(i) + " is not finite");
    mesh.add_vertex(Mesh::Point(x, y, z));
  }
  std::vector<std::uint8_t> label(std::size_t(m), 0);
  if(!labels.is_none()) {
    const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast> l(labels);
    if(l.ndim() != 1 || l.shape(0) != m)
      throw TS::Invalid_input("labels: one per triangle is needed");
    for(py::ssize_t i = 0; i < m; ++i)
      label[std::size_t(i)] = l.at(i);
  }
  auto face_label = mesh.add_property_map<Mesh::Face_index, std::uint8_t>("f:label", 0).first;
  for(py::ssize_t i = 0; i < m; ++i) {
    Mesh::Vertex_index c[3];
    for(int k = 0; k < 3; ++k) {
      const std::int64_t v = triangles.at(i, k);
      if(v < 0 || v >= n)
        throw TS::Invalid_input("triangles: triangle " + std::to_string(i) + " has the vertex index " +
                                std::to_string(v) + ", not in 0.." + std::to_string(n - 1));
      c[k] = Mesh::Vertex_index(std::uint32_t(v));
    }
    const Mesh::Face_index f = mesh.add_face(c[0], c[1], c[2]);
    if(f == Mesh::null_face())
      throw TS::Invalid_input("triangles: triangle " + std::to_string(i) +
                              " is degenerate or makes the mesh non-manifold (write_mesh writes a manifold mesh)");
    face_label[f] = label[std::size_t(i)];
  }
  py::gil_scoped_release free_python;
  try {
    TS::write_mesh(path, mesh);
  } catch(const TS::Invalid_input& e) {
    throw File_error(e.what());
  }
}

} // namespace

void bind_io(py::module_& m)
{
  m.def("_read_volume", &read_volume, py::arg("path"));
  m.def("_write_volume", &write_volume, py::arg("path"), py::arg("a"), py::arg("spacing"), py::arg("origin"),
        py::arg("direction"));
  m.def("_read_mesh", &read_mesh, py::arg("path"));
  m.def("_write_mesh", &write_mesh, py::arg("path"), py::arg("vertices"), py::arg("triangles"), py::arg("labels"));
}

} // namespace toposimp_python
