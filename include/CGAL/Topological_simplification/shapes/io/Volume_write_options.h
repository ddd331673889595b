// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The options of write_volume(), what it reports, and the error it throws.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_VOLUME_WRITE_OPTIONS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_VOLUME_WRITE_OPTIONS_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>

#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Compression of the written samples.
enum class Volume_compression
{
  none,    ///< raw samples
  deflate, ///< zlib's deflate: NRRD `gzip`, MetaImage and VTK XML zlib, TIFF deflate
  lzw      ///< TIFF only
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Options of `write_volume()`.
struct Volume_write_options
{
  /// Force a format instead of choosing by extension: "", "nrrd", "metaimage", "npy", "mrc",
  /// "vtk", "vti", "nifti" or "tiff".
  std::string format;
  /// The sample type written. Default: the volume's `source_type` when the format has it and it
  /// holds every value exactly, else the first type the format has among uint8, int8, uint16,
  /// int16, uint32, int32, int64, uint64 (integer values) or float32, float64 that does. A
  /// forced integer type must hold every value exactly; a forced float32 rounds.
  std::optional<Sample_type> type;
  /// Compression of NRRD (gzip), MetaImage and VTK XML (zlib) and TIFF data; `lzw` is TIFF's
  /// and means deflate in the others. NumPy, MRC and legacy VTK have none and ignore it; NIfTI
  /// is gzip-compressed when the name ends in `.gz` (`.nii.gz`, `.hdr.gz`) and ignores it.
  Volume_compression compression = Volume_compression::none;
  /// NIfTI version: 0 for the version of the volume's NIfTI metadata (1 without it), 1 or 2.
  /// Sizes above 32767 need NIfTI-2 and get it when this is 0.
  int nifti_version = 0;
};

/// \ingroup PkgTopologicalSimplificationShapes
/// What `write_volume()` wrote.
struct Volume_write_report
{
  Sample_type type = Sample_type::uint8; ///< the sample type written
  std::vector<std::string> files;        ///< the files written (two for a detached header or a pair)
  /// What the format could not hold and was dropped: "origin", "spacing", "direction",
  /// "2D" (written as a 3D volume of one slice), "NIfTI metadata".
  std::vector<std::string> lost;
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Thrown by `write_volume()`: an `Invalid_input` whose `what()` is one line,
/// "Topological_simplification: FILE: PROBLEM". A file that could not be written completely
/// is removed.
class Volume_write_error : public Invalid_input
{
public:
  /// An error writing `file`: `problem` says what is wrong.
  Volume_write_error(const std::string& file, const std::string& problem)
    : Invalid_input(internal::io::one_line(file + ": " + problem)), file_(file), problem_(problem)
  {}
  /// The file as given to the writer.
  const std::string& file() const { return file_; }
  /// The problem, without the file name.
  const std::string& problem() const { return problem_; }

private:
  std::string file_, problem_;
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_VOLUME_WRITE_OPTIONS_H
