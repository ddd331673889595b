// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// read_volume(): one entry point for every volume format.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_VOLUME_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_VOLUME_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>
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

#include <new>
#include <string>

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
  try {
    std::string format = lowercase(options.format);
    if(format.empty()) {
      const std::string ext = lower_extension(path), nifti_ext = nifti_stem(path).second;
      if(nifti_ext == ".nii" || nifti_ext == ".hdr" || nifti_ext == ".img")
        format = "nifti";
      else if(ext == ".tif" || ext == ".tiff")
        format = "tiff";
      else if(ext == ".nrrd" || ext == ".nhdr")
        format = "nrrd";
      else if(ext == ".mha" || ext == ".mhd")
        format = "metaimage";
      else if(ext == ".npy")
        format = "npy";
      else if(ext == ".mrc" || ext == ".map" || ext == ".ccp4" || ext == ".mrcs")
        format = "mrc";
      else if(ext == ".vtk")
        format = "vtk";
      else if(ext == ".vti")
        format = "vti";
      else if(ext == ".slc")
        format = "slc";
      else if(ext == ".raw" || options.raw_type)
        format = "raw";
      else {
        Input_file file(path);
        const std::string head = file.read_prefix(1024);
        if(head.compare(0, 7, "NRRD000") == 0)
          format = "nrrd";
        else if(head.compare(0, 6, "\x93NUMPY") == 0)
          format = "npy";
        else if(lowercase(head.substr(0, 14)) == "# vtk datafile")
          format = "vtk";
        else if(head.find("<VTKFile") != std::string::npos && head.find("\"ImageData\"") != std::string::npos)
          format = "vti";
        else if(head.compare(0, 6, "11111\n") == 0 || head.compare(0, 7, "11111\r\n") == 0)
          format = "slc";
        else if(head.size() == 1024 && head.compare(208, 3, "MAP") == 0)
          format = "mrc";
        else if(head.size() >= 348 && (head.compare(344, 4, std::string("n+1\0", 4)) == 0 ||
                                       head.compare(4, 4, std::string("n+2\0", 4)) == 0))
          format = "nifti";
        else if(is_tiff_magic(head))
          format = "tiff";
        else
          file.fail("unknown volume format (extension " + shown(ext) +
                    "); known: .nrrd .nhdr .mha .mhd .npy .mrc .map .ccp4 .vtk .vti .nii .nii.gz .hdr .img .tif "
                    ".tiff .slc .raw");
      }
    }
    if(format == "nrrd")
      return read_nrrd(path, options);
    if(format == "metaimage" || format == "mha" || format == "mhd")
      return read_metaimage(path, options);
    if(format == "npy")
      return read_npy(path, options);
    if(format == "mrc" || format == "ccp4")
      return read_mrc(path, options);
    if(format == "vtk")
      return read_vtk(path, options);
    if(format == "vti")
      return read_vti(path, options);
    if(format == "nifti" || format == "nii")
      return read_nifti(path, options);
    if(format == "tiff" || format == "tif")
      return read_tiff(path, options);
    if(format == "slc")
      return read_slc(path, options);
    if(format == "raw")
      return read_raw(path, options);
    throw Volume_read_error(path, "unknown format option " + shown(options.format) +
                                    " (nrrd, metaimage, npy, mrc, vtk, vti, nifti, tiff, slc or raw expected)");
  } catch(const std::bad_alloc&) {
    throw Volume_read_error(path, "not enough memory to read the volume");
  } catch(const std::length_error&) {
    throw Volume_read_error(path, "the volume is too large for this machine");
  }
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_VOLUME_H
