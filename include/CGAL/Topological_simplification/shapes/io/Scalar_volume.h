// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A scalar field sampled on a regular grid, as the volume readers return it,
// the options of the readers, and the error they throw.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_SCALAR_VOLUME_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_SCALAR_VOLUME_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/io/Nifti_metadata.h>
#include <CGAL/Topological_simplification/shapes/io/Volume_view.h>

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
/// The frame (`spacing`, `origin`, `direction`) is that of `Grid_frame`. Code that reads only
/// `origin` and `spacing` sees the grid in its index frame; that is the
/// world frame exactly when `has_identity_direction()`. `simplify_volume()` contours in the
/// index frame and maps the mesh to the world frame with `world_point()`.
///
/// Values are stored as `double`: exact for every sample type up to 32-bit integers and
/// float64; 64-bit integers above 2^53 in magnitude are rounded. Readers never return NaN or
/// infinite values.
struct Scalar_volume : Grid_frame
{
  int dimension = 3;                                ///< 2 or 3
  std::array<std::uint64_t, 3> size{{0, 0, 0}};     ///< points per axis, x first; trailing 1 in 2D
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
  /// A view of `values` (float64, x fastest) in this volume's frame, valid while `values` is
  /// neither resized nor destroyed: what the pipeline reads.
  Volume_view view() const
  {
    Volume_view v = Volume_view::of(values.data(), size, dimension);
    static_cast<Grid_frame&>(v) = *this;
    return v;
  }
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Byte order of multi-byte samples.
enum class Byte_order
{
  little, big
};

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
