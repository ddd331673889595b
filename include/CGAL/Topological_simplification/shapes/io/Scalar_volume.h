// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A scalar field sampled on a regular grid, as the volume readers return it,
// the options of the readers, and the error they throw.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_SCALAR_VOLUME_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_SCALAR_VOLUME_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/io/Nifti_metadata.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// A scalar field sampled at the vertices of a regular grid of `size[0] x size[1] x size[2]`
/// points. Point `(i,j,k)` is at `origin + D (i spacing[0], j spacing[1], k spacing[2])`,
/// where the columns of `D = direction` are the unit vectors of the index axes in world
/// coordinates (the identity unless the file gives a rotated, permuted or sheared frame), and
/// its value is `values[i + size[0] (j + size[1] k)]` (x varies fastest). A 2D image has
/// `dimension == 2` and `size[2] == 1`.
///
/// Code that reads only `origin` and `spacing` sees the grid in its index frame; that is the
/// world frame exactly when `has_identity_direction()`. `simplify_volume()` contours in the
/// index frame and maps the mesh to the world frame with `world_point()`.
///
/// Values are stored as `double`: exact for every sample type up to 32-bit integers and
/// float64; 64-bit integers above 2^53 in magnitude are rounded. Readers never return NaN or
/// infinite values.
struct Scalar_volume
{
  int dimension = 3;                                ///< 2 or 3
  std::array<std::uint64_t, 3> size{{0, 0, 0}};     ///< points per axis, x first; trailing 1 in 2D
  std::array<double, 3> spacing{{1.0, 1.0, 1.0}};   ///< distance between points per axis, > 0
  std::array<double, 3> origin{{0.0, 0.0, 0.0}};    ///< position of point (0,0,0)
  /// Row-major 3x3 matrix whose column `a` is the unit vector of index axis `a` in world
  /// coordinates; its determinant is not 0 (the readers check it), and it is negative for a
  /// left-handed frame.
  std::array<double, 9> direction{{1, 0, 0, 0, 1, 0, 0, 0, 1}};
  std::vector<double> values;                       ///< x fastest, then y, then z
  std::string source_type;                          ///< sample type in the file: "uint8", "int16", "float32", ...
  /// The NIfTI header fields of a volume read from NIfTI (codes, quaternion, sform, units,
  /// intent, description, scaling), written back by the NIfTI writer; other formats ignore it.
  std::optional<Nifti_metadata> nifti;

  /// `size[0] * size[1] * size[2]`.
  std::uint64_t number_of_voxels() const { return size[0] * size[1] * size[2]; }

  /// Linear index of point `(i,j,k)`.
  std::size_t index(std::uint64_t i, std::uint64_t j, std::uint64_t k = 0) const
  {
    return std::size_t(i + size[0] * (j + size[1] * k));
  }

