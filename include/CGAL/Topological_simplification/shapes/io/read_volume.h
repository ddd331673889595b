// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// read_volume(): one entry point for every volume format.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_VOLUME_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_VOLUME_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_formats.h>
#include <CGAL/Topological_simplification/shapes/io/read_metaimage.h>
#include <CGAL/Topological_simplification/shapes/io/read_mrc.h>
#include <CGAL/Topological_simplification/shapes/io/read_nifti.h>
#include <CGAL/Topological_simplification/shapes/io/read_npy.h>
#include <CGAL/Topological_simplification/shapes/io/read_nrrd.h>
#include <CGAL/Topological_simplification/shapes/io/read_raw.h>
#include <CGAL/Topological_simplification/shapes/io/read_slc.h>
#include <CGAL/Topological_simplification/shapes/io/read_tiff.h>
#include <CGAL/Topological_simplification/shapes/io/read_vti.h>
#include <CGAL/Topological_simplification/shapes/io/read_vtk.h>

#include <string>
#include <utility>

namespace CGAL {
namespace Topological_simplification {

namespace internal {
namespace io {

// The first bytes of a TIFF file: little- or big-endian, classic or BigTIFF.
inline bool is_tiff_magic(const std::string& head)
{
  const std::string m = head.substr(0, 4);
  return m == std::string("II*\0", 4) || m == std::string("MM\0*", 4) || m == std::string("II+\0", 4) ||
         m == std::string("MM\0+", 4);
}

// The format of a file whose extension names none, by its first bytes.
// \throws Volume_read_error when they match no format.
inline std::string volume_format_of_content(const std::string& path)
{
  Input_file file(path);
  const std::string head = file.read_prefix(1024);
  if(head.compare(0, 7, "NRRD000") == 0)
    return "nrrd";
  if(head.compare(0, 6, "\x93NUMPY") == 0)
    return "npy";
  if(lowercase(head.substr(0, 14)) == "# vtk datafile")
    return "vtk";
  if(head.find("<VTKFile") != std::string::npos && head.find("\"ImageData\"") != std::string::npos)
    return "vti";
  if(head.compare(0, 6, "11111\n") == 0 || head.compare(0, 7, "11111\r\n") == 0)
    return "slc";
  if(head.size() == 1024 && head.compare(208, 3, "MAP") == 0)
    return "mrc";
  if(head.size() >= 348 &&
     (head.compare(344, 4, std::string("n+1\0", 4)) == 0 || head.compare(4, 4, std::string("n+2\0", 4)) == 0))
    return "nifti";
  if(is_tiff_magic(head))
    return "tiff";
  file.fail("unknown volume format (extension " + shown(lower_extension(path)) +
            "); known: .nrrd .nhdr .mha .mhd .npy .mrc .map .ccp4 .vtk .vti .nii .nii.gz .hdr .img .tif "
            ".tiff .slc .raw");
  return "";
}

} // namespace io
} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Reads a scalar volume, choosing the reader by `options.format`, else by extension:
/// `.nrrd`/`.nhdr` NRRD, `.mha`/`.mhd` MetaImage, `.npy` NumPy, `.mrc`/`.map`/`.ccp4`/`.mrcs`
/// MRC/CCP4, `.vtk` legacy VTK, `.vti` VTK XML image data, `.nii`/`.nii.gz`/`.hdr`/`.img`
/// (and `.hdr.gz`, `.img.gz`) NIfTI, `.tif`/`.tiff` TIFF, `.slc` VolVis SLC, `.raw` RAW
/// (which needs `options.raw_dims` and `options.raw_type`), else by magic bytes (NRRD, NumPy,
/// VTK, VTK XML, SLC, MRC, NIfTI, TIFF); a file of another extension is read as RAW when
/// `options.raw_type` is set.
///
/// Every header field is validated before anything is allocated.
/// \throws Volume_read_error (an `Invalid_input`) with a one-line message naming the file and
/// the problem, for every unreadable, unsupported, inconsistent or truncated input and when
/// memory runs out.
inline Scalar_volume read_volume(const std::string& path, const Volume_read_options& options = {})
{
  using namespace internal::io;
  return naming_memory_errors<Volume_read_error>(path, "read the volume", [&]() {
    std::string format = volume_format_name(options.format);
    if(format.empty()) {
      format = volume_format_of_extension(path);
      if(format.empty())
        format = options.raw_type ? "raw" : volume_format_of_content(path);
    }
    using Reader = Scalar_volume (*)(const std::string&, const Volume_read_options&);
    static const std::pair<const char*, Reader> readers[] = {
      {"nrrd", read_nrrd}, {"metaimage", read_metaimage}, {"npy", read_npy},     {"mrc", read_mrc},
      {"vtk", read_vtk},   {"vti", read_vti},             {"nifti", read_nifti}, {"tiff", read_tiff},
      {"slc", read_slc},   {"raw", read_raw}};
    for(const auto& r : readers)
      if(format == r.first)
        return r.second(path, options);
    throw Volume_read_error(path, "unknown format option " + shown(options.format) +
                                    " (nrrd, metaimage, npy, mrc, vtk, vti, nifti, tiff, slc or raw expected)");
  });
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_VOLUME_H
