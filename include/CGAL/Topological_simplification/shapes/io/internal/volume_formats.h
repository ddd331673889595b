// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What read_volume() and write_volume() share: the format a file name
// means, the one name of each spelling of Volume_read_options::format and
// Volume_write_options::format, and how running out of memory reads to a
// user.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VOLUME_FORMATS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VOLUME_FORMATS_H

#include <CGAL/Topological_simplification/shapes/io/internal/nifti_header.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>

#include <new>
#include <stdexcept>
#include <string>
#include <utility>

namespace CGAL {
namespace Topological_simplification {
namespace internal {
namespace io {

// The format named by the extension of `path` ("nrrd", "metaimage", "npy",
// "mrc", "vtk", "vti", "nifti", "tiff", "slc", "raw"), or "" for another one.
// NIfTI names may end in .gz (.nii.gz, .hdr.gz, .img.gz).
inline std::string volume_format_of_extension(const std::string& path)
{
  const std::string nifti_ext = nifti_stem(path).second;
  if(nifti_ext == ".nii" || nifti_ext == ".hdr" || nifti_ext == ".img")
    return "nifti";
  static const std::pair<const char*, const char*> extensions[] = {
    {".tif", "tiff"}, {".tiff", "tiff"}, {".nrrd", "nrrd"}, {".nhdr", "nrrd"}, {".mha", "metaimage"},
    {".mhd", "metaimage"}, {".npy", "npy"}, {".mrc", "mrc"}, {".map", "mrc"}, {".ccp4", "mrc"},
    {".mrcs", "mrc"}, {".vtk", "vtk"}, {".vti", "vti"}, {".slc", "slc"}, {".raw", "raw"}};
  const std::string ext = lower_extension(path);
  for(const auto& e : extensions)
    if(ext == e.first)
      return e.second;
  return "";
}

// The one name of a format option, whatever its spelling (case, and the
// aliases mha, mhd, ccp4, nii, tif).
inline std::string volume_format_name(const std::string& option)
{
  const std::string f = lowercase(option);
  if(f == "mha" || f == "mhd")
    return "metaimage";
  if(f == "ccp4")
    return "mrc";
  if(f == "nii")
    return "nifti";
  if(f == "tif")
    return "tiff";
  return f;
}

// Runs `io()`, and turns running out of memory into an `Error` naming
// `path`: "not enough memory to `what`", or the volume being too large to
// index on this machine.
template <class Error, class IO>
auto naming_memory_errors(const std::string& path, const char* what, IO&& io) -> decltype(io())
{
  try {
    return io();
  } catch(const std::bad_alloc&) {
    throw Error(path, std::string("not enough memory to ") + what);
  } catch(const std::length_error&) {
    throw Error(path, "the volume is too large for this machine");
  }
}

} // namespace io
} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_INTERNAL_VOLUME_FORMATS_H
