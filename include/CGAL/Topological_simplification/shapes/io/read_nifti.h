// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// NIfTI-1 and NIfTI-2 reader: `.nii`, `.nii.gz`, `.hdr`/`.img` pairs (each
// file may be gzip-compressed), either byte order, every scalar data type.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_NIFTI_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_NIFTI_H

#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/io/internal/inflate.h>
#include <CGAL/Topological_simplification/shapes/io/internal/input_file.h>
#include <CGAL/Topological_simplification/shapes/io/internal/nifti_frame.h>
#include <CGAL/Topological_simplification/shapes/io/internal/nifti_header.h>
#include <CGAL/Topological_simplification/shapes/io/internal/text.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_grid.h>
#include <CGAL/Topological_simplification/shapes/io/internal/volume_payload.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {
namespace io {

inline bool is_gzip(Input_file& f)
{
  const std::string head = f.read_prefix(2);
  return head.size() == 2 && static_cast<unsigned char>(head[0]) == 0x1f && static_cast<unsigned char>(head[1]) == 0x8b;
}

// The other file of a .hdr/.img pair: the same name with `ext` (".hdr" or
// ".img"), in the case of the given extension, gzip-compressed or not; the
// first that exists (else the uncompressed name, for the message).
inline std::string nifti_pair_file(const std::string& path, std::string ext)
{
  const auto [stem, given] = nifti_stem(path);
  const std::string typed = path.substr(stem.size(), given.size());
  if(typed != given) // upper case
    for(char& c : ext)
      if(c >= 'a' && c <= 'z')
        c = char(c - 'a' + 'A');
  for(const std::string& name : {stem + ext, stem + ext + ".gz", stem + ext + ".GZ"})
    if(std::filesystem::exists(name))
      return name;
  return stem + ext;
}

// The first `n` bytes of the file (or of its gzip stream), fewer when it is
// shorter.
inline std::string nifti_prefix(Input_file& f, bool gz, std::size_t n)
{
  if(!gz)
    return f.read_prefix(n);
  const std::vector<unsigned char> z = f.read_exact(0, std::min<std::uint64_t>(f.size(), 1 << 16), "header");
  std::string out;
  inflate_stream(f, z.data(), z.size(), 0, n,
                 [&](const unsigned char* p, std::size_t k) { out.append(reinterpret_cast<const char*>(p), k); },
                 true);
  return out;
}

// What a NIfTI header says about the data.
struct Nifti_image
{
  bool big = false;
  bool single_file = true; // magic n+1 / n+2; else a .hdr/.img pair
  std::vector<std::uint64_t> sizes;
  Sample_type type = Sample_type::uint8;
  std::uint64_t vox_offset = 0;
  Nifti_metadata meta;
};

inline void check_nifti_magic(const Input_file& f, const Nifti_reader_fields& h, Nifti_image& image)
{
  const int version = h.layout().version;
  const std::string magic = h.text(h.layout().magic, 4);
  const std::string one = version == 2 ? "n+2" : "n+1", pair = version == 2 ? "ni2" : "ni1";
  if(magic != one && magic != pair)
    f.fail("not a NIfTI-" + std::to_string(version) + " file: magic " + shown(magic) + " (" + one + " or " + pair +
           " expected; Analyze 7.5 headers are not supported)");
  image.single_file = magic == one;
}

// The grid, data type and data offset of a header, checked.
inline void read_nifti_grid(const Input_file& f, const Nifti_reader_fields& h, Nifti_image& image)
{
  const Nifti_layout& l = h.layout();
  const std::int64_t rank = h.integer(l.dim, 0);
  if(rank < 1 || rank > 7)
    f.fail("dim[0] = " + std::to_string(rank) + " is not a number of dimensions from 1 to 7");
  if(rank == 1)
    f.fail("dim[0] = 1: 1D images are not supported (2 or 3 dimensions expected)");
  for(int a = 1; a <= rank; ++a) {
    const std::int64_t n = h.integer(l.dim, a);
    if(n < 1)
      f.fail("dim[" + std::to_string(a) + "] = " + std::to_string(n) + " is not a positive size");
    if(a > 3 && n > 1)
      f.fail("dim[" + std::to_string(a) + "] = " + std::to_string(n) +
             ": images of more than 3 dimensions (time series, vectors) are not supported");
    if(a <= 3)
      image.sizes.push_back(std::uint64_t(n));
  }
  const std::int64_t code = h.integer(l.datatype);
  const std::optional<Sample_type> type = nifti_sample_type(code);
  if(!type)
    f.fail(nifti_unsupported_datatype(code));
  image.type = *type;
  const double offset = h.real(l.vox_offset);
  const double least = image.single_file ? double(l.header_bytes) : 0.0;
  if(!(offset >= least) || offset != std::floor(offset) || offset > 9007199254740992.0)
    f.fail("vox_offset " + shown(std::to_string(offset)) + " is not a whole number of bytes" +
           (image.single_file ? " after the " + std::to_string(l.header_bytes) + "-byte header" : std::string()));
  image.vox_offset = std::uint64_t(offset);
}

inline void read_nifti_metadata(const Nifti_reader_fields& h, Nifti_metadata& m)
{
  const Nifti_layout& l = h.layout();
  m.version = l.version;
  m.qform_code = int(h.integer(l.qform_code));
  m.sform_code = int(h.integer(l.sform_code));
  for(int i = 0; i < 3; ++i) {
    m.quatern[std::size_t(i)] = h.real(l.quatern, i);
    m.qoffset[std::size_t(i)] = h.real(l.qoffset, i);
    m.intent_p[std::size_t(i)] = h.real(l.intent_p, i);
  }
  for(int i = 0; i < 8; ++i)
    m.pixdim[std::size_t(i)] = h.real(l.pixdim, i);
  for(int i = 0; i < 12; ++i)
    m.srow[std::size_t(i)] = h.real(l.srow, i);
  m.xyzt_units = int(h.integer(l.xyzt_units));
  m.intent_code = int(h.integer(l.intent_code));
  m.intent_name = h.text(l.intent_name, nifti_intent_name_bytes);
  m.descrip = h.text(l.descrip, nifti_descrip_bytes);
  m.scl_slope = h.real(l.scl_slope);
  m.scl_inter = h.real(l.scl_inter);
}

// The header of `file` (inflated when it is gzip), its version and byte
// order from sizeof_hdr.
inline Nifti_image read_nifti_header(Input_file& file, bool gz)
{
  const std::string start = nifti_prefix(file, gz, 4);
  bool big = false;
  const int version =
    start.size() == 4 ? nifti_version_of(reinterpret_cast<const unsigned char*>(start.data()), big) : 0;
  if(version == 0)
    file.fail("not a NIfTI file: sizeof_hdr is neither 348 (NIfTI-1) nor 540 (NIfTI-2) in either byte order");
  const Nifti_layout& layout = nifti_layout(version);
  const std::string bytes = nifti_prefix(file, gz, layout.header_bytes);
  if(bytes.size() < layout.header_bytes)
    file.fail("header is truncated: " + std::to_string(layout.header_bytes) + " bytes expected, " +
              std::to_string(bytes.size()) + " found");
  const Nifti_reader_fields h(reinterpret_cast<const unsigned char*>(bytes.data()), layout, big);
  Nifti_image image;
  image.big = big;
  check_nifti_magic(file, h, image);
  if(version == 2 && bytes.compare(8, 4, "\r\n\032\n") != 0)
    file.fail("the NIfTI-2 magic is damaged (its bytes \\r\\n\\032\\n changed, as a text-mode transfer does)");
  read_nifti_grid(file, h, image);
  read_nifti_metadata(h, image.meta);
  return image;
}

// Values = stored * scl_slope + scl_inter when scl_slope is a non-zero
// number (an intercept that is not a number counts as 0).
inline void apply_nifti_scaling(const Input_file& f, Scalar_volume& v, const Nifti_metadata& m)
{
  if(!std::isfinite(m.scl_slope) || m.scl_slope == 0)
    return;
  const double slope = m.scl_slope, inter = std::isfinite(m.scl_inter) ? m.scl_inter : 0.0;
  std::size_t bad = v.values.size();
  for(std::size_t i = 0; i < v.values.size(); ++i) {
    v.values[i] = v.values[i] * slope + inter;
    if(bad == v.values.size() && !std::isfinite(v.values[i]))
      bad = i;
  }
  check_finite(f, v, bad);
}

// The frame of the standard's rule, refused when it is singular.
inline Axis_frame checked_nifti_frame(const Input_file& f, const Nifti_metadata& m)
{
  const Axis_frame frame = nifti_frame(m);
  const auto& x = frame.axes;
  const double det = x[0][0] * (x[1][1] * x[2][2] - x[1][2] * x[2][1]) - x[0][1] * (x[1][0] * x[2][2] - x[1][2] * x[2][0]) +
                     x[0][2] * (x[1][0] * x[2][1] - x[1][1] * x[2][0]);
  if(!std::isfinite(det) || det == 0)
    f.fail(m.sform_code > 0 ? "the sform (sform_code " + std::to_string(m.sform_code) + ") is singular or not finite"
                            : "the qform (qform_code " + std::to_string(m.qform_code) + ") is not finite");
  return frame;
}

} // namespace io
} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Reads a NIfTI-1 or NIfTI-2 image: `.nii`, `.nii.gz`, or a `.hdr`/`.img` pair (either file
/// may be gzip-compressed: `.hdr.gz`, `.img.gz`; either name may be given). The version and
/// byte order come from `sizeof_hdr` (348 or 540, in either order). Data types uint8, int8,
/// int16, uint16, int32, uint32, int64, uint64, float32, float64 (binary, complex, RGB and
/// float128 are refused); 2D (`dim[0] = 2`) and 3D images, and higher ranks whose extra axes
/// have size 1. `bitpix` is not used (the data type says the sample size).
///
/// Values: `scl_slope` and `scl_inter` are applied (value = stored * slope + inter) when the
/// slope is a non-zero number; `source_type` stays the stored type.
///
/// Geometry, by the NIfTI standard's methods: the sform when `sform_code > 0`, else the
/// qform (quaternion, `qoffset`, `pixdim`, `qfac = pixdim[0]`) when `qform_code > 0`, else
/// `pixdim` along the world axes from the world origin; a `pixdim[1..3]` that is not a
/// positive number counts as 1. The world coordinates are the file's own (RAS+ by the
/// standard) and are not converted; axes pointing backwards are flipped as in the other
/// readers (see `read_nrrd()`), so `direction` is often the identity. Every header field the
/// writer needs to give the file back (codes, quaternion, pixdim, sform, units, intent,
/// description, scaling) is kept in `Scalar_volume::nifti`; extensions are not.
///
/// \throws Volume_read_error on a bad sizeof_hdr or magic (Analyze 7.5 headers are refused),
/// bad dimensions, an unsupported data type, a bad vox_offset, a singular frame, missing,
/// truncated or corrupt data, NaN or infinite values.
inline Scalar_volume read_nifti(const std::string& path, const Volume_read_options& options = {})
{
  using namespace internal::io;
  const bool img_given = nifti_stem(path).second == ".img";
  Input_file file(img_given ? nifti_pair_file(path, ".hdr") : path);
  const bool gz = is_gzip(file);
  const Nifti_image image = read_nifti_header(file, gz);
  const Grid grid = check_grid(file, image.sizes, image.type, options);
  const Axis_frame frame = checked_nifti_frame(file, image.meta);
  Volume_payload payload = raw_payload(image.type, image.big ? Byte_order::big : Byte_order::little, 0);
  bool data_gz = gz;
  if(!image.single_file) {
    payload.data_file =
      std::filesystem::path(img_given ? path : nifti_pair_file(file.path(), ".img")).filename().string();
    Input_file data(resolve_data_file(file.path(), payload.data_file), file.path());
    data_gz = is_gzip(data);
  }
  if(data_gz) {
    payload.encoding = Payload_encoding::zlib;
    payload.skip = image.vox_offset;
    payload.longer_allowed = true;
  } else
    payload.offset = image.vox_offset;
  Scalar_volume v = Payload_reader(file, payload).read(grid);
  apply_nifti_scaling(file, v, image.meta);
  set_geometry(file, v, frame);
  v.nifti = image.meta;
  return v;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_READ_NIFTI_H
