// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fields of a NIfTI header that a volume keeps so that writing it to
// NIfTI again gives them back unchanged.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_NIFTI_METADATA_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_NIFTI_METADATA_H

#include <array>
#include <string>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// The header fields of a NIfTI-1 or NIfTI-2 file that are not the grid or the values, as
/// `read_nifti()` found them (NIfTI-1 floats converted to double exactly). The volume's
/// geometry (`origin`, `spacing`, `direction`) is derived from them when it is read; the
/// NIfTI writer writes them back unchanged as long as the volume's geometry still agrees with
/// them, and otherwise writes a fresh qform and sform of the volume's geometry with the same
/// codes. Other formats ignore them.
struct Nifti_metadata
{
  int version = 1;                                  ///< 1 (348-byte header) or 2 (540-byte header)
  int qform_code = 0;                               ///< 0 unknown, 1 scanner, 2 aligned, 3 Talairach, 4 MNI, ...
  int sform_code = 0;                               ///< the same codes for the sform
  std::array<double, 3> quatern{{0, 0, 0}};         ///< quatern_b, quatern_c, quatern_d
  std::array<double, 3> qoffset{{0, 0, 0}};         ///< qoffset_x, qoffset_y, qoffset_z
  /// pixdim[0] is qfac (the sign of the third qform axis), pixdim[1..3] the voxel sizes,
  /// pixdim[4..7] the other axes' steps (time step, ...).
  std::array<double, 8> pixdim{{1, 1, 1, 1, 1, 1, 1, 1}};
  /// srow_x, srow_y, srow_z: row-major 3x4 affine from voxel indices to world coordinates.
  std::array<double, 12> srow{{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}};
  int xyzt_units = 0;                               ///< space units in bits 0-2, time units in bits 3-5
  int intent_code = 0;                              ///< e.g. 1002 for a label map (NIFTI_INTENT_LABEL)
  std::array<double, 3> intent_p{{0, 0, 0}};        ///< intent_p1, intent_p2, intent_p3
  std::string intent_name;                          ///< at most 15 characters
  std::string descrip;                              ///< at most 79 characters
  /// The scaling of the file (values = stored * scl_slope + scl_inter; slope 0: none). The
  /// values of a volume read from NIfTI are already scaled; the writer stores the values with
  /// this scaling again when the written sample type holds the unscaled values exactly.
  double scl_slope = 0;
  double scl_inter = 0;                             ///< see `scl_slope`
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_NIFTI_METADATA_H
