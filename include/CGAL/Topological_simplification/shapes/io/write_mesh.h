// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Mesh writers: OFF, OBJ, PLY (binary little-endian or ASCII) and STL
// (binary), chosen by the file's extension (case-insensitive). The cut/fill
// label of a face (property `f:label`, see contour_cubical_shape.h) goes to
// PLY as a colour (red, green, blue) and as the scalar face property `label`,
// to OFF as a face colour, and to binary STL as the attribute word. Written by
// hand so that the byte layout is documented here and stable:
//
//   PLY: vertices as three float64 x y z; faces as a list (uint8 count,
//        int32 indices), then uint8 red, green, blue and uint8 label.
//   OFF: "OFF", counts, "x y z" lines, "3 i j k r g b" lines (colours 0-255).
//   OBJ: "v x y z" and "f i j k" lines (1-based), no label.
//   STL: 80-byte header, uint32 count, per triangle 12 float32 (normal and
//        corners) and the uint16 label.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_WRITE_MESH_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_WRITE_MESH_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/io/Staged_file.h>
#include <CGAL/Topological_simplification/shapes/io/file_formats.h>
#include <CGAL/Topological_simplification/shapes/io/internal/bytes.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Options of `write_mesh()`.
struct Mesh_writer_options
{
  bool ply_binary = true; ///< binary little-endian PLY; false for ASCII
};

/// \ingroup PkgTopologicalSimplificationShapes
/// The colour of a face label in written files: grey unchanged, red cut, blue filled.
inline std::array<std::uint8_t, 3> label_colour(std::uint8_t label)
{
  switch(label) {
  case 1: return {{220, 50, 47}};
  case 2: return {{38, 110, 215}};
  default: return {{200, 200, 200}};
  }
}

namespace internal {
namespace io {

// Little-endian binary values gathered into blocks: one stream write per
// block rather than one per value (a mesh of 10^7 faces has 10^8 values).
class Little_endian_writer
{
public:
  explicit Little_endian_writer(std::ostream& out) : out_(out) {} // the block grows as values come
  Little_endian_writer(const Little_endian_writer&) = delete;
  Little_endian_writer& operator=(const Little_endian_writer&) = delete;
  ~Little_endian_writer() { flush(); }

  template <class T>
  void put(T value)
  {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    if(!host_is_little_endian())
      std::reverse(bytes, bytes + sizeof(T));
    buffer_.insert(buffer_.end(), bytes, bytes + sizeof(T));
    if(buffer_.size() >= block_size)
      flush();
  }
  void flush()
  {
    if(!buffer_.empty())
      out_.write(reinterpret_cast<const char*>(buffer_.data()), std::streamsize(buffer_.size()));
    buffer_.clear();
  }

private:
  static constexpr std::size_t block_size = std::size_t(1) << 20;
  std::ostream& out_;
  std::vector<unsigned char> buffer_;
};

// A triangle mesh as the writers lay it out: points in vertex order,
// triangles of indices into them, and the label of each triangle.
struct Mesh_to_write
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint8_t> labels;
};

// `mesh` densely numbered (it may hold removed elements), its faces checked
// to be triangles, their labels from the property `f:label` when present.
template <class Point>
Mesh_to_write mesh_to_write(const std::string& path, const CGAL::Surface_mesh<Point>& mesh)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  using V = typename Mesh::Vertex_index;
  using F = typename Mesh::Face_index;
  Mesh_to_write m;
  std::vector<std::uint32_t> id(std::size_t(mesh.num_vertices()), 0);
  for(V v : mesh.vertices()) {
    id[std::size_t(v)] = std::uint32_t(m.points.size());
    const auto& p = mesh.point(v);
    m.points.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
  }
  m.triangles.reserve(std::size_t(mesh.number_of_faces()));
  auto label_map = mesh.template property_map<F, std::uint8_t>("f:label");
  for(F f : mesh.faces()) {
    std::array<std::uint32_t, 3> t;
    int k = 0;
    for(V v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if(k == 3)
        throw Invalid_input("write_mesh: '" + path + "': the mesh has a face with more than 3 vertices");
      t[std::size_t(k++)] = id[std::size_t(v)];
    }
    if(k != 3)
      throw Invalid_input("write_mesh: '" + path + "': the mesh has a face with fewer than 3 vertices");
    m.triangles.push_back(t);
    m.labels.push_back(label_map.second ? label_map.first[f] : std::uint8_t(0));
  }
  return m;
}

inline void write_points_text(std::ostream& out, const Mesh_to_write& m, const char* prefix)
{
  for(const auto& p : m.points)
    out << prefix << p[0] << " " << p[1] << " " << p[2] << "\n";
}