  /// Value at point `(i,j,k)` (unchecked).
  double value(std::uint64_t i, std::uint64_t j, std::uint64_t k = 0) const { return values[index(i, j, k)]; }
  /// The determinant of `direction`: negative for a left-handed frame.
  double direction_determinant() const
  {
    const auto& d = direction;
    return d[0] * (d[4] * d[8] - d[5] * d[7]) - d[1] * (d[3] * d[8] - d[5] * d[6]) +
           d[2] * (d[3] * d[7] - d[4] * d[6]);
  }
  /// Whether `direction` is the identity: the index frame is the world frame.
  bool has_identity_direction() const
  {
    return direction == std::array<double, 9>{{1, 0, 0, 0, 1, 0, 0, 0, 1}};
  }
  /// The world position of a point `p` given in the index frame (`origin + (i spacing[0],
  /// j spacing[1], k spacing[2])` for point `(i,j,k)`, at any real `i, j, k`): `origin +
  /// D (p - origin)`.
  std::array<double, 3> world_point(const std::array<double, 3>& p) const
  {
    const double d[3] = {p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]};
    std::array<double, 3> w;
    for(int r = 0; r < 3; ++r)
      w[std::size_t(r)] = origin[std::size_t(r)] + direction[std::size_t(3 * r)] * d[0] +
                          direction[std::size_t(3 * r + 1)] * d[1] + direction[std::size_t(3 * r + 2)] * d[2];
    return w;
  }
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Sample types the readers decode.
enum class Sample_type
{
  int8, uint8, int16, uint16, int32, uint32, int64, uint64, float16, float32, float64
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Byte order of multi-byte samples.
enum class Byte_order
{
  little, big
};

/// \ingroup PkgTopologicalSimplificationShapes
/// The name of a sample type as it appears in `Scalar_volume::source_type` ("uint8", ...,
/// "float16", "float32", "float64").
inline const char* sample_type_name(Sample_type t)
{
  switch(t) {
  case Sample_type::int8: return "int8";
  case Sample_type::uint8: return "uint8";
  case Sample_type::int16: return "int16";
  case Sample_type::uint16: return "uint16";
  case Sample_type::int32: return "int32";
  case Sample_type::uint32: return "uint32";
  case Sample_type::int64: return "int64";
  case Sample_type::uint64: return "uint64";
  case Sample_type::float16: return "float16";
  case Sample_type::float32: return "float32";
  case Sample_type::float64: return "float64";
  }
  return "?";
}

/// \ingroup PkgTopologicalSimplificationShapes
/// Bytes per sample.
inline std::size_t sample_type_size(Sample_type t)
{
  switch(t) {
  case Sample_type::int8: case Sample_type::uint8: return 1;
  case Sample_type::int16: case Sample_type::uint16: case Sample_type::float16: return 2;
  case Sample_type::int32: case Sample_type::uint32: case Sample_type::float32: return 4;
  case Sample_type::int64: case Sample_type::uint64: case Sample_type::float64: return 8;
  }
  return 1;
}

/// \ingroup PkgTopologicalSimplificationShapes
/// The sample type named `name` in the spelling of the RAW options (`--raw-type`):
/// `uint8`, `int8`, `uint16`, `int16`, `uint32`, `int32`, `float32`, `float64`; also `float16`,
/// `int64`, `uint64`. `std::nullopt` for anything else.
inline std::optional<Sample_type> sample_type_from_name(const std::string& name)
{
  for(Sample_type t : {Sample_type::int8, Sample_type::uint8, Sample_type::int16, Sample_type::uint16,
                       Sample_type::int32, Sample_type::uint32, Sample_type::int64, Sample_type::uint64,
                       Sample_type::float16, Sample_type::float32, Sample_type::float64})
    if(name == sample_type_name(t))
      return t;
  return std::nullopt;
}

/// \ingroup PkgTopologicalSimplificationShapes
/// Options of `read_volume()`. The `raw_*` fields describe a headerless RAW file and are
/// required for it (a `.raw` file, or any file when `format == "raw"`); the other formats
/// ignore them.
struct Volume_read_options
{
  /// Force a format instead of choosing by extension and magic bytes: "", "nrrd",
  /// "metaimage", "npy", "mrc", "vtk", "vti", "nifti", "tiff", "slc" or "raw".
  std::string format;
  /// RAW: points along x, y, z (all > 0; z = 1 for a single slice). Required.
  std::array<std::uint64_t, 3> raw_dims{{0, 0, 0}};
  /// RAW: sample type. Required.
  std::optional<Sample_type> raw_type;
  /// RAW: byte order of multi-byte samples.
  Byte_order raw_endian = Byte_order::little;
  /// RAW: bytes to skip at the start of the file.
  std::uint64_t raw_header_bytes = 0;
  /// RAW: spacing and origin of the grid (RAW files do not store them).
  std::array<double, 3> raw_spacing{{1.0, 1.0, 1.0}};
  /// RAW: origin of the grid.
  std::array<double, 3> raw_origin{{0.0, 0.0, 0.0}};
  /// Every reader refuses volumes of more points than this before allocating anything
  /// (also refused: volumes whose values would not fit in the machine's physical memory).
  std::uint64_t max_voxels = std::uint64_t(1) << 40;
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Thrown by the volume readers. `what()` is one line naming the file and the problem, for
/// example `Topological_simplification: neghip.nrrd: data is truncated: 287496 bytes expected,
/// 1000 found`.
class Volume_read_error : public File_read_error
{
public:
  /// An error reading `file`: `problem` says what is wrong.
  Volume_read_error(const std::string& file, const std::string& problem) : File_read_error(file, problem) {}
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_SCALAR_VOLUME_H
