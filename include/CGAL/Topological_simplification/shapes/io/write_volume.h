// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// write_volume(): one entry point for every volume format written.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_WRITE_VOLUME_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_WRITE_VOLUME_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/Volume_write_options.h>
#include <CGAL/Topological_simplification/shapes/io/internal/nifti_header.h>
#include <CGAL/Topological_simplification/shapes/io/internal/sample_encoding.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_formats.h>
#include <CGAL/Topological_simplification/shapes/io/internal/write_metaimage.h>
#include <CGAL/Topological_simplification/shapes/io/internal/write_mrc.h>
#include <CGAL/Topological_simplification/shapes/io/internal/write_nifti.h>
#include <CGAL/Topological_simplification/shapes/io/internal/write_npy.h>
#include <CGAL/Topological_simplification/shapes/io/internal/write_nrrd.h>
#include <CGAL/Topological_simplification/shapes/io/internal/write_tiff.h>
#include <CGAL/Topological_simplification/shapes/io/internal/write_vti.h>
#include <CGAL/Topological_simplification/shapes/io/internal/write_vtk.h>

#include <string>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Writes a scalar volume in the format of `options.format`, else of the extension:
/// `.nrrd` (data attached) and `.nhdr` (data in `.raw` or `.raw.gz` beside it) NRRD,
/// `.mha` (LOCAL) and `.mhd` (data in `.raw` or `.zraw`) MetaImage, `.npy` NumPy,
/// `.mrc`/`.map`/`.ccp4`/`.mrcs` MRC2014, `.vti` VTK XML image data, `.vtk` legacy VTK,
/// `.nii`, `.nii.gz`, `.hdr`/`.img` and `.hdr.gz` NIfTI, `.tif`/`.tiff` TIFF. Samples are
/// little-endian (legacy VTK big-endian, TIFF in the host's order), of the type
/// `options.type` or the default rule of `Volume_write_options::type`.
///
/// What each format holds: NRRD, MetaImage, VTK XML and NIfTI the origin, spacing and direction
/// (NIfTI-1 in float32); MRC and legacy VTK the origin and spacing (MRC in float32); TIFF the
/// spacing (x and y as float32 resolutions, z in a description that `read_volume()` reads;
/// not an ImageJ description: for that, ImageJ's readers may take the pages as one contiguous
/// block, which libtiff's layout, each directory after its data, is not); NumPy none. NIfTI,
/// NumPy and TIFF keep a 2D volume 2D, the others write it as one slice. NIfTI writes the
/// volume's `nifti` metadata back (see `Nifti_metadata`), with the voxels in the file's
/// original order. The returned report says what was dropped. Each file read back with
/// `read_volume()` gives the same values, and the same geometry where the format holds it.
///
/// \throws Volume_write_error naming the file for an unknown extension, a volume that is not
/// consistent (sizes, non-finite values, spacing, direction), values the sample type cannot
/// hold, options the format has not, or a failed write; a partly written file is removed.
inline Volume_write_report write_volume(const std::string& path, const Scalar_volume& volume,
                                        const Volume_write_options& options = {})
{
  using namespace internal::io;
  return naming_memory_errors<Volume_write_error>(path, "write the volume", [&]() {
    std::string format = volume_format_name(options.format);
    if(format.empty()) {
      format = volume_format_of_extension(path);
      if(format.empty() || format == "slc" || format == "raw") // read, not written
        throw Volume_write_error(path, "unknown volume format (extension " + shown(lower_extension(path)) +
                                         "); known: .nrrd .nhdr .mha .mhd .npy .mrc .map .vti .vtk .nii .nii.gz "
                                         ".hdr .hdr.gz .tif .tiff");
    }
    check_volume_to_write(path, volume);
    // Each format: its writer and what it holds (origin, spacing, direction, 2D, NIfTI metadata).
    struct Writer
    {
      const char* format;
      Volume_write_report (*write)(const std::string&, const Scalar_volume&, const Volume_write_options&);
      Format_holds holds;
    };
    static const Writer writers[] = {{"nrrd", write_nrrd, {}},
                                     {"metaimage", write_metaimage, {}},
                                     {"npy", write_npy, {false, false, false, true, false}},
                                     {"mrc", write_mrc, {true, true, false, false, false}},
                                     {"vti", write_vti, {}},
                                     {"vtk", write_vtk, {true, true, false, false, false}},
                                     {"nifti", write_nifti, {true, true, true, true, true}},
                                     {"tiff", write_tiff, {false, true, false, true, false}}};
    for(const Writer& w : writers)
      if(format == w.format) {
        Volume_write_report r = w.write(path, volume, options);
        note_lost(r, volume, w.holds);
        return r;
      }
    throw Volume_write_error(path, "unknown format option " + shown(options.format) +
                                     " (nrrd, metaimage, npy, mrc, vti, vtk, nifti or tiff expected)");
  });
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_WRITE_VOLUME_H