// "3 i j k r g b" (and " label" when `with_label`) per triangle.
inline void write_labelled_triangles_text(std::ostream& out, const Mesh_to_write& m, bool with_label)
{
  for(std::size_t i = 0; i < m.triangles.size(); ++i) {
    const auto& t = m.triangles[i];
    const auto c = label_colour(m.labels[i]);
    out << "3 " << t[0] << " " << t[1] << " " << t[2] << " " << int(c[0]) << " " << int(c[1]) << " " << int(c[2]);
    if(with_label)
      out << " " << int(m.labels[i]);
    out << "\n";
  }
}

inline void write_off(std::ostream& out, const Mesh_to_write& m)
{
  out << "OFF\n" << m.points.size() << " " << m.triangles.size() << " 0\n";
  write_points_text(out, m, "");
  write_labelled_triangles_text(out, m, false);
}

inline void write_obj(std::ostream& out, const Mesh_to_write& m)
{
  write_points_text(out, m, "v ");
  for(const auto& t : m.triangles)
    out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
}

inline void write_ply(std::ostream& out, const Mesh_to_write& m, bool binary)
{
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n"
      << "comment Topological_simplification output; face label 0 unchanged, 1 cut, 2 filled\n"
      << "element vertex " << m.points.size() << "\n"
      << "property double x\nproperty double y\nproperty double z\n"
      << "element face " << m.triangles.size() << "\n"
      << "property list uchar int vertex_indices\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar label\n"
      << "end_header\n";
  if(!binary) {
    write_points_text(out, m, "");
    write_labelled_triangles_text(out, m, true);
    return;
  }
  Little_endian_writer le(out);
  for(const auto& p : m.points)
    for(double x : p)
      le.put(x);
  for(std::size_t i = 0; i < m.triangles.size(); ++i) {
    le.put(std::uint8_t(3));
    for(std::uint32_t x : m.triangles[i])
      le.put(std::int32_t(x));
    for(std::uint8_t c : label_colour(m.labels[i]))
      le.put(c);
    le.put(m.labels[i]);
  }
}

// Binary STL: a unit normal (0 for a degenerate triangle) and the corners in
// float32, the label as the attribute word.
inline void write_stl(std::ostream& out, const Mesh_to_write& m)
{
  char header[80] = {};
  std::strncpy(header, "Topological_simplification binary STL; attribute = label", sizeof(header) - 1);
  out.write(header, 80);
  Little_endian_writer le(out);
  le.put(std::uint32_t(m.triangles.size()));
  for(std::size_t i = 0; i < m.triangles.size(); ++i) {
    const auto& a = m.points[m.triangles[i][0]];
    const auto& b = m.points[m.triangles[i][1]];
    const auto& c = m.points[m.triangles[i][2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for(double& x : n)
      x = len > 0 ? x / len : 0;
    for(double x : n)
      le.put(float(x));
    for(const auto* p : {&a, &b, &c})
      for(double x : *p)
        le.put(float(x));
    le.put(std::uint16_t(m.labels[i]));
  }
}

} // namespace io
} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Writes a triangle mesh to `path` in the format of its extension: `.off`,
/// `.obj`, `.ply` or `.stl`. Uses the face property `f:label` when present.
/// \throws Invalid_input naming the file for an unknown extension, a
///         non-triangle face, a file that cannot be opened, or a failed write.
template <class Point>
void write_mesh(const std::string& path, const CGAL::Surface_mesh<Point>& mesh,
                const Mesh_writer_options& options = Mesh_writer_options())
{
  using namespace internal::io;
  const std::string ext = lower_extension(path);
  if(mesh_format_of(path).empty())
    throw Invalid_input("write_mesh: unknown extension '" + ext + "' of '" + path +
                        "'; use .off, .obj, .ply or .stl");
  const Mesh_to_write m = mesh_to_write(path, mesh);
  const bool binary = ext == ".stl" || (ext == ".ply" && options.ply_binary);
  Staged_file staged(path); // renamed over `path` when complete: never a truncated file
  std::ofstream out(staged.temporary(), binary ? std::ios::binary | std::ios::out : std::ios::out);
  if(!out)
    throw Invalid_input("write_mesh: cannot open '" + path + "' for writing: " + std::strerror(errno));
  out << std::setprecision(17);
  if(ext == ".off")
    write_off(out, m);
  else if(ext == ".obj")
    write_obj(out, m);
  else if(ext == ".ply")
    write_ply(out, m, options.ply_binary);
  else
    write_stl(out, m);
  out.close();
  if(!out)
    throw Invalid_input("write_mesh: writing '" + path + "' failed: " + std::strerror(errno));
  if(!staged.commit())
    throw Invalid_input("write_mesh: cannot replace '" + path + "': " + std::strerror(errno));
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_WRITE_MESH_H
